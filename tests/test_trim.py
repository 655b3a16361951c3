"""Steady flight and the steepest dive (agdi/trim.py) against the force balance by hand."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from agdi import kernels as kn
from agdi import linearise, scenario, trim, vehicle

ROOT = Path(__file__).resolve().parent.parent


def _vehicle(name: str) -> tuple[kn.Kernels, vehicle.Vehicle, np.ndarray]:
    k = kn.load_kernels(vehicle.read_vehicle_file(name)["structure"])
    v = vehicle.load_vehicle(name, k.contract.plant_parameters)
    return k, v, kn.parameter_vector(k, v.params)


@pytest.fixture(autouse=True)
def fresh_search():
    """Each test searches anew (agdi/trim.py keeps each vehicle's search for the process)."""
    trim._SEARCHED.clear()


@pytest.fixture(scope="module")
def remus() -> tuple[kn.Kernels, vehicle.Vehicle, np.ndarray]:
    return _vehicle("remus")


@pytest.mark.parametrize("pitch_deg", [0.0, -10.0, -20.0, 15.0])
def test_steady_speed_is_the_thrust_against_drag_and_net_weight(remus, pitch_deg):
    """Along the body axis T_p + X_uu u^2 - (W - B) sin(theta) = 0 once the heave's small
    terms are left out (w is -0.04 to -0.07 m/s here): u = sqrt((T_p - (W - B) sin theta)
    / -X_uu), to 1%; the plant's surge, heave and pitch rates vanish at the solution."""
    k, v, p = remus
    P = v.params
    theta = math.radians(pitch_deg)
    flight = trim.steady_flight(k, p, theta, np.array([1.5, 0.0, 0.0]))
    assert flight is not None
    net_weight = P["m"] * P["g"] - P["B"]
    by_hand = math.sqrt((P["T_p"] - net_weight * math.sin(theta)) / -P["X_uu"])
    assert flight[0] == pytest.approx(by_hand, rel=0.01)
    assert np.max(np.abs(trim._residual(k, p, theta, flight))) < 1e-9


def test_remus_steepest_dive_is_its_fastest_steady_descent(remus):
    """REMUS (7 N buoyant against 3.86 N of thrust) slows as it dives: the search's pitch
    descends faster than 0.5 deg either side of it, within the 13.6 deg planes."""
    k, v, p = remus
    speed = linearise.cruise_speed(v.params)
    dive = trim.steepest_dive(k, p, speed, v.max_deflection_rad, math.radians(30.0))
    assert dive is not None and math.radians(15.0) < dive < math.radians(25.0)
    best = trim.steady_flight(k, p, -dive, np.array([speed, 0.0, 0.0]))
    assert abs(best[2]) <= v.max_deflection_rad
    rate = trim.descent_rate(-dive, best)
    for other in (dive - math.radians(0.5), dive + math.radians(0.5)):
        flight = trim.steady_flight(k, p, -other, best)
        assert trim.descent_rate(-other, flight) < rate or abs(flight[2]) > v.max_deflection_rad
    # with a command limit short of it, there is no dive limit
    assert trim.steepest_dive(k, p, speed, v.max_deflection_rad, dive * 0.5) is None


def test_plane_limit_ends_the_dive_before_the_descent_peaks(remus):
    """With planes of 6.5 deg (level flight needs 5.9 deg) the dive ends where the steady
    plane angle reaches the limit, short of the 21 deg peak; with 5 deg not even level
    flight is held, and there is no dive to limit."""
    k, v, p = remus
    speed, limit = linearise.cruise_speed(v.params), math.radians(6.5)
    dive = trim.steepest_dive(k, p, speed, limit, math.radians(30.0))
    assert dive is not None and math.radians(19.0) < dive < math.radians(21.0)
    at = trim.steady_flight(k, p, -dive, np.array([speed, 0.0, 0.0]))
    deeper = trim.steady_flight(k, p, -dive - math.radians(0.1), at)
    assert abs(at[2]) <= limit < abs(deeper[2])
    assert trim.descent_rate(-dive - math.radians(0.1), deeper) > trim.descent_rate(-dive, at)
    assert trim.steepest_dive(k, p, speed, math.radians(5.0), math.radians(30.0)) is None


def _brute_force_dive(k, p, speed, delta_max, theta_max_deg):
    """The fastest steady descent on a plain 0.1 deg grid, walked from level flight."""
    flight, best, best_rate = np.array([speed, 0.0, 0.0]), 0.0, -math.inf
    for i in range(1, round(theta_max_deg * 10) + 1):
        theta = math.radians(i / 10)
        flight = trim.steady_flight(k, p, -theta, flight)
        if flight is None or abs(flight[2]) > delta_max:
            break
        rate = trim.descent_rate(-theta, flight)
        if rate <= best_rate:
            break
        best, best_rate = theta, rate
    return best


@pytest.mark.parametrize("thrust, planes_deg", [(0.7, 13.6), (1.0, 13.6), (1.3, 13.6),
                                                 (1.0, 8.0), (0.85, 10.0)])
def test_search_finds_the_peak_a_plain_scan_finds(remus, thrust, planes_deg):
    """The coarse-then-fine search gives the pitch of a plain 0.1 deg scan, for peaks set
    by the thrust (14-28 deg) and by the plane limit."""
    k, v, _ = remus
    params = {**v.params, "T_p": v.params["T_p"] * thrust}
    p, speed = kn.parameter_vector(k, params), linearise.cruise_speed(params)
    limit = math.radians(planes_deg)
    dive = trim.steepest_dive(k, p, speed, limit, math.radians(30.0))
    assert dive == pytest.approx(_brute_force_dive(k, p, speed, limit, 30.0), abs=1e-9)


def test_scan_takes_every_step_to_its_stop(remus):
    """_scan's path holds each grid pitch from its start, the last one the stop itself."""
    k, v, p = remus
    level = trim.steady_flight(k, p, 0.0, np.array([1.5, 0.0, 0.0]))
    path = trim._scan(k, p, [(0.0, level)], math.radians(1.0), v.max_deflection_rad,
                      math.radians(2.5))
    np.testing.assert_allclose([math.degrees(t) for t, _ in path], [0.0, 1.0, 2.0, 2.5],
                               atol=1e-12)


def test_no_steady_dive_past_where_the_thrust_gives_out(remus):
    """At 40 deg and steeper the 7 N of net buoyancy beats the 3.86 N of thrust along the
    axis: no steady flight ahead (Newton's iterate would reach u <= 0)."""
    k, _, p = remus
    for pitch_deg in (-40.0, -60.0):
        assert trim.steady_flight(k, p, math.radians(pitch_deg), np.array([1.5, 0.0, 0.0])) is None


def test_neutrally_buoyant_mbari_descends_faster_the_steeper_it_dives():
    k, v, p = _vehicle("mbari")
    assert trim.steepest_dive(k, p, linearise.cruise_speed(v.params), v.max_deflection_rad,
                              math.radians(30.0)) is None


@pytest.mark.parametrize("sets, expected", [
    ([], None), (["loop.dive_max_deg=15"], 15.0), (["loop.theta_max_deg=12"], 12.0)])
def test_scenario_takes_the_dive_limit_given_else_the_vehicles(remus, sets, expected):
    """build packs loop.dive_max_deg as given, else the vehicle's steepest dive within
    theta_max (theta_max itself when the vehicle dives steeper than that)."""
    k, v, p = remus
    sc = scenario.load(ROOT / "scenarios" / "remus-staircase.toml", sets)
    _, inputs, facts = scenario.build(sc, k)
    if expected is None:
        expected = math.degrees(trim.steepest_dive(k, p, linearise.cruise_speed(v.params),
                                                   v.max_deflection_rad, math.radians(30.0)))
    assert facts["dive_max_deg"] == pytest.approx(expected, rel=1e-12)
    index = k.contract.layout("loop").index("dive_max")
    assert inputs.loop[index] == pytest.approx(math.radians(expected), rel=1e-12)


def test_mbari_dive_limit_is_its_pitch_limit_and_summary_records_it(tmp_path):
    """No dive limit short of theta_max: the MBARI staircase packs theta_max itself; a
    run's summary.json records the limit it ran with (REMUS: the derived 21.2 deg)."""
    import json

    from agdi.cli import main

    sc = scenario.load(ROOT / "scenarios" / "staircase.toml", ["loop.theta_max_deg=27"])
    assert scenario.build(sc)[2]["dive_max_deg"] == 27.0
    out = tmp_path / "r"
    assert main(["run", str(ROOT / "scenarios" / "remus-staircase.toml"), "--no-figures",
                 "--set", "time.duration=2", "--out", str(out)]) == 0
    loop = json.loads((out / "summary.json").read_text())["settings"]["loop"]
    assert loop["dive_max_deg"] == pytest.approx(21.2, abs=1e-9)
    assert loop["theta_max_deg"] == 30.0
