"""The control laws in closed loop: law selection, the printed law's failure and what the
corrected law changes (docs/controller.md), and `agdi compare`."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from agdi import batch, compare, driver, runner, scenario
from agdi.cli import main
from agdi.errors import UserError

ROOT = Path(__file__).resolve().parent.parent
HELIX = ROOT / "scenarios" / "helix.toml"
STAIRCASE = ROOT / "scenarios" / "staircase.toml"


def run(path: Path, overrides: list[str]) -> tuple[driver.Run, dict[str, int], scenario.Scenario]:
    sc = scenario.load(path, overrides)
    kernels, inputs, _ = scenario.build(sc)
    names = {n: i for i, n in enumerate(kernels.contract.layout("z").names)}
    return driver.run(kernels, inputs), names, sc


@pytest.fixture(scope="module")
def helix_runs() -> dict[str, tuple[driver.Run, dict[str, int], scenario.Scenario]]:
    return {law: run(HELIX, [f"controller.law={law}"]) for law in ("agdi", "agdi_printed")}


def test_default_law_is_the_corrected_agdi_and_gdi_has_no_sliding_term():
    assert scenario.load(STAIRCASE).data["controller"]["law"] == "agdi"
    gdi = scenario.load(STAIRCASE, ["controller.law=gdi"]).data["controller"]
    agdi = scenario.load(STAIRCASE).data["controller"]
    assert gdi["att_sliding"] == gdi["pos_sliding"] == 0.0
    assert agdi["att_sliding"] == agdi["pos_sliding"] == agdi["att_adapt"] == 1.0


def test_printed_surfaces_never_change_sign_corrected_ones_do(helix_runs):
    """(64), (70) on xi = e^T D e >= 0: s_i, s_o > 0 in more than 99% of the helix's samples
    after the transient; the corrected per-axis surfaces take both signs, each sign in at
    least a fifth of the samples."""
    r, i, sc = helix_runs["agdi_printed"]
    after = r.t >= sc.data["time"]["transient"]
    for name in ("s_i", "s_o"):
        assert np.mean(r.z[after, i[name]] > 0) > 0.99
    r, i, sc = helix_runs["agdi"]
    after = r.t >= sc.data["time"]["transient"]
    for name in ("s_theta", "s_psi", "s_y", "s_z"):
        positive = np.mean(r.z[after, i[name]] > 0)
        assert 0.2 < positive < 0.8, name


def test_printed_adaptation_winds_up_corrected_one_is_bounded(helix_runs):
    """The printed (63) on (64) grows C_hat without bound (eps = 1); the corrected gains
    stay in [0, C_max] on the perturbed helix."""
    r, i, _ = run(HELIX, ["controller.law=agdi_printed", "controller.eps_si=1",
                          "controller.eps_so=1", "time.duration=600"])
    assert r.z[-1, i["C_hat_i"]] > 1e3 and r.z[-1, i["C_hat_o"]] > 1e3
    r, i, sc = helix_runs["agdi"]
    gains = sc.data["controller"]
    for name, bound in (("C_hat_theta", "att_C_max"), ("C_hat_psi", "att_C_max"),
                        ("C_hat_y", "pos_C_max"), ("C_hat_z", "pos_C_max")):
        assert np.all(r.z[:, i[name]] >= 0) and np.all(r.z[:, i[name]] <= gains[bound])


@pytest.mark.parametrize("measured", [0, 1])
def test_observer_estimates_the_current(measured):
    """A 0.3 m/s cross and 0.2 m/s along-track current on the nominal staircase: the
    estimate is within 5% of both at the end (900 s), from the observer (obs_water = 0) or
    as the low-pass of the water track (1)."""
    r, i, _ = run(STAIRCASE, ["environment.current_E=0.3", "environment.current_N=0.2",
                              f"controller.obs_water={measured}"])
    assert r.stopped is None
    assert abs(r.z[-1, i["c_E"]] - 0.3) < 0.015 and abs(r.z[-1, i["c_N"]] - 0.2) < 0.01


@pytest.mark.parametrize("start", [0, 1])
def test_water_track_estimate_follows_the_measurement_at_its_rate(start):
    """obs_water = 1: the current estimate is c' = L_m (w - c) of the measured water; in a
    steady 0.3 m/s cross current with no wave it is 0.3 (1 - exp(-L_m t)) at the samples,
    to the Euler step's order (L_m T = 0.01); with the running mean's start (obs_start =
    1) it is the measurement from the first sample on."""
    r, i, _ = run(STAIRCASE, ["environment.current_E=0.3", "time.duration=30",
                              "controller.obs_L_m=0.1", f"controller.obs_start={start}"])
    t = np.arange(r.z.shape[0]) * 0.1
    want = np.where(t > 0, 0.3, 0.0) if start else 0.3 * (1 - np.exp(-0.1 * t))
    assert np.max(np.abs(r.z[:, i["c_E"]] - want)) < (1e-12 if start else 0.002)
    assert np.max(np.abs(r.z[:, i["c_N"]])) < 1e-9


def test_water_track_start_settles_a_first_step_in_a_cross_current():
    """The REMUS staircase of 1.6 m / 2.5 m steps in a 0.2 m/s cross current (set S's row
    that missed): from c = 0 the estimate is 0.127 m/s at 10 s and the first east step
    settles in 39 s (the PID's 33); with the running mean's start in 22 s, and the later
    steps as before (within 2 s)."""
    path = ROOT / "scenarios" / "remus-staircase.toml"
    settle = {}
    for start in (0, 1):
        sc = scenario.load(path, ["reference.step_y=1.6", "reference.step_z=2.5",
                                  "environment.current_E=0.2", f"controller.obs_start={start}"])
        settle[start] = [s["y"] for s in runner.closed_loop_run(sc)[2]["settling_time_s"]]
    assert settle[0][0] > 35 and settle[1][0] < 25
    assert all(abs(a - b) < 2 for a, b in zip(settle[0][1:], settle[1][1:], strict=True))


def test_heading_widening_meets_the_pid_on_the_later_east_steps_in_a_helping_current():
    """Set U's MBARI staircase in a 1.65 m wave and a 0.16 m/s cross current: the later
    east steps settle in 35.7 s about the crab heading alone (the PID's 32.6 and 32.5 s),
    under 34 s with the limit widened towards the path by up to 8 deg far from the level
    (loop.psi_widen_deg); in a 0.5 m/s cross current the widening's cap keeps the steps
    saturated under 5% (the whole |psi_t| = 19.5 deg saturated 6.7%). The widening alone:
    the dive's heading limit off (loop.psi_dive = 0), as it was judged."""
    path = ROOT / "scenarios" / "staircase.toml"
    later = {}
    for w in (0, 8):
        sc = scenario.load(path, ["environment.wave_amplitude=1.65", "loop.psi_dive=0",
                                  "environment.current_E=0.16", f"loop.psi_widen_deg={w}"])
        later[w] = [s["y"] for s in runner.closed_loop_run(sc)[2]["settling_time_s"]][1:]
    assert min(later[0]) > 35 and max(later[8]) < 34
    strong = runner.closed_loop_run(scenario.load(path, ["environment.current_E=0.5",
                                                         "loop.psi_widen_deg=8",
                                                         "loop.psi_dive=0"]))[2]
    assert strong["saturated_fraction"] < 0.05


def test_the_widening_waits_for_the_turn_rate_the_plant_has_shown():
    """loop.psi_widen_rate_deg_s = 5.5 (the default): the nominal vehicle shows it in its
    first turn back (r_shown past 5.5 deg/s within the first 40 s) and keeps the widening's
    later east steps under 34 s; the weakest plant of the MBARI law campaign's 30% Table I staircase
    in a 0.25 m/s current (seed 30032, at most 4.6 deg/s with its yaw command at the limit)
    never opens the gate and flies the unwidened run to the bit (the dive's heading limit
    off, loop.psi_dive = 0: its fade moves with the gate too)."""
    gate = ["loop.psi_widen_deg=8", "loop.psi_widen_rate_deg_s=5.5", "loop.psi_dive=0"]
    family = ["environment.wave_amplitude=1.65", "environment.current_E=0.16"]
    r, i, sc = run(STAIRCASE, family + gate)
    shown = r.z[:, i["r_shown"]]
    assert shown[0] == 0 and np.radians(5.5) <= shown[np.searchsorted(r.t, 40.0)]
    later = [s["y"] for s in runner.closed_loop_run(sc)[2]["settling_time_s"]][1:]
    assert max(later) < 34
    weak = ["perturbation.table1_variation=0.3", "environment.current_E=0.25", "seed=30032"]
    gated, i, _ = run(STAIRCASE, weak + gate)
    assert gated.z[:, i["r_shown"]].max() < 0.9 * np.radians(5.5)
    ungated = run(STAIRCASE, [*weak, "loop.psi_widen_deg=0", "loop.psi_dive=0"])[0]
    np.testing.assert_array_equal(gated.z[:, :12], ungated.z[:, :12])


def test_the_default_widens_the_heading_limit_once_the_turn_rate_is_shown():
    """The shipped law widens the heading limit by up to 8 deg once the vehicle has shown
    5.5 deg/s (the default since set X judged it)."""
    loop = scenario.load(STAIRCASE).data["loop"]
    assert (loop["psi_widen_deg"], loop["psi_widen_rate_deg_s"]) == (8.0, 5.5)


def test_the_sea_state_keeps_the_start_off_the_orbital_velocity():
    """The perturbed helix starts at the surface in a 1 m wave (orbital speed 0.79 m/s)
    with a 0.18 m/s current (c_E 0.15): from the first sample alone the estimate's c_E is
    0.78 m/s at 1 s; weighed by the sea state (obs_sea = 1, the default) 0.13. In still
    water the sea state changes nothing (S's REMUS row, the first 60 s, to the bit)."""
    c_E = {}
    for sea in (0, 1, None):
        flag = [] if sea is None else [f"controller.obs_sea={sea}"]
        r, i, _ = run(HELIX, ["time.duration=5", "time.transient=0", *flag])
        c_E[sea] = r.z[np.searchsorted(r.t, 1.0), i["c_E"]]
    assert c_E[0] > 0.6 and abs(c_E[1] - 0.15) < 0.05 and c_E[None] == c_E[1]
    still = [run(ROOT / "scenarios" / "remus-staircase.toml", [
        "reference.step_y=1.6", "reference.step_z=2.5", "environment.current_E=0.2",
        "time.duration=60", f"controller.obs_sea={sea}"])[0].z for sea in (0, 1)]
    np.testing.assert_array_equal(still[0], still[1])


@pytest.mark.parametrize("freeze", [0, 1])
def test_adaptation_is_frozen_through_a_clipped_step(freeze):
    """The staircase's first 20 s: the depth and east demands are clipped to the speed's
    bound; with the conditional adaptation the outer gains stay at 0 there, without it they
    rise (0.065 m/s both at the shipped gains; 0.24 and 0.29 m/s before the change, at the
    gains of then)."""
    r, i, _ = run(STAIRCASE, ["time.duration=20", f"controller.pos_freeze={freeze}",
                              f"controller.att_freeze={freeze}"])
    grown = max(np.max(r.z[:, i["C_hat_y"]]), np.max(r.z[:, i["C_hat_z"]]))
    assert (grown == 0.0) if freeze else (grown > 0.03)


def test_unknown_law_is_a_one_line_error(capsys):
    code = main(["run", str(STAIRCASE), "--no-figures", "--set", "controller.law=lqr"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "controller.law is 'lqr'" in err and "agdi_printed" in err


def test_per_law_gain_table_applies_to_its_law_only(tmp_path):
    """[controller.pid] gains apply to the pid law, not to agdi; an unknown gain there is an
    error naming it."""
    text = STAIRCASE.read_text() + "\n[controller.pid]\npid_kp_z = 0.5\n"
    path = tmp_path / "s.toml"
    path.write_text(text)
    assert scenario.load(path, ["controller.law=pid"]).data["controller"]["pid_kp_z"] == 0.5
    assert scenario.load(path).data["controller"]["pid_kp_z"] != 0.5
    path.write_text(text + "pid_nope = 1.0\n")
    with pytest.raises(UserError, match=r"controller\.pid\.pid_nope"):
        scenario.load(path)


def test_compare_writes_the_table_json_and_figure(tmp_path, capsys):
    """Two laws on a short staircase: compare.md has a line per law with every column,
    compare.json the same numbers, and the figure is written; a second run gives the same
    bytes; a bad --laws is a one-line error."""
    out = tmp_path / "c"
    args = ["compare", str(STAIRCASE), "--laws", "agdi,pid", "--out", str(out),
            "--set", "time.duration=120", "--set", "reference.step_period=60",
            "--set", "reference.steps=2"]
    assert main(args) == 0
    table = (out / "compare.md").read_text().splitlines()
    assert len(table) == 4 and table[2].startswith("| staircase") and "| agdi |" in table[2]
    assert table[0].count("|") == table[2].count("|") == 14
    doc = json.loads((out / "compare.json").read_text())
    assert [r["law"] for r in doc["rows"]] == ["agdi", "pid"]
    assert doc["rows"][0]["case"] == ("staircase (time.duration=120, reference.step_period=60, "
                                      "reference.steps=2)")
    assert doc["rows"][0]["metrics"]["runs"] == 1
    m = doc["rows"][1]["metrics"]
    assert len(m["settling_y_s"]) == 2 and m["stopped"] == 0 and 0 <= m["saturated"] <= 1
    cells = [c.strip() for c in table[3].split("|")]
    assert cells[8] == f"{100 * m['overshoot_y']:.1f}/{100 * m['overshoot_z']:.1f}"
    assert cells[9] == f"{100 * m['saturated']:.1f}"
    assert (out / "figures").is_dir() and any((out / "figures").glob("*.png"))
    first = (out / "compare.json").read_bytes()
    assert main(args) == 0 and (out / "compare.json").read_bytes() == first
    capsys.readouterr()
    assert main(["compare", str(STAIRCASE), "--laws", "agdi,fuzzy", "--out", str(out)]) == 2
    assert "--laws 'agdi,fuzzy'" in capsys.readouterr().err


def test_compare_runs_are_the_seeded_variants_of_agdi_run_runs(tmp_path):
    """compare --runs 2 --seed 7: the runs are seeds 7 and 8, each the variant batch.variant
    draws (the path of `agdi run --runs` and of campaign blocks), to the last digit."""
    out = tmp_path / "c"
    short = ["--set", "time.duration=120", "--set", "reference.step_period=60",
             "--set", "reference.steps=2", "--set", "perturbation.table1_variation=0.1"]
    assert main(["compare", str(STAIRCASE), "--laws", "pid", "--runs", "2", "--seed", "7",
                 "--out", str(out), "--no-figures", *short]) == 0
    per_run = json.loads((out / "compare.json").read_text())["rows"][0]["per_run"]
    assert [r["seed"] for r in per_run] == [7, 8]
    base = scenario.load(STAIRCASE, [*short[1::2], "controller.law=pid"])
    for r in per_run:
        alone = batch.variant(base, r["seed"]).summary
        assert r["rms_m"] == alone["rms_error_m"]["3d"] and r["stopped"] is None
    assert per_run[0]["rms_m"] != per_run[1]["rms_m"]  # the seeds draw other plants


def test_variant_set_rows_become_cases(tmp_path):
    """scenarios/comparison.toml: 26 rows, paths relative to the file, each row's own sets
    before the command line's, its runs unless --runs is given; a bad file is one line."""
    path = ROOT / "scenarios" / "comparison.toml"
    cases = compare.variant_cases(path, ["loop.servo_time_constant_s=0.1"], None)
    assert len(cases) == 26
    assert cases[0].name == "helix (as shipped: current, wave, +-10%)"
    assert cases[0].path == path.parent / "helix.toml" and cases[0].runs == 1
    assert cases[1].overrides == ("perturbation.table1_variation=0.3",
                                  "loop.servo_time_constant_s=0.1")
    assert cases[1].runs == 20
    assert {c.runs for c in compare.variant_cases(path, [], 3)} == {3}
    bad = tmp_path / "v.toml"
    for text, message in [
        ('x = 1\n', "must hold [[row]] tables only"),
        ('[[row]]\nscenario = "a.toml"\n', "row[0].name is missing; it is required"),
        ('[[row]]\nname = "a"\nscenario = "a.toml"\nset = [1]\n',
         "row[0].set is [1]; allowed: a list of KEY=VALUE strings"),
        ('[[row]]\nname = "a"\nscenario = "a.toml"\nruns = 0\n',
         "row[0].runs is 0; allowed: an integer >= 1"),
        ('[[row]]\nname = "a"\nscenario = "a.toml"\nruns = "x"\n', "allowed: an integer"),
    ]:
        bad.write_text(text)
        with pytest.raises(UserError, match=re.escape(message)):
            compare.variant_cases(bad, [], None)


def test_compare_of_scenarios_and_variants_into_the_default_folder(tmp_path, monkeypatch,
                                                                  capsys):
    """A scenario and a variant file together: both cases, a progress line per case and
    law (RMS, saturated, stopped), the default folder results/compare, no figures with
    --no-figures; no case at all or --runs 0 is one line."""
    (tmp_path / "s.toml").write_text(STAIRCASE.read_text())
    row = '[[row]]\nname = "short, east 2 m"\nscenario = "s.toml"\nset = ["reference.{}=2.0"]\n'
    monkeypatch.chdir(tmp_path)
    short = ["--set", "time.duration=60", "--set", "reference.step_period=60",
             "--set", "reference.steps=1"]
    (tmp_path / "v.toml").write_text(row.format("step_east"))
    assert main(["compare", "s.toml", "--variants", "v.toml", "--laws", "pid", *short]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "unknown key 'reference.step_east'" in err  # before any run
    (tmp_path / "v.toml").write_text(row.format("step_y"))
    assert main(["compare", "s.toml", "--variants", "v.toml", "--laws", "pid",
                 "--no-figures", *short]) == 0
    lines = capsys.readouterr().out.splitlines()
    doc = json.loads((tmp_path / "results" / "compare" / "compare.json").read_text())
    assert [r["case"] for r in doc["rows"]][1] == "short, east 2 m" and len(doc["rows"]) == 2
    m = doc["rows"][1]["metrics"]
    assert f"  short, east 2 m / pid: RMS {m['rms_m']:.3f} m, saturated " \
           f"{100 * m['saturated']:.1f}%, stopped 0/1" in lines
    assert lines[-1] == "wrote results/compare/compare.md, results/compare/compare.json"
    assert not (tmp_path / "results" / "compare" / "figures").exists()
    assert main(["compare"]) == 2
    assert "compare needs a SCENARIO file or --variants FILE" in capsys.readouterr().err
    assert main(["compare", "s.toml", "--runs", "0"]) == 2
    assert "--runs 0; allowed: an integer >= 1" in capsys.readouterr().err
    rudder = str(ROOT / "scenarios" / "remus-rudder-step.toml")
    assert main(["compare", rudder, "--laws", "pid"]) == 2
    assert ("remus-rudder-step: reference.kind is 'open_loop'; allowed: a closed-loop kind "
            "(an open-loop manoeuvre runs no law)") in capsys.readouterr().err


def test_compare_runs_start_at_the_scenario_seed(tmp_path):
    """Without --seed, --runs 2 are the scenario's seed and the next."""
    out = tmp_path / "c"
    assert main(["compare", str(STAIRCASE), "--laws", "pid", "--runs", "2", "--out", str(out),
                 "--no-figures", "--set", "time.duration=30", "--set", "seed=41"]) == 0
    per_run = json.loads((out / "compare.json").read_text())["rows"][0]["per_run"]
    assert [r["seed"] for r in per_run] == [41, 42]


def test_markdown_row_of_known_metrics():
    """compare.md's line of a row: every column from its metric, in the header's order;
    '-' for a metric that is None, 'never' for a step that did not settle."""
    m = {"rms_m": 0.2094, "p95_m": 0.3456, "max_m": 0.394, "settling_y_s": [36.2, None],
         "settling_z_s": None, "overshoot_y": 0.015, "overshoot_z": 0.25, "saturated": 0.0021,
         "rms_deflection_deg": 1.994, "rms_rate_deg_s": 1.126, "rate_limited": 0.0005,
         "stopped": 1, "runs": 20}
    lines = compare.markdown([{"case": "helix", "law": "agdi", "metrics": m}]).splitlines()
    assert lines[1] == "|" + "---|" * 13
    assert lines[2] == ("| helix | agdi | 0.209 | 0.346 | 0.39 | 36/never | - | 1.5/25.0 | 0.2 "
                        "| 1.99 | 1.13 | 0.1 | 1/20 |")
    m2 = {**m, "rms_m": None, "overshoot_y": None}
    row = compare.markdown([{"case": "c", "law": "pid", "metrics": m2}]).splitlines()[2]
    assert row.startswith("| c | pid | - | 0.346 |") and "| - | - | 0.2 |" in row


@pytest.mark.parametrize(("sets", "tilt", "inner", "outer"), [
    ([], ("theta", 0.05), True, True),
    (["loop.dtheta_max_deg=0.001", "loop.dpsi_max_deg=0.001"], ("theta", 0.05), True, False),
    (["loop.theta_max_deg=2"], ("theta", 0.05), True, False),
    (["reference.step_y=100"], ("theta", 0.05), True, False),
    ([], ("theta", 0.5), False, False),
    ([], ("psi", 0.5), False, False),
    (["controller.att_freeze=0"], ("psi", 0.5), True, False),
    (["controller.att_freeze=0", "controller.pos_freeze=0"], ("psi", 0.5), True, True),
])
def test_one_sample_grows_each_loops_gain_only_while_its_commands_are_free(sets, tilt, inner,
                                                                           outer):
    """The composed corrected sample (SymPy layers), 1 m off a 1 m / 1 m staircase with an
    attitude angle `tilt` off its command: both surfaces outside their layers, so each
    loop's gain grows unless frozen. Clipped increments, a clipped pitch angle or a clipped
    demand freeze the outer gains only; a saturated gimbal (0.5 rad off; in heading no
    outer limit is reached) freezes both, or the outer ones only with att_freeze = 0. Both
    loops last frozen long ago (`since` 100 s, past the hold)."""
    z, zl = composed_sample(sets, tilt, since=(100.0, 100.0))
    grown_inner = z[zl.index("C_hat_theta")] + z[zl.index("C_hat_psi")] > 0
    assert grown_inner == inner
    assert (z[zl.index("C_hat_y")] > 0) == (z[zl.index("C_hat_z")] > 0) == outer


def composed_sample(sets: list[str], tilt: tuple[str, float], since: tuple[float, float]
                    ) -> tuple[np.ndarray, object]:
    """One composed corrected sample (SymPy layers) 1 m off a 1 m / 1 m staircase, the
    attitude `tilt` off its command, the loops last frozen `since` [s] ago; z after it."""
    from derive import closed_loop
    from derive.layers import NumpyBackend

    sc = scenario.load(STAIRCASE, ["reference.step_y=1", "reference.step_z=1", *sets])
    k, inp, _ = scenario.build(sc)
    zl = k.contract.layout("z")
    z0 = inp.z0.copy()
    z0[zl.index(tilt[0])] += tilt[1]
    z0[zl.index("since_i")], z0[zl.index("since_o")] = since
    return closed_loop.sample(NumpyBackend(), k.structure, "agdi", z0, inp.reference[0],
                              inp.gains, inp.loop, inp.p_ctrl, 0.0, inp.env), zl


@pytest.mark.parametrize(("since", "inner", "outer"), [
    ((0.0, 0.0), False, False),       # a run starts as from a limit: both held
    ((0.85, 100.0), False, True),     # inner: 0.85 + T < 1 / sqrt(att_c2) = 1 s
    ((0.9, 6.7), True, False),        # inner: 0.9 + T reaches 1 s; outer: 6.8 < 1 / 0.147
    ((0.9, 6.71), True, True),        # outer: 6.71 + 0.1 >= 6.803 s
])
def test_a_loop_frozen_less_than_its_time_constant_ago_grows_nothing(since, inner, outer):
    """The freeze's hold (att_freeze_hold = pos_freeze_hold = 1): a loop's gains grow only
    once one of its time constants has passed since it was last frozen, 1/sqrt(att_c2)
    inner and 1/pos_c3 outer at the MBARI gains (1 s and 6.80 s), and the time since then
    counts up by T; both surfaces outside their layers, no command limited."""
    z, zl = composed_sample([], ("theta", 0.05), since=since)
    assert (z[zl.index("C_hat_theta")] + z[zl.index("C_hat_psi")] > 0) == inner
    assert (z[zl.index("C_hat_y")] > 0) == (z[zl.index("C_hat_z")] > 0) == outer
    np.testing.assert_allclose([z[zl.index("since_i")], z[zl.index("since_o")]],
                               [s + 0.1 for s in since], rtol=1e-12)


@pytest.mark.parametrize("start", [0, 1])
def test_the_hold_keeps_the_hardest_campaign_plant_off_its_limits(start):
    """laws-mbari's seed 30038 (a hull 27% longer and wider at 94% of the mass, a 0.5 m/s
    current). From c = 0 (obs_start = 0, the law the hold was judged on): with the hold
    the staircase saturates 17.6% of its steps and settles the later east steps in 68 s;
    without it (both holds 0) 20.5% and 69 / 95 s (with the start over the ground, before
    the start through the water: 17.5% against 33.2%, 68 against 161 / 142 s;
    docs/comparison.md, "The laws over thousands of seeded runs"). With the water track's
    running-mean start the current is known from the first sample and the hold buys less:
    15.2% against 15.9%, the last east step 67 against 90 s. Both without the heading
    limit's widenings (psi_widen_deg = 0, psi_dive = 0), the law the hold was judged on."""
    def summary(hold: int) -> dict:
        return batch.variant(scenario.load(STAIRCASE, [
            "perturbation.table1_variation=0.3", "environment.current_E=0.5",
            "loop.psi_widen_deg=0", "loop.psi_dive=0",
            f"controller.obs_start={start}", f"controller.att_freeze_hold={hold}",
            f"controller.pos_freeze_hold={hold}"]), 30038).summary
    held, free = summary(1), summary(0)
    east = {k: [e["y"] for e in r["settling_time_s"][1:]] for k, r in (("held", held),
                                                                       ("free", free))}
    assert max(east["held"]) < 70.0 < 85.0 < max(east["free"])
    less = 0.005 if start else 0.02  # the saturated fraction the hold saves, at least
    assert held["saturated_fraction"] < free["saturated_fraction"] - less


@pytest.mark.parametrize("measured", [0, 1])
def test_sample_routes_the_measured_water_to_the_model_and_the_estimate_to_the_offsets(
        measured):
    """In a 2 m wave near the surface, with the current estimate off the true current: the
    guidance's speed through the water (`water`) and the attitude model's current are the
    water at the vehicle (flow layer) with obs_water = 1, the estimate with 0; the
    guidance's steady current (`current`) is the estimate either way; the feed-forward's
    change of speed (`u_dot`) is the model's in straight flight through the same water
    (v_r = w_r = 0, no rotation, gimbal centred; the water's own acceleration taken as 0);
    the guidance gets its gains by name (pos_ff_accel set against pos_course, pos_u_min
    apart from every other gain), and the command layer its fade of the dive's widening."""
    import sympy as sp

    from derive import closed_loop, guidance
    from derive.layers import NumpyBackend
    from derive.symbols import STATE_LAYOUT

    class Spy(NumpyBackend):
        def __init__(self) -> None:
            super().__init__()
            self.seen: dict = {}

        def call(self, layer, **values):
            self.seen[layer.name] = values
            return super().call(layer, **values)

    sc = scenario.load(STAIRCASE, ["environment.wave_amplitude=2.0", "environment.current_E=0.3",
                                   f"controller.obs_water={measured}",
                                   f"controller.pos_ff_accel={1 - measured}",
                                   "controller.pos_u_min=0.37"])
    k, inp, _ = scenario.build(sc)
    zl = k.contract.layout("z")
    z0 = inp.z0.copy()
    z0[zl.index("z")] = 2.0
    z0[zl.index("c_E")] = 0.1  # the estimate, not the truth
    z0[zl.indices("delta_theta", "delta_psi")] = [0.1, -0.05]  # the gimbal off centre
    bk = Spy()
    t = 3.0
    closed_loop.sample(bk, k.structure, "agdi", z0, inp.reference[0], inp.gains, inp.loop,
                       inp.p_ctrl, t, inp.env)
    estimate = z0[zl.indices("c_N", "c_E", "c_D")]
    flow = closed_loop.layers()["flow"]
    g = inp.p_ctrl[k.contract.layout("p").index("g")]
    water = NumpyBackend().call(flow, t=[t], x=z0[zl.indices("plant")], env=inp.env,
                                g=[g])["flow"][:3]
    assert abs(water[1] - 0.3) > 0.1 or abs(water[0]) > 0.1  # the wave moves the water
    want = water if measured else estimate
    np.testing.assert_allclose(bk.seen["guidance"]["water"], want, rtol=1e-12)
    np.testing.assert_allclose(bk.seen["attitude_model"]["current"], want, rtol=1e-12)
    np.testing.assert_allclose(bk.seen["guidance"]["current"], estimate, rtol=1e-12)
    plant = closed_loop.controller.layers(k.structure)["plant"]
    x = z0[zl.indices("plant")]
    body = guidance.T1().subs(dict(zip(sp.symbols("phi theta psi", real=True), x[3:6],
                                       strict=True))).T * sp.Matrix(want)
    straight = np.concatenate([x[:7], np.array(body[1:3], float).ravel(), np.zeros(3)])
    x_dot = NumpyBackend().call(plant, x=straight, delta=np.zeros(2), p=inp.p_ctrl,
                                flow=np.concatenate([want, np.zeros(3)]))["x_dot"]
    np.testing.assert_allclose(bk.seen["guidance"]["u_dot"],
                               x_dot[STATE_LAYOUT.indices("u")], rtol=1e-12)
    gl = k.contract.layout("gains")
    np.testing.assert_array_equal(bk.seen["guidance"]["gains"],
                                  inp.gains[gl.indices("pos_c3", "pos_course", "pos_ff_accel",
                                                       "pos_u_min", "pos_filter_omega",
                                                       "pos_filter_zeta")])
    assert bk.seen["guidance"]["gains"][2] == 1 - measured
    assert bk.seen["guidance"]["gains"][3] == 0.37
    # the dive's fade gets the guidance's errors, near and lead; the command layer its fade
    out = NumpyBackend().call(guidance.guidance_layer(), **bk.seen["guidance"])
    for name in ("e", "e_dot", "near"):
        np.testing.assert_array_equal(bk.seen["dive_fade"][name], out[name])
    fade = NumpyBackend().call(guidance.dive_fade_layer(), **bk.seen["dive_fade"])
    np.testing.assert_array_equal(bk.seen["guidance_command"]["east_fade"], fade["east_fade"])


def test_the_default_feed_forward_follows_the_speed_in_a_cross_current():
    """REMUS staircase in a 0.3 m wave and a 0.35 m/s cross current (held-out set K): each
    10 m dive slows REMUS and the crab angle changes with the speed. With the change of
    speed in the feed-forward (the default) the later east steps settle in under 30 s (19 s
    measured); with pos_ff_accel = 0 the heading follows through the filter's lag, over 40 s
    (52 s measured)."""
    from agdi import runner, trajectory

    def east_settling(sets: list[str]) -> list[float]:
        sc = scenario.load(ROOT / "scenarios" / "remus-staircase.toml",
                           ["environment.wave_amplitude=0.3", "environment.current_E=0.35",
                            *sets])
        k, inputs, facts = scenario.build(sc)
        r = driver.run(k, inputs)
        arrays = trajectory.arrays(r, k.contract.layout("z"), k.contract.layout("ref"))
        s = runner.summary_of(sc, r, arrays, facts, k.mode)
        return [step["y"] for step in s["settling_time_s"][1:]]

    default, without = east_settling([]), east_settling(["controller.pos_ff_accel=0"])
    assert all(y is not None and y < 30.0 for y in default), default
    assert all(y is None or y > 40.0 for y in without), without


def test_at_the_surface_in_a_2_m_wave_the_commands_point_towards_the_step():
    """The staircase starts at the surface in a 2 m wave (held-out set A): the orbital surge
    matches the 1.5 m/s cruise speed, so u_r is near 0 (-0.07 m/s at 0 s) and (36) is
    inverted near its singularity. With the planned surge floored at pos_u_min (the
    default 0.5 m/s) every command of the first 2 s points towards the 25 m east and 50 m
    depth step: heading right, nose down. Inverted at the u_r it saw (commit c82c29a),
    both pointed away for the first second (-45 deg heading, +30 deg pitch at 1 s)."""
    sc = scenario.load(STAIRCASE, ["environment.wave_amplitude=2.0", "time.duration=2.0"])
    k, inputs, _ = scenario.build(sc)
    r = driver.run(k, inputs)
    cmd = r.z[1:, k.contract.layout("z").indices("theta_cmd", "psi_cmd")]
    assert r.stopped is None and len(cmd) == 20
    assert np.all(cmd[:, 0] < 0) and np.all(cmd[:, 1] > 0)


def test_in_a_dive_the_heading_limit_reaches_the_demanded_east_rate():
    """The first diagonal step of the staircase in a 1.2 m wave (held-out set F): diving
    at 30 deg, the heading whose east rate U cos(theta) sin(psi) is the demand's bound
    U sin(45 deg) is 54.7 deg (loop.psi_dive = 1, the default): the heading flown in the
    middle of the step is near it, and the east step settles in under 35 s (34.0 s
    measured; the PID's 35.0 s). At psi_dive = 0 the heading stays at 45 deg and the step
    takes over 36 s (36.8 s)."""
    from agdi import runner, trajectory

    def first_step(sets: list[str]) -> tuple[float, float]:
        sc = scenario.load(STAIRCASE, ["environment.wave_amplitude=1.2", "time.duration=300",
                                       "reference.steps=1", *sets])
        k, inputs, facts = scenario.build(sc)
        r = driver.run(k, inputs)
        arrays = trajectory.arrays(r, k.contract.layout("z"), k.contract.layout("ref"))
        s = runner.summary_of(sc, r, arrays, facts, k.mode)
        psi = r.z[(r.t >= 14) & (r.t < 20), k.contract.layout("z").index("psi")]
        return s["settling_time_s"][0]["y"], float(np.degrees(psi.mean()))

    (settled, heading), (off, level) = first_step([]), first_step(["loop.psi_dive=0"])
    assert settled < 35.0 and off > 36.0, (settled, off)
    assert 52.0 < heading < 56.0 and 44.0 < level < 46.0, (heading, level)
