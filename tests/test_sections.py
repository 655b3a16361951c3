"""The MBARI vehicle as variable-length: midbody sections change mass, inertia, CG,
buoyancy and hydrodynamic coefficients consistently."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from agdi import hull, scenario
from agdi.config import check_table, read_toml
from agdi.errors import UserError
from agdi.kernels import read_contract
from agdi.sections import Section, insert_sections, insertion_station
from agdi.vehicle import SCHEMA, vehicle_from_table, vehicle_path

NAMES = read_contract("thrust_vector_ring_wing").plant_parameters


def mbari_table() -> dict:
    raw = read_toml(vehicle_path("mbari"), "vehicle")
    return check_table(raw, {**SCHEMA, "coefficients": dict.fromkeys(NAMES, float)})


def uniform_inertia(body: hull.MyringHull, density: float) -> tuple[float, float, float, float]:
    """Mass, CG station, J_x and J_y about the CG of a uniform solid of revolution."""
    s = np.linspace(0.0, body.length, 40001)
    r = body.radius(s)
    dm = density * np.pi * r**2
    mass = np.trapezoid(dm, s)
    s_g = np.trapezoid(dm * s, s) / mass
    j_x = np.trapezoid(dm * r**2 / 2, s)
    j_y = np.trapezoid(dm * ((s - s_g) ** 2 + r**2 / 4), s)
    return float(mass), float(s_g), float(j_x), float(j_y)


def test_uniform_vehicle_lengthened_is_the_longer_uniform_vehicle():
    """A uniform-density base vehicle with a section of the same density: mass, CG and
    inertia equal those of the longer uniform hull (the split is exact there)."""
    data = mbari_table()
    t1 = data["table1"]
    base = hull.MyringHull(length=t1["length"], diameter=t1["diameter"], **data["hull"])
    density = 1000.0
    m0, _, jx0, jy0 = uniform_inertia(base, density)
    t1.update(mass=m0, J_x=jx0, J_y=jy0, J_z=jy0)
    data["mass_properties"].update(x_g=0.0, y_g=0.0, z_g=0.0)
    length = 0.8
    section = Section(length, density * np.pi * (t1["diameter"] / 2) ** 2 * length)
    out = insert_sections(data, [section])
    longer = hull.MyringHull(length=t1["length"] + length, diameter=t1["diameter"],
                             **data["hull"])
    m1, s_g1, jx1, jy1 = uniform_inertia(longer, density)
    assert out["table1"]["mass"] == pytest.approx(m1, rel=1e-4)
    assert out["table1"]["J_x"] == pytest.approx(jx1, rel=1e-4)
    assert out["table1"]["J_y"] == pytest.approx(jy1, rel=1e-4)
    assert out["table1"]["J_z"] == pytest.approx(jy1, rel=1e-4)
    assert out["mass_properties"]["x_g"] == pytest.approx(
        hull.buoyancy_centre(longer) - s_g1, abs=1e-4)
    expected_net = (data["environment"]["rho"] - density) * data["environment"]["g"] * (
        section.mass / density)
    assert out["mass_properties"]["net_buoyancy"] == pytest.approx(expected_net, rel=1e-9)
    assert data["table1"]["mass"] == m0  # the input table is not modified


def test_coefficients_follow_the_longer_hull():
    """With a 1 m neutral section: Z_wdot grows by rho pi R^2 L (strip theory of the added
    cylinder), axial drag is unchanged, the gimbal is 1 m further from the nose, and the
    net buoyancy is unchanged."""
    data = mbari_table()
    radius = data["table1"]["diameter"] / 2
    rho = data["environment"]["rho"]
    neutral = rho * np.pi * radius**2 * 1.0
    longer = copy.deepcopy(data)
    longer["midbody_sections"] = [{"length": 1.0, "mass": neutral}]
    v0, v1 = vehicle_from_table(data, NAMES), vehicle_from_table(longer, NAMES)
    assert v1.params["Z_wdot"] - v0.params["Z_wdot"] == pytest.approx(
        -rho * np.pi * radius**2, rel=1e-5)
    assert v1.params["X_uu"] == v0.params["X_uu"]
    assert v1.params["m"] == pytest.approx(v0.params["m"] + neutral)
    assert v1.params["J_y"] > v0.params["J_y"] and v1.params["M_qdot"] < v0.params["M_qdot"]
    arm0 = v0.estimated["origin_s"] - v0.params["x_R"]
    arm1 = v1.estimated["origin_s"] - v1.params["x_R"]
    assert arm1 - arm0 == pytest.approx(1.0, abs=1e-12)
    assert v1.params["B"] - v1.params["m"] * v1.params["g"] == pytest.approx(0.0, abs=1e-6)


def test_no_section_changes_nothing():
    """An empty list of sections leaves every parameter as it was."""
    data = mbari_table()
    longer = copy.deepcopy(data)
    longer["midbody_sections"] = []
    assert vehicle_from_table(longer, NAMES).params == vehicle_from_table(data, NAMES).params


@pytest.mark.parametrize("section, message", [
    ({"length": -1.0, "mass": 10.0}, "length -1.0, mass 10.0; allowed: length > 0"),
    ({"length": 1.0}, "midbody_sections[0] is {'length': 1.0}; allowed: a table"),
])
def test_bad_section(section, message):
    """A bad section is a one-line user error naming it."""
    data = mbari_table()
    data["midbody_sections"] = [section]
    with pytest.raises(UserError, match=message.replace("[", r"\[").replace("]", r"\]")
                       .replace("{", r"\{").replace("}", r"\}").replace("(", r"\(")):
        vehicle_from_table(data, NAMES)


def test_scenario_option_adds_sections():
    """A scenario's vehicle_sections lengthen the vehicle of both plant and controller."""
    sc = scenario.load(Path(__file__).resolve().parent.parent / "scenarios" / "staircase.toml",
                       ["vehicle_sections=[{length = 1.0, mass = 200.0}]", "time.duration=5"])
    _, inputs, facts = scenario.build(sc)
    assert facts["plant_parameters"]["m"] == pytest.approx(1093.1 + 200.0)
    assert np.array_equal(inputs.p_plant, inputs.p_ctrl)


