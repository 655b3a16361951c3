"""The adaptive sliding-mode term of AGDI: (61)-(64) inner, (67)-(70) outer.

For a constraint of order n the sliding variable is s = xi^(n-1) + ... + c_n integral(xi),
so that s' is the constraint residual, A u - B (66)/(71) (PAPER-NOTES lead 9):
order 2 (inner, and the printed outer form): s = xi' + c_a xi + c_b int(xi)   (64), (70);
order 1 (the derived outer form):            s = xi + c_a int(xi).
"""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column, vec


def sliding_surface(order: int, xi: sp.Expr, xi_dot: sp.Expr, xi_int: sp.Expr,
                    c_a: sp.Expr, c_b: sp.Expr) -> sp.Expr:
    """s for a constraint of the given order (1 or 2), from xi, xi' and int(xi)."""
    if order == 2:
        return xi_dot + c_a * xi + c_b * xi_int
    if order == 1:
        return xi + c_a * xi_int
    raise ValueError(f"constraint order {order}; allowed: 1 or 2")


def sliding_layer(name: str, order: int | None) -> Layer:
    """u* = u_eq - C A* sat(s) (61)/(67), C = ||u_eq|| C_hat + eta (62)/(68), C_hat' (63)/(69).

    u_eq = A* B + P lambda is the nominal GDI control (57)/(60). s/|s| of the paper is
    sign(s) (s is scalar, PAPER-NOTES lead 8); `boundary` > 0 replaces it by the boundary
    layer s / (|s| + boundary), `boundary` = 0 keeps the pure sign. `order2` selects the
    surface of a second-order (1) or first-order (0) constraint when `order` is None (the
    outer loop, whose constraint order is an option); `sliding_on` = 0 removes the term.
    """
    xi, xi_dot, xi_int, B, C_hat = sp.symbols("xi xi_dot xi_int B C_hat", real=True)
    dsgi = column("As0", "As1")
    w = column("w0", "w1")
    names = ["c_a", "c_b", "order2", "eta", "k_a", "k_b", "eps_s", "boundary", "sliding_on"]
    if order is not None:
        names.remove("order2")
    gains = column(*names)
    g = dict(zip(names, gains, strict=True))
    c_a, c_b, eta, boundary, on = g["c_a"], g["c_b"], g["eta"], g["boundary"], g["sliding_on"]
    k_a, k_b, eps_s = g["k_a"], g["k_b"], g["eps_s"]
    if order is None:
        s = (g["order2"] * sliding_surface(2, xi, xi_dot, xi_int, c_a, c_b)
             + (1 - g["order2"]) * sliding_surface(1, xi, xi_dot, xi_int, c_a, c_b))
    else:
        s = sliding_surface(order, xi, xi_dot, xi_int, c_a, c_b)
    u_eq = dsgi * B + w
    norm_u_eq = sp.sqrt(u_eq[0] ** 2 + u_eq[1] ** 2)
    C = norm_u_eq * C_hat + eta
    sat = sp.Piecewise((s / (sp.Abs(s) + boundary), boundary > 0), (sp.sign(s), True))
    u = u_eq - on * C * dsgi * sat
    C_hat_dot = on * (-k_a * C_hat + k_b * eps_s * norm_u_eq * sp.Abs(s))
    return Layer(
        name,
        {"xi": sp.Matrix([xi]), "xi_dot": sp.Matrix([xi_dot]), "xi_int": sp.Matrix([xi_int]),
         "dsgi": dsgi, "B": sp.Matrix([B]), "w": w, "C_hat": sp.Matrix([C_hat]), "gains": gains},
        {"u": u, "s": sp.Matrix([s]), "C_hat_dot": sp.Matrix([C_hat_dot])},
    )


