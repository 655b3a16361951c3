"""Inner loop (8)-(33): the paper's formulas typed by hand against the derived layers."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from derive import inner_loop as il
from derive.eom import generalized_force, mass_matrix
from derive.hydrodynamics import control_derivative
from derive.inverse import inverse_layer
from derive.layers import column
from derive.sliding import sliding_surface
from derive.symbols import (
    DELTA,
    FINS,
    MINV,
    NU_DOT,
    PARAM,
    RING_WING,
    STATE,
    p,
    phi,
    psi,
    q,
    r,
    theta,
    u,
    v,
    w,
)

P = PARAM
RNG_SEED = 20261213


def hand_H() -> sp.Matrix:
    """(9) as printed."""
    return sp.Matrix([[sp.cos(phi), -sp.sin(phi)],
                      [sp.sin(phi) / sp.cos(theta), sp.cos(phi) / sp.cos(theta)]])


def hand_H_dot() -> sp.Matrix:
    """dH/dphi phi' + dH/dtheta theta', with phi' and theta' from (1) typed by hand."""
    phi_dot = p + (q * sp.sin(phi) + r * sp.cos(phi)) * sp.tan(theta)
    theta_dot = q * sp.cos(phi) - r * sp.sin(phi)
    return hand_H().diff(phi) * phi_dot + hand_H().diff(theta) * theta_dot


def constraint_symbols():
    layer = il.constraint_layer()
    return layer, il.X_ID, il.X_ID_DOT, il.X_ID_DDOT, il.A_R, il.B_R


def test_A_i_is_eq16():
    """(16): A_i = 2 e_i^T D(a_1, a_2) H B_r."""
    layer, x_id, *_ , B_r = constraint_symbols()
    e = sp.Matrix([theta, psi]) - x_id
    written = 2 * e.T * sp.diag(il.a_1, il.a_2) * hand_H() * B_r
    derived = sp.Matrix(layer.outputs["A"]).T
    assert sp.simplify(derived - written) == sp.zeros(1, 2)


def corrected_B_i() -> sp.Expr:
    """(17) corrected: -[2 e'^T D e' + 2 e^T D (H' x_r + H A_r - x_id'') + c_1 xi' + c_2 xi]."""
    x_id, x_id_dot, x_id_ddot, A_r = il.X_ID, il.X_ID_DOT, il.X_ID_DDOT, il.A_R
    D = sp.diag(il.a_1, il.a_2)
    x_r = sp.Matrix([q, r])
    e = sp.Matrix([theta, psi]) - x_id
    e_dot = hand_H() * x_r - x_id_dot
    xi = (e.T * D * e)[0]
    xi_dot = (2 * e.T * D * e_dot)[0]
    inner = hand_H_dot() * x_r + hand_H() * A_r - x_id_ddot
    return -((2 * e_dot.T * D * e_dot)[0] + (2 * e.T * D * inner)[0]
             + il.c_1 * xi_dot + il.c_2 * xi)


def printed_B_i_literal() -> sp.Expr:
    """(17) exactly as printed, with H' H^-1 x_id and c_2 [a_1, a_2] e_i'."""
    x_id, x_id_dot, x_id_ddot, A_r = il.X_ID, il.X_ID_DOT, il.X_ID_DDOT, il.A_R
    D = sp.diag(il.a_1, il.a_2)
    e = sp.Matrix([theta, psi]) - x_id
    e_dot = hand_H() * sp.Matrix([q, r]) - x_id_dot
    bracket = -x_id_ddot + hand_H_dot() * hand_H().inv() * x_id + hand_H() * A_r
    return (-(2 * e.T * D * bracket)[0] - (2 * e_dot.T * D * e_dot)[0]
            - 2 * il.c_1 * (e.T * D * e_dot)[0]
            - il.c_2 * (sp.Matrix([[il.a_1, il.a_2]]) * e_dot)[0])


def _random_subs(exprs, rng, n=1):
    free = sorted(set().union(*(e.free_symbols for e in exprs)), key=str)
    out = []
    for _ in range(n):
        vals = {s: rng.uniform(-1, 1) for s in free}
        vals[theta] = rng.uniform(-1.0, 1.0)
        out.append(vals)
    return out


def test_B_i_is_corrected_eq17():
    """(17) corrected: H' x_r for "H' H^-1 x_id", c_2 xi for "c_2 [a_1, a_2] e'"."""
    derived = il.constraint_layer().outputs["B"][0]
    assert sp.simplify(sp.expand(derived - corrected_B_i())) == 0


def test_B_i_printed_literally_differs():
    """(17) as printed is not the derived B_i: the typos change its value."""
    derived = il.constraint_layer().outputs["B"][0]
    literal = printed_B_i_literal()
    rng = np.random.default_rng(RNG_SEED)
    diffs = [abs(float((derived - literal).evalf(subs=s))) for s in _random_subs([literal], rng, 5)]
    assert min(diffs) > 1e-6


def test_xi_dot_is_eq13():
    """(13): xi_i' = 2 e_i^T D (H x_r - x_id')."""
    layer = il.constraint_layer()
    e = sp.Matrix([theta, psi]) - il.X_ID
    written = (2 * e.T * sp.diag(il.a_1, il.a_2) * (hand_H() * sp.Matrix([q, r]) - il.X_ID_DOT))[0]
    assert sp.simplify(layer.outputs["xi_dot"][0] - written) == 0


def test_constraint_follows_the_flow():
    """(14)-(15): xi'' from a finite difference of xi' along x_i' = H x_r, x_r' = A_r + B_r u
    equals A_i u - B_i - c_1 xi' - c_2 xi, at random states (the p rate moves phi)."""
    layer = il.constraint_layer()
    ins = layer.inputs
    args = [s for k in ins for s in ins[k]]
    f_xi_dot = sp.lambdify(args, layer.outputs["xi_dot"][0])
    f_xi = sp.lambdify(args, layer.outputs["xi"][0])
    f_A = sp.lambdify(args, list(layer.outputs["A"]))
    f_B = sp.lambdify(args, layer.outputs["B"][0])
    index = {s: i for i, s in enumerate(args)}
    rng = np.random.default_rng(RNG_SEED)
    h = 1e-5
    for _ in range(50):
        vals = rng.uniform(-1, 1, len(args))
        vals[index[theta]] = rng.uniform(-1.0, 1.0)
        u_i = rng.uniform(-1, 1, 2)
        A_r = vals[[index[s] for s in il.A_R]]
        B_r = vals[[index[s] for s in il.B_R]].reshape(2, 2)

        def rates(x, A_r=A_r, B_r=B_r, u_i=u_i):
            """Time derivative of every input along the model, gains and A_r, B_r held."""
            d = np.zeros_like(x)
            ph, th = x[index[phi]], x[index[theta]]
            qq, rr, pp = x[index[q]], x[index[r]], x[index[p]]
            d[index[phi]] = pp + (qq * np.sin(ph) + rr * np.cos(ph)) * np.tan(th)
            d[index[theta]] = qq * np.cos(ph) - rr * np.sin(ph)
            d[index[psi]] = (qq * np.sin(ph) + rr * np.cos(ph)) / np.cos(th)
            d[index[q]], d[index[r]] = A_r + B_r @ u_i
            for pos, der in ((il.X_ID, il.X_ID_DOT), (il.X_ID_DOT, il.X_ID_DDOT)):
                for a, b in zip(pos, der, strict=True):
                    d[index[a]] = x[index[b]]
            return d

        plus = vals + h * rates(vals)
        minus = vals - h * rates(vals)
        xi_ddot_fd = (f_xi_dot(*plus) - f_xi_dot(*minus)) / (2 * h)
        c1, c2 = vals[index[il.c_1]], vals[index[il.c_2]]
        predicted = (np.dot(f_A(*vals), u_i) - f_B(*vals)
                     - c1 * f_xi_dot(*vals) - c2 * f_xi(*vals))
        assert xi_ddot_fd == pytest.approx(predicted, rel=1e-5, abs=1e-7)


def coupling_free() -> dict:
    """CG at the origin, no added-mass coupling, no ring-wing lift."""
    return {P["x_g"]: 0, P["y_g"]: 0, P["z_g"]: 0, P["M_wdot"]: 0, P["N_vdot"]: 0,
            P["CLa_w"]: 0}


def test_B_r_reduces_to_printed_diagonal():
    """(10): the derived B_r equals diag(-T_p x_R/(J_y - M_qdot), T_p x_R/(J_z - N_rdot))
    once the CG offset, M_wdot, N_vdot and the ring-wing lift are zero."""
    zero = coupling_free()
    m_inv = mass_matrix().xreplace(zero).inv()
    _, B_r = il.attitude_rate_model()
    B_r = B_r.xreplace(zero).xreplace(dict(zip(MINV, m_inv, strict=True)))
    written = sp.diag(-P["T_p"] * P["x_R"] / (P["J_y"] - P["M_qdot"]),
                      P["T_p"] * P["x_R"] / (P["J_z"] - P["N_rdot"]))
    assert sp.simplify(B_r - written) == sp.zeros(2, 2)


def test_B_r_with_coupling_is_not_diagonal():
    """With M_wdot and the CG offset the derived B_r gains the ring-wing and coupling terms."""
    _, B_r = il.attitude_rate_model()
    assert B_r[0, 0].has(P["CLa_w"]) and B_r[0, 0].has(MINV[4, 2])


def printed_A_r_corrected(acc: dict) -> sp.Matrix:
    """A_r of (10) with its accelerations, the coefficients named as in [17], corrected:
    the N row's m{x_g(...) - y_g(...)} and (x_g W - x_b B) terms change sign (the derivation
    of (7) and of the restoring moment), and the M_vp v p, N_wp w p terms the print omits
    are added. Coefficients are identified with the model's (Kirchhoff, lift, ring-wing)."""
    k = P["rho"] * P["S_w"] * P["CLa_w"] / 2
    x_w = P["x_w"]
    W, B = P["m"] * P["g"], P["B"]
    ud, vd, wd = acc[NU_DOT[0]], acc[NU_DOT[1]], acc[NU_DOT[2]]
    M_q = -P["M_wdot"] - k * x_w**2
    M_w = P["X_udot"] - P["Z_wdot"] + P["M_uwl"] + k * x_w
    M_rp = P["K_pdot"] - P["N_rdot"]
    M_vp = -P["N_vdot"]
    N_r = P["N_vdot"] - k * x_w**2
    N_v = P["Y_vdot"] - P["X_udot"] + P["N_uvl"] - k * x_w
    N_pq = P["M_qdot"] - P["K_pdot"]
    N_wp = P["M_wdot"]
    m, xg, yg, zg = P["m"], P["x_g"], P["y_g"], P["z_g"]
    row_q = (-(P["J_x"] - P["J_z"]) * r * p
             - m * (zg * (ud - v * r + w * q) - xg * (wd - u * q + v * p))
             + P["M_wdot"] * wd + M_rp * r * p + M_q * u * q + M_w * u * w
             + P["M_ww"] * w * sp.Abs(w) + P["M_qq"] * q * sp.Abs(q)
             - (xg * W - P["x_b"] * B) * sp.cos(theta) * sp.cos(phi)
             - (zg * W - P["z_b"] * B) * sp.sin(theta)
             + M_vp * v * p) / (P["J_y"] - P["M_qdot"])
    row_r = (-(P["J_y"] - P["J_x"]) * p * q
             - m * (xg * (vd - w * p + u * r) - yg * (ud - v * r + w * q))
             + P["N_vdot"] * vd + N_pq * p * q + N_r * u * r + N_v * u * v
             + P["N_rr"] * r * sp.Abs(r) + P["N_vv"] * v * sp.Abs(v)
             + (xg * W - P["x_b"] * B) * sp.cos(theta) * sp.sin(phi)
             + (P["y_g"] * W - P["y_b"] * B) * sp.sin(theta)
             + N_wp * w * p) / (P["J_z"] - P["N_rdot"])
    return sp.Matrix([row_q, row_r])


def _random_vehicle(rng) -> dict:
    """Plausible random parameters: positive inertia, negative added-mass diagonals."""
    vals = {s: rng.uniform(-1, 1) for s in P.values()}
    for name in ("m", "J_x", "J_y", "J_z", "rho", "g", "B", "S_w", "CLa_w", "T_p"):
        vals[P[name]] = rng.uniform(1, 3)
    for name in ("X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot"):
        vals[P[name]] = -rng.uniform(0.1, 1)
    for name in ("x_g", "y_g", "z_g", "M_wdot", "N_vdot"):
        vals[P[name]] = rng.uniform(-0.1, 0.1)
    return vals


def test_A_r_is_corrected_eq10():
    """(10): the derived A_r (full mass matrix inverted) equals the printed implicit A_r,
    corrected, with the derived accelerations substituted, at random states and vehicles."""
    A_r, _ = il.attitude_rate_model()
    M = mass_matrix()
    f0 = generalized_force().xreplace({d: 0 for d in DELTA})
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(10):
        par = _random_vehicle(rng)
        state = {s: rng.uniform(-1, 1) for s in STATE}
        m_num = np.array(M.xreplace(par), dtype=float)
        f_num = np.array(f0.xreplace(par).xreplace(state), dtype=float).ravel()
        acc_num = np.linalg.solve(m_num, f_num)
        m_inv = dict(zip(MINV, np.linalg.inv(m_num).ravel(), strict=True))
        derived = np.array(A_r.xreplace(m_inv).xreplace(par).xreplace(state), dtype=float)
        acc = dict(zip(NU_DOT, acc_num, strict=True))
        written = np.array(printed_A_r_corrected(acc).xreplace(par).xreplace(state), dtype=float)
        np.testing.assert_allclose(derived.ravel(), written.ravel(), rtol=1e-10, atol=1e-12)


def test_control_derivative_enters_B_r():
    """B_r is the q, r rows of M^-1 times d(tau)/d(delta) at delta = 0."""
    _, B_r = il.attitude_rate_model()
    assert sp.expand(B_r - MINV[4:6, :] * control_derivative()) == sp.zeros(2, 2)


def _inverse_numeric():
    layer = inverse_layer("t")
    args = [s for k in layer.inputs for s in layer.inputs[k]]
    funcs = {k: sp.lambdify(args, list(v)) for k, v in layer.outputs.items()}
    return layer, args, funcs


def test_P_i_is_an_idempotent_null_projector():
    """(20): P_i P_i = P_i and A_i P_i = 0 (exact inverse, pinv_floor = 0)."""
    layer = inverse_layer("t")
    A = layer.inputs["A"]
    floor = layer.inputs["gains"][2]
    Pm = sp.Matrix(2, 2, list(layer.outputs["P"])).xreplace({floor: 0})
    assert sp.simplify(Pm * Pm - Pm) == sp.zeros(2, 2)
    assert sp.simplify(A.T * Pm) == sp.zeros(1, 2)
    pinv = layer.outputs["pinv"].xreplace({floor: 0})
    assert sp.simplify((A.T * pinv)[0]) == 1  # (19): A A^+ = 1


def test_P_dot_matches_finite_difference():
    """P_i' by the chain rule equals a central difference of P_i along A_i'."""
    layer, args, funcs = _inverse_numeric()
    rng = np.random.default_rng(RNG_SEED)
    iA, iAd = [args.index(s) for s in layer.inputs["A"]], [args.index(s)
                                                           for s in layer.inputs["A_dot"]]
    h = 1e-6
    for _ in range(100):
        x = rng.uniform(-1, 1, len(args))
        x[args.index(layer.inputs["gains"][2])] = 0.0
        plus, minus = x.copy(), x.copy()
        plus[iA] += h * x[iAd]
        minus[iA] -= h * x[iAd]
        fd = (np.array(funcs["P"](*plus)) - np.array(funcs["P"](*minus))) / (2 * h)
        np.testing.assert_allclose(funcs["P_dot"](*x), fd, rtol=1e-5, atol=1e-6)


def test_scaled_inverse_is_bounded_as_A_vanishes():
    """(56): A* = A^T/(A A^T + nu) -> 0 as A -> 0 for nu > 0, while A^+ grows as 1/|A|;
    and A* -> A^+ as nu -> 0."""
    layer, args, funcs = _inverse_numeric()
    x = np.zeros(len(args))
    iA = [args.index(s) for s in layer.inputs["A"]]
    i_nu = args.index(layer.inputs["nu"][0])
    x[i_nu] = 0.1
    norms_dsgi, norms_pinv = [], []
    for scale in (1e-1, 1e-3, 1e-6):
        x[iA] = np.array([0.6, -0.8]) * scale
        norms_dsgi.append(np.linalg.norm(funcs["dsgi"](*x)))
        norms_pinv.append(np.linalg.norm(funcs["pinv"](*x)))
    assert norms_dsgi[-1] < 1e-4 and norms_dsgi == sorted(norms_dsgi, reverse=True)
    assert norms_pinv[-1] > 1e5
    x[iA] = [0.6, -0.8]
    x[i_nu] = 1e-12
    np.testing.assert_allclose(funcs["dsgi"](*x), funcs["pinv"](*x), rtol=1e-10)


def test_scaling_factor_rate_is_eq55():
    """(55): nu' = -nu + gamma / ||e||^2 (with the regularising nu_floor added to ||e||^2)."""
    layer = inverse_layer("t")
    e, nu = layer.inputs["e"], layer.inputs["nu"][0]
    gamma, nu_floor, _ = layer.inputs["gains"]
    written = -nu + gamma / (e[0] ** 2 + e[1] ** 2 + nu_floor)
    assert sp.simplify(layer.outputs["nu_dot"][0] - written) == 0


def test_null_control_is_eq33():
    """(33): P_i lambda_i = -(Pbar B_r)^-1 (Pbar Delta_i + P_i' e_r / 2 + Q_i e_r / 2)."""
    layer = il.null_control_layer()
    Pm = sp.Matrix(2, 2, list(layer.inputs["P"]))
    Pd = sp.Matrix(2, 2, list(layer.inputs["P_dot"]))
    B_r = sp.Matrix(2, 2, list(layer.inputs["B_r"]))
    delta = layer.inputs["Delta"]
    e_r = layer.inputs["x_r"] - layer.inputs["x_rd"]
    eps, Q1, Q2, _, _ = layer.inputs["gains"]
    P_bar = Pm + eps * sp.eye(2)
    written = -(P_bar * B_r).inv() * (P_bar * delta + Pd * e_r / 2 + sp.diag(Q1, Q2) * e_r / 2)
    assert sp.simplify(layer.outputs["w"] - written) == sp.zeros(2, 1)


def test_lyapunov_rate_is_eq30():
    """(29) -> (30): V' = e_r^T (2 Pbar e_r' + P' e_r) for a symmetric P."""
    assert il.lyapunov_rate_identity() == 0


def test_reference_model_and_delta_are_eq26_eq28():
    """(26) x_rd' = A_r(x_rd) + B_r A^+ B_i(x_rd);
    (28) Delta_i = A_r - A_r(x_rd) + B_r A^+ (B_i - B_i(x_rd))."""
    layer = il.reference_rate_layer()
    ins = layer.inputs
    B_r = sp.Matrix(2, 2, list(ins["B_r"]))
    Ap, Bi, Bid = ins["A_pinv"], ins["B_i"][0], ins["B_i_d"][0]
    unlimited = {ins["gains"][0]: sp.oo}  # within the gimbal range the limit is inactive
    x_rd_dot = layer.outputs["x_rd_dot"].xreplace(unlimited)
    assert sp.expand(x_rd_dot - (ins["A_r_d"] + B_r * Ap * Bid)) == sp.zeros(2, 1)
    written = ins["A_r"] - ins["A_r_d"] + B_r * Ap * (Bi - Bid)
    assert sp.expand(layer.outputs["Delta"].xreplace(unlimited) - written) == sp.zeros(2, 1)


def test_sliding_surface_matches_constraint_order():
    """(64)-(65): order 2, s' = xi'' + c_1 xi' + c_2 xi; order 1, s' = xi' + c xi."""
    xi, xi_d, xi_dd, xi_i, c_a, c_b = sp.symbols("xi xi_d xi_dd xi_i c_a c_b")
    s2 = sliding_surface(2, xi, xi_d, xi_i, c_a, c_b)
    rates = {xi: xi_d, xi_d: xi_dd, xi_i: xi}
    ds2 = sum(sp.diff(s2, k) * v_ for k, v_ in rates.items())
    assert sp.expand(ds2 - (xi_dd + c_a * xi_d + c_b * xi)) == 0
    s1 = sliding_surface(1, xi, xi_d, xi_i, c_a, c_b)
    ds1 = sum(sp.diff(s1, k) * v_ for k, v_ in rates.items())
    assert sp.expand(ds1 - (xi_d + c_a * xi)) == 0
    with pytest.raises(ValueError, match="order 3"):
        sliding_surface(3, xi, xi_d, xi_i, c_a, c_b)


def test_adaptive_gain_is_eq62_eq63():
    """(61)-(63): u* = u_eq - C A* sign(s), C = ||u_eq|| C_hat + eta,
    C_hat' = -k_1 C_hat + k_2 eps ||u_eq|| |s|."""
    from derive.sliding import sliding_layer

    layer = sliding_layer("t", order=2)
    ins = layer.inputs
    c_a, c_b, eta, k1, k2, eps, boundary, on = ins["gains"]
    xi, xi_dot, xi_int = ins["xi"][0], ins["xi_dot"][0], ins["xi_int"][0]
    As, B, w_, C_hat = ins["dsgi"], ins["B"][0], ins["w"], ins["C_hat"][0]
    s = xi_dot + c_a * xi + c_b * xi_int
    u_eq = As * B + w_
    norm = sp.sqrt(u_eq.dot(u_eq))
    C = norm * C_hat + eta
    pure = {boundary: 0, on: 1}
    assert sp.simplify(layer.outputs["u"].xreplace(pure) - (u_eq - C * As * sp.sign(s))) == \
        sp.zeros(2, 1)
    written_rate = -k1 * C_hat + k2 * eps * norm * sp.Abs(s)
    assert sp.simplify(layer.outputs["C_hat_dot"][0].xreplace(pure) - written_rate) == 0


def test_layer_refuses_undeclared_symbols():
    """A layer whose output uses a symbol that no input declares is refused when built."""
    bad = column("a", "b")
    with pytest.raises(ValueError, match="undeclared"):
        from derive.layers import Layer

        Layer("bad", {"x": bad[:1, 0]}, {"y": bad})


def test_inner_null_control_switches():
    """w_used = on ((1 - projected) w + projected P w): each flag selects exactly its term."""
    layer = il.null_control_layer()
    ins, out = layer.inputs, layer.outputs
    *_, on, projected = ins["gains"]
    P = sp.Matrix(2, 2, list(ins["P"]))
    for flags, expected in [((1, 0), out["w"]), ((1, 1), P * out["w"]),
                            ((0, 1), sp.zeros(2, 1))]:
        chosen = out["w_used"].xreplace(dict(zip((on, projected), flags, strict=True)))
        assert sp.simplify(chosen - expected) == sp.zeros(2, 1), flags


def test_printed_B_r_is_the_form_under_eq10():
    """B_r as printed under (10), typed from the paper: diag(-T_p x_R / (J_y - M_qdot),
    T_p x_R / (J_z - N_rdot)); the fins' form has the fin lift k u^2 at x_w as the arm."""
    arm = P["T_p"] * P["x_R"]
    expected = sp.diag(-arm / (P["J_y"] - P["M_qdot"]), arm / (P["J_z"] - P["N_rdot"]))
    assert sp.simplify(il.printed_B_r(RING_WING) - expected) == sp.zeros(2, 2)
    fin = P["rho"] * P["S_w"] * P["CLa_w"] * u**2 * P["x_w"] / 2
    expected = sp.diag(-fin / (P["J_y"] - P["M_qdot"]), fin / (P["J_z"] - P["N_rdot"]))
    assert sp.simplify(il.printed_B_r(FINS) - expected) == sp.zeros(2, 2)
