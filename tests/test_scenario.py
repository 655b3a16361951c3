"""Scenario files and `agdi run`: bad input, overrides, determinism, references."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from agdi import reference, scenario
from agdi.cli import main
from agdi.errors import UserError

ROOT = Path(__file__).resolve().parent.parent
STAIRCASE = (ROOT / "scenarios" / "staircase.toml").read_text()


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "s.toml"
    path.write_text(text)
    return path


def short(text: str, duration: float = 20.0) -> str:
    return text.replace("duration = 900.0", f"duration = {duration}")


@pytest.mark.parametrize("edit, message", [
    (("seed = 0", "seed = 0\ncolour = 3"), "unknown key 'colour'"),
    (("[time]", "[time]\nstep = 1"), "unknown key 'time.step'"),
    (("dt = 0.1 ", 'dt = "fast" '), "time.dt is 'fast'; allowed: a number"),
    (("dt = 0.1 ", "dt = nan "), "time.dt is nan; allowed: a finite number"),
    (("dt = 0.1 ", "dt = 0.0 "), "time.dt is 0.0; allowed: > 0"),
    (("dt = 0.1 ", "dt = -0.05 "), "time.dt is -0.05; allowed: > 0"),
    (("dt = 0.1 ", "dt = 0.2 "), "time.dt is 0.2; allowed: <= the control period 0.1 s"),
    (("dt = 0.1 ", "dt = 0.03 "), "time.dt is 0.03; allowed: a divisor of the control period"),
    (('vehicle = "mbari"', 'vehicle = "nautilus"'), "vehicle 'nautilus' is unknown"),
    (('kind = "staircase"', 'kind = "spiral"'), "reference.kind is 'spiral'"),
    (("steps = 3", "steps = 3.5"), "reference.steps is 3.5; allowed: an integer"),
    (("steps = 3", "steps = 3\namplitude = 1.0"),
     "unknown key 'reference.amplitude' for kind 'staircase'"),
    (("steps = 3", ""), "reference.steps is missing; it is required for kind 'staircase'"),
    (("[reference]", "[controller]\nc_9 = 1.0\n[reference]"), "unknown key 'controller.c_9'"),
])
def test_bad_scenario_exits_2_with_one_line(tmp_path, capsys, edit, message):
    """Each user mistake: one line naming the field, the value and what is allowed; exit 2;
    no result files."""
    path = write(tmp_path, short(STAIRCASE).replace(*edit))
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()


def test_missing_scenario_file(tmp_path, capsys):
    """A missing file is a one-line error with exit status 2."""
    assert main(["run", str(tmp_path / "nope.toml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "does not exist" in err


def test_bad_override(tmp_path, capsys):
    """--set with an unknown key or a bad value is a user error too."""
    path = write(tmp_path, short(STAIRCASE))
    assert main(["run", str(path), "--set", "time.dtt=1"]) == 2
    assert "unknown key 'time.dtt'" in capsys.readouterr().err
    assert main(["run", str(path), "--set", "time.dt=-1"]) == 2
    assert "time.dt is -1.0; allowed: > 0" in capsys.readouterr().err


def test_run_writes_results_and_overrides_apply(tmp_path):
    """`agdi run --set time.duration=10` writes the summary, trajectory and figures."""
    path = write(tmp_path, STAIRCASE)
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--set", "time.duration=10"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["steps"] == 100 and summary["sim_time_s"] == pytest.approx(10.0)
    for key in ("scenario", "vehicle", "wall_time_s", "us_per_step", "rms_error_m",
                "max_error_m", "max_abs_deflection_deg", "saturated_fraction",
                "settling_time_s"):
        assert key in summary
    assert set(summary["rms_error_m"]) == {"y", "z", "3d"}
    # the settings the run was made with, as read (the staircase sets no coefficient set)
    assert sorted(summary["settings"]) == ["controller", "environment", "initial", "loop",
                                           "metrics", "perturbation", "reference", "time"]
    assert summary["settings"]["time"]["duration"] == 10.0
    data = np.load(out / "trajectory.npz")
    assert data["state"].shape == (101, 12) and data["delta"].shape == (101, 2)
    assert data["reference"].shape == (101, 3) and data["t"].shape == (101,)
    assert (out / "overview.png").exists() and (out / "errors.png").exists()
    assert sorted(p.name for p in out.iterdir()) == [".agdi-results", "errors.png",
                                                    "overview.png", "summary.json",
                                                    "trajectory.npz"]


@pytest.mark.parametrize("scenario_name, figure_names", [
    ("helix", ("overview.png", "errors.png")),
    ("remus-pitch-up", ("planview.png", "response.png")),  # an open-loop manoeuvre
])
def test_same_inputs_same_bytes(tmp_path, scenario_name, figure_names):
    """Two runs of the same scenario and seed (the helix perturbed): identical trajectory and
    figures; the summaries differ only in the wall-clock fields."""
    text = (ROOT / "scenarios" / f"{scenario_name}.toml").read_text()
    path = write(tmp_path, text.replace("duration = 6700.0", "duration = 30.0")
                 .replace("transient = 500.0", "transient = 10.0"))
    outs = [tmp_path / "a", tmp_path / "b"]
    for out in outs:
        assert main(["run", str(path), "--out", str(out)]) == 0
    for name in ("trajectory.npz", *figure_names):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name
    a, b = (json.loads((o / "summary.json").read_text()) for o in outs)
    for doc in (a, b):
        doc.pop("wall_time_s")
        doc.pop("us_per_step")
    assert a == b


def test_seed_changes_the_perturbed_plant(tmp_path):
    """A different seed draws different Table I variations."""
    text = (ROOT / "scenarios" / "helix.toml").read_text().replace("duration = 6700.0",
                                                                  "duration = 5.0").replace(
        "transient = 500.0", "transient = 1.0")
    path = write(tmp_path, text)
    finals = []
    for seed in ("1", "2"):
        out = tmp_path / seed
        assert main(["run", str(path), "--out", str(out), "--no-figures",
                     "--set", f"seed={seed}"]) == 0
        finals.append(np.load(out / "trajectory.npz")["state"][-1])
    assert not np.allclose(finals[0], finals[1])


def test_helix_reference_is_continuous_and_consistent():
    """The helix reference has no jump where the sinusoids begin, and its rates are the
    derivatives of its positions (central differences)."""
    t = np.arange(0, 800, 0.01)
    ref = reference.helix(t, 30.0, 10.0, 200.0, np.pi / 2, 150.0, 200.0)
    inside = (np.abs(t - 150.0) > 0.05) & (np.abs(t - 350.0) > 0.05)
    for axis in ("y", "z"):
        pos, rate, acc = (ref[f"{axis}_d{k}"] for k in ("", "_dot", "_ddot"))
        assert np.max(np.abs(np.diff(pos))) < 0.01
        np.testing.assert_allclose(np.gradient(pos, t)[inside][1:-1], rate[inside][1:-1],
                                   atol=2e-5)
        np.testing.assert_allclose(np.gradient(rate, t)[inside][1:-1], acc[inside][1:-1],
                                   atol=2e-5)
    assert ref["z_d"][t < 150].max() == 30.0 and ref["y_d"][t < 150].max() == 0.0
    # y = A sin(w tau), z = depth + A sin(w tau + 90 deg): a circle about the track
    late = t > 400
    radius = np.hypot(ref["y_d"][late], ref["z_d"][late] - 30.0)
    np.testing.assert_allclose(radius, 10.0, rtol=1e-12)


def test_staircase_reference():
    """Staircase levels of step_y, step_z, held step_period each, up to `steps`."""
    t = np.array([0.0, 299.9, 300.0, 650.0, 2000.0])
    ref = reference.staircase(t, 25.0, 50.0, 300.0, 3)
    assert list(ref["y_d"]) == [25.0, 25.0, 50.0, 75.0, 75.0]
    assert list(ref["z_d"]) == [50.0, 50.0, 100.0, 150.0, 150.0]
    assert not any(ref[k].any() for k in ("y_d_dot", "z_d_dot", "y_d_ddot", "z_d_ddot"))


def test_unwritable_output_folder(tmp_path, capsys):
    """--out under a file: one line naming the path, exit 2, no traceback."""
    blocker = tmp_path / "file"
    blocker.write_text("")
    path = write(tmp_path, short(STAIRCASE, 1.0))
    assert main(["run", str(path), "--out", str(blocker / "out"), "--no-figures"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cannot write" in err and "Traceback" not in err


def test_remus_rejects_mbari_only_options(capsys):
    """Table I variations and midbody sections belong to the MBARI file format: for REMUS
    each is a one-line error with exit 2."""
    remus = str(ROOT / "scenarios" / "remus-staircase.toml")
    assert main(["run", remus, "--set", "perturbation.table1_variation=0.1"]) == 2
    assert "no [table1] to vary" in capsys.readouterr().err
    assert main(["run", remus, "--set", "vehicle_sections=[{length=1.0, mass=1.0}]"]) == 2
    assert "unknown key 'midbody_sections'" in capsys.readouterr().err


@pytest.mark.parametrize("override, message", [
    ("seed=-1", "seed is -1; allowed: >= 0"),
    ("time.duration=1e9", "time.duration is 1000000000.0; allowed: at most"),
    ("time.duration=1e6", "steps would take about 11.2 GiB of memory"),
    ("loop.control_rate_hz=1e-300", "loop.control_rate_hz is 1e-300; allowed: >= 0.00111111"),
    ("loop.servo_time_constant_s=1e-9", "loop.servo_time_constant_s is 1e-09; allowed: >= time.dt"),
    ("loop.filter_omega=20", "loop.filter_omega is 20.0; allowed: > 0 and <= 10 rad/s"),
    ("loop.theta_max_deg=89", "loop.theta_max_deg is 89.0; allowed: > 0 and < 85"),
    ("loop.psi_max_deg=90", "loop.psi_max_deg is 90.0; allowed: > 0 and < 90"),
    ("loop.dive_max_deg=90", "loop.dive_max_deg is 90.0; allowed: > 0 and < 90 [deg]"),
    ("loop.psi_widen_deg=-1", "loop.psi_widen_deg is -1.0; allowed: >= 0"),
    ("loop.psi_widen_deg=46", "loop.psi_widen_deg is 46.0; allowed: >= 0 and <= "
                              "loop.psi_max_deg (45) [deg]"),
    ("loop.psi_widen_rate_deg_s=-2", "loop.psi_widen_rate_deg_s is -2.0; allowed: >= 0"),
    ("loop.dive_max_deg=0", "loop.dive_max_deg is 0.0; allowed: > 0"),
    ("loop.wave_filter=0.5", "loop.wave_filter is 0.5; allowed: 0 or 1"),
    ("loop.wave_filter_depth=1", "loop.wave_filter_depth is 1.0; allowed: > 0 and < 1"),
    ("loop.wave_filter_width=0", "loop.wave_filter_width is 0.0; allowed: > 0"),
    ("controller.sliding_on_i=2", "controller.sliding_on_i is 2.0; allowed: 0 or 1"),
    ("controller.printed_B_r=0.5", "controller.printed_B_r is 0.5; allowed: 0 or 1"),
    ('controller.law="lqr"', "controller.law is 'lqr'; allowed: agdi or agdi_printed or gdi or "
                             "pid"),
    ('controller.law="open_loop"', "controller.law is 'open_loop'; allowed: agdi or"),
    ("controller.att_adapt=0.5", "controller.att_adapt is 0.5; allowed: 0 or 1"),
    ("controller.pos_filter_omega=11",
     "controller.pos_filter_omega is 11.0; allowed: > 0 and <= 10"),
    ("controller.obs_L_v=20", "controller.obs_L_v is 20.0; allowed: > 0 and < 20 1/s"),
    ("controller.obs_L_m=0", "controller.obs_L_m is 0.0; allowed: > 0 and < 20 1/s"),
    ("controller.pos_u_min=0", "controller.pos_u_min is 0.0; allowed: > 0 [m/s]"),
    ("controller.pos_u_min=-0.5", "controller.pos_u_min is -0.5; allowed: > 0 [m/s]"),
    ("controller.pos_freeze_hold=-1", "controller.pos_freeze_hold is -1.0; allowed: >= 0 (time "
     "constants)"),
    ("controller.obs_L_m=25", "controller.obs_L_m is 25.0; allowed: > 0 and < 20 1/s"),
    ("controller.pos_freeze=0.5", "controller.pos_freeze is 0.5; allowed: 0 or 1"),
    ("controller.obs_water=2", "controller.obs_water is 2.0; allowed: 0 or 1"),
    ("controller.obs_start=0.5", "controller.obs_start is 0.5; allowed: 0 or 1"),
    ("controller.obs_sea=2", "controller.obs_sea is 2.0; allowed: 0 or 1"),
    ("controller.obs_prior=0", "controller.obs_prior is 0.0; allowed: > 0 [m/s]"),
    ("controller.pid_ff=2", "controller.pid_ff is 2.0; allowed: 0 or 1"),
    ("controller.pid.pid_nope=1", "unknown key 'controller.pid.pid_nope'"),
    ("controller.gdi.att_c1=true", "controller.gdi.att_c1 is True; allowed: a number"),
    ("controller.open_loop.att_c1=1", "unknown key 'controller.open_loop'"),
    ('name="../../x"', "name is '../../x'; allowed: letters, digits"),
    ("initial.speed=-1", "initial.speed is -1.0; allowed: >= 0 and < limits.speed"),
    ("initial.depth=-3", "initial.depth is -3.0; allowed: >= 0"),
    ("initial.pitch_deg=88", "initial.pitch_deg is 88.0; allowed: between -85 and 85"),
    ("initial.roll_deg=95", "initial.roll_deg is 95.0; allowed: between -90 and 90"),
    ("initial.nu_i=0", "initial.nu_i is 0.0; allowed: > 0"),
    ("initial.nu_o=-1e-6", "initial.nu_o is -1e-06; allowed: > 0"),
    ("reference.step_period=0", "reference.step_period is 0.0; allowed: > 0"),
    ("limits.memory_gib=0", "limits.memory_gib is 0.0; allowed: > 0"),
    ("environment.wave_amplitude=-1", "environment.wave_amplitude is -1.0; allowed: >= 0"),
    ("environment.wave_heading=3", "unknown key 'environment.wave_heading'"),
    ("loop.servo_tau=0.1", "unknown key 'loop.servo_tau'"),
])
def test_out_of_range_values_exit_2_before_anything_runs(tmp_path, capsys, override, message):
    """Values outside their range: one line naming the field, the value and what is allowed,
    exit 2, nothing written."""
    out = tmp_path / "out"
    assert main(["run", str(write(tmp_path, STAIRCASE)), "--out", str(out),
                 "--set", override]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()


@pytest.mark.parametrize("table, message", [
    ("[controller.pid]\npid_kp_zz = 1.0\n",
     "vehicle mbari: unknown key 'controller.pid.pid_kp_zz'"),
    ("[controller]\natt_c1 = \"fast\"\n", "vehicle mbari: controller.att_c1 is 'fast'"),
    ("controller = 3\n", "vehicle mbari: controller is 3; allowed: a table"),
])
def test_bad_vehicle_controller_table_is_one_line(tmp_path, capsys, table, message):
    """The vehicle file's [controller] is checked against the same schema as a scenario's:
    one line naming the vehicle and the field, exit 2."""
    text = (ROOT / "agdi" / "data" / "mbari.toml").read_text()
    veh = tmp_path / "veh.toml"
    veh.write_text(table + text if table.startswith("controller =") else text + "\n" + table)
    assert main(["run", str(write(tmp_path, STAIRCASE)), "--set", f"vehicle={veh}",
                 "--no-figures", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err


def test_controller_tables_in_order_and_set_wins(tmp_path):
    """Defaults, then the vehicle's [controller] and [controller.<law>], then the scenario's,
    each table's shared gains before its law table; the scenario's shared gains (--set) last.
    REMUS's law tables apply to REMUS only, and to their law only."""
    remus = ROOT / "scenarios" / "remus-staircase.toml"
    pid = scenario.load(remus, ["controller.law=pid"]).data["controller"]
    assert pid["pid_ki_theta"] == 0.392  # agdi/data/remus.toml [controller.pid]
    assert scenario.load(write(tmp_path, STAIRCASE), ["controller.law=pid"]).data[
        "controller"]["pid_ki_theta"] == 0.2  # the MBARI default
    assert scenario.load(remus).data["controller"]["pid_ki_theta"] == 0.2  # not agdi's
    gdi = scenario.load(remus, ["controller.law=gdi", "controller.att_c1=3.5"])
    assert gdi.data["controller"]["att_c1"] == 3.5
    assert gdi.data["controller"]["att_sliding"] == 0  # the defaults' [controller.gdi]
    path = tmp_path / "r.toml"
    path.write_text(remus.read_text() + "\n[controller]\natt_eta = 0.3\n[controller.agdi]\n"
                    "att_eta = 0.2\n")
    assert scenario.load(path).data["controller"]["att_eta"] == 0.3  # shared last
    assert scenario.load(path, ["controller.att_eta=0.1"]).data["controller"][
        "att_eta"] == 0.1