def vector_sliding_layer(name: str, order: int) -> Layer:
    """Per-axis sliding term on signed surfaces with a bounded adaptive gain (corrected AGDI).

    For the per-axis constraints of derive/attitude.py and derive/guidance.py each axis k
    has its own surface of the constraint's order, s_k = sliding_surface(order, e_k, e_k',
    I_k, c_a, c_b) with I_k = int(e_k), so that s' = A u - B ((66)/(71), per axis), and s_k
    changes sign with e_k. The law replaces (61)-(63) by
      u = A* (B - sliding_on v),   v_k = C_k sat(s_k / phi_k),   C_k = eta + C_hat_k,
    sat the unit saturation (linear inside the boundary layer, the sign outside), with the
    layer scaled to the surface and the gain, phi_k = C_k / lambda: inside it v = lambda s,
    so that s' = -lambda s whatever C_k is (with A A* = I the closed loop of the surface is
    (p + lambda)(p^2 + c_a p + c_b) for order 2, (p + lambda)(p + c_a) for order 1, and the
    integral in s takes a constant disturbance d < C_k to e = 0); outside it v = C_k sign(s).
    The adaptive gain grows only where the reaching condition fails: outside the layer
    (a dead zone inside it) the surface must approach it, d|s_k|/dt <= -eta; the gain
    grows at k times the violation, measured between samples from the last sample's
    surface s_prev (T apart), and leaks:
      C_hat_k' = sliding_on adapt (free k min(max((|s_k| - |s_prev_k|) / T + eta, 0), C_max)
                                   - leak C_hat_k)
    outside the layer, - sliding_on adapt leak C_hat_k inside; the layer gives the growth
    and the leakage, projection_layer applies them with `free` (freeze_layer): 0 while a
    command of the loop is at its limit, when the reaching condition fails for want of
    authority, not of gain. Against a disturbance d,
    |s| grows at d - C_k outside the layer, so C_k rises towards d + eta at the rate k and s
    returns into the layer; a surface that shrinks faster than eta (a transient the nominal
    law is removing) adapts nothing, and a jump of the reference adds at most k T C_max in
    one sample. The gain is projected onto [0, C_max] by the discrete update
    (projection_layer): bounded whatever s does. (The printed (63) integrates
    ||u_eq|| |s| and grows without bound while s != 0: docs/controller.md.)
    The integral runs inside the layer only, I_k' = e_k if |s_k| <= phi_k else 0, so
    it does not wind up through a large transient.
    """
    names = ["c_a", "c_b", "eta", "lam", "k", "leak", "C_max", "sliding_on", "adapt"]
    if order == 1:
        names.remove("c_b")
    gains = column(*names)
    g = dict(zip(names, gains, strict=True))
    c_a, c_b = g["c_a"], g.get("c_b", sp.Integer(0))
    e, e_dot, integral = column("e0", "e1"), column("ed0", "ed1"), column("I0", "I1")
    C_hat, B = column("C_hat0", "C_hat1"), column("B0", "B1")
    s_prev, T = column("s_prev0", "s_prev1"), sp.Symbol("T", real=True)
    dsgi = sp.Matrix(2, 2, list(column("As00", "As01", "As10", "As11")))
    s = sp.Matrix([sliding_surface(order, e[k], e_dot[k], integral[k], c_a, c_b)
                   for k in range(2)])
    gain = [g["eta"] + C_hat[k] for k in range(2)]
    phi = [gain[k] / g["lam"] for k in range(2)]
    v = sp.Matrix([gain[k] * sp.Min(sp.Max(s[k] / phi[k], -1), 1) for k in range(2)])
    on = g["sliding_on"]
    u = dsgi * (B - on * v)
    growth = [sp.Piecewise(
        (g["k"] * sp.Min(sp.Max((sp.Abs(s[k]) - sp.Abs(s_prev[k])) / T + g["eta"], 0),
                         g["C_max"]),
         sp.Abs(s[k]) > phi[k]), (0, True)) for k in range(2)]
    adapting = on * g["adapt"]
    I_dot = sp.Matrix([sp.Piecewise((e[k], sp.Abs(s[k]) <= phi[k]), (0, True))
                       for k in range(2)])
    return Layer(
        name, {"e": e, "e_dot": e_dot, "I": integral, "dsgi": vec(dsgi), "B": B,
               "C_hat": C_hat, "s_prev": s_prev, "T": sp.Matrix([T]), "gains": gains},
        {"u": u, "s": s, "growth": adapting * sp.Matrix(growth),
         "leakage": adapting * g["leak"] * C_hat, "I_dot": I_dot},
    )


