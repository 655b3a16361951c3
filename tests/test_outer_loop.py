"""Outer loop (34)-(54): the paper's formulas typed by hand against the derived layers."""

from __future__ import annotations

import numpy as np
import sympy as sp

from derive import outer_loop as ol
from derive.symbols import phi, psi, theta, u, v, w, y, z

s_, c_ = sp.sin, sp.cos
RNG_SEED = 7


def printed_M_entries() -> dict[str, sp.Expr]:
    """The entries printed under (36), labels as printed (the last "M_(2,1)" is N_(2,1))."""
    return {
        "M11": -u * s_(theta) * s_(psi) + v * s_(phi) * c_(theta) * s_(psi)
        + w * c_(phi) * c_(theta) * s_(psi),
        "M12": -u * c_(theta) - v * s_(theta) * s_(phi) - w * s_(theta) * c_(phi),
        "M21": u * c_(theta) * c_(psi) + v * (s_(phi) * s_(theta) * c_(psi) - c_(phi) * s_(psi))
        + w * (s_(phi) * s_(psi) - c_(phi) * s_(theta) * c_(psi)),
        "M22": sp.Integer(0),
        "N11": u * c_(theta) * s_(psi) + v * (s_(phi) * s_(theta) * s_(psi) + c_(phi) * c_(psi))
        + w * (s_(theta) * c_(phi) * s_(psi) - s_(phi) * c_(psi)),
        "N21": -u * s_(theta) + v * s_(phi) * c_(theta) + w * c_(phi) * c_(theta),
    }


def test_N_is_the_position_rate():
    """(36): N = [y_dot, z_dot] of (1), equal to the printed N_(1,1) and the last "M_(2,1)"."""
    _, N = ol.linearised_kinematics()
    pr = printed_M_entries()
    assert sp.simplify(N - sp.Matrix([pr["N11"], pr["N21"]])) == sp.zeros(2, 1)


def test_M_is_the_jacobian_reindexed():
    """(36): the derived row-major Jacobian d[y', z']/d[theta, psi] against the printed entries:
    M[0,0] = printed M_(1,1), M[1,0] = printed M_(1,2), M[1,1] = 0 = printed M_(2,2), and
    M[0,1] = printed M_(2,1) except the sign of its w c_phi s_theta c_psi term."""
    M, _ = ol.linearised_kinematics()
    pr = printed_M_entries()
    assert sp.simplify(M[0, 0] - pr["M11"]) == 0
    assert sp.simplify(M[1, 0] - pr["M12"]) == 0
    assert sp.simplify(M[1, 1] - pr["M22"]) == 0
    corrected_21 = pr["M21"] + 2 * w * c_(phi) * s_(theta) * c_(psi)
    assert sp.simplify(M[0, 1] - corrected_21) == 0
    assert sp.simplify(M[0, 1] - pr["M21"]) != 0


def test_printed_eq34_mixes_rows_of_T1():
    """(34) as printed at dtheta = dpsi = 0 is not y_dot; (35) is z_dot."""
    _, N = ol.linearised_kinematics()
    y_dot_34 = (c_(psi) * c_(theta) * u
                + (c_(phi) * s_(theta) * s_(psi) - c_(phi) * s_(psi)) * v
                + (s_(psi) * s_(phi) - c_(phi) * s_(theta) * c_(psi)) * w)
    z_dot_35 = -s_(theta) * u + c_(theta) * s_(phi) * v + c_(phi) * c_(theta) * w
    assert sp.simplify(N[0] - y_dot_34) != 0
    assert sp.simplify(N[1] - z_dot_35) == 0


def test_linearisation_is_first_order_accurate():
    """(36): [y', z'](theta + dt, psi + dp) - (N + M [dt, dp]) shrinks as the square of the step."""
    M, N = ol.linearised_kinematics()
    args = [phi, theta, psi, u, v, w]
    fN, fM = sp.lambdify(args, list(N)), sp.lambdify(args, list(M))
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(20):
        a = rng.uniform(-1, 1, 6)
        errs = []
        for h in (1e-2, 1e-3):
            d = np.array([h, -h])
            b = a.copy()
            b[1] += d[0]
            b[2] += d[1]
            lin = np.array(fN(*a)) + np.array(fM(*a)).reshape(2, 2) @ d
            errs.append(np.linalg.norm(np.array(fN(*b)) - lin))
        assert errs[1] < errs[0] / 50


