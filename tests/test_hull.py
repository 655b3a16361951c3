"""Tests for agdi.hull: Myring profile, spheroid checks, Lamb limits, signs."""

import math

import numpy as np
import pytest

from agdi.hull import (
    MyringHull,
    RingWing,
    SpheroidHull,
    buoyancy_centre,
    estimate_coefficients,
    hull_volume,
    lamb_coefficients,
    ring_wing_station,
)

RHO = 1025.0
MBARI = MyringHull(length=5.554, diameter=0.533, nose_length=0.6, tail_length=1.2,
                   nose_exponent=2.0, tail_half_angle_deg=20.0)
MBARI_KW = {"rho": RHO, "axial_drag_coefficient": 0.2, "crossflow_drag_coefficient": 1.1,
            "body_lift_coefficient": 1.2, "body_lift_centre_fraction": 0.6}
# Only the added-mass terms are compared for spheroids; drag inputs are arbitrary.
SPHEROID_KW = {**MBARI_KW, "body_lift_centre_fraction": 0.5}


def _spheroid_volume(length: float, diameter: float) -> float:
    return 4.0 / 3.0 * math.pi * (length / 2) * (diameter / 2) ** 2


def test_myring_nose_tip_and_midbody():
    """Radius is 0 at the nose tip and d/2 all along the midbody."""
    r0 = MBARI.radius(np.array([0.0]))[0]
    mid = MBARI.radius(np.linspace(0.6, MBARI.length - 1.2, 50))
    assert r0 == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(mid, MBARI.diameter / 2, rtol=1e-12)


def test_myring_continuous_at_joints():
    """Profile is continuous at the nose/midbody and midbody/tail joints."""
    eps = 1e-7
    for joint in (MBARI.nose_length, MBARI.length - MBARI.tail_length):
        left, right = MBARI.radius(np.array([joint - eps, joint + eps]))
        assert left == pytest.approx(right, abs=1e-5)
        assert left == pytest.approx(MBARI.diameter / 2, abs=1e-5)


def test_myring_tail_closes_with_half_angle_slope():
    """Tail closes at s = L with slope -tan(theta)."""
    h = 1e-6
    r_end, r_before = MBARI.radius(np.array([MBARI.length, MBARI.length - h]))
    assert r_end == pytest.approx(0.0, abs=1e-12)
    slope = (r_end - r_before) / h
    assert slope == pytest.approx(-math.tan(math.radians(20.0)), rel=1e-4)


def test_myring_volume_between_bounds():
    """Volume lies between the enclosing cylinder and the cone-tipped cylinder."""
    area = math.pi * MBARI.diameter**2 / 4
    midbody = MBARI.length - MBARI.nose_length - MBARI.tail_length
    cone_tipped = area * (midbody + (MBARI.nose_length + MBARI.tail_length) / 3)
    assert cone_tipped < hull_volume(MBARI) < area * MBARI.length


def test_spheroid_volume_and_centre():
    """Spheroid volume is 4/3 pi a b^2 and its buoyancy centre is at L/2."""
    hull = SpheroidHull(length=3.0, diameter=0.4)
    assert hull_volume(hull) == pytest.approx(_spheroid_volume(3.0, 0.4), rel=1e-6)
    assert buoyancy_centre(hull) == pytest.approx(1.5, rel=1e-12)


def test_spheroid_strip_theory_converges_to_lamb():
    """Strip Z_wdot and M_qdot err by at most Lamb's deficit, shrinking with L/d."""
    heave_errors, pitch_errors = [], []
    for ratio in (5.0, 10.0, 20.0):
        hull = SpheroidHull(length=ratio, diameter=1.0)
        coeffs = estimate_coefficients(hull, **SPHEROID_KW)
        _, k2, k_rot = lamb_coefficients(hull.length, hull.diameter)
        volume = _spheroid_volume(hull.length, hull.diameter)
        a, b = hull.length / 2, hull.diameter / 2
        exact_heave = -k2 * RHO * volume
        exact_pitch = -k_rot * RHO * volume * (a**2 + b**2) / 5
        heave_err = abs(coeffs["Z_wdot"] - exact_heave) / abs(coeffs["Z_wdot"])
        pitch_err = abs(coeffs["M_qdot"] - exact_pitch) / abs(coeffs["M_qdot"])
        assert heave_err < (1 - k2) + 1e-3
        assert pitch_err < (1 - k_rot) + 1e-3
        heave_errors.append(heave_err)
        pitch_errors.append(pitch_err)
    assert heave_errors[0] > heave_errors[1] > heave_errors[2]
    assert pitch_errors[0] > pitch_errors[1] > pitch_errors[2]


