"""Open-loop runs: the open-loop law through the driver, the scenario kinds, their inputs and
their results."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from agdi import driver, openloop, packing, reference, scenario, trajectory, vehicle
from agdi import kernels as kn
from agdi.cli import main
from derive.symbols import FINS

ROOT = Path(__file__).resolve().parent.parent
K = kn.load_kernels(FINS)
CON = K.contract
W = 30.48 * 9.81  # REMUS weight m g [N]


def remus(**overrides: float) -> vehicle.Vehicle:
    raw = vehicle.with_options(vehicle.read_vehicle_file("remus"), coefficients=overrides)
    return vehicle.vehicle_from_table(raw, CON.plant_parameters)


def run_rows(veh: vehicle.Vehicle, speed: float, rows: list[list[float]], duration: float,
             dt: float = 0.01) -> dict[str, np.ndarray]:
    """The trajectory arrays of the plant from straight flight at `speed` with the command
    of the schedule rows [t_s, delta_theta_deg, delta_psi_deg] (openloop.inputs: the
    shipped servo, 0.1 s, and the vehicle's rate limit, 20 deg/s)."""
    t = np.arange(round(duration / dt) + 1) * dt
    cmd = reference.open_loop(t, rows)
    schedule = np.column_stack([cmd[n] for n in CON.layout("ref").block_names_of("schedule")])
    x0 = packing.by_name(CON.layout("x"), {"u": speed})
    run = driver.run(K, openloop.inputs(K, veh, x0, schedule, dt))
    assert run.stopped is None
    return trajectory.arrays(run, CON.layout("z"), CON.layout("ref"))


def test_trimmed_vehicle_flies_straight_and_level():
    """Neutral buoyancy, no propeller torque, thrust against drag at its speed: the plant
    stays on its straight, level equilibrium (the unstable modes need a seed)."""
    speed = math.sqrt(3.86 / 1.62)
    d = run_rows(remus(B=W, K_prop=0.0), speed, [[0.0, 0.0, 0.0]], 5.0)
    assert trajectory.column(d, "state", "x")[-1] == pytest.approx(speed * 5.0, rel=1e-9)
    still = trajectory.columns(d, "state", "y", "z", "phi", "theta", "psi", "v", "w", "p",
                               "q", "r")
    assert np.max(np.abs(still)) < 1e-9
    assert np.all(d["delta"] == 0)


def test_fins_follow_the_schedule_through_the_rate_limited_servo():
    """A 4 deg rudder step at t = 1 s: the rudder moves at the 20 deg/s limit (0.2 s),
    then lags the command as the first-order servo; it holds between the rows."""
    d = run_rows(remus(), 1.54, [[0.0, 0.0, 0.0], [1.0, 0.0, 4.0], [3.0, 0.0, -2.0]], 4.0)
    rudder = np.degrees(trajectory.column(d, "delta", "delta_psi"))
    assert np.all(rudder[:101] == 0) and np.all(trajectory.column(d, "delta", "delta_theta") == 0)
    assert rudder[110] == pytest.approx(2.0, abs=1e-6)       # 0.1 s at 20 deg/s
    assert np.all(np.diff(rudder[100:300]) <= 0.2 + 1e-9)    # never faster than the limit
    assert rudder[299] == pytest.approx(4.0, abs=1e-3)       # settled before the next row
    assert rudder[-1] == pytest.approx(-2.0, abs=1e-3)


def test_command_starts_at_the_first_row_and_changes_at_its_own_step():
    """One sample per step: the servo starts at the first step's command (not the
    second's) and a row at an odd step (1.01 s) moves the rudder from the step after it."""
    d = run_rows(remus(), 1.54, [[0.0, 2.0, 3.0], [0.01, 0.0, 0.0], [1.01, 0.0, 4.0]], 1.2)
    delta = np.degrees(d["delta"])
    assert delta[0] == pytest.approx([2.0, 3.0], abs=1e-12)
    rudder = np.degrees(trajectory.column(d, "delta", "delta_psi"))
    assert rudder[101] == pytest.approx(0.0, abs=1e-3) and rudder[102] > rudder[101] + 0.1


def test_simulate_uses_the_parameters_it_is_given():
    """simulate with a parameter vector of twice the drag runs that plant: the speed after
    20 s from 1.5 m/s is lower than with the vehicle's own parameters."""
    veh = remus(B=W)
    p = kn.parameter_vector(K, {**veh.params, "X_uu": 2 * veh.params["X_uu"]})
    x0 = packing.by_name(CON.layout("x"), {"u": 1.5})
    u = CON.layout("x").index("u")
    t, own = openloop.simulate(K, veh, x0, np.zeros(2), 0.05, 20.0)
    _, draggy = openloop.simulate(K, veh, x0, np.zeros(2), 0.05, 20.0, p)
    assert t[-1] == pytest.approx(20.0) and t.size == 401 and own.shape == (401, 12)
    assert draggy[-1, u] < own[-1, u] - 0.1


def test_positive_rudder_turns_remus_to_port():
    """Prestero's convention (Fig. 8-2): positive delta_r, negative yaw."""
    d = run_rows(remus(B=W, K_prop=0.0), 1.54, [[0.0, 0.0, 4.0]], 3.0)
    assert trajectory.column(d, "state", "r")[-1] < -math.radians(2)
    assert trajectory.column(d, "state", "psi")[-1] < 0


def test_open_loop_scenario_holds_the_schedule_at_the_control_samples():
    """An open-loop kind runs the kernels' open_loop law, sampled at the control rate, with
    the rows in the schedule block of the per-step input and no tracking-error bound."""
    sc = scenario.load(ROOT / "scenarios" / "remus-rudder-step.toml")
    _, inputs, _ = scenario.build(sc)
    loop = CON.layout("loop")
    assert inputs.loop[loop.index("law")] == CON.laws.index("open_loop")
    period = 1.0 / sc.data["loop"]["control_rate_hz"]
    assert inputs.steps_per_sample == round(period / sc.data["time"]["dt"]) > 1
    ref = CON.layout("ref")
    rudder = np.degrees(inputs.reference[:, ref.index("delta_psi_sched")])
    t = np.arange(rudder.size) * inputs.dt
    assert np.all(rudder[t < 10 - 1e-9] == 0) and rudder[1000] == pytest.approx(4.0)
    assert rudder[3500] == pytest.approx(-4.0) and np.all(inputs.reference[:, ref.indices(
        "outer")] == 0)
    assert inputs.limits["error"] == math.inf


def run(tmp_path: Path, name: str, *sets: str) -> dict:
    out = tmp_path / name
    args = ["run", str(ROOT / "scenarios" / f"{name}.toml"), "--out", str(out), "--no-figures"]
    assert main([*args, *(a for s in sets for a in ("--set", s))]) == 0
    return json.loads((out / "summary.json").read_text())


def test_rudder_step_turn_radius_is_the_thesis(tmp_path):
    """Neutrally buoyant REMUS: the steady turn at +4 deg of rudder has the radius of
    Prestero's 10 deg/s at 1.54 m/s (8.8 m) within 5%, turning to port; -4 deg reverses
    it (docs/validation.md)."""
    doc = run(tmp_path, "remus-rudder-step", f"vehicle_coefficients.B={W}")
    traj = np.load(tmp_path / "remus-rudder-step" / "trajectory.npz")
    assert {"t", "state", "state_names", "delta", "delta_names", "delta_cmd",
            "delta_cmd_names"} <= set(traj.files)
    assert traj["state"].shape == (6501, 12)
    assert tuple(traj["state_names"]) == CON.layout("x").names
    # the sample at t = 10 s takes the row; row k + 1 logs the state after step k
    cmd = traj["delta_cmd"][:, list(traj["delta_cmd_names"]).index("delta_psi_cmd")]
    rudder = traj["delta"][:, list(traj["delta_names"]).index("delta_psi")]
    assert cmd[1000] == 0 and np.degrees(cmd[1001]) == pytest.approx(4.0)
    assert rudder[1000] == 0 < rudder[1001]
    seg = doc["manoeuvre"]["segments"]
    assert seg[1]["mean_yaw_rate_deg_s"] < 0 < seg[2]["mean_yaw_rate_deg_s"]
    radius = seg[1]["speed_m_s"] / math.radians(-seg[1]["mean_yaw_rate_deg_s"])
    assert radius == pytest.approx(1.54 / math.radians(10.0), rel=0.05)


def test_zigzag_schedule_reproduces_as_an_open_loop_run(tmp_path):
    """The zig-zag's schedule in summary.json, run as an open_loop scenario, gives the same
    trajectory bit for bit (each reversal on a control sample)."""
    doc = run(tmp_path, "mbari-zigzag", "time.duration=40")
    rows = doc["manoeuvre"]["schedule"]
    assert len(rows) >= 4 and all(abs(r[0] * 10 - round(r[0] * 10)) < 1e-9 for r in rows)
    zz = doc["manoeuvre"]["zigzag"]
    assert zz["first_overshoot_deg"] > 0 and zz["initial_turning_time_s"] > 0
    text = (ROOT / "scenarios" / "mbari-zigzag.toml").read_text().split("[reference]")[0]
    path = tmp_path / "again.toml"
    path.write_text(f'{text}[reference]\nkind = "open_loop"\nschedule = {json.dumps(rows)}\n')
    out = tmp_path / "again"
    assert main(["run", str(path), "--out", str(out), "--no-figures",
                 "--set", "time.duration=40"]) == 0
    assert json.loads((out / "summary.json").read_text())["manoeuvre"]["schedule"] == rows
    a = np.load(tmp_path / "mbari-zigzag" / "trajectory.npz")["state"]
    assert np.array_equal(a, np.load(out / "trajectory.npz")["state"])


def test_turning_circle_metrics_in_the_summary(tmp_path):
    doc = run(tmp_path, "remus-turning-circle", "time.duration=40")
    tc = doc["manoeuvre"]["turning_circle"]
    assert tc["direction"] == "port" and tc["tactical_diameter_m"] > tc["transfer_m"] > 0
    assert tc["steady_turning_diameter_m"] is None  # 40 s turn under 540 deg
    # a staircase's only
    assert not {"settling_time_s", "overshoot", "level_residual_m"} & doc.keys()


def test_coefficient_set_from_the_scenario(tmp_path):
    """The scenario's coefficient_set reaches the vehicle (summary says which)."""
    assert run(tmp_path, "remus-pitch-up")["coefficient_set"] == "adjusted"
    doc = run(tmp_path, "remus-pitch-up", "coefficient_set=unadjusted")
    assert doc["coefficient_set"] == "unadjusted"
    assert doc["settings"]["coefficient_set"] == "unadjusted"


@pytest.mark.parametrize("name, sets, message", [
    ("remus-pitch-up", ["reference.schedule=[[0.0, 0.0, 0.0], [2.05, 4.0, 0.0]]"],
     "reference.schedule[1][0] is 2.05; allowed: a multiple of the control period 0.1 s"),
    ("remus-pitch-up", ["reference.schedule=[[2.0, 0.0, 0.0], [1.0, 4.0, 0.0]]"],
     "reference.schedule[1][0] is 1.0; allowed: > the previous row's 2"),
    ("remus-pitch-up", ["reference.schedule=[[0.0, 0.0, 0.0], [20.0, 4.0, 0.0]]"],
     "reference.schedule[1][0] is 20.0; allowed: >= 0 and < time.duration (10)"),
    ("remus-pitch-up", ["reference.schedule=[[0.0, 4.0]]"],
     "reference.schedule[0] is [0.0, 4.0]; allowed: 3"),
    ("remus-pitch-up", ["reference.schedule=[]"],
     "reference.schedule is []; allowed: a list of rows"),
    ("remus-pitch-up", ["reference.schedule=[[0.0, 20.0, 0.0]]"],
     "reference.schedule[0][1] is 20.0; allowed: within +-13.6 deg"),
    ("remus-pitch-up", ["reference.schedule=[[0.0, \"up\", 0.0]]"],
     "reference.schedule[0][1] is 'up'; allowed: a number"),
    ("remus-pitch-up", ["coefficient_set=final"],
     "coefficient_set is 'final'; allowed: 'adjusted' or"),
    ("remus-pitch-up", ["vehicle_coefficients.Q=1.0"], "unknown key 'vehicle_coefficients.Q'"),
    ("remus-pitch-up", ["initial.roll=1.0"], "unknown key 'initial.roll'"),
    ("remus-turning-circle", ["reference.rudder_deg=20.0"],
     "reference.rudder_deg is 20.0; allowed: within +-13.6 deg"),
    ("remus-turning-circle", ["reference.execute_s=2.03"],
     "reference.execute_s is 2.03; allowed: a multiple of the control period"),
    ("remus-zigzag", ["reference.check_deg=0.0"], "reference.check_deg is 0.0; allowed: > 0"),
    ("remus-zigzag", ["reference.rudder_deg=0.0"], "reference.rudder_deg is 0.0; allowed: not 0"),
    ("mbari-zigzag", ["coefficient_set=unadjusted"], "only with a vehicle whose file has"),
])
def test_bad_open_loop_input_is_one_line(tmp_path, capsys, name, sets, message):
    out = tmp_path / "out"
    args = ["run", str(ROOT / "scenarios" / f"{name}.toml"), "--out", str(out)]
    assert main([*args, *(a for s in sets for a in ("--set", s))]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()


def test_open_loop_has_no_batched_runs(capsys):
    assert main(["run", str(ROOT / "scenarios" / "remus-zigzag.toml"), "--runs", "2"]) == 2
    assert "--runs with reference.kind 'zigzag'" in capsys.readouterr().err


def test_diverging_open_loop_run_stops_cleanly(tmp_path, capsys):
    """MBARI 800 N light (B far above W) rises past the speed bound: exit 1, the results so
    far written, the summary saying where and why."""
    out = tmp_path / "out"
    path = ROOT / "scenarios" / "mbari-turning-circle.toml"
    raw = vehicle.read_vehicle_file("mbari")
    veh = vehicle.vehicle_from_table(raw, kn.read_contract(raw["structure"]).plant_parameters)
    light = veh.params["B"] + 20000.0
    assert main(["run", str(path), "--out", str(out), "--no-figures",
                 "--set", f"vehicle_coefficients.B={light}"]) == 1
    assert "stopped at t =" in capsys.readouterr().err
    doc = json.loads((out / "summary.json").read_text())
    assert doc["stopped"].startswith("stopped at t =")
    assert np.load(out / "trajectory.npz")["t"][-1] == pytest.approx(doc["sim_time_s"])


def test_initial_roll_enters_the_state():
    sc = scenario.load(ROOT / "scenarios" / "remus-steady.toml")
    _, inputs, _ = scenario.build(sc)
    z = CON.layout("z")
    assert inputs.z0[z.index("phi")] == pytest.approx(math.radians(-5.0))
    assert inputs.z0[z.index("u")] == pytest.approx(1.54)


def test_rudder_turn_sign_from_the_compiled_plant():
    """REMUS at 1.54 m/s: a positive rudder accelerates the yaw rate negative (to port,
    Fig. 8-2), a negative one positive; the sign is exactly +-1."""
    from agdi import manoeuvre

    x0 = packing.by_name(CON.layout("x"), {"u": 1.54})
    inputs = openloop.inputs(K, remus(), x0, np.zeros((2, 2)), 0.01)
    assert manoeuvre.rudder_turn_sign(K, inputs, 0.0, 10.0) == -1.0
    assert manoeuvre.rudder_turn_sign(K, inputs, 0.0, -10.0) == 1.0