def test_non_utf8_files_are_one_line(tmp_path, capsys):
    """A scenario or vehicle file that is not UTF-8: one line, exit 2."""
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b'name = "x\xff"\n')
    assert main(["run", str(bad)]) == 2
    assert "is not UTF-8 text" in capsys.readouterr().err
    assert main(["run", str(write(tmp_path, STAIRCASE)), "--set", f"vehicle={bad}"]) == 2
    err = capsys.readouterr().err
    assert "vehicle file" in err and "is not UTF-8 text" in err


def test_more_staircase_levels_than_the_run_reaches(tmp_path):
    """reference.steps beyond the run is harmless: the levels that start are reported."""
    out = tmp_path / "out"
    assert main(["run", str(write(tmp_path, STAIRCASE)), "--out", str(out), "--no-figures",
                 "--set", "reference.steps=10000000000", "--set", "time.duration=650"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert [s["step"] for s in summary["settling_time_s"]] == [1, 2, 3]


def test_vehicle_file_of_a_known_structure_runs_from_anywhere(tmp_path):
    """A copy of the MBARI file, renamed and lengthened, saved elsewhere: it runs on the
    structure's kernels without generating, and the plant follows the new length."""
    text = (ROOT / "agdi" / "data" / "mbari.toml").read_text()
    path = tmp_path / "elsewhere" / "long.toml"
    path.parent.mkdir()
    path.write_text(text.replace('name = "mbari"', 'name = "remus"')
                    .replace("length = 5.554 ", "length = 6.2 "))
    out = tmp_path / "out"
    assert main(["run", str(write(tmp_path, STAIRCASE)), "--out", str(out), "--no-figures",
                 "--set", f"vehicle={path}", "--set", "time.duration=30"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["vehicle"] == "remus" and summary["structure"] == "thrust_vector_ring_wing"


def test_schema_errors_name_what_is_allowed():
    """An unknown key lists the keys allowed there, sorted ("no keys" for an empty table);
    a list of tables given something else names the tables' keys."""
    from agdi import config
    from agdi.errors import UserError

    with pytest.raises(UserError, match=r"^unknown key 'loop.x'; allowed here: a, b$"):
        config.check_table({"x": 1}, {"b": float, "a": float}, "loop")
    with pytest.raises(UserError, match=r"^unknown key 'x'; allowed here: no keys$"):
        config.check_table({"x": 1}, {})
    with pytest.raises(UserError, match=r"^sections is 5; allowed: a list of tables of "
                                        r"length, mass$"):
        config.check_value("sections", 5, [{"length": float, "mass": float}])


def test_a_heading_widening_up_to_the_heading_limit_is_allowed():
    """loop.psi_widen_deg may be 0 (off) and up to loop.psi_max_deg itself; its gate
    loop.psi_widen_rate_deg_s 0 (no gate) or any rate above."""
    for w, rate in ((0.0, 0.0), (45.0, 5.5)):
        sc = scenario.load(str(ROOT / "scenarios" / "staircase.toml"),
                           [f"loop.psi_widen_deg={w}", f"loop.psi_widen_rate_deg_s={rate}",
                            "time.duration=2"])
        assert sc.data["loop"]["psi_widen_deg"] == w
        assert sc.data["loop"]["psi_widen_rate_deg_s"] == rate


def test_a_step_period_under_a_second_is_allowed():
    """reference.step_period only has to be positive (and a whole number of periods)."""
    sc = scenario.load(str(ROOT / "scenarios" / "staircase.toml"),
                       ["reference.step_period=0.5", "time.duration=2"])
    assert sc.data["reference"]["step_period"] == 0.5



def test_every_held_out_set_loads_and_repeats_no_row():
    """Each scenarios/comparison*.toml (docs/comparison.md's held-out sets A to AB) loads,
    every row's scenario with its overrides is valid and builds (a check made only at build
    time, such as a Table I variation of a vehicle without Table I, once stopped a set
    that had never been run), and no row (scenario and overrides) appears in two sets or
    twice in one: a set that repeats another's row does not hold it out."""
    from agdi import compare

    seen: dict[tuple[str, frozenset[str]], str] = {}
    paths = sorted((ROOT / "scenarios").glob("comparison*.toml"))
    assert len(paths) == 28
    for path in paths:
        for case in compare.variant_cases(path, [], None):
            scenario.build(scenario.load(case.path, list(case.overrides)))
            key = (case.path.name, frozenset(case.overrides))
            assert key not in seen, f"{path.name}: {case.name!r} repeats {seen[key]}"
            seen[key] = f"{path.name}: {case.name!r}"


def test_a_rows_named_current_direction_is_its_components():
    """A held-out row named "current from the X" sets a current coming from X (flowing the
    other way): the name is what the tables say the row is."""
    from agdi import compare

    compass = ("north", "north-east", "east", "south-east", "south", "south-west", "west",
               "north-west")
    named = 0
    for path in sorted((ROOT / "scenarios").glob("comparison*.toml")):
        for case in compare.variant_cases(path, [], None):
            m = re.search(r"current from the ([a-z-]+)", case.name)
            if not m:
                continue
            env = scenario.load(case.path, list(case.overrides)).data["environment"]
            towards = math.degrees(math.atan2(env["current_E"], env["current_N"]))
            source = compass[round(((towards + 180.0) % 360.0) / 45.0) % 8]
            assert source == m[1], f"{path.name}: {case.name!r} comes from the {source}"
            named += 1
    assert named >= 25


def test_metrics_definitions_default_and_override():
    """[metrics] holds agdi/metrics.py's settling band and dwell unless the scenario sets
    them; a run's summary follows them (the east step of a 60 s run of a 65 s level, in the
    band from about 41 s: settled with the default dwell of 6.5 s, not with half the level)."""
    from agdi import metrics, runner

    sc = scenario.load(ROOT / "scenarios" / "staircase.toml")
    assert sc.data["metrics"] == {"settling_band": metrics.SETTLING_BAND,
                                  "settling_dwell": metrics.SETTLING_DWELL}
    short = ["time.duration=60.0", "reference.step_period=65.0"]
    east, residual = {}, {}
    for dwell in ("0.1", "0.5"):
        sc = scenario.load(ROOT / "scenarios" / "staircase.toml",
                           [*short, f"metrics.settling_dwell={dwell}"])
        doc = runner.closed_loop_run(sc)[2]
        east[dwell] = doc["settling_time_s"][0]["y"]
        residual[dwell] = doc["level_residual_m"][0]["y"]
        assert doc["settings"]["metrics"]["settling_dwell"] == float(dwell)
    assert 30.0 < east["0.1"] < 53.5 and east["0.5"] is None
    # the residual's window follows the dwell: the last half of the level holds the approach
    assert residual["0.5"] > residual["0.1"]
    wide = scenario.load(ROOT / "scenarios" / "staircase.toml",
                         [*short, "metrics.settling_band=0.2"])
    assert runner.closed_loop_run(wide)[2]["settling_time_s"][0]["y"] < east["0.1"]


@pytest.mark.parametrize("setting", ["metrics.settling_band=0", "metrics.settling_band=1",
                                     "metrics.settling_dwell=1", "metrics.settling_dwell=-0.1"])
def test_metrics_definitions_out_of_range_are_refused(setting):
    """The band in (0, 1), the dwell in [0, 1): outside, one error naming the field."""
    with pytest.raises(UserError, match=setting.split("=")[0].replace(".", r"\.")):
        scenario.load(ROOT / "scenarios" / "staircase.toml", [setting])
    assert scenario.load(ROOT / "scenarios" / "staircase.toml",
                         ["metrics.settling_dwell=0"]).data["metrics"]["settling_dwell"] == 0
