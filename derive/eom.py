"""The 6-DOF equations of motion solved for the state derivative.

    (M_RB + M_A) nu_dot = tau(eta, nu, delta) - C_RB(nu) nu          (2)-(7)
    x_dot = [T_1 v; T_2 omega; M^-1 (tau - C_RB nu)]                 (1) and (2)-(7)

M = M_RB + M_A depends on the parameters only; its inverse enters as the symbols MINV,
evaluated once per parameter set by the kernel `mass_inverse` (see derive/symbols.py).
"""

from __future__ import annotations

import sympy as sp

from derive.hydrodynamics import added_mass_matrix, external_forces
from derive.kinematics import eta_dot
from derive.layers import Layer
from derive.rigid_body import rigid_body_coriolis, rigid_body_mass_matrix
from derive.symbols import (
    DELTA,
    FLOW,
    MINV,
    PARAM,
    PLANT_PARAMETERS,
    RING_WING,
    STATE,
    parameter_vector,
)


def mass_matrix() -> sp.Matrix:
    """M = M_RB + M_A, the full 6x6 mass matrix (rigid body about O plus added mass)."""
    return rigid_body_mass_matrix() + added_mass_matrix()


def generalized_force(with_flow: bool = False, structure: str = RING_WING,
                      through_water: dict[sp.Symbol, sp.Expr] | None = None) -> sp.Matrix:
    """f = tau - C_RB(nu) nu, so that M nu_dot = f (in moving water with `with_flow`, or with
    the hydrodynamics on the velocity map `through_water`: hydrodynamics.external_forces)."""
    return external_forces(with_flow, structure, through_water) - rigid_body_coriolis()


def nu_dot(with_flow: bool = False, structure: str = RING_WING) -> sp.Matrix:
    """Body accelerations M^-1 f, with M^-1 as the symbols MINV."""
    return MINV * generalized_force(with_flow, structure)


def state_derivative(with_flow: bool = False, structure: str = RING_WING) -> sp.Matrix:
    """The 12-state plant x_dot(x, delta, p[, flow]), state order of derive/symbols.STATE.

    nu is the velocity over ground (what a DVL in bottom lock measures), so the kinematics
    (1) integrate it directly; the hydrodynamics see the velocity through the water.
    """
    return sp.Matrix.vstack(eta_dot(), nu_dot(with_flow, structure))


def plant_layer(structure: str = RING_WING) -> Layer:
    """The plant x' = f(x, delta, p, flow) as a layer; flow = NED water velocity, acceleration."""
    return Layer("plant", {"x": sp.Matrix(STATE), "delta": sp.Matrix(DELTA),
                           "p": parameter_vector(), "flow": FLOW},
                 {"x_dot": state_derivative(with_flow=True, structure=structure)})


def mass_matrix_layer() -> Layer:
    """M = M_RB + M_A (row-major) from the plant parameters; inverted numerically once."""
    return Layer("mass_matrix", {"p": sp.Matrix([PARAM[n] for n, _ in PLANT_PARAMETERS])},
                 {"M": sp.Matrix(list(mass_matrix()))})
