"""The compiled closed loop: behaviour on short runs, the constraint (12), divergence."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from agdi import driver, scenario
from agdi.cli import main
from derive import closed_loop
from derive.layers import NumpyBackend

ROOT = Path(__file__).resolve().parent.parent
STAIRCASE = ROOT / "scenarios" / "staircase.toml"


def run(overrides: list[str]) -> tuple[driver.Run, scenario.Scenario, dict]:
    sc = scenario.load(STAIRCASE, overrides)
    kernels, inputs, _ = scenario.build(sc)
    names = {n: i for i, n in enumerate(kernels.contract.layout("z").names)}
    return driver.run(kernels, inputs), sc, names


def test_step_kernel_matches_sympy_numerics():
    """The compiled step (the sample of each law, then RK4) equals the same layers
    lambdified by SymPy."""
    sc = scenario.load(ROOT / "scenarios" / "helix.toml", ["time.duration=10",
                                                            "time.transient=1"])
    kernels, inp, _ = scenario.build(sc)
    con = kernels.contract
    z_layout, ref_layout = con.layout("z"), con.layout("ref")
    bk = NumpyBackend()
    rng = np.random.default_rng(5)
    f = kernels.functions["step"]
    for code, law in enumerate(con.laws):
        loop = inp.loop.copy()
        loop[con.layout("loop").index("law")] = code
        ref = inp.reference[60].copy()
        ref[ref_layout.indices("schedule")] = rng.uniform(-0.3, 0.3, 2)
        for sample in (0.0, 1.0):
            z = inp.z0.copy()
            z[z_layout.indices("plant")] += rng.uniform(-0.1, 0.1, 12)
            z[z_layout.indices("actuator", "command")] = rng.uniform(-0.1, 0.1, 4)
            t = 3.0
            want = closed_loop.sample(bk, kernels.structure, law, z, ref, inp.gains, loop,
                                      inp.p_ctrl, t, inp.env) if sample else z
            want = closed_loop.advance(bk, kernels.structure, want, t, inp.dt, loop, inp.env,
                                       inp.p_plant)
            got = np.asarray(f(z, t, sample, inp.dt, ref, inp.gains, loop, inp.env,
                               inp.p_plant, inp.p_ctrl)).ravel()
            scale = np.maximum(np.abs(want), 1.0)
            assert np.max(np.abs(got - want) / scale) < 1e-12, (law, sample)
            if law == "open_loop" and sample:  # the command is the schedule, saturated
                limit = np.radians(15.0)
                np.testing.assert_allclose(got[z_layout.indices("command")],
                                           np.clip(ref[ref_layout.indices("schedule")],
                                                   -limit, limit), rtol=1e-15)


def test_short_staircase_errors_shrink_within_limits():
    """Two minutes of the staircase: both errors fall below a fifth of the step, and the
    gimbal stays inside +-15 deg."""
    r, _, i = run(["time.duration=120"])
    assert r.stopped is None
    e_y, e_z = r.z[:, i["y"]] - r.reference[:, 0], r.z[:, i["z"]] - r.reference[:, 1]
    assert abs(e_y[-1]) < 25.0 / 5 and abs(e_z[-1]) < 50.0 / 5
    assert abs(e_z[-1]) < abs(e_z[0]) and abs(e_y[-1]) < abs(e_y[0])
    deflection = np.abs(r.z[:, [i["delta_theta"], i["delta_psi"]]])
    assert deflection.max() <= np.radians(15.0) + 1e-12


def test_constraint_dynamics_is_realised_when_unsaturated(tmp_path):
    """(12): with a fast gimbal (servo 2 ms, no rate limit), the controller sampled at 200 Hz
    and the scaled inverse near the exact one (delta = A A* > 0.99), the sampled xi_i obeys
    xi'' + c_1 xi' + c_2 xi = 0: median residual under 5% of the size of its terms.
    At the defaults (10 Hz, 0.1 s servo) the held command and the servo lag keep it from
    holding this closely (docs/controller.md)."""
    vehicle = tmp_path / "fast.toml"
    vehicle.write_text((ROOT / "agdi" / "data" / "mbari.toml").read_text().replace(
        "gimbal_rate_limit_deg_s = 20.0", "gimbal_rate_limit_deg_s = 1000.0"))
    r, sc, i = run([f"vehicle={vehicle}", "time.duration=40", "time.dt=0.001",
                    "loop.servo_time_constant_s=0.002", "loop.control_rate_hz=200",
                    "reference.step_y=2", "reference.step_z=2", "controller.law=agdi_printed",
                    "controller.sliding_on_i=0",
                    "controller.sliding_on_o=0", "controller.gamma_i=1e-10"])
    every, T = 5, 0.005
    xi = r.z[1::every, i["xi_i"]]  # xi at each sample (diagnostics of the sample)
    c_1, c_2 = sc.data["controller"]["c_1"], sc.data["controller"]["c_2"]
    d1 = np.gradient(xi, T)
    d2 = np.gradient(d1, T)
    residual = d2 + c_1 * d1 + c_2 * xi
    size = np.abs(d2) + c_1 * np.abs(d1) + c_2 * np.abs(xi)
    cmd = r.z[1::every, [i["delta_theta_cmd"], i["delta_psi_cmd"]]]
    unsaturated = np.all(np.abs(cmd) < np.radians(15.0) * (1 - 1e-9), axis=1)
    t = r.t[:-1:every]
    use = unsaturated & (r.z[1::every, i["dsgi_i"]] > 0.99) & (xi > 1e-5) & (t > 1.0)
    assert use.sum() > 200
    assert np.median(np.abs(residual[use]) / size[use]) < 0.05


def test_diverging_run_stops_cleanly(tmp_path, capsys):
    """An unstable gain: the run stops with the time, the state and the cause, exit 1, and
    keeps what it computed up to there."""
    out = tmp_path / "out"
    code = main(["run", str(STAIRCASE), "--out", str(out), "--no-figures",
                 "--set", "controller.pos_c3=-2", "--set", "limits.error=100"])
    assert code == 1
    err = capsys.readouterr().err
    assert "stopped at t =" in err and "state:" in err and "beyond" in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stopped"].startswith("stopped at t =")
    data = np.load(out / "trajectory.npz")
    assert 0 < data["t"][-1] < 900.0
    assert np.all(np.isfinite(data["state"]))
    # the state printed is the last one kept, every plant entry and the deflections
    last = dict(zip(data["state_names"], data["state"][-1], strict=True))
    shown = err.split("state: ")[1].split(" (results")[0]
    assert shown.split(", ")[:3] == [f"{n}={last[n]:.4g}" for n in ("x", "y", "z")]
    assert shown.count("=") == 14 and "delta_psi=" in shown


def test_unprojected_outer_null_control_cancels_position_feedback():
    """(54) unprojected cancels A_o^+ B_o (docs/derivation.md): in a minute the depth error
    barely moves, while the projected default has more than halved it."""
    finals = {}
    for projected in (1, 0):
        r, _, i = run(["time.duration=60", "controller.law=agdi_printed",
                       f"controller.null_projected_o={projected}"])
        e_z = r.z[:, i["z"]] - r.reference[:, 1]
        finals[projected] = abs(e_z[-1]) / abs(e_z[0])
    assert finals[1] < 0.5 and finals[0] > 0.9


def test_chunk_kernel_equals_step_by_step():
    """The runtime's chunked run gives the same states as calling the step kernel per step,
    across a chunk boundary and a partial last chunk."""
    sc = scenario.load(ROOT / "scenarios" / "helix.toml", ["time.duration=30",
                                                            "time.transient=1"])
    kernels, inp, _ = scenario.build(sc)
    r = driver.run(kernels, inp)
    step = kernels.functions["step"]
    z = inp.z0.copy()
    for k in range(len(r.t) - 1):
        flag = 1.0 if k % inp.steps_per_sample == 0 else 0.0
        z = np.asarray(step(z, r.t[k], flag, inp.dt, inp.reference[k], inp.gains, inp.loop,
                            inp.env, inp.p_plant, inp.p_ctrl)).ravel()
        assert np.array_equal(z, r.z[k + 1]), k
