"""Rigid-body equations of motion (2)-(7), from the Newton-Euler laws about the body origin.

The body origin O need not be the centre of gravity G (r_g = [x_g, y_g, z_g]). With the
momenta about O written in the rotating body frame,
    linear   P = m (v + omega x r_g),
    angular  h = I_O omega + m r_g x v,
the laws dP/dt|_inertial = F and dh/dt|_inertial + v x P = M_O become, in body axes,
    P' + omega x P = F,        h' + omega x h + v x P = M_O.
I_O = diag(J_x, J_y, J_z): Table I gives principal moments only (products assumed zero).
"""

from __future__ import annotations

import sympy as sp

from derive.symbols import NU, NU_DOT, PARAM


def inertia_about_origin() -> sp.Matrix:
    """I_O, the inertia tensor about the body origin (Table I; principal axes assumed)."""
    return sp.diag(PARAM["J_x"], PARAM["J_y"], PARAM["J_z"])


def cg_vector() -> sp.Matrix:
    """r_g, the body-frame position of the centre of gravity."""
    return sp.Matrix([PARAM["x_g"], PARAM["y_g"], PARAM["z_g"]])


def newton_euler_lhs() -> sp.Matrix:
    """Left-hand sides of (2)-(7): [X, Y, Z, K, M, N] needed to produce the motion (nu, nu-dot).

    Obtained by differentiating the momenta along time (nu -> nu_dot) and adding the
    transport terms of the rotating frame.
    """
    m = PARAM["m"]
    vel, omega = NU[:3, 0], NU[3:, 0]
    acc, alpha = NU_DOT[:3, 0], NU_DOT[3:, 0]
    r_g, inertia = cg_vector(), inertia_about_origin()
    P = m * (vel + omega.cross(r_g))
    h = inertia * omega + m * r_g.cross(vel)
    P_dot = m * (acc + alpha.cross(r_g))  # r_g is fixed in the body
    h_dot = inertia * alpha + m * r_g.cross(acc)
    force = P_dot + omega.cross(P)
    moment = h_dot + omega.cross(h) + vel.cross(P)
    return sp.expand(sp.Matrix.vstack(force, moment))


def rigid_body_mass_matrix() -> sp.Matrix:
    """M_RB: the part of (2)-(7) linear in the accelerations, d(lhs)/d(nu_dot)."""
    return newton_euler_lhs().jacobian(NU_DOT)


def rigid_body_coriolis() -> sp.Matrix:
    """C_RB(nu) nu: the part of (2)-(7) free of accelerations."""
    return newton_euler_lhs().subs({a: 0 for a in NU_DOT})
