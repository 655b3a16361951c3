"""REMUS 100 (fins, fixed propeller): the derived model against Prestero's lumped tables."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from agdi import kernels as kn
from agdi import vehicle
from agdi.errors import UserError
from derive.hydrodynamics import control_derivative, external_forces
from derive.symbols import DELTA, FINS, PARAM, STATE, p, q, r, u, v, w

K = kn.load_kernels(FINS)
REMUS = vehicle.load_vehicle("remus", K.contract.plant_parameters)
VALUES = {PARAM[name]: value for name, value in REMUS.params.items()}
AXES = dict(zip("XYZKMN", range(6), strict=True))

# Prestero (2001) lumped coefficients (Table B.1, App. C): the coefficient of each monomial
# in the force or moment, e.g. Y = ... + Y_ur u r + ... Y_uv and Z_uw are the sums of
# Sec. 4.7, Y_uvl + Y_uvf = -28.6 - 9.64 (Table B.1 prints the body lift -28.6 alone).
PRESTERO = {
    ("X", w * q): -35.5, ("X", q * q): -1.93, ("X", v * r): 35.5, ("X", r * r): -1.93,
    ("Y", u * r): 5.22, ("Y", w * p): 35.5, ("Y", p * q): 1.93, ("Y", u * v): -38.24,
    ("Z", u * q): -5.22, ("Z", v * p): -35.5, ("Z", r * p): 1.93, ("Z", u * w): -38.24,
    ("M", u * q): -2.00, ("M", v * p): -1.93,
    ("N", u * r): -2.00, ("N", w * p): -1.93,
}
# Within 0.06: M_uw = M_uwa + M_uwl + M_uwf = 34.57 - 4.47 - 6.15 = 23.95 against the
# printed 24.0, whose added-mass part is rounded to 34.6 (App. C.8).
PRESTERO_ROUNDED = {("M", u * w): 24.0, ("N", u * v): -24.0}
# Within 1%: the derived K_pdot - N_rdot = 4.81 against the printed 4.86 (likewise N_pq).
PRESTERO_1PCT = {("M", r * p): 4.86, ("N", p * q): -4.86}


@cache
def still_water_forces() -> sp.Matrix:
    """The derived forces of the fin structure at delta = 0, REMUS values, expanded."""
    forces = external_forces(structure=FINS).xreplace(VALUES).xreplace({d: 0 for d in DELTA})
    return forces.applyfunc(sp.expand)


def lumped(axis: str, monomial: sp.Expr) -> float:
    """The coefficient of a monomial in the derived still-water force, REMUS values."""
    force = still_water_forces()[AXES[axis]]
    return float(force.coeff(monomial).xreplace({s: 0 for s in STATE}))


@pytest.mark.parametrize("key", sorted(PRESTERO, key=str))
def test_derived_cross_terms_are_prestero(key):
    """Added mass (Kirchhoff), body lift and fin lift together give Prestero's lumped term."""
    assert lumped(*key) == pytest.approx(PRESTERO[key], abs=0.011)


@pytest.mark.parametrize("key", sorted(PRESTERO_ROUNDED, key=str))
def test_derived_munk_terms_within_rounding(key):
    """M_uw and N_uv: Munk moment, body lift (App. C.4) and fin, within the table's rounding."""
    assert lumped(*key) == pytest.approx(PRESTERO_ROUNDED[key], abs=0.06)


@pytest.mark.parametrize("key", sorted(PRESTERO_1PCT, key=str))
def test_derived_roll_coupling_within_one_percent(key):
    """M_rp and N_pq: derived from K_pdot and the pitch/yaw added inertia, within 1%."""
    assert lumped(*key) == pytest.approx(PRESTERO_1PCT[key], rel=0.011)


def test_fin_control_terms_and_the_disputed_sign():
    """Y_uudr = 9.64, Z_uuds = -9.64 (delta_s = -delta_theta), M_uuds = -6.15, and
    N_uudr = x_fin Y_uudr = -6.15: the sign copies disagree on follows from the geometry."""
    B = control_derivative(FINS).xreplace(VALUES)
    per_u2 = np.array(B.xreplace({u: 1.0}), dtype=float)
    assert per_u2[1, 1] == pytest.approx(9.64)          # Y_uudr
    assert -per_u2[2, 0] == pytest.approx(-9.64)        # Z_uuds
    assert -per_u2[4, 0] == pytest.approx(-6.15, abs=0.005)  # M_uuds
    assert per_u2[5, 1] == pytest.approx(-6.15, abs=0.005)   # N_uudr
    assert sp.simplify(B.xreplace({u: 2.0}) - 4 * B.xreplace({u: 1.0})) == sp.zeros(6, 2)


def test_fixed_propeller_makes_no_control_moment():
    """With fins the thrust does not turn with the deflections: at zero speed no control."""
    B = control_derivative(FINS).xreplace({u: 0})
    assert sp.zeros(6, 2) == B


