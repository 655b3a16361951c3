"""Tests for derive/hydrodynamics.py and derive/eom.py against hand-written formulas.

Expected values are typed here from Fossen (2011, Handbook of Marine Craft Hydrodynamics and
Motion Control: C_A eq. 6.43, g(eta) eq. 4.6), Prestero (2001, MIT/WHOI thesis, chapter 3:
added-mass cross terms, hydrostatics) and the paper's B_r under (10); none is built by calling
derive. Symbolic checks use sympy.simplify(derived - written) == 0; numerical checks use a
fixed numpy seed.
"""

import numpy as np
import pytest
import sympy as sp

from derive.eom import generalized_force, mass_matrix, nu_dot
from derive.hydrodynamics import (
    added_mass_coriolis,
    control_derivative,
    restoring_forces,
    ring_wing_forces,
    thrust_forces,
)
from derive.symbols import (
    DELTA,
    MINV,
    NU,
    PARAM,
    PLANT_PARAMETERS,
    STATE,
    delta_psi,
    delta_theta,
    p,
    phi,
    q,
    r,
    theta,
    u,
    v,
    w,
)

P = PARAM
X_udot, Y_vdot, Z_wdot = P["X_udot"], P["Y_vdot"], P["Z_wdot"]
K_pdot, M_qdot, N_rdot = P["K_pdot"], P["M_qdot"], P["N_rdot"]
M_wdot, N_vdot = P["M_wdot"], P["N_vdot"]
RING_K = P["rho"] * P["S_w"] * P["CLa_w"] / 2  # k = rho S_w CLa_w / 2

N_STATES = 200
RNG_SEED = 20240613


def _is_zero(expr) -> bool:
    if isinstance(expr, sp.MatrixBase):
        return sp.simplify(expr) == sp.zeros(*expr.shape)
    return sp.simplify(expr) == 0


# --- hand-written formulas of the literature ------------------------------------------

def fossen_S(a) -> sp.Matrix:
    """Fossen (2011) eq. 2.10: skew-symmetric S(a) with S(a) b = a x b."""
    return sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def prestero_M_A() -> sp.Matrix:
    """Added-mass matrix from Prestero's coefficient names, Y_rdot = N_vdot, Z_qdot = M_wdot."""
    return -sp.Matrix([
        [X_udot, 0, 0, 0, 0, 0],
        [0, Y_vdot, 0, 0, 0, N_vdot],
        [0, 0, Z_wdot, 0, M_wdot, 0],
        [0, 0, 0, K_pdot, 0, 0],
        [0, 0, M_wdot, 0, M_qdot, 0],
        [0, N_vdot, 0, 0, 0, N_rdot],
    ])


def fossen_C_A(m_a: sp.Matrix) -> sp.Matrix:
    """Fossen (2011) eq. 6.43: C_A = [[0, -S(A11 nu1 + A12 nu2)], [-S(.), -S(A21 nu1 + A22 nu2)]]"""
    nu1, nu2 = NU[:3, 0], NU[3:, 0]
    a11, a12, a21, a22 = m_a[:3, :3], m_a[:3, 3:], m_a[3:, :3], m_a[3:, 3:]
    s1 = fossen_S(a11 * nu1 + a12 * nu2)
    s2 = fossen_S(a21 * nu1 + a22 * nu2)
    return sp.BlockMatrix([[sp.zeros(3), -s1], [-s1, -s2]]).as_explicit()


def fossen_g(ph, th) -> sp.Matrix:
    """Fossen (2011) eq. 4.6: g(eta), restoring on the left side (force = -g), W = m g."""
    W, B = P["m"] * P["g"], P["B"]
    x_g, y_g, z_g = P["x_g"], P["y_g"], P["z_g"]
    x_b, y_b, z_b = P["x_b"], P["y_b"], P["z_b"]
    c, s = sp.cos, sp.sin
    return sp.Matrix([
        (W - B) * s(th),
        -(W - B) * c(th) * s(ph),
        -(W - B) * c(th) * c(ph),
        -(y_g * W - y_b * B) * c(th) * c(ph) + (z_g * W - z_b * B) * c(th) * s(ph),
        (z_g * W - z_b * B) * s(th) + (x_g * W - x_b * B) * c(th) * c(ph),
        -(x_g * W - x_b * B) * c(th) * s(ph) - (y_g * W - y_b * B) * s(th),
    ])


def printed_eq10_Ar_restoring(ph, th) -> tuple[sp.Expr, sp.Expr]:
    """(10) A_r as printed, restoring part of its M and N numerators."""
    W, B = P["m"] * P["g"], P["B"]
    x_g, y_g, z_g = P["x_g"], P["y_g"], P["z_g"]
    x_b, y_b, z_b = P["x_b"], P["y_b"], P["z_b"]
    c, s = sp.cos, sp.sin
    A_M = -(x_g * W - x_b * B) * c(th) * c(ph) - (z_g * W - z_b * B) * s(th)
    A_N = -(x_g * W - x_b * B) * c(th) * s(ph) + (y_g * W - y_b * B) * s(th)
    return A_M, A_N


