"""Inner (attitude) loop of AGDI, equations (8)-(33) and (55)-(57), (61)-(64).

x_i = [theta, psi], x_r = [q, r], u_i = [delta_theta, delta_psi]. Each function returns a
Layer whose inputs are abstract symbols (A_r, B_r, H... as plain symbol columns), so every
formula is derived once, small, and checked against the paper in tests/test_inner_loop.py.
"""

from __future__ import annotations

import sympy as sp

from derive.eom import generalized_force, state_derivative
from derive.hydrodynamics import control_derivative
from derive.kinematics import H, euler_rates
from derive.layers import Layer, column, vec
from derive.symbols import (
    DELTA,
    MINV,
    PARAM,
    RING_WING,
    STATE,
    d_dt,
    parameter_vector,
    phi,
    psi,
    q,
    r,
    theta,
    u,
)

X_I = sp.Matrix([theta, psi])
X_R = sp.Matrix([q, r])
STATE_COL = sp.Matrix(STATE)
DELTA_COL = sp.Matrix(DELTA)
REF_I = column("theta_d", "psi_d", "theta_d_dot", "psi_d_dot", "theta_d_ddot", "psi_d_ddot")
X_ID, X_ID_DOT, X_ID_DDOT = REF_I[0:2, 0], REF_I[2:4, 0], REF_I[4:6, 0]
X_RD = column("q_d", "r_d")
A_R = column("A_r0", "A_r1")
B_R = sp.Matrix(2, 2, list(column("B_r00", "B_r01", "B_r10", "B_r11")))
B_R_DOT = sp.Matrix(2, 2, list(column("B_rdot00", "B_rdot01", "B_rdot10", "B_rdot11")))
GAINS_I = column("a_1", "a_2", "c_1", "c_2")
# The constraint layer takes x_r = [q, r] as its own input (it is evaluated at x_r and at
# x_rd), so its state input carries placeholders in the q, r slots.
X_FIXED = STATE_COL.xreplace({q: sp.Symbol("q_unused"), r: sp.Symbol("r_unused")})
X_R_IN = X_R
a_1, a_2, c_1, c_2 = GAINS_I


def D(a: sp.Expr, b: sp.Expr) -> sp.Matrix:
    """D(a, b) of (11): the diagonal weight matrix."""
    return sp.diag(a, b)


def attitude_rate_model(structure: str = RING_WING) -> tuple[sp.Matrix, sp.Matrix]:
    """A_r and B_r of (10) from the full model: the q, r rows of M^-1 f, affine in delta.

    The thrust force is exact in sin/cos; A_r is the q_dot, r_dot rows at delta = 0 and
    B_r their derivative with respect to delta at delta = 0 (the ring-wing part makes it
    speed-dependent). No accelerations remain: the full mass matrix has been inverted.
    """
    f0 = generalized_force(structure=structure).subs({d: 0 for d in DELTA})
    rows = MINV[4:6, :]
    return rows * f0, rows * control_derivative(structure)


def printed_B_r(structure: str = RING_WING) -> sp.Matrix:
    """B_r as printed under (10): diag(-T_p x_R / (J_y - M_qdot), T_p x_R / (J_z - N_rdot)).

    For the fins, the same form with their own direct moments: the fin lift
    k u^2 delta at x_w, k = rho/2 S_w CLa_w (the printed form assumes the thrust moment).
    """
    P = PARAM
    if structure == RING_WING:
        arm = P["T_p"] * P["x_R"]
    else:
        arm = sp.Rational(1, 2) * P["rho"] * P["S_w"] * P["CLa_w"] * u**2 * P["x_w"]
    return sp.diag(-arm / (P["J_y"] - P["M_qdot"]), arm / (P["J_z"] - P["N_rdot"]))


