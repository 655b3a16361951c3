"""Tests for derive/kinematics.py against the literature's hand-written formulas.

Expected values are typed here from Fossen (2011, Handbook of Marine Craft Hydrodynamics and
Motion Control, eqs. 2.18 and 2.28/2.29) and from the paper's (9); none is built by calling
derive. Symbolic checks use sympy.simplify(derived - written) == 0; numerical checks use a
fixed numpy seed.
"""

import numpy as np
import sympy as sp

from derive.kinematics import T1, T2, H, H_dot, eta_dot
from derive.symbols import STATE, p, phi, psi, q, r, theta, u, v, w

N_STATES = 200
RNG_SEED = 20240611
THETA_MAX = 1.2  # |theta| < 1.2 rad, away from the Euler-angle singularity at pi/2


def _is_zero(matrix: sp.Matrix) -> bool:
    return sp.simplify(matrix) == sp.zeros(*matrix.shape)


# --- hand-written formulas of the literature ------------------------------------------

def fossen_J1(ph, th, ps) -> sp.Matrix:
    """Fossen (2011) eq. 2.18: R^n_b(Theta_nb), zyx convention."""
    c, s = sp.cos, sp.sin
    return sp.Matrix([
        [c(ps) * c(th), -s(ps) * c(ph) + c(ps) * s(th) * s(ph),
         s(ps) * s(ph) + c(ps) * c(ph) * s(th)],
        [s(ps) * c(th), c(ps) * c(ph) + s(ph) * s(th) * s(ps),
         -c(ps) * s(ph) + s(th) * s(ps) * c(ph)],
        [-s(th), c(th) * s(ph), c(th) * c(ph)],
    ])


def fossen_T_theta(ph, th) -> sp.Matrix:
    """Fossen (2011) eqs. 2.28/2.29: T_Theta(Theta_nb), Euler-angle rates from body rates."""
    c, s, t = sp.cos, sp.sin, sp.tan
    return sp.Matrix([
        [1, s(ph) * t(th), c(ph) * t(th)],
        [0, c(ph), -s(ph)],
        [0, s(ph) / c(th), c(ph) / c(th)],
    ])


def printed_eq9(ph, th) -> sp.Matrix:
    """The paper's (9) as printed: H(x_i) = [[cos phi, -sin phi], [sin phi/cos theta, ...]]."""
    return sp.Matrix([
        [sp.cos(ph), -sp.sin(ph)],
        [sp.sin(ph) / sp.cos(th), sp.cos(ph) / sp.cos(th)],
    ])


def printed_eq9_dphi(ph, th) -> sp.Matrix:
    """d/dphi of the paper's (9), differentiated by hand."""
    return sp.Matrix([
        [-sp.sin(ph), -sp.cos(ph)],
        [sp.cos(ph) / sp.cos(th), -sp.sin(ph) / sp.cos(th)],
    ])


def printed_eq9_dtheta(ph, th) -> sp.Matrix:
    """d/dtheta of the paper's (9), differentiated by hand."""
    return sp.Matrix([
        [0, 0],
        [sp.sin(ph) * sp.sin(th) / sp.cos(th) ** 2, sp.cos(ph) * sp.sin(th) / sp.cos(th) ** 2],
    ])


def fossen_euler_rates(ph, th, pp, qq, rr) -> tuple:
    """Fossen (2011) eq. 2.29 written out: (phi_dot, theta_dot, psi_dot)."""
    phi_dot = pp + (qq * sp.sin(ph) + rr * sp.cos(ph)) * sp.tan(th)
    theta_dot = qq * sp.cos(ph) - rr * sp.sin(ph)
    psi_dot = (qq * sp.sin(ph) + rr * sp.cos(ph)) / sp.cos(th)
    return phi_dot, theta_dot, psi_dot