def prestero_added_mass_terms() -> list[tuple[int, sp.Expr, sp.Expr, str]]:
    """Prestero (2001) ch. 3 added-mass cross terms: (row, monomial, coefficient, name).

    Prestero's convention: the force term is coefficient * monomial, e.g. X = X_wq w q.
    With Y_rdot = N_vdot and Z_qdot = M_wdot (potential-flow symmetry).
    """
    return [
        (0, w * q, Z_wdot, "X_wq = Z_wdot"),
        (0, q**2, M_wdot, "X_qq = Z_qdot"),
        (0, v * r, -Y_vdot, "X_vr = -Y_vdot"),
        (0, r**2, -N_vdot, "X_rr = -Y_rdot"),
        (1, u * r, X_udot, "Y_ura = X_udot"),
        (1, w * p, -Z_wdot, "Y_wp = -Z_wdot"),
        (1, p * q, -M_wdot, "Y_pq = -Z_qdot"),
        (2, u * q, -X_udot, "Z_uqa = -X_udot"),
        (2, v * p, Y_vdot, "Z_vp = Y_vdot"),
        (2, r * p, N_vdot, "Z_rp = Y_rdot"),
        (4, u * w, -(Z_wdot - X_udot), "M_uwa = -(Z_wdot - X_udot)"),
        (4, r * p, K_pdot - N_rdot, "M_rp = (K_pdot - N_rdot)"),
        (4, u * q, -M_wdot, "M_uqa = -Z_qdot"),
        (4, v * p, -N_vdot, "M_vp = -Y_rdot"),
        (5, u * v, -(X_udot - Y_vdot), "N_uva = -(X_udot - Y_vdot)"),
        (5, p * q, -(K_pdot - M_qdot), "N_pq = -(K_pdot - M_qdot)"),
        (5, u * r, N_vdot, "N_ura = Y_rdot"),
        (5, w * p, M_wdot, "N_wp = Z_qdot"),
    ]


def paper_control_derivative() -> sp.Matrix:
    """Thrust (B_r under (10)) plus ring-wing lift: the 6x2 d(tau)/d(delta_theta, delta_psi)."""
    T_p, x_R, x_w, k = P["T_p"], P["x_R"], P["x_w"], RING_K
    return sp.Matrix([
        [0, 0],
        [0, T_p + k * u**2],
        [T_p + k * u**2, 0],
        [0, 0],
        [-(T_p * x_R + k * u**2 * x_w), 0],
        [0, T_p * x_R + k * u**2 * x_w],
    ])


def _added_mass_poly(row: int) -> sp.Poly:
    return sp.Poly(sp.expand(added_mass_coriolis()[row]), *NU)


# --- added mass ------------------------------------------------------------------------

def test_added_mass_coriolis_equals_fossen_C_A():
    """Added-mass velocity forces equal -C_A(nu) nu with Fossen (2011) eq. 6.43."""
    expected = -fossen_C_A(prestero_M_A()) * NU
    assert _is_zero(added_mass_coriolis() - expected)


def test_added_mass_coriolis_does_no_work():
    """Added-mass velocity forces do no work: nu^T tau_A = 0 (C_A skew, Fossen 2011 6.43)."""
    assert sp.expand((NU.T * added_mass_coriolis())[0, 0]) == 0


def test_munk_moment_coefficient():
    """Munk moment: the u w coefficient of M is exactly X_udot - Z_wdot (Prestero 2001 M_uwa)."""
    coefficient = _added_mass_poly(4).coeff_monomial(u * w)
    assert sp.expand(coefficient - (X_udot - Z_wdot)) == 0


@pytest.mark.parametrize(("row", "monomial", "coefficient", "name"),
                         prestero_added_mass_terms(),
                         ids=[t[3] for t in prestero_added_mass_terms()])
def test_prestero_added_mass_cross_term(row, monomial, coefficient, name):
    """Prestero (2001) ch. 3 added-mass cross term: coefficient of its monomial in the force."""
    derived = _added_mass_poly(row).coeff_monomial(monomial)
    assert sp.expand(derived - coefficient) == 0, (name, derived)


def test_added_mass_rows_hold_only_prestero_terms():
    """Prestero (2001) ch. 3: X, Y, Z, M, N added-mass forces are exactly the listed terms."""
    derived = added_mass_coriolis()
    for row in (0, 1, 2, 4, 5):
        expected = sum(c * mono for i, mono, c, _ in prestero_added_mass_terms() if i == row)
        assert sp.expand(derived[row] - expected) == 0, row


