"""Kinematics: the transformations T_1, T_2 of (1), the inner-loop matrix H of (9), H-dot.

Derived from the elementary rotations (zyx convention: yaw psi, then pitch theta, then
roll phi), not typed: tests/test_kinematics.py compares them with the textbook forms.
"""

from __future__ import annotations

import sympy as sp

from derive.symbols import NU, d_dt, phi, psi, theta


def rot_x(a: sp.Expr) -> sp.Matrix:
    """Rotation by a about x, taking body coordinates to the rotated (parent) frame."""
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def rot_y(a: sp.Expr) -> sp.Matrix:
    """Rotation by a about y."""
    return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])


def rot_z(a: sp.Expr) -> sp.Matrix:
    """Rotation by a about z."""
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])


def T1() -> sp.Matrix:
    """T_1 of (1): body velocity [u, v, w] to NED position rates, R_z(psi) R_y(theta) R_x(phi)."""
    return rot_z(psi) * rot_y(theta) * rot_x(phi)


def T2() -> sp.Matrix:
    """T_2 of (1): body rates [p, q, r] to Euler-angle rates [phi, theta, psi]-dot.

    The body rate is the sum of the three Euler rates, each expressed in the body frame:
    omega = e_x phi' + R_x^T e_y theta' + R_x^T R_y^T e_z psi'; T_2 is the inverse of that map.
    """
    e_x, e_y, e_z = sp.eye(3)[:, 0], sp.eye(3)[:, 1], sp.eye(3)[:, 2]
    euler_to_body = sp.Matrix.hstack(
        e_x, rot_x(phi).T * e_y, rot_x(phi).T * rot_y(theta).T * e_z
    )
    return sp.simplify(euler_to_body.inv())


def eta_dot() -> sp.Matrix:
    """(1): [x, y, z, phi, theta, psi]-dot = blockdiag(T_1, T_2) [u, v, w, p, q, r]."""
    return sp.Matrix.vstack(T1() * NU[:3, 0], T2() * NU[3:, 0])


def euler_rates() -> dict[sp.Symbol, sp.Expr]:
    """phi, theta, psi -> their rates from (1), for the chain rule."""
    rates = T2() * NU[3:, 0]
    return {phi: rates[0], theta: rates[1], psi: rates[2]}


def H() -> sp.Matrix:
    """H of (8)-(9): [theta, psi]-dot = H [q, r]; the theta and psi rows of T_2 on q, r.

    The p column of those rows is identically zero, which is what makes (8) exact.
    """
    t2 = T2()
    assert sp.simplify(t2[1:, 0]) == sp.zeros(2, 1)
    return t2[1:, 1:]


def H_dot() -> sp.Matrix:
    """H-dot by the chain rule along (1): dH/dphi phi' + dH/dtheta theta'."""
    rates = euler_rates()
    return sp.simplify(d_dt(H(), {phi: rates[phi], theta: rates[theta]}))