def test_A_o_is_eq42_and_B_o_first_order():
    """(42) A_o = 2 e_o^T D(a_3, a_4) M; B_o of the first-order constraint xi_o' + c_3 xi_o = 0:
    B_o = -(2 e_o^T D (N - x_od') + c_3 xi_o)."""
    layer = ol.constraint_layer()
    M, N = ol.M_SYM, ol.N_SYM
    e = sp.Matrix([y, z]) - ol.X_OD
    D = sp.diag(ol.a_3, ol.a_4)
    assert sp.expand(layer.outputs["A_first"].T - 2 * e.T * D * M) == sp.zeros(1, 2)
    written_B = -((2 * e.T * D * (N - ol.X_OD_DOT))[0] + ol.c_3 * (e.T * D * e)[0])
    assert sp.expand(layer.outputs["B_first"][0] - written_B) == 0


def printed_B_o_literal() -> sp.Expr:
    """(43) as printed: D(a_1, a_2), c_1, c_2 and "x_o''" where the outer loop's belong."""
    a1, a2, c1, c2 = sp.symbols("a_1 a_2 c_1 c_2", real=True)
    e = sp.Matrix([y, z]) - ol.X_OD
    e_dot = ol.N_SYM - ol.X_OD_DOT
    D = sp.diag(a1, a2)
    x_o_ddot = sp.Matrix(sp.symbols("yo_ddot zo_ddot", real=True))
    return ((2 * e.T * D * (x_o_ddot - ol.N_SYM))[0] + (2 * e_dot.T * D * e_dot)[0]
            + 2 * c1 * (e.T * D * e_dot)[0] + c2 * (e.T * D * e)[0])


def corrected_B_o() -> sp.Expr:
    """(43) corrected: D(a_3, a_4), c_3, c_4, x_od'' for "x_o''", signs of a stable constraint."""
    e = sp.Matrix([y, z]) - ol.X_OD
    e_dot = ol.N_SYM - ol.X_OD_DOT
    D = sp.diag(ol.a_3, ol.a_4)
    return ((2 * e.T * D * (ol.X_OD_DDOT - ol.N_SYM))[0] - (2 * e_dot.T * D * e_dot)[0]
            - 2 * ol.c_3 * (e.T * D * e_dot)[0] - ol.c_4 * (e.T * D * e)[0])


def test_B_o_printed_form_is_corrected_eq43():
    """(40)-(43): the second-order form under the paper's reading equals (43) corrected, and
    A_o is (42) in that form too."""
    layer = ol.constraint_layer()
    assert sp.expand(layer.outputs["B_printed"][0] - corrected_B_o()) == 0
    e = sp.Matrix([y, z]) - ol.X_OD
    A_42 = 2 * e.T * sp.diag(ol.a_3, ol.a_4) * ol.M_SYM
    assert sp.expand(layer.outputs["A_printed"].T - A_42) == sp.zeros(1, 2)


def test_B_o_printed_literally_is_not_a_stable_constraint():
    """(43) as printed (with a_3, c_3... substituted) has the opposite sign on the e_o', xi_o
    terms: it equals the corrected form only where those terms vanish."""
    a1, a2, c1, c2 = sp.symbols("a_1 a_2 c_1 c_2", real=True)
    x_o_ddot = sp.Matrix(sp.symbols("yo_ddot zo_ddot", real=True))
    relabelled = printed_B_o_literal().xreplace({a1: ol.a_3, a2: ol.a_4, c1: ol.c_3, c2: ol.c_4,
                                                 x_o_ddot[0]: ol.X_OD_DDOT[0],
                                                 x_o_ddot[1]: ol.X_OD_DDOT[1]})
    e = sp.Matrix([y, z]) - ol.X_OD
    e_dot = ol.N_SYM - ol.X_OD_DOT
    D = sp.diag(ol.a_3, ol.a_4)
    sign_terms = ((2 * e_dot.T * D * e_dot)[0] + 2 * ol.c_3 * (e.T * D * e_dot)[0]
                  + ol.c_4 * (e.T * D * e)[0])
    assert sp.expand(relabelled - corrected_B_o() - 2 * sign_terms) == 0