def test_remus_kernels_match_the_derivation():
    """The compiled REMUS plant equals the SymPy plant of the fin structure."""
    from derive import controller
    from derive.layers import NumpyBackend

    layer = controller.layers(FINS)["plant"]
    p_vec = kn.parameter_vector(K, REMUS.params)
    rng = np.random.default_rng(3)
    for _ in range(10):
        x = np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-0.3, 0.3, 3),
                            [rng.uniform(0.5, 2.0)], rng.uniform(-0.2, 0.2, 5)])
        delta, flow = rng.uniform(-0.2, 0.2, 2), rng.uniform(-0.2, 0.2, 6)
        want = NumpyBackend().call(layer, x=x, delta=delta, p=p_vec, flow=flow)["x_dot"]
        got = np.asarray(K.functions["plant"](x, delta, p_vec, flow)).ravel()
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.max(np.abs(want)))


@pytest.mark.parametrize("edit, message", [
    (("mass = 30.48", "mass = 0.0"), "mass_properties.mass is 0.0; allowed: > 0"),
    (("buoyancy = ", "buoyancy = -1.0 #"), "mass_properties.buoyancy is -1.0; allowed: > 0"),
    (("X_prop = 3.86", "X_prop = -3.86"), "propulsion.X_prop is -3.86; allowed: > 0"),
    (("max_deflection_deg = 13.6", "max_deflection_deg = 95.0"),
     "limits.max_deflection_deg is 95.0; allowed: > 0 and < 90"),
])
def test_bad_fin_vehicle_file(tmp_path, edit, message):
    """The fin format's physical checks: one line naming the field and what is allowed."""
    text = Path(vehicle.vehicle_path("remus")).read_text()
    assert edit[0] in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(*edit, 1))
    with pytest.raises(UserError, match=message.replace("(", r"\(").replace(")", r"\)")):
        vehicle.load_vehicle(str(path), K.contract.plant_parameters)


# The adjusted set of App. B/C where it applies Table 8.2 as stated, and the two values the
# vehicle file takes from Table 8.2 instead of the appendix (docs/validation.md).
ADJUSTED = {"Y_vv": -1310.0, "N_rr": -94.0, "K_pp": -0.130, "K_pdot": -0.0704,
            "Z_ww": -1310.0, "M_qq": -117.5}
UNADJUSTED = {"Y_vv": -131.0, "N_rr": -9.40, "K_pp": -0.0013, "K_pdot": -0.0141,
              "Z_ww": -131.0, "M_qq": -9.40}


def _remus(**options) -> vehicle.Vehicle:
    raw = vehicle.with_options(vehicle.read_vehicle_file("remus"), **options)
    return vehicle.vehicle_from_table(raw, K.contract.plant_parameters)


@pytest.mark.parametrize("chosen, table", [(None, ADJUSTED), ("adjusted", ADJUSTED),
                                           ("unadjusted", UNADJUSTED)])
def test_coefficient_sets(chosen, table):
    """Tables 4.2/4.3 as they are, or times Table 8.2 (the default); nothing else changes."""
    veh = _remus(coefficient_set=chosen)
    assert veh.coefficient_set == (chosen or "adjusted")
    for name, value in table.items():
        assert veh.params[name] == pytest.approx(value, rel=2e-3), name
    other = _remus(coefficient_set="unadjusted").params
    changed = {n for n in veh.params if veh.params[n] != other[n]}
    assert changed <= set(table)


def test_both_sets_run_on_the_same_kernels():
    """The coefficient set is parameters only: both sets run on the one fins contract (that
    generated/ stays current for every structure is test_codegen's --check test)."""
    for chosen in ("adjusted", "unadjusted"):
        p_vec = kn.parameter_vector(K, _remus(coefficient_set=chosen).params)
        x = np.zeros(12)
        x[6] = 1.54
        assert np.all(np.isfinite(np.asarray(K.functions["plant"](x, [0, 0], p_vec, [0] * 6))))


@pytest.mark.parametrize("raw_edit, options, message", [
    ({"coefficient_set": "final"}, {}, "coefficient_set is 'final'; allowed: 'adjusted' or"),
    ({}, {"coefficient_set": "final"}, "coefficient_set is 'final'; allowed: 'adjusted' or"),
    ({"adjustment": None}, {}, "has no [adjustment] table"),
    ({"adjustment": {"B": 2.0}}, {}, "unknown key 'adjustment.B'"),
])
def test_bad_coefficient_set_is_a_user_error(raw_edit, options, message):
    raw = {**vehicle.read_vehicle_file("remus"), **raw_edit}
    raw = {k: v for k, v in raw.items() if v is not None}
    with pytest.raises(UserError, match=re.escape(message)):
        vehicle.vehicle_from_table(vehicle.with_options(raw, **options),
                                   K.contract.plant_parameters)


def test_coefficient_set_needs_an_adjustment_table():
    """The MBARI file has no [adjustment]: choosing a set is a one-line error."""
    with pytest.raises(UserError, match="only with a vehicle whose file has"):
        vehicle.with_options(vehicle.read_vehicle_file("mbari"), "unadjusted")


def test_a_file_without_coefficient_set_takes_the_adjusted_one():
    """coefficient_set is optional in a vehicle file: "adjusted" when absent."""
    raw = vehicle.read_vehicle_file("remus")
    del raw["coefficient_set"]
    assert vehicle.coefficient_set(raw) == "adjusted"