def test_added_mass_roll_moment_vanishes_for_body_of_revolution():
    """Prestero (2001) ch. 3: added-mass K vanishes for a body of revolution (N_vdot = -M_wdot)."""
    axisymmetric = {Y_vdot: Z_wdot, N_rdot: M_qdot, N_vdot: -M_wdot}
    assert sp.expand(added_mass_coriolis()[3].subs(axisymmetric)) == 0


# --- restoring -------------------------------------------------------------------------

def test_restoring_forces_equal_minus_fossen_g():
    """Restoring forces equal -g(eta) of Fossen (2011) eq. 4.6 (Prestero 2001 3.1), W = m g."""
    assert _is_zero(restoring_forces() - (-fossen_g(phi, theta)))


def test_printed_eq10_Ar_restoring_terms_and_their_typo():
    """(10) A_r restoring: M row as printed; N row's x_g term has the wrong sign in print."""
    A_M, A_N = printed_eq10_Ar_restoring(phi, theta)
    tau = restoring_forces()
    assert _is_zero(tau[4] - A_M)
    W, B = P["m"] * P["g"], P["B"]
    # a roll phi > 0 puts a +y weight component at x_g: N = +(x_g W - x_b B) cos(theta) sin(phi)
    typo = 2 * (P["x_g"] * W - P["x_b"] * B) * sp.cos(theta) * sp.sin(phi)
    assert _is_zero(tau[5] - A_N - typo)
    assert not _is_zero(tau[5] - A_N)


# --- thrust ----------------------------------------------------------------------------

def test_thrust_at_zero_deflection():
    """(10) thrust at delta = 0 is [T_p, 0, 0, K_prop, 0, 0]."""
    at_zero = thrust_forces().subs({delta_theta: 0, delta_psi: 0})
    expected = sp.Matrix([P["T_p"], 0, 0, P["K_prop"], 0, 0])
    assert _is_zero(at_zero - expected)


def test_thrust_small_angle_moments_match_B_r():
    """(10) B_r: small-angle thrust moments M = -T_p x_R delta_theta, N = T_p x_R delta_psi."""
    tau = thrust_forces()
    eps = sp.Symbol("eps", real=True)
    scaled = {delta_theta: eps * delta_theta, delta_psi: eps * delta_psi}
    first_order = [sp.expand(sp.series(tau[i].subs(scaled), eps, 0, 2).removeO()
                             .coeff(eps, 1)) for i in (4, 5)]
    assert sp.expand(first_order[0] - (-P["T_p"] * P["x_R"] * delta_theta)) == 0
    assert sp.expand(first_order[1] - P["T_p"] * P["x_R"] * delta_psi) == 0


def test_thrust_magnitude_is_T_p_for_any_angles():
    """(10) the gimballed thrust keeps its magnitude: |F|^2 = T_p^2 at any delta."""
    force = thrust_forces()[:3, 0]
    assert sp.simplify((force.T * force)[0, 0] - P["T_p"] ** 2) == 0


# --- ring-wing -------------------------------------------------------------------------

def test_ring_wing_linear_in_delta_with_lift_slope():
    """Ring-wing lift is linear in delta, Z coefficient of delta_theta rho/2 S_w CLa_w u^2."""
    tau = ring_wing_forces()
    for i in range(6):
        assert sp.hessian(tau[i], DELTA) == sp.zeros(2, 2), i
    assert sp.expand(sp.diff(tau[2], delta_theta) - RING_K * u**2) == 0
    assert sp.expand(sp.diff(tau[1], delta_psi) - RING_K * u**2) == 0


def test_ring_wing_pitch_moment_per_heave_is_stabilising():
    """Ring-wing dM/dw at delta = 0, q = r = 0 is rho/2 S_w CLa_w x_w u (< 0 for x_w < 0)."""
    pitch = ring_wing_forces()[4]
    at_trim = {delta_theta: 0, delta_psi: 0, q: 0, r: 0}
    derivative = sp.diff(pitch, w).subs(at_trim)
    assert sp.expand(derivative - RING_K * P["x_w"] * u) == 0
    a, speed = sp.symbols("a speed", positive=True)
    positives = {P["rho"]: sp.Symbol("rho_", positive=True),
                 P["S_w"]: sp.Symbol("S_", positive=True),
                 P["CLa_w"]: sp.Symbol("CL_", positive=True),
                 P["x_w"]: -a, u: speed}
    assert derivative.subs(positives).is_negative


def test_ring_wing_pitch_damping():
    """Ring-wing dM/dq < 0 for x_w != 0, u > 0: pitch damping."""
    damping = sp.diff(ring_wing_forces()[4], q)
    assert sp.expand(damping + RING_K * P["x_w"] ** 2 * u) == 0
    positives = {P["rho"]: sp.Symbol("rho_", positive=True),
                 P["S_w"]: sp.Symbol("S_", positive=True),
                 P["CLa_w"]: sp.Symbol("CL_", positive=True),
                 P["x_w"]: sp.Symbol("x_", real=True, nonzero=True),
                 u: sp.Symbol("speed", positive=True)}
    assert damping.subs(positives).is_negative