def test_outer_null_control_derived_from_eq53():
    """(48)-(53) solved for P_o lambda_o: with Delta_o = x_od' - M A_o^+ B_o - N (49, the
    desired rate for the printed "x_o'") and e_o'' = x_od'' - x_o'' (desired - actual),
    w = M^-1 (Delta_o + 2 Q_o^-1 R_o e_o''); the printed (54) M^-1 (2 R_o e_o'' + Q_o Delta_o)
    agrees only for Q_o = I."""
    layer = ol.null_control_layer()
    ins = layer.inputs
    M = sp.Matrix(2, 2, list(ins["M"]))
    R1, R2, Q1, Q2, *_ = ins["gains"]
    R, Q = sp.diag(R1, R2), sp.diag(Q1, Q2)
    e_ddot = ol.X_OD_DDOT - ins["x_o_ddot"]
    delta_o = ol.X_OD_DOT - M * ins["pinv"] * ins["B"][0] - ins["N"]
    assert sp.expand(layer.outputs["Delta"] - delta_o) == sp.zeros(2, 1)
    derived = M.inv() * (delta_o + 2 * Q.inv() * R * e_ddot)
    assert sp.simplify(layer.outputs["w"] - derived) == sp.zeros(2, 1)
    printed = M.inv() * (2 * R * e_ddot + Q * delta_o)
    assert sp.simplify(layer.outputs["w_printed"] - printed) == sp.zeros(2, 1)
    unit = {Q1: 1, Q2: 1}
    assert sp.simplify((layer.outputs["w"] - layer.outputs["w_printed"]).xreplace(unit)) == \
        sp.zeros(2, 1)
    assert sp.simplify(layer.outputs["w"] - layer.outputs["w_printed"]) != sp.zeros(2, 1)


def test_outer_null_control_switches():
    """w_used = on ((1 - projected) w_chosen + projected P w_chosen), w_chosen the derived w
    or, with null_printed_o, the printed (54): each flag selects exactly its term."""
    layer = ol.null_control_layer()
    ins, out = layer.inputs, layer.outputs
    *_, on, projected, printed = ins["gains"]
    P = sp.Matrix(2, 2, list(ins["P"]))
    for flags, expected in [((1, 0, 0), out["w"]), ((1, 0, 1), out["w_printed"]),
                            ((1, 1, 0), P * out["w"]), ((1, 1, 1), P * out["w_printed"]),
                            ((0, 1, 1), sp.zeros(2, 1))]:
        chosen = out["w_used"].xreplace(dict(zip((on, projected, printed), flags, strict=True)))
        assert sp.simplify(chosen - expected) == sp.zeros(2, 1), flags


def test_unprojected_outer_null_control_cancels_the_particular_part():
    """With A_o* = A_o^+, u_o = A_o^+ B_o + w (54) loses A_o^+ B_o: the position feedback;
    the projected P_o w keeps it (P_o A_o^+ = 0)."""
    layer = ol.null_control_layer()
    ins = layer.inputs
    u_o = ins["pinv"] * ins["B"][0] + layer.outputs["w"]
    assert sp.simplify(u_o.diff(ins["B"][0])) == sp.zeros(2, 1)
    assert sp.simplify(layer.outputs["w"].diff(ins["B"][0])) != sp.zeros(2, 1)


def test_acceleration_is_the_derivative_of_the_position_rate():
    """e_o'' of (53) uses [y, z]'' = d/dt (rows 2, 3 of T_1 [u, v, w]) along the model."""
    layer = ol.kinematics_layer()
    ins = layer.inputs
    args = [s for k in ins for s in ins[k]]
    f_acc = sp.lambdify(args, list(layer.outputs["x_o_ddot"]))
    f_N = sp.lambdify(args, list(layer.outputs["N"]))
    from derive.kinematics import T2

    f_T2 = sp.lambdify([phi, theta], T2())
    rng = np.random.default_rng(RNG_SEED)
    idx = {s: i for i, s in enumerate(args)}
    h = 1e-6
    for _ in range(50):
        a = rng.uniform(-1, 1, len(args))
        rates = np.zeros_like(a)
        x = ins["x"]
        euler = np.array(f_T2(a[idx[x[3]]], a[idx[x[4]]])) @ a[[idx[x[9]], idx[x[10]], idx[x[11]]]]
        for k in range(3):
            rates[idx[x[3 + k]]] = euler[k]
            rates[idx[x[6 + k]]] = a[idx[ins["nu_dot"][k]]]
        fd = (np.array(f_N(*(a + h * rates))) - np.array(f_N(*(a - h * rates)))) / (2 * h)
        np.testing.assert_allclose(f_acc(*a), fd, rtol=1e-6, atol=1e-8)