def test_spheroid_axial_added_mass_is_lamb():
    """X_udot equals -k1 rho V for a spheroid."""
    hull = SpheroidHull(length=4.0, diameter=0.5)
    k1, _, _ = lamb_coefficients(4.0, 0.5)
    x_udot = estimate_coefficients(hull, **SPHEROID_KW)["X_udot"]
    assert x_udot == pytest.approx(-k1 * RHO * _spheroid_volume(4.0, 0.5), rel=1e-12)


def test_spheroid_coupling_terms_vanish():
    """M_wdot and N_vdot vanish for a spheroid about its centre."""
    hull = SpheroidHull(length=4.0, diameter=0.5)
    coeffs = estimate_coefficients(hull, **SPHEROID_KW)
    tol = 1e-9 * abs(coeffs["Z_wdot"]) * hull.length
    assert abs(coeffs["M_wdot"]) < tol
    assert abs(coeffs["N_vdot"]) < tol


def test_lamb_sphere_limit():
    """k1 and k2 tend to 1/2 as the spheroid tends to a sphere."""
    k1, k2, _ = lamb_coefficients(1.0001, 1.0)
    assert k1 == pytest.approx(0.5, abs=1e-3)
    assert k2 == pytest.approx(0.5, abs=1e-3)


def test_lamb_slender_limit():
    """k1 tends to 0 and k2 to 1 for a slender spheroid."""
    k1, k2, _ = lamb_coefficients(100.0, 1.0)
    assert k1 == pytest.approx(0.0, abs=1e-2)
    assert k2 == pytest.approx(1.0, abs=1e-2)


def test_lamb_tabulated_ratio_ten():
    """L/d = 10 matches Lamb's table: k1 0.021, k2 0.960, k' 0.883."""
    k1, k2, k_rot = lamb_coefficients(10.0, 1.0)
    assert k1 == pytest.approx(0.0207, abs=2e-3)
    assert k2 == pytest.approx(0.9602, abs=2e-3)
    assert k_rot == pytest.approx(0.8835, abs=2e-3)


def test_mbari_signs_and_relations():
    """MBARI-like hull: damping and added-mass signs and moment relations hold."""
    c = estimate_coefficients(MBARI, **MBARI_KW)
    for key in ("X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot"):
        assert c[key] < 0, key
    for key in ("X_uu", "Y_vv", "M_qq", "N_rr"):
        assert c[key] < 0, key
    assert c["Y_rr"] * c["Z_qq"] < 0
    assert c["N_vv"] == -c["M_ww"]
    x_cp = c["origin_s"] - 0.6 * MBARI.length
    assert c["M_uwl"] == pytest.approx(-x_cp * c["Z_uwl"], rel=1e-12)
    assert c["x_cb"] == 0.0


def test_mbari_volume_near_displacement():
    """MBARI-like hull volume is within 10% of 1093.1 kg / 1025 kg/m^3."""
    assert hull_volume(MBARI) == pytest.approx(1093.1 / 1025.0, rel=0.10)


def test_explicit_origin_shifts_frame():
    """An explicit origin gives x_cb = origin - CB and a matching wing station."""
    c = estimate_coefficients(MBARI, origin_s=2.0, **MBARI_KW)
    assert c["x_cb"] == pytest.approx(2.0 - buoyancy_centre(MBARI), rel=1e-12)
    wing = RingWing(chord=0.2, diameter=0.6, lift_slope_per_rad=3.0, s_center=5.0)
    assert ring_wing_station(wing, 2.0) == pytest.approx(-3.0)
    assert wing.area == pytest.approx(0.12)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"length": -1.0, "diameter": 0.5, "nose_length": 0.2, "tail_length": 0.3}, "length"),
        ({"length": 1.0, "diameter": 0.5, "nose_length": 0.6, "tail_length": 0.6},
         "nose_length"),
    ],
)
def test_invalid_hull_raises(kwargs, field):
    """Invalid Myring geometry raises ValueError naming the offending field."""
    with pytest.raises(ValueError, match=field):
        MyringHull(**kwargs)


