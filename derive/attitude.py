"""The corrected inner (attitude) loop: a model in moving water and per-axis constraints.

Two departures from the printed inner loop (8)-(17), both derived here and measured in
docs/controller.md:
- the model (10) is evaluated with the velocity through the water: the hydrodynamic
  forces of A_r and B_r see nu - [T_1^T v_c; 0], with v_c = [c_N, c_E, 0] the current
  estimated by derive/current_observer.py (the printed model takes the velocity over
  ground for it; with c = 0 the two are the same, tests/test_attitude.py);
- the scalar deviation xi_i = e_i^T D e_i >= 0 of (11) is replaced by the signed errors
  themselves, one constraint per axis, e_i'' + c_1 e_i' + c_2 e_i = 0 (each axis with roots
  of s^2 + c_1 s + c_2). The algebraic form A_i u_i = B_i then has a 2x2 A_i = H B_r, which
  does not vanish on the reference (the 1x2 row of (16) is proportional to e_i), and
  A_i u_i - B_i is the derivative of the signed surface s = e_i' + c_1 e_i + c_2 int(e_i)
  (derive/sliding.py), which changes sign with the errors.
"""

from __future__ import annotations

import sympy as sp

from derive.eom import generalized_force
from derive.inner_loop import B_R, REF_I, STATE_COL, X_I, X_ID, X_ID_DDOT, X_ID_DOT, X_R
from derive.kinematics import T1, H, euler_rates
from derive.layers import Layer, column, vec
from derive.symbols import (
    DELTA,
    FLOW,
    MINV,
    RING_WING,
    d_dt,
    parameter_vector,
    phi,
    psi,
    q,
    r,
    u,
    v,
    w,
)
from derive.symbols import theta as theta_

CURRENT = column("c_N", "c_E", "c_D")
CROSS = sp.Symbol("cross", real=True)
A_R = column("A_r0", "A_r1")
GAINS = column("c_1", "c_2")


def through_water() -> dict[sp.Symbol, sp.Expr]:
    """u, v, w -> the model's velocity through the water in the current [c_N, c_E, 0]:
    u - c_u, k (v - c_v), k (w - c_w) in body axes, k = `cross` (1: the whole sway and heave
    through the water; 0: the flight along the body axis only)."""
    c_body = T1().T * CURRENT
    k = CROSS
    return {u: u - c_body[0], v: k * (v - c_body[1]), w: k * (w - c_body[2])}


def water_relative_model(structure: str = RING_WING) -> tuple[sp.Matrix, sp.Matrix]:
    """A_r and B_r of (10) in a horizontal current [c_N, c_E] (NED, steady, uniform).

    The q, r rows of M^-1 f with the hydrodynamics on the velocity through the water
    (through_water), at delta = 0 (A_r) and their derivative with respect to delta there
    (B_r). The current is steady (no acceleration in NED), but in the turning body axes it
    moves: its added-mass force M_A (-omega x v_c^b) stays.
    """
    steady = dict(zip(FLOW, [*CURRENT, 0, 0, 0], strict=True))
    force = generalized_force(structure=structure,
                              through_water=through_water()).xreplace(steady)
    at_zero = {d: 0 for d in DELTA}
    rows = MINV[4:6, :]
    return rows * force.subs(at_zero), rows * force.jacobian(sp.Matrix(DELTA)).subs(at_zero)


def model_layer(structure: str = RING_WING) -> Layer:
    """The corrected controller's attitude-rate model: A_r, B_r (row-major) in the current."""
    A_r, B_r = water_relative_model(structure)
    return Layer("attitude_model", {"x": STATE_COL, "current": CURRENT, "p": parameter_vector(),
                                    "gains": sp.Matrix([CROSS])},
                 {"A_r": A_r, "B_r": vec(B_r)})


def constraint_layer() -> Layer:
    """Per-axis constraint e'' + c_1 e' + c_2 e = 0, e = x_i - x_id, in the form A u = B.

    e' = H x_r - x_id' (8); e'' follows along the Euler rates (phi moves too),
    x_r' = A_r + B_r u_i (10) and x_id'' -> x_id'' as the reference's given rate. The
    residual is affine in u_i: A (2x2) is its Jacobian, B minus its value at u_i = 0;
    closed form A = H B_r, B = x_id'' - H' x_r - H A_r - c_1 e' - c_2 e.
    """
    u_i = column("u_theta", "u_psi")
    c_1, c_2 = GAINS
    e = X_I - X_ID
    Hm = H()
    e_dot = Hm * X_R - X_ID_DOT
    angle_rates = euler_rates()
    x_r_rates = A_R + B_R * u_i
    rates = {phi: angle_rates[phi], theta_: angle_rates[theta_], psi: angle_rates[psi],
             q: x_r_rates[0], r: x_r_rates[1],
             X_ID_DOT[0]: X_ID_DDOT[0], X_ID_DOT[1]: X_ID_DDOT[1]}
    e_ddot = d_dt(e_dot, rates)
    residual = sp.expand(e_ddot + c_1 * e_dot + c_2 * e)
    A = residual.jacobian(u_i)
    B = -residual.subs({u_i[0]: 0, u_i[1]: 0})
    assert sp.expand(residual - A * u_i + B) == sp.zeros(2, 1)  # affine in u_i
    return Layer(
        "attitude_constraint",
        {"x": STATE_COL, "ref": REF_I, "A_r": A_R, "B_r": vec(B_R), "gains": GAINS},
        {"e": e, "e_dot": e_dot, "A": vec(A), "B": B},
    )
