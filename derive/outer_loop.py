"""Outer (position) loop of AGDI, equations (34)-(54) and (58)-(60).

x_o = [y_e, z_e] (east, depth), u_o = [dtheta_d, dpsi_d]; theta_d = theta + dtheta_d and
psi_d = psi + dpsi_d go to the inner loop through the command filter.
"""

from __future__ import annotations

import sympy as sp

from derive.kinematics import T1, euler_rates
from derive.layers import Layer, column, vec
from derive.symbols import NU, STATE, d_dt, psi, theta, y, z

STATE_COL = sp.Matrix(STATE)
REF_O = column("y_d", "z_d", "y_d_dot", "z_d_dot", "y_d_ddot", "z_d_ddot")
X_OD, X_OD_DOT, X_OD_DDOT = REF_O[0:2, 0], REF_O[2:4, 0], REF_O[4:6, 0]
NU_DOT_IN = column("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot", prefix="m_")
M_SYM = sp.Matrix(2, 2, list(column("M00", "M01", "M10", "M11")))
N_SYM = column("N0", "N1")
GAINS_O = column("a_3", "a_4", "c_3", "c_4", "printed_outer")
a_3, a_4, c_3, c_4, printed_outer = GAINS_O


def position_rates() -> sp.Matrix:
    """[y_e, z_e]-dot: the second and third rows of T_1 [u, v, w] (1)."""
    return (T1() * NU[:3, 0])[1:3, 0]


def linearised_kinematics() -> tuple[sp.Matrix, sp.Matrix]:
    """M and N of (36): [y, z]-dot(theta + dtheta, psi + dpsi) ~ N + M [dtheta, dpsi].

    First-order Taylor expansion about the current attitude: N is the value of
    [y_dot, z_dot], M its row-major Jacobian with respect to [theta, psi].
    """
    rates = position_rates()
    return rates.jacobian(sp.Matrix([theta, psi])), rates


def kinematics_layer() -> Layer:
    """M, N (36) and the measured acceleration [y, z]-ddot along the model, for e_o-ddot (53)."""
    M, N = linearised_kinematics()
    angle_rates = euler_rates()
    nu_rates = dict(zip(NU, NU_DOT_IN, strict=True))
    accel = d_dt(N, {**angle_rates, **nu_rates})
    return Layer("outer_kinematics", {"x": STATE_COL, "nu_dot": NU_DOT_IN},
                 {"M": vec(M), "N": N, "x_o_ddot": accel})


def D(a: sp.Expr, b: sp.Expr) -> sp.Matrix:
    """D(a_3, a_4) of (37)."""
    return sp.diag(a, b)


def constraint_layer() -> Layer:
    """xi_o (37) and the algebraic constraint A_o u_o = B_o (41), in two forms.

    Derived (the default): along x_o' = M u_o + N (36), xi_o' = 2 e_o^T D (M u_o + N - x_od')
    already contains u_o, so the relative degree is 1 and the constraint that order gives
    is xi_o' + c_3 xi_o = 0: A_o = 2 e_o^T D M (42) and B_o = -(2 e_o^T D (N - x_od') + c_3 xi_o).

    Printed, corrected (`printed_outer` = 1): the second-order constraint (40),
    xi_o'' + c_3 xi_o' + c_4 xi_o = 0 with (39), under the paper's reading of M u_o + N in
    place of the position acceleration x_o'' in e_o'' = x_o'' - x_od''. It keeps the form of
    (43) with a_3, a_4, c_3, c_4 for a_1, a_2, c_1, c_2, x_od'' for "x_o''" and the signs
    of a stable constraint (docs/derivation.md).
    """
    u_o = column("u_dtheta", "u_dpsi")
    # Derived in the errors e_o = x_o - x_od as symbols of their own, which become
    # y - y_d, z - z_d only at the end: expanded in y and y_d, (y - y_d)^2 would lose digits
    # in proportion to |y|^2 (1e-6 relative at 10 km along a track) before it cancels.
    e = column("e_y", "e_z")
    xi = (e.T * D(a_3, a_4) * e)[0]
    along_model = M_SYM * u_o + N_SYM
    first = d_dt(xi, {e[0]: along_model[0] - X_OD_DOT[0], e[1]: along_model[1] - X_OD_DOT[1]})
    residual_1 = sp.expand(first + c_3 * xi)
    # second order, the paper's reading: e_o' measured (= N - x_od'), e_o'' = M u_o + N - x_od''
    e_dot = N_SYM - X_OD_DOT
    e_ddot = along_model - X_OD_DDOT
    xi_dot = (2 * e.T * D(a_3, a_4) * e_dot)[0]
    xi_ddot = (2 * e_dot.T * D(a_3, a_4) * e_dot + 2 * e.T * D(a_3, a_4) * e_ddot)[0]
    residual_2 = sp.expand(xi_ddot + c_3 * xi_dot + c_4 * xi)
    forms = []
    for res in (residual_1, residual_2):
        A = sp.Matrix([res.diff(u_o[0]), res.diff(u_o[1])])
        B = -res.subs({u_o[0]: 0, u_o[1]: 0})
        forms.append((A, B))
    (A1, B1), (A2, B2) = forms
    errors = {e[0]: y - X_OD[0], e[1]: z - X_OD[1]}
    outputs = {
        "e": e, "e_dot": e_dot, "xi": sp.Matrix([xi]), "xi_dot": sp.Matrix([xi_dot]),
        "A": (1 - printed_outer) * A1 + printed_outer * A2,
        "B": sp.Matrix([(1 - printed_outer) * B1 + printed_outer * B2]),
        "A_first": A1, "B_first": sp.Matrix([B1]), "A_printed": A2, "B_printed": sp.Matrix([B2]),
    }
    return Layer(
        "outer_constraint",
        {"x": STATE_COL, "ref": REF_O, "M": vec(M_SYM), "N": N_SYM, "gains": GAINS_O},
        {k: v.xreplace(errors) for k, v in outputs.items()},
    )