def test_frame_orientation_nose_forward():
    """With the origin at the nose tip the whole hull lies at negative body x."""
    c = estimate_coefficients(MBARI, origin_s=0.0, **MBARI_KW)
    assert c["M_wdot"] < 0
    assert c["M_ww"] < 0
    assert c["Y_rr"] > 0
    assert c["M_uwl"] < 0
    assert c["x_cb"] == pytest.approx(-buoyancy_centre(MBARI))


MYRING = {"length": 5.0, "diameter": 0.5, "nose_length": 0.6, "tail_length": 1.2,
          "nose_exponent": 2.0, "tail_half_angle_deg": 20.0}


@pytest.mark.parametrize("field, value, message", [
    ("length", 0.0, "length is 0.0; allowed: > 0"),
    ("diameter", -0.5, "diameter is -0.5; allowed: > 0"),
    ("nose_length", 0.0, "nose_length is 0.0; allowed: > 0"),
    ("tail_length", -1.0, "tail_length is -1.0; allowed: > 0"),
    ("nose_exponent", 0.0, "nose_exponent is 0.0; allowed: > 0"),
    ("tail_half_angle_deg", 90.0, "tail_half_angle_deg is 90.0; allowed: in [0, 90)"),
    ("tail_half_angle_deg", -1.0, "tail_half_angle_deg is -1.0; allowed: in [0, 90)"),
    ("nose_length", 3.9, "nose_length + tail_length is 5.1; allowed: <= length (5.0) so "
                         "the midbody is >= 0"),
])
def test_each_myring_field_is_checked(field, value, message):
    """Every Myring field has its own check, and the message names it with its value."""
    with pytest.raises(ValueError) as err:
        MyringHull(**{**MYRING, field: value})
    assert message in str(err.value)


def test_myring_edges_are_allowed():
    """A hull without a midbody, and one with a blunt (0 deg) tail, are valid."""
    MyringHull(**{**MYRING, "nose_length": 3.8})
    MyringHull(**{**MYRING, "tail_half_angle_deg": 0.0})


@pytest.mark.parametrize("kwargs, field", [
    ({"length": 0.0, "diameter": 0.5}, "length"), ({"length": 5.0, "diameter": 0.0}, "diameter"),
])
def test_spheroid_fields_are_checked(kwargs, field):
    with pytest.raises(ValueError, match=f"{field} is 0.0; allowed: > 0"):
        SpheroidHull(**kwargs)


@pytest.mark.parametrize("field", ["chord", "diameter"])
def test_ring_wing_fields_are_checked(field):
    kwargs = {"chord": 0.35, "diameter": 0.6, "lift_slope_per_rad": 4.6, "s_center": 5.29}
    with pytest.raises(ValueError, match=f"{field} is -1.0; allowed: > 0"):
        RingWing(**{**kwargs, field: -1.0})


def test_spheroid_radius_is_zero_beyond_its_ends():
    """Outside [0, L] the spheroid has no radius (not a NaN of a negative root)."""
    body = SpheroidHull(length=4.0, diameter=1.0)
    np.testing.assert_array_equal(body.radius(np.array([-1.0, 5.0])), [0.0, 0.0])
    assert body.radius(np.array([2]))[0] == pytest.approx(0.5)


