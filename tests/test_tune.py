"""tools/tune.py's tuning set: the shipped nominal scenarios, a staircase and a helix per
vehicle, and nothing of the held-out comparison sets; its cost and the gimbal term of a
staircase (its search is run by hand, not here)."""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import tune  # noqa: E402

from agdi import driver, metrics, scenario, trajectory  # noqa: E402


def test_every_vehicle_tunes_on_a_nominal_staircase_and_helix():
    for vehicle, cases in tune.SCENARIOS.items():
        kinds = set()
        for name, extra in cases:
            assert not name.startswith("comparison"), name
            sc = scenario.load(ROOT / "scenarios" / name, extra)
            assert sc.vehicle["name"] == vehicle
            env = sc.data["environment"]
            assert env.get("wave_amplitude", 0) == 0 and not any(
                env.get(f"current_{a}", 0) for a in "NED"), name
            assert sc.data["perturbation"]["table1_variation"] == 0, name
            kinds.add(sc.data["reference"]["kind"])
        assert kinds == {"staircase", "helix"}, vehicle


def test_rules_set_their_gain_from_the_searched_one():
    tuned = tune.with_rules("agdi", {"pos_c3": 0.21, "pos_lambda": 0.1, "att_c1": 2.0})
    assert tuned == {"pos_c3": 0.21, "pos_lambda": 0.21, "att_c1": 2.0}
    assert tune.with_rules("pid", {"pid_kp_z": 0.1}) == {"pid_kp_z": 0.1}


def test_every_vehicles_shipped_gains_follow_the_rules():
    """The shipped gains are the procedure's: a gain of RULES equals its rule's value (a
    file that changes pos_c3 and not pos_lambda would fail here)."""
    for vehicle, cases in tune.SCENARIOS.items():
        name, extra = cases[0]
        for law, rules in tune.RULES.items():
            gains = scenario.load(ROOT / "scenarios" / name,
                                  [*extra, f"controller.law={law}"]).data["controller"]
            for gain, rule in rules.items():
                assert gains[gain] == gains[rule], (vehicle, law, gain)