def projection_layer(name: str) -> Layer:
    """The discrete adaptive law: C_hat + T (free growth - leakage), projected onto
    [0, C_max] per axis.

    Forward Euler of the leaky law is stable for T leak < 2; the projection keeps the gain
    bounded whatever the growth term does. `free` = 0 holds the growth (conditional
    adaptation, freeze_layer); the leakage runs on."""
    C_hat, growth, leakage = column("C_hat0", "C_hat1"), column("g0", "g1"), column("l0", "l1")
    T, C_max, free = sp.symbols("T C_max free", real=True)
    nxt = (C_hat + T * (free * growth - leakage)).applyfunc(
        lambda c: sp.Min(sp.Max(c, 0), C_max))
    return Layer(name, {"C_hat": C_hat, "growth": growth, "leakage": leakage,
                        "free": sp.Matrix([free]), "T": sp.Matrix([T]),
                        "C_max": sp.Matrix([C_max])}, {"C_hat_next": nxt})


def freeze_layer() -> Layer:
    """Conditional adaptation: whether each loop's adaptive gains may grow this sample, and
    the time since each loop was last frozen.

    An adaptive gain is sized against an uncertainty the nominal law does not remove; while
    a command is at its limit the reaching condition fails for want of authority instead,
    and a gain grown then (through every large step's transient, where the demand is
    clipped to the speed's bound) is too large once the loop is back in its linear range:
    the overshoot and the saturation it causes are the gain's, not the disturbance's. So
    the inner gains grow only while neither gimbal command is saturated, the outer gains
    only while, besides, neither axis's demand (guidance_layer) nor attitude command
    (command_layer: increment or angle) is clipped. `freeze_i`, `freeze_o` = 0 let them
    grow regardless (the law before this change).

    The hold: a loop released from a limit still carries the error the limit left, which
    its nominal law removes over its own time constant; a gain grown while it does is the
    limit's too (on the law campaign's hardest plant the gains grew in the seconds between
    two saturated stretches: docs/comparison.md). So a loop's gains stay frozen until
    `n` of its time constants have passed since it was last frozen: 1/sqrt(c2) inner (the
    natural frequency of s^2 + c1 s + c2), 1/c3 outer. With `since` the time since the
    last frozen sample (0 at the start: a run starts as from a limit),
        frozen = freeze * limited,  since+ = (1 - frozen) (since + T),
        free = (1 - frozen) [since + T >= freeze n tau];
    `n` = 0 is the freeze without its hold, `freeze` = 0 neither.
    limited_o: the outer axes' clip indicators (demand y, z; command theta, psi), 0 or 1;
    u_i: the unsaturated gimbal command; since: [since_i, since_o] [s]; gains: freeze_i,
    freeze_o, n_i, n_o, c2, c3."""
    limited_o, u_i = column("lim_dy", "lim_dz", "lim_th", "lim_ps"), column("u_theta", "u_psi")
    since = column("since_i", "since_o")
    delta_max, freeze_i, freeze_o, n_i, n_o, T, c2, c3 = sp.symbols(
        "delta_max freeze_i freeze_o n_i n_o T c2 c3", real=True)
    saturated = sp.Max(*[sp.Piecewise((1, sp.Abs(c) > delta_max), (0, True)) for c in u_i])
    outer = sp.Max(saturated, *limited_o)
    frozen = (freeze_i * saturated, freeze_o * outer)
    hold = (freeze_i * n_i / sp.sqrt(c2), freeze_o * n_o / c3)  # no freeze, no hold
    # products of 0/1 factors, not nested conditions: CasADi takes a flat Piecewise only
    free = [(1 - f) * sp.Piecewise((1, s + T - h >= 0), (0, True))
            for f, s, h in zip(frozen, since, hold, strict=True)]
    return Layer("adaptation_freeze",
                 {"limited_o": limited_o, "u_i": u_i, "delta_max": sp.Matrix([delta_max]),
                  "since": since, "T": sp.Matrix([T]),
                  "gains": sp.Matrix([freeze_i, freeze_o, n_i, n_o, c2, c3])},
                 {"free_i": sp.Matrix([free[0]]), "free_o": sp.Matrix([free[1]]),
                  "since_next": sp.Matrix([(1 - f) * (s + T)
                                           for f, s in zip(frozen, since, strict=True)])})