def test_crossflow_drag_and_body_lift_of_a_spheroid_by_hand():
    """Prestero 3.4-3.5 on a spheroid (R = b sqrt(1 - (x/a)^2) about its centre) with the
    origin 0.3 a ahead of the centre, every integral in closed form:
    Y_vv = Z_ww = -rho c_dc / 2 * int 2R dx = -rho c_dc / 2 * pi a b,
    M_ww = rho c_dc / 2 * int 2R x dx,
    Y_rr = -rho c_dc / 2 * int 2R x |x| dx, M_qq = N_rr = -rho c_dc / 2 * int 2R x^2 |x| dx,
    Z_uwl = -rho d^2 c_yd / 2 acting at x_cp, M_uwl = -x_cp Z_uwl; X_uu = -rho c_d pi d^2 / 8."""
    a, b, rho, c_dc, c_yd, c_d = 2.0, 0.25, 1025.0, 1.1, 1.2, 0.2
    body = SpheroidHull(length=2 * a, diameter=2 * b)
    shift = 0.3 * a
    c = estimate_coefficients(body, rho=rho, axial_drag_coefficient=c_d,
                              crossflow_drag_coefficient=c_dc, body_lift_coefficient=c_yd,
                              body_lift_centre_fraction=0.6, origin_s=a - shift)
    x = np.linspace(-a, a, 400001)  # station about the centre, aft positive
    radius = b * np.sqrt(np.clip(1 - (x / a) ** 2, 0, None))
    bx = -shift - x  # body x: forward positive, from the origin 0.3 a ahead of the centre

    def integral(f: np.ndarray) -> float:
        return float(np.trapezoid(f, x))

    half = 0.5 * rho * c_dc
    # rel 1e-5: the model integrates on its own stations (agdi/hull.py _stations)
    assert c["Y_vv"] == c["Z_ww"] == pytest.approx(-half * math.pi * a * b, rel=1e-5)
    assert c["M_ww"] == pytest.approx(half * integral(2 * radius * bx), rel=1e-4)
    assert c["N_vv"] == -c["M_ww"]
    assert c["Y_rr"] == pytest.approx(-half * integral(2 * radius * bx * np.abs(bx)), rel=1e-4)
    assert c["Z_qq"] == -c["Y_rr"]
    m_qq = -half * integral(2 * radius * bx**2 * np.abs(bx))
    assert c["M_qq"] == c["N_rr"] == pytest.approx(m_qq, rel=1e-4)
    z_uwl = -0.5 * rho * (2 * b) ** 2 * c_yd
    x_cp = (a - shift) - 0.6 * 2 * a
    assert c["Z_uwl"] == c["Y_uvl"] == pytest.approx(z_uwl, rel=1e-12)
    assert c["M_uwl"] == pytest.approx(-x_cp * z_uwl, rel=1e-12)
    assert c["N_uvl"] == -c["M_uwl"]
    assert c["X_uu"] == pytest.approx(-rho * c_d * math.pi * (2 * b) ** 2 / 8, rel=1e-12)
    assert c["x_cb"] == pytest.approx(-shift, rel=1e-9)


@pytest.mark.parametrize("length, diameter, field", [
    (4.0, 0.0, "diameter is 0.0; allowed: > 0"),
    (1.0, 1.0, "length is 1.0; allowed: > diameter (1.0), prolate"),
])
def test_lamb_needs_a_prolate_spheroid(length, diameter, field):
    with pytest.raises(ValueError, match=field.replace("(", r"\(").replace(")", r"\)")):
        lamb_coefficients(length, diameter)


def test_estimate_needs_a_positive_density():
    with pytest.raises(ValueError, match=r"rho is 0\.0; allowed: > 0"):
        estimate_coefficients(MBARI, **{**MBARI_KW, "rho": 0.0})


def test_myring_radius_by_parts():
    """The Myring profile: elliptic nose to its length, a cylinder to the tail, zero outside
    [0, L]; at the joints the radius is continuous and the midbody radius is d/2."""
    body = MyringHull(length=5.0, diameter=0.5, nose_length=0.6, tail_length=1.2,
                      nose_exponent=2.0, tail_half_angle_deg=20.0)
    s = np.array([-0.1, 0.0, 0.3, 0.6, 2.0, 3.8, 5.0, 5.1])
    r = body.radius(s)
    assert r[0] == 0.0 and r[-1] == 0.0 and r[1] == 0.0
    assert r[2] == pytest.approx(0.25 * math.sqrt(1 - ((0.3 - 0.6) / 0.6) ** 2), rel=1e-12)
    assert r[3] == r[4] == r[5] == 0.25
    assert r[6] == pytest.approx(0.0, abs=1e-12)
    sharper = MyringHull(length=5.0, diameter=0.5, nose_length=0.6, tail_length=1.2,
                         nose_exponent=3.0, tail_half_angle_deg=20.0)
    assert sharper.radius(np.array([0.3]))[0] == pytest.approx(
        0.25 * (1 - ((0.3 - 0.6) / 0.6) ** 2) ** (1 / 3), rel=1e-12)