def null_control_layer() -> Layer:
    """The outer null control P_o lambda_o of (46)/(54), derived from (48)-(53).

    With u_o = A_o^+ B_o + w (45), w = P_o lambda_o, the model (36) predicts the velocity
    error e_o' = x_o' - x_od' = N + M (A_o^+ B_o + w) - x_od' (48)-(49). The Lyapunov
    function V = e_o'^T R_o e_o' (50) has V' = 2 e_o'^T R_o e_o'' (51) = -e_o'^T Q_o e_o' (52)
    through the vector condition 2 R_o e_o'' + Q_o e_o' = 0 (53), solved here for w.
    In the paper's terms, Delta_o = x_od' - M A_o^+ B_o - N (the printed "x_o'" is the
    desired rate x_od': with the measured rate, x_o' = N at the linearisation point and
    Delta_o would not depend on the reference velocity at all) and the errors are
    desired - actual, so (49) reads e_o' = Delta_o - M w and the solution is
    w = M^-1 (Delta_o + 2 Q_o^-1 R_o e_o''); the printed (54), M^-1 (2 R_o e_o'' + Q_o Delta_o),
    is the same only for Q_o = I. `null_projected_o` applies P_o (PAPER-NOTES lead 10).
    """
    w_ = column("w0", "w1")
    pinv = column("Ap0", "Ap1")
    B_o = sp.Symbol("B_o", real=True)
    x_o_ddot = column("xo_ddot0", "xo_ddot1")
    P = sp.Matrix(2, 2, list(column("P00", "P01", "P10", "P11")))
    gains = column("R_1", "R_2", "Qo_1", "Qo_2", "null_on_o", "null_projected_o",
                   "null_printed_o")
    R_1, R_2, Q_1, Q_2, on, projected, printed = gains
    R, Q = sp.diag(R_1, R_2), sp.diag(Q_1, Q_2)
    e_dot = N_SYM + M_SYM * (pinv * B_o + w_) - X_OD_DOT     # (36), (45), (48)
    e_ddot = x_o_ddot - X_OD_DDOT
    condition = 2 * R * e_ddot + Q * e_dot                     # (53)
    sol = sp.solve(list(condition), list(w_), dict=True)[0]
    w_sol = sp.Matrix([sp.together(sol[w_[0]]), sp.together(sol[w_[1]])])
    delta_o = X_OD_DOT - M_SYM * pinv * B_o - N_SYM            # (49), desired rate
    w_printed = M_SYM.inv() * (2 * R * (-e_ddot) + Q * delta_o)  # (54) as printed
    w_chosen = (1 - printed) * w_sol + printed * w_printed
    w_used = on * ((1 - projected) * w_chosen + projected * P * w_chosen)
    return Layer(
        "outer_null",
        {"M": vec(M_SYM), "N": N_SYM, "pinv": pinv, "B": sp.Matrix([B_o]),
         "x_o_ddot": x_o_ddot, "ref": REF_O, "P": vec(P), "gains": gains},
        {"w_used": w_used, "w": w_sol, "w_printed": w_printed, "Delta": delta_o},
    )