def test_sections_go_to_the_midbody_centre():
    """The insertion station is the middle of the cylinder between nose and tail."""
    body = hull.MyringHull(length=5.0, diameter=0.5, nose_length=0.6, tail_length=1.4,
                           nose_exponent=2.0, tail_half_angle_deg=20.0)
    assert insertion_station(body) == pytest.approx(0.6 + 1.5)


def test_two_sections_are_one_of_their_sum():
    """Two 0.5 m sections of 100 kg in a row make the vehicle one 1 m section of 200 kg does."""
    data = mbari_table()
    two = insert_sections(data, [Section(0.5, 100.0), Section(0.5, 100.0)])
    one = insert_sections(data, [Section(1.0, 200.0)])
    for table in ("table1", "mass_properties"):
        for key, value in one[table].items():
            assert two[table][key] == pytest.approx(value, rel=1e-9, abs=1e-12), key


def test_the_base_cg_offset_is_kept():
    """Moving the base vehicle's CG 0.1 m aft moves the lengthened vehicle's CG by
    0.1 m0 / (m0 + m_sections): the sections do not carry the base's offset."""
    data = mbari_table()
    aft = copy.deepcopy(data)
    aft["mass_properties"]["x_g"] = -0.1
    for mass in (0.0, 228.7):
        a, b = (insert_sections(d, [Section(1.0, mass)]) for d in (data, aft))
        shift = a["mass_properties"]["x_g"] - b["mass_properties"]["x_g"]
        assert shift == pytest.approx(0.1 * 1093.1 / (1093.1 + mass), rel=1e-9)


@pytest.mark.parametrize("section, ok", [
    (Section(0.0, 10.0), False), (Section(1.0, -1.0), False), (Section(1.0, 0.0), True),
    (Section(1e-3, 0.2), True),
])
def test_section_bounds(section, ok):
    """A section has a positive length and a mass of at least zero (a buoyancy module)."""
    if ok:
        insert_sections(mbari_table(), [section])
    else:
        with pytest.raises(UserError, match="allowed: length > 0 \\[m\\], mass >= 0 \\[kg\\]"):
            insert_sections(mbari_table(), [section])
