"""Tests for derive/rigid_body.py against the literature's hand-written formulas.

Expected values are typed here from the paper's (2)-(7) as printed and from Fossen (2011,
Handbook of Marine Craft Hydrodynamics and Motion Control, eqs. 3.44/3.45 and the component
form of the rigid-body equations about the body origin CO); none is built by calling derive.
The printed (3) and (4) carry typos; the tests state the exact difference.
"""

import numpy as np
import sympy as sp

from derive.rigid_body import newton_euler_lhs, rigid_body_coriolis, rigid_body_mass_matrix
from derive.symbols import NU, NU_DOT, PARAM, p, q, r, u, v, w

u_dot, v_dot, w_dot, p_dot, q_dot, r_dot = NU_DOT

m, J_x, J_y, J_z = PARAM["m"], PARAM["J_x"], PARAM["J_y"], PARAM["J_z"]
x_g, y_g, z_g = PARAM["x_g"], PARAM["y_g"], PARAM["z_g"]

N_STATES = 200
RNG_SEED = 20240612


def _is_zero(expr) -> bool:
    if isinstance(expr, sp.MatrixBase):
        return sp.simplify(expr) == sp.zeros(*expr.shape)
    return sp.simplify(expr) == 0


# --- the paper's (2)-(7) as printed (left-hand sides) ----------------------------------

def printed_eq2() -> sp.Expr:
    """(2) as printed: m[u' - vr + wq - x_g(q^2 + r^2) + y_g(pq - r') + z_g(pr + q')]."""
    return m * (u_dot - v * r + w * q - x_g * (q**2 + r**2) + y_g * (p * q - r_dot)
                + z_g * (p * r + q_dot))


def printed_eq3() -> sp.Expr:
    """(3) as printed (typo): m[v' - wp + ur - y_g(p^2 + r^2) + z_g(pr - q') + x_g(qp - r')]."""
    return m * (v_dot - w * p + u * r - y_g * (p**2 + r**2) + z_g * (p * r - q_dot)
                + x_g * (q * p - r_dot))


def printed_eq4() -> sp.Expr:
    """(4) as printed (typo): m[w' - uq + vp - z_g(q^2 + p^2) + x_g(pr - q') + y_g(rq - p')]."""
    return m * (w_dot - u * q + v * p - z_g * (q**2 + p**2) + x_g * (p * r - q_dot)
                + y_g * (r * q - p_dot))


def printed_eq5() -> sp.Expr:
    """(5) as printed: J_x p' + (J_z - J_y) q r + m[y_g(w' - uq + vp) - z_g(v' - wp + ur)]."""
    return (J_x * p_dot + (J_z - J_y) * q * r
            + m * (y_g * (w_dot - u * q + v * p) - z_g * (v_dot - w * p + u * r)))


def printed_eq6() -> sp.Expr:
    """(6) as printed: J_y q' + (J_x - J_z) r p + m[z_g(u' - vr + wq) - x_g(w' - uq + vp)]."""
    return (J_y * q_dot + (J_x - J_z) * r * p
            + m * (z_g * (u_dot - v * r + w * q) - x_g * (w_dot - u * q + v * p)))


def printed_eq7() -> sp.Expr:
    """(7) as printed: J_z r' + (J_y - J_x) p q + m[x_g(v' - wp + ur) - y_g(u' - vr + wq)]."""
    return (J_z * r_dot + (J_y - J_x) * p * q
            + m * (x_g * (v_dot - w * p + u * r) - y_g * (u_dot - v * r + w * q)))


def printed_eq10_Ar_rigid() -> tuple[sp.Expr, sp.Expr]:
    """(10) A_r as printed, rigid-body part of its M and N numerators (sign typo in N)."""
    A_M = (-(J_x - J_z) * r * p
           - m * (z_g * (u_dot - v * r + w * q) - x_g * (w_dot - u * q + v * p)))
    A_N = (-(J_y - J_x) * p * q
           + m * (x_g * (v_dot - w * p + u * r) - y_g * (u_dot - v * r + w * q)))
    return A_M, A_N


# --- Fossen (2011) ----------------------------------------------------------------------

