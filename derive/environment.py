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

from derive.kinematics import T1
from derive.layers import Layer, column
from derive.ports import Block, Entry, Layout
from derive.symbols import PARAM, STATE, x, y, z


def _env(name: str, unit: str, key: str = "", key_unit: str = "") -> Entry:
    """An entry of the water port, read from the scenario's [environment] table."""
    return Entry(name, unit, f"environment.{key or name}", key_unit or unit)


# The water, one value per run; scenario keys in the scenario's units (degrees).
ENV_LAYOUT = Layout("env", (Block("water", (
    _env("current_N", "m/s"), _env("current_E", "m/s"), _env("current_D", "m/s"),
    _env("wave_amplitude", "m"), _env("wave_period", "s"),
    _env("wave_direction", "rad", "wave_direction_deg", "deg"),
    _env("wave_phase", "rad", "wave_phase_deg", "deg"),
)),))
ENV_NAMES = ENV_LAYOUT.names
ENV = column(*ENV_NAMES)
E = dict(zip(ENV_NAMES, ENV, strict=True))


def wave_frequency() -> sp.Expr:
    """w [rad/s] of the scenario's wave, 2 pi / its period."""
    return 2 * sp.pi / E["wave_period"]


def vehicle_depth() -> sp.Expr:
    """The depth the wave field is taken at for the vehicle: its own, the surface's above
    the mean surface (z < 0)."""
    return sp.Max(z, 0)


def wave_potential(t: sp.Symbol, depth: sp.Expr) -> sp.Expr:
    """phi_w of a linear deep-water wave at NED position (x, y, depth)."""
    a, beta, phase = (E[n] for n in ("wave_amplitude", "wave_direction", "wave_phase"))
    omega = wave_frequency()
    k = omega**2 / PARAM["g"]
    return (a * omega / k * sp.exp(-k * depth)
            * sp.sin(k * (x * sp.cos(beta) + y * sp.sin(beta)) - omega * t + phase))


def orbital_velocity(t: sp.Symbol, depth: sp.Symbol) -> sp.Matrix:
    """grad phi_w, the wave's orbital velocity (NED) at (x, y, depth) and time t."""
    potential = wave_potential(t, depth)
    return sp.Matrix([potential.diff(x), potential.diff(y), potential.diff(depth)])


def orbital_speed_squared(depth: sp.Expr) -> sp.Expr:
    """|grad phi_w|^2 of the wave at `depth`: the squared speed of the orbital motion
    (a^2 w^2 exp(-2 k depth)). A deep-water wave's orbital speed is the same at every
    phase (tests/test_flow.py), so it is taken where the phase is 0 (x = y = 0, w t = the
    wave's phase), where the simplification is short."""
    t, at = sp.symbols("t depth", real=True)
    orbital = orbital_velocity(t, at)
    where = {x: 0, y: 0, t: E["wave_phase"] / wave_frequency()}
    return sp.simplify(orbital.dot(orbital).xreplace(where)).xreplace({at: depth})


def flow_layer() -> Layer:
    """NED water velocity (current + grad phi_w) and local acceleration at the vehicle."""
    t, depth = sp.symbols("t depth", real=True)
    orbital = orbital_velocity(t, depth)
    velocity = sp.Matrix([E["current_N"], E["current_E"], E["current_D"]]) + orbital
    acceleration = orbital.diff(t)
    at_vehicle = {depth: vehicle_depth()}
    return Layer(
        "flow", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE), "env": ENV,
                 "g": sp.Matrix([PARAM["g"]])},
        {"flow": sp.Matrix.vstack(velocity, acceleration).xreplace(at_vehicle)},
    )


def water_body_layer() -> Layer:
    """nu_c: the water's velocity at the vehicle (current and orbital) in body axes,
    T_1^T v_c, as the hydrodynamics see it (derive/hydrodynamics.relative_velocity). The
    runtime starts a run at cruise through the water with it: nu(0) = [U, 0, 0] + nu_c
    (agdi/scenario.initial_state)."""
    t = sp.Symbol("t", real=True)
    flow = flow_layer()
    velocity = flow.outputs["flow"][:3, 0]
    return Layer("water_body", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE), "env": ENV,
                                "g": sp.Matrix([PARAM["g"]])},
                 {"nu_c": T1().T * velocity})
