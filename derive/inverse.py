"""Generalized inversion of a 1x2 constraint row: (19)-(20), (55)-(56) and (58)-(59).

Shared by both loops: A u = B with A a 1x2 row has the Moore-Penrose inverse
A^+ = A^T (A A^T)^-1 (19), the null projector P = I - A^+ A (20), and the dynamically
scaled inverse A* = A^T / (A A^T + nu) (56), nu' = -nu + gamma / ||e||^2 (55).

Two regularisations the printed equations need (PAPER-NOTES lead 7), both gains:
- `pinv_floor` is added to A A^T in A^+ and P: A -> 0 as the error vanishes, and P is
  then the projector of a vanishing direction;
- `nu_floor` is added to ||e||^2 in (55), singular at e = 0 (for example at t = 0 on a
  trajectory that starts on its reference).
"""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column
from derive.symbols import d_dt


def inverse_layer(name: str) -> Layer:
    """A^+, A*, P, P-dot and nu-dot for a 1x2 row A with rate A-dot and error e."""
    A = column("A0", "A1")
    A_dot = column("Ad0", "Ad1")
    e = column("e0", "e1")
    nu = sp.Symbol("nu", real=True)
    gains = column("gamma", "nu_floor", "pinv_floor")
    gamma, nu_floor, pinv_floor = gains
    row = A.T
    norm2 = (row * A)[0]
    pinv = A / (norm2 + pinv_floor)                      # (19), regularised
    dsgi = A / (norm2 + nu)                              # (56) / (58)
    P = sp.eye(2) - pinv * row                           # (20)
    P_dot = d_dt(P, dict(zip(A, A_dot, strict=True)))
    nu_dot = -nu + gamma / ((e.T * e)[0] + nu_floor)     # (55) / (59), regularised
    return Layer(
        name,
        {"A": A, "A_dot": A_dot, "nu": sp.Matrix([nu]), "e": e, "gains": gains},
        {"pinv": pinv, "dsgi": dsgi, "P": sp.Matrix(list(P)), "P_dot": sp.Matrix(list(P_dot)),
         "nu_dot": sp.Matrix([nu_dot]), "delta": sp.Matrix([(row * dsgi)[0]])},
    )