def test_the_staircases_gimbal_term_is_taken_while_the_level_is_held():
    """A slew of 10 deg in the first half of each 100 s level (the step's answer) costs
    nothing; a 0.1 Hz oscillation in the second half (chatter while holding), 0.3 deg of
    delta_theta and 0.5 deg of delta_psi, costs the two channels' RMS rates in quadrature,
    hypot(0.3, 0.5) deg x 2 pi 0.1 Hz / sqrt(2) = 0.259 deg/s."""
    t = np.arange(0.0, 200.0, 0.01)
    phase = t % 100.0
    slew = np.radians(10.0 * (t // 100.0) + np.where(phase < 50.0, 0.2 * phase, 10.0))
    chatter = np.where(phase >= 50.0, np.radians(0.5) * np.sin(2 * np.pi * 0.1 * phase), 0.0)
    arrays = {"t": t, "delta": np.column_stack([slew + 0.6 * chatter, chatter]),
              "delta_names": np.array(["delta_theta", "delta_psi"])}
    expected = np.hypot(0.3, 0.5) * 2 * np.pi * 0.1 / np.sqrt(2)
    assert tune.hold_rate(arrays, 100.0) == pytest.approx(expected, rel=2e-3)
    arrays["delta"] = np.column_stack([slew, 0 * chatter])
    assert tune.hold_rate(arrays, 100.0) == pytest.approx(0.0, abs=1e-9)


def test_the_cost_is_the_documented_sum_of_its_parts():
    """J of REMUS's shipped agdi gains against the module docstring's formula, typed here
    from the parts evaluate() reports; the staircase's rate part is the hold's
    (hold_rate of the same run), not the whole run's."""
    gains = {g: scenario.load(ROOT / "scenarios" / "remus-staircase.toml").data["controller"][g]
             for g in tune.TUNED["agdi"]}
    cost, parts = tune.evaluate("agdi", "remus", gains)
    stair, helix = "remus-staircase.toml", "remus-helix.toml"
    expected = ((parts[f"{stair} settling y"] + parts[f"{stair} settling z"]) / 100.0
                + max(parts[f"{helix} rms"], 0.05) / 0.1
                + 20.0 * sum(max(0.0, parts[f"{n} saturated"] - 0.05) for n in (stair, helix))
                + (parts[f"{stair} rate"] + parts[f"{helix} rate"]) / 5.0)
    assert cost == pytest.approx(expected, rel=1e-12)
    sc = scenario.load(ROOT / "scenarios" / stair, ["controller.law=agdi"])
    k, inputs, _ = scenario.build(sc)
    arrays = trajectory.arrays(driver.run(k, inputs), k.contract.layout("z"),
                               k.contract.layout("ref"))
    assert parts[f"{stair} rate"] == pytest.approx(tune.hold_rate(arrays, 150.0), rel=1e-12)
    whole = np.hypot(*np.degrees(np.sqrt(np.mean(metrics.deflection_rates(arrays) ** 2, axis=0))))
    assert parts[f"{stair} rate"] < 0.5 * whole


def test_the_search_keeps_a_step_only_past_its_threshold_and_within_the_bound(monkeypatch):
    """On a made-up cost: a factor that lowers J by 1.5% is kept, one that lowers it by 0.8%
    is not (THRESHOLD 1%); the best of the four factors is the one kept; no gain leaves a
    factor 2 of its start; the other gains stay where they started."""
    def cost(law: str, vehicle: str, gains: dict[str, float], extra: object = ()
             ) -> tuple[float, dict]:
        j = 1.0
        j -= 0.015 * (gains["att_c1"] == 4.0) + 0.008 * (gains["att_c2"] == 2.0)
        j -= 0.03 * (gains["pos_c3"] == 0.3) + 0.05 * (gains["pos_c3"] == 0.6)  # 0.6: bound
        return j, {}
    monkeypatch.setattr(tune, "evaluate", cost)
    start = {"att_c1": 2.0, "att_c2": 1.0, "pos_c3": 0.15, "pos_filter_omega": 0.5,
             "obs_L_m": 0.1}
    assert tune.THRESHOLD == 0.01
    tuned = tune.tune("gdi", "mbari", start, sweeps=2)
    assert tuned == {**start, "att_c1": 4.0, "pos_c3": 0.3}


def test_a_warm_search_starts_from_the_gains_in_use_within_the_designed_bounds(monkeypatch):
    """--warm (a re-tuning after a change to the law): the search starts from the gains
    given, and the factor-2 bound stays about the designed gains: from pos_c3 = 0.21
    (designed 0.15) the factor 2 (0.42) is past the bound of 0.3 and is not tried, 1.4
    (0.294) is."""
    tried: list[float] = []

    def cost(law: str, vehicle: str, gains: dict[str, float], extra: object = ()
             ) -> tuple[float, dict]:
        tried.append(gains["pos_c3"])
        return 1.0 - 0.1 * (gains["pos_c3"] > 0.25), {}
    monkeypatch.setattr(tune, "evaluate", cost)
    designed = {"att_c1": 2.0, "att_c2": 1.0, "pos_c3": 0.15, "pos_filter_omega": 0.5,
                "obs_L_m": 0.1}
    tuned = tune.tune("gdi", "mbari", {**designed, "pos_c3": 0.21}, sweeps=1,
                      designed=designed)
    assert tuned["pos_c3"] == pytest.approx(0.294)
    assert max(tried) == pytest.approx(0.294)
    assert min(tried) == pytest.approx(0.105)


@pytest.mark.parametrize("bad", ["controller.pos_shape=7", "nonsense"])
def test_a_bad_override_is_one_line_and_exit_2(bad: str, capsys):
    assert tune.main(["agdi", "remus", "--sweeps", "0", "--set", bad]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("tune: ")


def test_the_overrides_reach_every_evaluation_of_the_search(monkeypatch):
    """tune() hands `extra` to the start's, every trial's and the final evaluation."""
    seen: list[tuple[str, ...]] = []

    def cost(law: str, vehicle: str, gains: dict[str, float], extra: object = ()
             ) -> tuple[float, dict]:
        seen.append(tuple(extra))
        return 1.0, {}
    monkeypatch.setattr(tune, "evaluate", cost)
    start = {"att_c1": 2.0, "att_c2": 1.0, "pos_c3": 0.15, "pos_filter_omega": 0.5,
             "obs_L_m": 0.1}
    tune.tune("gdi", "mbari", start, sweeps=1, extra=["controller.pos_shape=1"])
    assert len(seen) == 2 + 4 * len(start)
    assert set(seen) == {("controller.pos_shape=1",)}


def test_evaluate_runs_the_scenarios_with_the_overrides():
    """The shaping switched on through `extra` changes REMUS's J (1.1537 against 1.1676
    measured at the shipped gains)."""
    gains = {g: float(v) for g, v in scenario.load(
        ROOT / "scenarios" / "remus-staircase.toml", []).data["controller"].items()
        if g in tune.TUNED["agdi"]}
    plain, _ = tune.evaluate("agdi", "remus", gains)
    shaped, _ = tune.evaluate("agdi", "remus", gains, ["controller.pos_shape=1"])
    assert plain == pytest.approx(1.1676, abs=5e-4)
    assert shaped == pytest.approx(1.1537, abs=5e-4)


@pytest.mark.parametrize(("warm", "c3"), [(False, 0.15), (True, 0.21)])
def test_warm_starts_from_the_gains_in_use_and_cold_from_the_designs(warm, c3, tmp_path):
    """With no sweep the written gains are the start (RULES applied): REMUS's designed
    pos_c3 0.15 (tools/tune_start.toml), its shipped 0.21 with --warm."""
    out = tmp_path / "gains.toml"
    assert tune.main(["agdi", "remus", "--sweeps", "0", "--out", str(out),
                      *(["--warm"] if warm else [])]) == 0
    written = tomllib.loads(out.read_text())["controller"]["agdi"]
    assert written["pos_c3"] == pytest.approx(c3)
    assert written["pos_lambda"] == pytest.approx(c3)