def model_layer(structure: str = RING_WING) -> Layer:
    """The controller's model: A_r at x_r and at x_rd (for (26), (28)), B_r and B_r-dot.

    B_r-dot is the chain rule along the model, with the measured gimbal angles as input.
    Also returns the printed diagonal B_r, selectable in the controller.
    """
    A_r, B_r = attitude_rate_model(structure)
    rates = dict(zip(STATE, state_derivative(structure=structure), strict=True))
    B_r_dot = d_dt(B_r, rates)
    printed = sp.Symbol("printed_B_r", real=True)
    return Layer(
        "inner_model",
        {"x": STATE_COL, "delta": DELTA_COL, "x_rd": X_RD, "p": parameter_vector(),
         "gains": sp.Matrix([printed])},
        {"A_r": A_r, "A_r_d": A_r.xreplace({q: X_RD[0], r: X_RD[1]}),
         "B_r": vec((1 - printed) * B_r + printed * printed_B_r(structure)),
         "B_r_dot": vec((1 - printed) * B_r_dot + printed * d_dt(printed_B_r(structure), rates)),
         "B_r_derived": vec(B_r), "B_r_printed": vec(printed_B_r(structure))},
    )


def constraint_layer() -> Layer:
    """xi_i (11), its derivatives (13)-(14) and the algebraic constraint A_i u_i = B_i (15)-(17).

    Derived: xi_i = e_i^T D e_i with e_i = x_i - x_id is differentiated twice along
    x_i' = H x_r (8) and x_r' = A_r + B_r u_i (10); the residual of (12),
    xi'' + c_1 xi' + c_2 xi, is affine in u_i: A_i is its gradient and B_i minus its value
    at u_i = 0. A_i-dot (for P_i-dot) follows by the chain rule with B_r-dot.
    """
    u_i = column("u_theta", "u_psi")
    e = X_I - X_ID
    xi = (e.T * D(a_1, a_2) * e)[0]
    Hm = H()
    x_i_rates = Hm * X_R
    angle_rates = euler_rates()
    x_r_rates = A_R + B_R * u_i
    first = {theta: x_i_rates[0], psi: x_i_rates[1],
             X_ID[0]: X_ID_DOT[0], X_ID[1]: X_ID_DOT[1]}
    xi_dot = d_dt(xi, first)
    second = {phi: angle_rates[phi], theta: x_i_rates[0], psi: x_i_rates[1],
              q: x_r_rates[0], r: x_r_rates[1],
              X_ID[0]: X_ID_DOT[0], X_ID[1]: X_ID_DOT[1],
              X_ID_DOT[0]: X_ID_DDOT[0], X_ID_DOT[1]: X_ID_DDOT[1]}
    xi_ddot = sp.expand(d_dt(xi_dot, second))
    residual = xi_ddot + c_1 * xi_dot + c_2 * xi
    A_i = sp.Matrix([[residual.diff(u_i[0]), residual.diff(u_i[1])]])
    B_i = -residual.subs({u_i[0]: 0, u_i[1]: 0})
    assert sp.expand(residual - (A_i * u_i)[0] + B_i) == 0  # affine in u_i
    B_r_rates = {b: bd for b, bd in zip(B_R, B_R_DOT, strict=True)}
    A_i_dot = d_dt(A_i, {**{k: vv for k, vv in second.items() if k not in (q, r)},
                         **B_r_rates})
    return Layer(
        "inner_constraint",
        {"x": X_FIXED, "x_r": X_R_IN, "ref": REF_I, "A_r": A_R, "B_r": vec(B_R),
         "B_r_dot": vec(B_R_DOT), "gains": GAINS_I},
        {"e": e, "e_dot": x_i_rates - X_ID_DOT, "xi": sp.Matrix([xi]),
         "xi_dot": sp.Matrix([xi_dot]), "A": vec(A_i), "A_dot": vec(A_i_dot),
         "B": sp.Matrix([B_i])},
    )