# --- control derivative ----------------------------------------------------------------

def test_control_derivative_equals_hand_typed():
    """(10) control derivative equals thrust (B_r) plus ring-wing lift, k = rho S_w CLa_w / 2."""
    assert _is_zero(control_derivative() - paper_control_derivative())


# --- equations of motion ---------------------------------------------------------------

def _random_parameters(rng: np.random.Generator) -> dict[sp.Symbol, float]:
    """Plausible numbers: positive m and J, negative added-mass diagonals, small CG offsets."""
    ranges = {
        "rho": (1000.0, 1030.0), "g": (9.78, 9.83), "m": (300.0, 2000.0),
        "J_x": (10.0, 100.0), "J_y": (500.0, 3000.0), "J_z": (500.0, 3000.0),
        "x_g": (-0.05, 0.05), "y_g": (-0.02, 0.02), "z_g": (-0.05, 0.05),
        "x_b": (-0.05, 0.05), "y_b": (-0.02, 0.02), "z_b": (-0.05, 0.05),
        "B": (3000.0, 20000.0),
        "X_udot": (-100.0, -5.0), "Y_vdot": (-1500.0, -200.0), "Z_wdot": (-1500.0, -200.0),
        "K_pdot": (-5.0, -0.1), "M_qdot": (-2000.0, -200.0), "N_rdot": (-2000.0, -200.0),
        "M_wdot": (-50.0, 50.0), "N_vdot": (-50.0, 50.0),
        "x_w": (-3.0, -2.0), "S_w": (0.1, 0.3), "CLa_w": (2.0, 5.0),
        "T_p": (10.0, 100.0), "x_R": (-3.0, -2.0), "K_prop": (-1.0, 1.0),
    }
    values = {}
    for name, _ in PLANT_PARAMETERS:
        low, high = ranges.get(name, (-100.0, 0.0))  # drag and lift coefficients
        values[P[name]] = rng.uniform(low, high)
    return values


def test_mass_matrix_is_symmetric():
    """(2)-(7) M = M_RB + M_A is symmetric."""
    mass = mass_matrix()
    assert _is_zero(mass - mass.T)


def test_mass_matrix_is_positive_definite():
    """(2)-(7) M = M_RB + M_A is positive definite at plausible parameters."""
    rng = np.random.default_rng(RNG_SEED)
    names = [P[n] for n, _ in PLANT_PARAMETERS]
    mass_num = sp.lambdify(names, mass_matrix(), "numpy")
    for _ in range(N_STATES):
        values = _random_parameters(rng)
        mass = np.asarray(mass_num(*[values[s] for s in names]), dtype=float)
        np.testing.assert_allclose(mass, mass.T, rtol=0, atol=0)
        assert np.linalg.eigvalsh(mass).min() > 0


def test_nu_dot_solves_mass_matrix_equation():
    """(2)-(7) nu_dot = M^-1 f satisfies M nu_dot = f with MINV the numeric inverse."""
    rng = np.random.default_rng(RNG_SEED + 1)
    names = [P[n] for n, _ in PLANT_PARAMETERS]
    minv = list(MINV)
    args = [*STATE, *DELTA, *names]
    mass_num = sp.lambdify(names, mass_matrix(), "numpy")
    force_num = sp.lambdify(args, generalized_force(), "numpy")
    nu_dot_num = sp.lambdify([*args, *minv], nu_dot(), "numpy")
    for _ in range(4):
        values = _random_parameters(rng)
        params = [values[s] for s in names]
        mass = np.asarray(mass_num(*params), dtype=float)
        inverse = np.linalg.inv(mass).ravel().tolist()  # row-major, as MINV
        for _ in range(N_STATES // 4):
            state = np.concatenate([
                rng.uniform(-100.0, 100.0, 3),
                rng.uniform(-np.pi, np.pi, 1), rng.uniform(-1.2, 1.2, 1),
                rng.uniform(-np.pi, np.pi, 1),
                rng.uniform(0.5, 2.5, 1), rng.uniform(-0.5, 0.5, 2),
                rng.uniform(-0.5, 0.5, 3),
            ])
            delta = rng.uniform(-0.26, 0.26, 2)
            point = [*state, *delta, *params]
            accel = np.asarray(nu_dot_num(*point, *inverse), dtype=float).ravel()
            force = np.asarray(force_num(*point), dtype=float).ravel()
            np.testing.assert_allclose(mass @ accel, force, rtol=1e-9,
                                       atol=1e-9 * np.abs(force).max())
