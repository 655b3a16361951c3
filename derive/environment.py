"""The water around the vehicle: a uniform current plus a linear (Airy) deep-water wave.

The "perturbed marine conditions" of the paper's Section VII are not specified; this is the
documented model the scenarios use. The wave is a velocity potential
    phi_w = (a omega / k) exp(-k z) sin(k (x cos beta + y sin beta) - omega t + phase),
z positive down (NED), with the deep-water dispersion k = omega^2 / g; its gradient is the
orbital velocity and the time derivative of that the local acceleration, both derived.
Above the surface (z < 0) the wave field is taken at z = 0.
"""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column
from derive.symbols import PARAM, STATE, x, y, z

ENV_NAMES = ("current_N", "current_E", "current_D", "wave_amplitude", "wave_period",
             "wave_direction", "wave_phase")
ENV = column(*ENV_NAMES)


def wave_potential(t: sp.Symbol, depth: sp.Expr) -> sp.Expr:
    """phi_w of a linear deep-water wave at NED position (x, y, depth)."""
    _, _, _, a, period, beta, phase = ENV
    omega = 2 * sp.pi / period
    k = omega**2 / PARAM["g"]
    return (a * omega / k * sp.exp(-k * depth)
            * sp.sin(k * (x * sp.cos(beta) + y * sp.sin(beta)) - omega * t + phase))


def flow_layer() -> Layer:
    """NED water velocity (current + grad phi_w) and local acceleration at the vehicle."""
    t, depth = sp.symbols("t depth", real=True)
    potential = wave_potential(t, depth)
    orbital = sp.Matrix([potential.diff(x), potential.diff(y), potential.diff(depth)])
    velocity = ENV[:3, 0] + orbital
    acceleration = orbital.diff(t)
    at_vehicle = {depth: sp.Max(z, 0)}
    return Layer(
        "flow", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE), "env": ENV,
                 "g": sp.Matrix([PARAM["g"]])},
        {"flow": sp.Matrix.vstack(velocity, acceleration).xreplace(at_vehicle)},
    )