def reference_rate_layer() -> Layer:
    """The reference model (26) and the mismatch Delta_i (28).

    x_rd' = A_r(x_rd) + B_r A_i^+ B_i(x_rd);
    Delta_i = A_r - A_r(x_rd) + B_r A_i^+ (B_i - B_i(x_rd)),
    with A_i^+ the inverse supplied by the controller (derive/controller.py feeds A_i*).
    The particular control of the reference model is limited to the gimbal range
    (`u_limit_i`), as the applied one is: B_i(x_rd) holds -2 e'^T D e' with e' = H x_rd - x_id',
    so unlimited, x_rd' grows with |x_rd|^2 and escapes in finite time (docs/controller.md).
    """
    A_r_d = column("A_rd0", "A_rd1")
    A_pinv = column("Ap0", "Ap1")
    B_i, B_i_d = sp.symbols("B_i B_i_d", real=True)
    u_limit = sp.Symbol("u_limit_i", real=True)

    def limited(u: sp.Matrix) -> sp.Matrix:
        return u.applyfunc(lambda c: sp.Min(sp.Max(c, -u_limit), u_limit))

    x_rd_dot = A_r_d + B_R * limited(A_pinv * B_i_d)
    x_r_dot_nominal = A_R + B_R * limited(A_pinv * B_i)  # (21) with lambda_i = 0
    delta_i = x_r_dot_nominal - x_rd_dot
    return Layer(
        "inner_reference",
        {"A_r": A_R, "A_r_d": A_r_d, "B_r": vec(B_R), "A_pinv": A_pinv,
         "B_i": sp.Matrix([B_i]), "B_i_d": sp.Matrix([B_i_d]), "gains": sp.Matrix([u_limit])},
        {"x_rd_dot": x_rd_dot, "Delta": delta_i},
    )


def null_control_layer() -> Layer:
    """The null control P_i lambda_i of (33), derived from the Lyapunov function (29).

    V = e_r^T Pbar e_r with Pbar = P_i + eps I (29); along e_r' = Delta_i + B_r w (27),
    w = P_i lambda_i, V' = e_r^T (2 Pbar e_r' + P_i' e_r) (30). Asking for V' = -e_r^T Q_i e_r
    through the vector condition (32), 2 Pbar e_r' + P_i' e_r + Q_i e_r = 0, gives w by a
    linear solve. Also returned: P_i w, the same vector projected on the null space of A_i
    (PAPER-NOTES lead 10).
    """
    P = sp.Matrix(2, 2, list(column("P00", "P01", "P10", "P11")))
    P_dot = sp.Matrix(2, 2, list(column("Pd00", "Pd01", "Pd10", "Pd11")))
    delta_i = column("Delta0", "Delta1")
    e_r = X_R - X_RD
    gains = column("eps", "Q_1", "Q_2", "null_on_i", "null_projected_i")
    eps, Q_1, Q_2, on, projected = gains
    Q = sp.diag(Q_1, Q_2)
    w = column("w0", "w1")
    P_bar = P + eps * sp.eye(2)
    condition = 2 * P_bar * (delta_i + B_R * w) + P_dot * e_r + Q * e_r  # (32)
    sol = sp.solve(list(condition), list(w), dict=True)[0]
    w_sol = sp.Matrix([sp.together(sol[w[0]]), sp.together(sol[w[1]])])
    return Layer(
        "inner_null",
        {"P": vec(P), "P_dot": vec(P_dot), "B_r": vec(B_R), "Delta": delta_i,
         "x_r": X_R, "x_rd": X_RD, "gains": gains},
        {"w_used": on * ((1 - projected) * w_sol + projected * P * w_sol), "w": w_sol},
    )


def lyapunov_rate_identity() -> sp.Expr:
    """V' - e_r^T (2 Pbar e_r' + P' e_r) for symmetric P, which must vanish: (29) -> (30)."""
    p00, p01, p11, pd00, pd01, pd11, eps = sp.symbols("p00 p01 p11 pd00 pd01 pd11 eps")
    e_r = column("e_q", "e_r")
    e_r_dot = column("ed_q", "ed_r")
    P = sp.Matrix([[p00, p01], [p01, p11]])
    P_dot = sp.Matrix([[pd00, pd01], [pd01, pd11]])
    V = (e_r.T * (P + eps * sp.eye(2)) * e_r)[0]
    rates = {e_r[0]: e_r_dot[0], e_r[1]: e_r_dot[1], p00: pd00, p01: pd01, p11: pd11}
    V_dot = d_dt(V, rates)
    return sp.expand(V_dot - (e_r.T * (2 * (P + eps * sp.eye(2)) * e_r_dot + P_dot * e_r))[0])