def skew(a: np.ndarray) -> np.ndarray:
    """S(a), the skew-symmetric matrix with S(a) b = a x b (Fossen 2011 eq. 2.10)."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


# numeric versions of the hand-written formulas (numpy), for the finite differences
_num_H = sp.lambdify((phi, theta), printed_eq9(phi, theta), "numpy")
_num_euler_rates = sp.lambdify((phi, theta, p, q, r),
                               fossen_euler_rates(phi, theta, p, q, r), "numpy")


def _random_states(rng: np.random.Generator, n: int) -> np.ndarray:
    """n rows of (phi, theta, psi, p, q, r) with |theta| < THETA_MAX."""
    angles = np.column_stack([
        rng.uniform(-np.pi, np.pi, n),
        rng.uniform(-THETA_MAX, THETA_MAX, n),
        rng.uniform(-np.pi, np.pi, n),
    ])
    rates = rng.uniform(-1.0, 1.0, (n, 3))
    return np.hstack([angles, rates])


# --- T_1 ------------------------------------------------------------------------------

def test_T1_equals_fossen_J1():
    """(1) T_1 equals Fossen (2011) eq. 2.18 (zyx Euler angles)."""
    assert _is_zero(T1() - fossen_J1(phi, theta, psi))


def test_T1_is_orthogonal():
    """(1) T_1 is a rotation: T_1^T T_1 = I and det T_1 = 1."""
    t1 = T1()
    assert _is_zero(t1.T * t1 - sp.eye(3))
    assert sp.simplify(t1.det() - 1) == 0


# --- T_2 ------------------------------------------------------------------------------

def test_T2_equals_fossen_T_theta():
    """(1) T_2 equals Fossen (2011) eqs. 2.28/2.29, T_Theta."""
    assert _is_zero(T2() - fossen_T_theta(phi, theta))


def test_eta_dot_position_rows_are_fossen_J1_times_velocity():
    """(1) rows 1-3 of eta_dot are Fossen's J_1 (eq. 2.18) times [u, v, w]."""
    expected = fossen_J1(phi, theta, psi) * sp.Matrix([u, v, w])
    assert _is_zero(eta_dot()[:3, 0] - expected)


def test_eta_dot_euler_rates_agree_with_rotation_kinematics():
    """(1) rows 4-6: T1(eta + h eta_dot) = T1(eta) (I + h S(omega)) + O(h^2), R' = R S(omega)."""
    t1_num = sp.lambdify((phi, theta, psi), T1(), "numpy")
    angle_rates = sp.lambdify(STATE, eta_dot()[3:, 0], "numpy")
    rng = np.random.default_rng(RNG_SEED)
    states = _random_states(rng, N_STATES)
    h = 1e-4
    ratios = []
    for ph, th, ps, pp, qq, rr in states:
        omega = np.array([pp, qq, rr])
        full = (0.0, 0.0, 0.0, ph, th, ps, 0.0, 0.0, 0.0, pp, qq, rr)
        rates = np.asarray(angle_rates(*full), dtype=float).ravel()
        rot = np.asarray(t1_num(ph, th, ps), dtype=float)

        def error(step, rot=rot, rates=rates, omega=omega, ph=ph, th=th, ps=ps):
            stepped = np.asarray(t1_num(*(np.array([ph, th, ps]) + step * rates)), dtype=float)
            return np.abs(stepped - rot @ (np.eye(3) + step * skew(omega))).max()

        e_h, e_half = error(h), error(h / 2)
        # second order: bounded by a modest constant times h^2 (rates <= ~3 rad/s here) ...
        assert e_h < 20.0 * h**2, (ph, th, ps, pp, qq, rr, e_h)
        if e_h > 1e3 * np.finfo(float).eps:
            ratios.append(e_h / e_half)
    # ... and the error shrinks by 4 when h halves (a wrong T2 leaves an O(h) error: ratio 2)
    assert len(ratios) > N_STATES // 2
    assert 3.8 < np.median(ratios) < 4.2


# --- H and H-dot ----------------------------------------------------------------------

def test_H_equals_printed_eq9():
    """(9) H(x_i) equals the paper's (9) as printed."""
    assert _is_zero(H() - printed_eq9(phi, theta))


def test_H_dot_equals_hand_chain_rule():
    """(14) H-dot equals dH/dphi phi_dot + dH/dtheta theta_dot, typed from (9) and eq. 2.29."""
    phi_dot, theta_dot, _ = fossen_euler_rates(phi, theta, p, q, r)
    expected = (printed_eq9_dphi(phi, theta) * phi_dot
                + printed_eq9_dtheta(phi, theta) * theta_dot)
    assert _is_zero(H_dot() - expected)


def test_H_dot_matches_central_difference_along_flow():
    """(14) H-dot equals the central difference of (9) along the Euler-angle flow of eq. 2.29."""
    h_dot_num = sp.lambdify((phi, theta, p, q, r), H_dot(), "numpy")
    rng = np.random.default_rng(RNG_SEED + 1)
    states = _random_states(rng, N_STATES)
    h = 1e-6
    for ph, th, _, pp, qq, rr in states:
        phi_dot, theta_dot, _ = _num_euler_rates(ph, th, pp, qq, rr)
        forward = np.asarray(_num_H(ph + h * phi_dot, th + h * theta_dot), dtype=float)
        backward = np.asarray(_num_H(ph - h * phi_dot, th - h * theta_dot), dtype=float)
        fd = (forward - backward) / (2 * h)
        derived = np.asarray(h_dot_num(ph, th, pp, qq, rr), dtype=float)
        scale = max(np.abs(derived).max(), 1.0)
        assert np.abs(fd - derived).max() / scale < 1e-6, (ph, th, pp, qq, rr)
