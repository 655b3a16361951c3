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

from derive.layers import Layer, column, vec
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


def matrix_inverse_layer(name: str) -> Layer:
    """The dynamically scaled inverse of a square 2x2 A (per-axis constraints):
    A* = A^T (A A^T + nu I)^-1, the matrix form of (56), with nu' of (55) regularised.

    For an invertible A, A* -> A^-1 as nu -> 0; nu > 0 bounds A* where A loses rank
    (damped least squares). delta = trace(A A*) / 2 is 1 for the exact inverse (the
    matrix form of the delta of (73), for diagnostics).
    """
    A = sp.Matrix(2, 2, list(column("A00", "A01", "A10", "A11")))
    e = column("e0", "e1")
    nu = sp.Symbol("nu", real=True)
    gains = column("gamma", "nu_floor")
    gamma, nu_floor = gains
    gram = A * A.T + nu * sp.eye(2)
    dsgi = A.T * gram.adjugate() / gram.det()
    nu_dot = -nu + gamma / ((e.T * e)[0] + nu_floor)
    return Layer(
        name, {"A": vec(A), "nu": sp.Matrix([nu]), "e": e, "gains": gains},
        {"dsgi": vec(dsgi), "nu_dot": sp.Matrix([nu_dot]),
         "delta": sp.Matrix([(A * dsgi).trace() / 2])},
    )
