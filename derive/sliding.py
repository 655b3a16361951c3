"""The adaptive sliding-mode term of AGDI: (61)-(64) inner, (67)-(70) outer.

For a constraint of order n the sliding variable is s = xi^(n-1) + ... + c_n integral(xi),
so that s' is the constraint residual, A u - B (66)/(71) (PAPER-NOTES lead 9):
order 2 (inner, and the printed outer form): s = xi' + c_a xi + c_b int(xi)   (64), (70);
order 1 (the derived outer form):            s = xi + c_a int(xi).
"""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column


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
        {"u": u, "s": sp.Matrix([s]), "u_eq": u_eq, "C_hat_dot": sp.Matrix([C_hat_dot])},
    )