def fossen_rigid_body_equations() -> sp.Matrix:
    """Fossen (2011) rigid-body equations about CO in component form (products of inertia 0)."""
    X = m * (u_dot - v * r + w * q - x_g * (q**2 + r**2) + y_g * (p * q - r_dot)
             + z_g * (p * r + q_dot))
    Y = m * (v_dot - w * p + u * r - y_g * (r**2 + p**2) + z_g * (q * r - p_dot)
             + x_g * (q * p + r_dot))
    Z = m * (w_dot - u * q + v * p - z_g * (p**2 + q**2) + x_g * (r * p - q_dot)
             + y_g * (r * q + p_dot))
    K = (J_x * p_dot + (J_z - J_y) * q * r
         + m * (y_g * (w_dot - u * q + v * p) - z_g * (v_dot - w * p + u * r)))
    M = (J_y * q_dot + (J_x - J_z) * r * p
         + m * (z_g * (u_dot - v * r + w * q) - x_g * (w_dot - u * q + v * p)))
    N = (J_z * r_dot + (J_y - J_x) * p * q
         + m * (x_g * (v_dot - w * p + u * r) - y_g * (u_dot - v * r + w * q)))
    return sp.Matrix([X, Y, Z, K, M, N])


def fossen_S(a) -> sp.Matrix:
    """Fossen (2011) eq. 2.10: skew-symmetric S(a) with S(a) b = a x b."""
    return sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def fossen_M_RB() -> sp.Matrix:
    """Fossen (2011) eq. 3.44: M_RB = [[m I, -m S(r_g)], [m S(r_g), I_o]], I_o = diag(J)."""
    s_rg = fossen_S([x_g, y_g, z_g])
    return sp.BlockMatrix([
        [m * sp.eye(3), -m * s_rg],
        [m * s_rg, sp.diag(J_x, J_y, J_z)],
    ]).as_explicit()


# --- Newton-Euler equations ------------------------------------------------------------

def test_newton_euler_equals_fossen_component_form():
    """(2)-(7) derived equal Fossen (2011) eqs. 3.44/3.45 in component form, all six."""
    assert _is_zero(newton_euler_lhs() - fossen_rigid_body_equations())


def test_newton_euler_equals_printed_eq2_eq5_eq6_eq7():
    """(2), (5), (6), (7) derived equal the paper's equations exactly as printed."""
    lhs = newton_euler_lhs()
    assert _is_zero(lhs[0] - printed_eq2())
    assert _is_zero(lhs[3] - printed_eq5())
    assert _is_zero(lhs[4] - printed_eq6())
    assert _is_zero(lhs[5] - printed_eq7())


def test_newton_euler_differs_from_printed_eq3_eq4_by_the_typos():
    """(3), (4): derived minus printed is exactly the printed typos' terms."""
    lhs = newton_euler_lhs()
    # (3): printed z_g(pr - q') + x_g(qp - r'), correct z_g(qr - p') + x_g(qp + r')
    assert _is_zero(lhs[1] - printed_eq3()
                    - m * (z_g * (q * r - p_dot - p * r + q_dot) + 2 * x_g * r_dot))
    # (4): printed y_g(rq - p'), correct y_g(rq + p')
    assert _is_zero(lhs[2] - printed_eq4() - 2 * m * y_g * p_dot)
    # and the differences are not zero: the printed (3), (4) are wrong
    assert not _is_zero(lhs[1] - printed_eq3())
    assert not _is_zero(lhs[2] - printed_eq4())


def test_printed_eq10_Ar_rigid_terms_and_their_typo():
    """(10) A_r rigid part is -(lhs of (6), (7) less J q', J r'); the printed N row has +m{..}."""
    lhs = newton_euler_lhs()
    from_M = -(lhs[4] - J_y * q_dot)
    from_N = -(lhs[5] - J_z * r_dot)
    A_M, A_N = printed_eq10_Ar_rigid()
    assert _is_zero(from_M - A_M)
    # printed +m{x_g(v' - wp + ur) - y_g(u' - vr + wq)} where moving (7) across gives -m{...}
    assert _is_zero(from_N - A_N
                    + 2 * m * (x_g * (v_dot - w * p + u * r) - y_g * (u_dot - v * r + w * q)))
    assert not _is_zero(from_N - A_N)


# --- M_RB and C_RB ---------------------------------------------------------------------

def test_mass_matrix_equals_fossen_M_RB():
    """(2)-(7) M_RB equals Fossen (2011) eq. 3.44, [[m I, -m S(r_g)], [m S(r_g), I_o]]."""
    assert _is_zero(rigid_body_mass_matrix() - fossen_M_RB())


def test_mass_matrix_is_symmetric():
    """(2)-(7) M_RB = M_RB^T (Fossen 2011 eq. 3.44)."""
    mrb = rigid_body_mass_matrix()
    assert _is_zero(mrb - mrb.T)


def test_coriolis_does_no_work():
    """(2)-(7) C_RB(nu) nu does no work: nu^T C_RB(nu) nu = 0."""
    power = (NU.T * rigid_body_coriolis())[0, 0]
    assert sp.expand(power) == 0


def test_lhs_is_mass_matrix_times_acceleration_plus_coriolis():
    """(2)-(7) split as M_RB nu_dot + C_RB(nu) nu, with no other terms."""
    rest = newton_euler_lhs() - rigid_body_mass_matrix() * NU_DOT - rigid_body_coriolis()
    assert sp.expand(rest) == sp.zeros(6, 1)


# --- about the origin, not the CG ------------------------------------------------------

def _random_rigid_body(rng):
    values = {
        m: rng.uniform(50.0, 2000.0), J_x: rng.uniform(5.0, 100.0),
        J_y: rng.uniform(100.0, 3000.0), J_z: rng.uniform(100.0, 3000.0),
        x_g: rng.uniform(-0.5, 0.5), y_g: rng.uniform(-0.1, 0.1), z_g: rng.uniform(-0.2, 0.2),
    }
    nu_values = dict(zip(list(NU) + list(NU_DOT), rng.uniform(-2.0, 2.0, 12), strict=True))
    return values, nu_values


def test_force_is_mass_times_cg_acceleration():
    """(2)-(4) about O equal m a_G, a_G = v' + w x v + w' x r_g + w x (w x r_g)."""
    symbols = [m, J_x, J_y, J_z, x_g, y_g, z_g, *NU, *NU_DOT]
    lhs_num = sp.lambdify(symbols, newton_euler_lhs(), "numpy")
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(N_STATES):
        values, nu_values = _random_rigid_body(rng)
        args = [values[s] for s in symbols[:7]] + [nu_values[s] for s in symbols[7:]]
        vel, omega = np.array(args[7:10]), np.array(args[10:13])
        acc, alpha = np.array(args[13:16]), np.array(args[16:19])
        r_g = np.array(args[4:7])
        a_g = (acc + np.cross(omega, vel) + np.cross(alpha, r_g)
               + np.cross(omega, np.cross(omega, r_g)))
        derived = np.asarray(lhs_num(*args), dtype=float).ravel()
        np.testing.assert_allclose(derived[:3], args[0] * a_g, rtol=1e-10, atol=1e-9)


def test_moment_about_origin_from_cg_and_parallel_axes():
    """(5)-(7) about O equal I_G w' + w x I_G w + r_g x m a_G, I_G by the parallel-axis rule."""
    symbols = [m, J_x, J_y, J_z, x_g, y_g, z_g, *NU, *NU_DOT]
    lhs_num = sp.lambdify(symbols, newton_euler_lhs(), "numpy")
    rng = np.random.default_rng(RNG_SEED + 1)
    for _ in range(N_STATES):
        values, nu_values = _random_rigid_body(rng)
        args = [values[s] for s in symbols[:7]] + [nu_values[s] for s in symbols[7:]]
        mass = args[0]
        vel, omega = np.array(args[7:10]), np.array(args[10:13])
        acc, alpha = np.array(args[13:16]), np.array(args[16:19])
        r_g = np.array(args[4:7])
        i_o = np.diag(args[1:4])
        i_g = i_o - mass * (r_g @ r_g * np.eye(3) - np.outer(r_g, r_g))  # Steiner
        a_g = (acc + np.cross(omega, vel) + np.cross(alpha, r_g)
               + np.cross(omega, np.cross(omega, r_g)))
        moment_o = i_g @ alpha + np.cross(omega, i_g @ omega) + np.cross(r_g, mass * a_g)
        derived = np.asarray(lhs_num(*args), dtype=float).ravel()
        np.testing.assert_allclose(derived[3:], moment_o, rtol=1e-9, atol=1e-8)
