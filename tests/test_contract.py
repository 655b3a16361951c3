"""The contract between derive/ and agdi/: layouts, units and the packing of every port.

Each value a scenario or vehicle sets is packed by name and unit; these tests give every
entry a distinct value and read it back by name, so a swapped, mis-converted or mis-read
entry fails.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from agdi import contract, driver, packing, reference, scenario, vehicle
from agdi import kernels as kn
from agdi.errors import UserError
from derive import closed_loop, controller, export
from derive.symbols import FINS, RING_WING, STATE

ROOT = Path(__file__).resolve().parent.parent
HELIX = ROOT / "scenarios" / "helix.toml"
CON = kn.read_contract(RING_WING)


def test_layouts_in_the_manifest_are_those_of_derive():
    """What derive/ declares is what the manifest says and the runtime reads."""
    for name, layout in export.LAYOUTS.items():
        assert CON.layout(name) == layout, name
    assert CON.layout("z").names == closed_loop.Z_NAMES
    assert CON.layout("x").names == tuple(str(s) for s in STATE)
    assert CON.laws == closed_loop.LAWS
    assert CON.plant_parameters[:3] == ("rho", "g", "m")


def test_z_blocks_and_units():
    """z is the plant state, the gimbal, the held command, the filter, every law's controller
    states (printed, corrected, PID), the wave filter's (depth, then the water track's), the
    step shaping's and the diagnostics, in that order; SI units."""
    z = CON.layout("z")
    assert z.block_names == ("plant", "actuator", "command", "filter", "inner", "outer",
                             "observer", "attitude", "position", "adaptive", "surfaces",
                             "freeze_hold", "turn", "pid", "wave_filter", "water_notch",
                             "shaping", "diagnostics")
    units = dict(zip(z.names, (e.unit for e in z.entries), strict=True))
    assert [units[n] for n in ("x", "phi", "u", "p", "delta_psi", "psi_f_dot")] == \
        ["m", "rad", "m/s", "rad/s", "rad", "rad/s"]
    assert [units[n] for n in ("c_E", "I_theta", "I_y", "C_hat_psi", "C_hat_z", "s_theta",
                               "s_y", "pid_I_z", "pid_y_int")] == \
        ["m/s", "rad s", "m s", "rad/s^2", "m/s", "rad/s", "m", "rad", "s"]
    assert [units[n] for n in ("wf_q1", "wf_q2", "wn_q1_N", "wn_q1_D", "wn_q2_E")] == \
        ["m s^2", "m s", "m s", "m s", "m"]
    assert [units[n] for n in ("y_d_prev", "z_d_dot_prev", "o_y", "o_z_dot", "o_y_ddot")] == \
        ["m", "m/s", "m", "m/s", "m/s^2"]
    assert [units[n] for n in ("since_i", "since_o", "r_shown")] == ["s", "s", "rad/s"]
    assert list(z.block_range("actuator")) == [12, 13]


def distinct_scenario() -> scenario.Scenario:
    """The helix with a distinct value for every loop and water setting."""
    sets = ["loop.control_rate_hz=5", "time.dt=0.1", "loop.theta_max_deg=21",
            "loop.psi_max_deg=43", "loop.dtheta_max_deg=17", "loop.dpsi_max_deg=29",
            "loop.filter_omega=0.7", "loop.filter_zeta=0.9", "loop.servo_time_constant_s=0.3",
            "loop.wave_filter=1", "loop.wave_filter_width=0.45", "loop.wave_filter_depth=0.23",
            "environment.current_N=0.11", "environment.current_E=-0.13",
            "environment.current_D=0.017", "environment.wave_amplitude=0.8",
            "environment.wave_period=9.5", "environment.wave_direction_deg=75",
            "environment.wave_phase_deg=33", "controller.c_3=0.37", "controller.a_2=1.9",
            "controller.null_on_i=0", "loop.psi_widen_deg=7", "loop.psi_widen_rate_deg_s=5.5",
            "time.duration=1", "time.transient=0"]
    return scenario.load(HELIX, sets)


def test_loop_and_water_are_packed_by_name_in_si_units():
    """Each loop and water entry holds its scenario value, converted to the kernel's unit."""
    _, inp, _ = scenario.build(distinct_scenario())
    loop = dict(zip(CON.layout("loop").names, inp.loop, strict=True))
    env = dict(zip(CON.layout("env").names, inp.env, strict=True))
    assert loop["T_c"] == pytest.approx(0.2)
    assert loop["theta_max"] == pytest.approx(math.radians(21))
    assert loop["psi_max"] == pytest.approx(math.radians(43))
    assert loop["dtheta_max"] == pytest.approx(math.radians(17))
    assert loop["dpsi_max"] == pytest.approx(math.radians(29))
    assert loop["psi_widen"] == pytest.approx(math.radians(7))
    assert loop["psi_widen_rate"] == pytest.approx(math.radians(5.5))
    assert (loop["filter_omega"], loop["filter_zeta"]) == (0.7, 0.9)
    assert loop["servo_tau"] == 0.3
    assert (loop["wave_filter"], loop["wave_filter_width"], loop["wave_filter_depth"]) == \
        (1.0, 0.45, 0.23)
    assert loop["delta_max"] == pytest.approx(math.radians(15.0))   # the vehicle's limit
    assert loop["gimbal_rate"] == pytest.approx(math.radians(20.0))
    assert CON.laws[int(loop["law"])] == "agdi"
    assert (env["current_N"], env["current_E"], env["current_D"]) == (0.11, -0.13, 0.017)
    assert (env["wave_amplitude"], env["wave_period"]) == (0.8, 9.5)
    assert env["wave_direction"] == pytest.approx(math.radians(75))
    assert env["wave_phase"] == pytest.approx(math.radians(33))
    gains = dict(zip(CON.gains, inp.gains, strict=True))
    assert (gains["c_3"], gains["a_2"], gains["null_on_i"]) == (0.37, 1.9, 0.0)
    assert inp.steps_per_sample == 2


def test_unit_conversions():
    """deg -> rad, deg/s -> rad/s, Hz -> s; an unknown pair is refused."""
    assert packing.convert(180.0, "deg", "rad") == pytest.approx(math.pi)
    assert packing.convert(90.0, "deg/s", "rad/s") == pytest.approx(math.pi / 2)
    assert packing.convert(4.0, "Hz", "s") == 0.25
    assert packing.convert(3.0, "m", "m") == 3.0
    with pytest.raises(ValueError, match="no conversion"):
        packing.convert(1.0, "ft", "m")


def test_reference_is_packed_by_name():
    """The per-step input holds y_d, z_d and their rates by name; the schedule is zero."""
    sc = scenario.load(HELIX, ["time.duration=400", "time.transient=0"])
    _, inp, _ = scenario.build(sc)
    ref = CON.layout("ref")
    t = np.arange(inp.reference.shape[0]) * inp.dt
    cols = reference.helix(t, 30.0, 10.0, 200.0, math.pi / 2, 150.0, 200.0)
    for name in ("y_d", "z_d", "y_d_dot", "z_d_dot", "y_d_ddot", "z_d_ddot"):
        np.testing.assert_array_equal(inp.reference[:, ref.index(name)], cols[name])
    assert not inp.reference[:, ref.indices("schedule")].any()


def test_initial_state_starts_the_filter_and_command_at_the_attitude():
    """z(0): the vehicle at the given speed, depth, east, attitude; the command filter and
    the held attitude command at that attitude; nu small; everything else zero."""
    z = CON.layout("z")
    init = {"speed": 1.4, "depth": 3.0, "east": -2.0, "heading_deg": 20.0, "pitch_deg": -5.0,
            "roll_deg": 4.0}
    z0 = dict(zip(z.names, scenario.initial_state(z, init, np.zeros(3)), strict=True))
    assert (z0["u"], z0["z"], z0["y"]) == (1.4, 3.0, -2.0)
    for name in ("theta", "theta_f", "theta_cmd"):
        assert z0[name] == pytest.approx(math.radians(-5.0))
    for name in ("psi", "psi_f", "psi_cmd"):
        assert z0[name] == pytest.approx(math.radians(20.0))
    assert z0["phi"] == pytest.approx(math.radians(4.0))
    assert z0["nu_i"] == z0["nu_o"] == 1e-6
    set_ = {"u", "z", "y", "theta", "theta_f", "theta_cmd", "psi", "psi_f", "psi_cmd", "phi",
            "nu_i", "nu_o"}
    assert all(v == 0.0 for n, v in z0.items() if n not in set_)


def rotation_zyx(phi: float, theta: float, psi: float) -> np.ndarray:
    """Body to NED, yaw-pitch-roll (Fossen 2011, (2.18)), written out by hand."""
    cf, sf, ct, st, cp, sp_ = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                               math.cos(psi), math.sin(psi))
    return np.array([[cp * ct, -sp_ * cf + cp * st * sf, sp_ * sf + cp * cf * st],
                     [sp_ * ct, cp * cf + sf * st * sp_, -cp * sf + st * sp_ * cf],
                     [-st, ct * sf, ct * cf]])


@pytest.mark.parametrize("structure", [RING_WING, FINS])
def test_water_kernel_is_the_current_and_the_airy_wave_in_body_axes(structure):
    """The `water` kernel at t = 0: v_c = current + a w exp(-k z) [cos b cos f, sin b cos f,
    -sin f] (grad of the potential of derive/environment.py at x = y = 0; k = w^2 / g),
    rotated into the body axes, R^T v_c; at 5 m depth, turned, pitched and rolled."""
    k = kn.load_kernels(structure)
    a, period, beta, phase, g = 1.2, 7.0, math.radians(40.0), math.radians(70.0), 9.81
    current = np.array([0.1, -0.2, 0.05])
    env = packing.by_name(k.contract.layout("env"), {
        "current_N": current[0], "current_E": current[1], "current_D": current[2],
        "wave_amplitude": a, "wave_period": period, "wave_direction": beta,
        "wave_phase": phase})
    p = packing.by_name(k.contract.layout("p"), {"g": g})
    angles = (math.radians(5.0), math.radians(10.0), math.radians(30.0))
    x = packing.by_name(k.contract.layout("x"), {"z": 5.0, "phi": angles[0],
                                                  "theta": angles[1], "psi": angles[2]})
    omega = 2 * math.pi / period
    decay = a * omega * math.exp(-omega**2 / g * 5.0)
    ned = current + decay * np.array([math.cos(beta) * math.cos(phase),
                                      math.sin(beta) * math.cos(phase), -math.sin(phase)])
    got = np.asarray(k.functions["water"](x, 0.0, env, p), dtype=float).ravel()
    np.testing.assert_allclose(got, rotation_zyx(*angles).T @ ned, rtol=0, atol=1e-12)


def test_a_run_starts_at_cruise_through_the_water():
    """initial.speed is the surge through the water: nu(0) - nu_c(0) = [speed, 0, 0]. At the
    surface, heading north, under the 1.9 m, 8 s wave travelling north (phase 0) with a
    0.05 m/s cross current, u(0) = 1.5 + a w and v(0) = 0.05; in still water nu(0) is
    [speed, 0, 0] itself."""
    wave = ["environment.wave_amplitude=1.9", "environment.current_E=0.05"]
    for overrides, nu in ((wave, [1.5 + 1.9 * 2 * math.pi / 8, 0.05, 0.0]),
                          (["initial.speed=1.2"], [1.2, 0.0, 0.0])):
        sc = scenario.load(ROOT / "scenarios" / "staircase.toml", overrides)
        _, inputs, _ = scenario.build(sc)
        z0 = dict(zip(CON.layout("z").names, inputs.z0, strict=True))
        np.testing.assert_allclose([z0["u"], z0["v"], z0["w"]], nu, rtol=0, atol=1e-12)
    sc = scenario.load(ROOT / "scenarios" / "staircase.toml", [
        "environment.wave_amplitude=1.0", "environment.wave_direction_deg=200",
        "environment.wave_phase_deg=30", "environment.current_N=-0.3", "initial.depth=4",
        "initial.heading_deg=60", "initial.pitch_deg=-8"])
    # as given, and a seeded variant's (its wave phase drawn, its current turned)
    for k, inputs, _ in (scenario.build(sc),
                         scenario.build(scenario.with_seed(sc, 7), draw_disturbances=True)):
        z0 = inputs.z0
        x = z0[CON.layout("z").indices(*CON.layout("x").names)]
        water = np.asarray(k.functions["water"](x, 0.0, inputs.env, inputs.p_plant)).ravel()
        nu = z0[CON.layout("z").indices("u", "v", "w")]
        np.testing.assert_allclose(nu - water, [1.5, 0.0, 0.0], rtol=0, atol=1e-12)
        assert np.abs(water).min() > 0.01  # every axis moves with the water here


def test_seeded_variants_turn_the_current_and_draw_the_wave_phase():
    """draw_disturbances keeps the current's speed, turns it by up to 45 deg (a different
    turn per seed) and draws the wave phase; without it the water is the scenario's."""
    sc = scenario.load(HELIX, ["time.duration=1", "time.transient=0"])
    env_layout = CON.layout("env")
    turns, phases = [], []
    for seed in range(6):
        _, inp, _ = scenario.build(scenario.with_seed(sc, seed), draw_disturbances=True)
        env = dict(zip(env_layout.names, inp.env, strict=True))
        assert math.hypot(env["current_N"], env["current_E"]) == pytest.approx(math.hypot(0.1,
                                                                                          0.15))
        turn = math.atan2(env["current_E"], env["current_N"]) - math.atan2(0.15, 0.1)
        assert abs(turn) <= math.pi / 4 + 1e-12
        turns.append(turn)
        phases.append(env["wave_phase"])
    assert len(set(np.round(turns, 9))) == 6 and len(set(np.round(phases, 9))) == 6
    assert max(abs(t) for t in turns) > 0.05
    _, plain, _ = scenario.build(sc)
    env = dict(zip(env_layout.names, plain.env, strict=True))
    assert (env["current_N"], env["current_E"], env["wave_phase"]) == (0.1, 0.15, 0.0)


def test_turned_current():
    """A current turned by 90 deg about the vertical: north becomes east."""
    env = scenario.turned_current({"current_N": 0.3, "current_E": 0.0}, math.pi / 2)
    assert env["current_N"] == pytest.approx(0.0, abs=1e-15) and env["current_E"] == 0.3


def test_net_buoyancy_is_buoyancy_minus_weight(tmp_path):
    """B = m g + net_buoyancy: a positively buoyant vehicle has B > W."""
    path = tmp_path / "light.toml"
    text = Path(vehicle.vehicle_path("mbari")).read_text()
    path.write_text(text.replace("net_buoyancy = 0.0", "net_buoyancy = 7.0"))
    v = vehicle.load_vehicle(str(path), CON.plant_parameters)
    assert v.params["B"] - v.params["m"] * v.params["g"] == pytest.approx(7.0)


def limits() -> dict[str, float]:
    return {"speed": 10.0, "rate": 3.0, "error": 500.0}


@pytest.mark.parametrize("values, cause", [
    ({"q": 3.5}, "body rate 3.5 rad/s beyond 3 rad/s"),
    ({"p": -3.2}, "body rate 3.2 rad/s beyond 3 rad/s"),
    ({"r": 3.01}, "body rate 3.01 rad/s beyond 3 rad/s"),
    ({"u": 10.5}, "speed 10.5 m/s beyond 10 m/s"),
    ({"w": 8.0, "v": 8.0}, "speed 11.3 m/s beyond 10 m/s"),
    ({"z": 1000.0}, "tracking error 700 m beyond 500 m (the loop is not tracking: unstable "
                    "gains?)"),
    ({"y": 1100.0, "z": 310.0}, "tracking error 500.1 m beyond 500 m (the loop is not "
                                "tracking: unstable gains?)"),
    ({"theta": 1.6}, "pitch beyond 85 deg (Euler-angle singularity ahead)"),
    ({"theta": -1.6}, "pitch beyond 85 deg (Euler-angle singularity ahead)"),
    ({"r_d": math.nan}, "non-finite r_d (a singular or unstable controller)"),
    ({"u": math.inf, "v": math.nan, "w": math.nan, "p": math.nan, "q": math.nan,
      "r": math.nan, "x": math.nan}, "non-finite x, u, v, w, p, q (a singular or unstable "
                                     "controller)"),
])
def test_stop_rule(values, cause):
    """Each bound of the stop rule stops a run with its cause; the errors are taken from
    the reference (y_d = 600 m, z_d = 300 m here)."""
    z_layout, ref_layout = CON.layout("z"), CON.layout("ref")
    z = np.zeros((3, len(z_layout)))
    ref = np.zeros((3, len(ref_layout)))
    ref[:, ref_layout.index("y_d")], ref[:, ref_layout.index("z_d")] = 600.0, 300.0
    z[:, z_layout.index("y")], z[:, z_layout.index("z")] = 600.0, 300.0
    assert driver.divergence(z, ref, z_layout, ref_layout, limits()) is None
    for name, value in values.items():
        z[1, z_layout.index(name)] = value
    assert driver.divergence(z, ref, z_layout, ref_layout, limits()) == cause


@pytest.mark.parametrize("values", [
    {"u": 10.0}, {"q": 3.0}, {"y": 1100.0}, {"theta": driver.PITCH_LIMIT_RAD},
    {"u": 6.0, "v": 8.0},
])
def test_stop_rule_bounds_are_inclusive(values):
    """On a bound (speed 10 m/s, rate 3 rad/s, error 500 m, pitch 85 deg) a run goes on."""
    z_layout, ref_layout = CON.layout("z"), CON.layout("ref")
    z = np.zeros((2, len(z_layout)))
    ref = np.zeros((2, len(ref_layout)))
    ref[:, ref_layout.index("y_d")] = 600.0
    z[:, z_layout.index("y")] = 600.0
    for name, value in values.items():
        z[1, z_layout.index(name)] = value
    assert driver.divergence(z, ref, z_layout, ref_layout, limits()) is None


def test_a_run_stops_at_the_first_bad_step_of_a_later_chunk():
    """On the first level from the start, the staircase's second level at t = 300 s (in the
    twelfth chunk) puts the error at 55.9 m, beyond a 40 m bound: the run stops at that very
    step and keeps it."""
    sc = scenario.load(ROOT / "scenarios" / "staircase.toml",
                       ["initial.east=25", "initial.depth=50", "limits.error=40",
                        "time.duration=400"])
    k, inputs, _ = scenario.build(sc)
    run = driver.run(k, inputs)
    assert run.stopped.startswith("stopped at t = 300.000 s: tracking error 55.9")
    assert run.t[-1] == pytest.approx(300.0) and len(run.t) == 3001
    assert run.z.shape == (3001, len(CON.layout("z")))


def test_manifest_records_the_generated_files():
    """The manifest holds each generated file's sha256; verify passes on the committed tree."""
    for structure in (RING_WING, FINS):
        con = kn.read_contract(structure)
        for kind in ("c", "vm"):
            con.verify(kind)
        assert con.path("c").name == f"agdi_{structure}_kernels.c"


@pytest.mark.parametrize("damage", ["", "{", '{"structure": 3}', "\xff\xfe"])
def test_damaged_manifest_is_one_line_naming_the_file(tmp_path, damage):
    """An empty, truncated or wrong manifest: a UserError naming the file and the fix."""
    folder = tmp_path / RING_WING
    folder.mkdir()
    (folder / "manifest.json").write_bytes(damage.encode("latin-1"))
    with pytest.raises(UserError) as err:
        contract.read(folder)
    assert "manifest.json" in str(err.value) and "agdi generate" in str(err.value)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("kernel", ["step", "chunk", "plant", "mass_inverse", "water"])
def test_manifest_without_a_kernel_the_runtime_calls_is_one_line(tmp_path, kernel):
    """A manifest lacking one of the kernels the runtime calls (the `water` kernel of the
    start through the water among them) is refused when read, in one line naming the file,
    not when a run first needs it."""
    doc = json.loads((kn.generated_root() / RING_WING / "manifest.json").read_text())
    del doc["functions"][kernel]
    folder = tmp_path / RING_WING
    folder.mkdir()
    (folder / "manifest.json").write_text(json.dumps(doc))
    with pytest.raises(UserError) as err:
        contract.read(folder)
    assert "manifest.json" in str(err.value) and "\n" not in str(err.value)


def test_manifest_of_another_structure_is_refused(tmp_path):
    """A folder whose manifest is for another structure is not used."""
    folder = tmp_path / FINS
    folder.mkdir()
    doc = json.loads((CON.folder / "manifest.json").read_text())
    (folder / "manifest.json").write_text(json.dumps(doc))
    with pytest.raises(UserError, match="is for structure 'thrust_vector_ring_wing'"):
        contract.read(folder)


def test_gain_layout_marks_the_flags():
    """The variant switches of every law are flags in the contract, a block of gains per law
    or loop; the scenario checks the flags to {0, 1}."""
    gains = CON.layout("gains")
    flags = {e.name for e in gains.entries if e.unit == "flag"}
    assert flags == set(closed_loop.FLAGS)
    assert set(controller.FLAGS) < flags and {"att_adapt", "pos_sliding", "pid_ff"} < flags
    assert gains.block_names == ("printed", "observer", "attitude", "position", "adaptation",
                                 "pid")
    assert gains.block_names_of("printed") == controller.GAIN_NAMES


def test_by_name_fills_defaults_and_refuses_unknown_names():
    """by_name: floats in layout order, the default where no value is given, and a name the
    layout lacks is an error that names it."""
    layout = CON.layout("x")
    out = packing.by_name(layout, {"u": 1, "q": 2}, default=-1.0)
    assert out.dtype == np.float64
    assert out[layout.index("u")] == 1.0 and out[layout.index("q")] == 2.0
    assert np.count_nonzero(out == -1.0) == 10
    with pytest.raises(KeyError, match="has no entries \\['speed'\\]"):
        packing.by_name(layout, {"speed": 1.0})


def test_pack_needs_a_source_for_every_entry():
    """A layout entry without a source cannot be packed from user values."""
    with pytest.raises(ValueError, match=r"x\.x has no source to pack from"):
        packing.pack(CON.layout("x"), {})


def test_trajectory_arrays_name_their_columns():
    """trajectory.npz: state and delta are the plant and actuator blocks, controller_states
    every other block of z, each with the names of its columns."""
    from agdi import trajectory

    z_layout, ref_layout = CON.layout("z"), CON.layout("ref")
    rng = np.random.default_rng(0)
    run = driver.Run(t=np.arange(4.0), z=rng.normal(size=(4, len(z_layout))),
                     reference=rng.normal(size=(4, len(ref_layout))), stopped=None, wall_s=0.0)
    d = trajectory.arrays(run, z_layout, ref_layout)
    others = [n for b in z_layout.block_names if b not in ("plant", "actuator")
              for n in z_layout.block_names_of(b)]
    assert list(d["controller_states_names"]) == others
    np.testing.assert_array_equal(d["controller_states"], run.z[:, z_layout.indices(*others)])
    assert list(d["state_names"]) == list(z_layout.block_names_of("plant"))
    assert list(d["delta_names"]) == ["delta_theta", "delta_psi"]
    np.testing.assert_array_equal(trajectory.column(d, "state", "q"),
                                  run.z[:, z_layout.index("q")])
    np.testing.assert_array_equal(trajectory.column(d, "reference", "z_d"),
                                  run.reference[:, ref_layout.index("z_d")])
    np.testing.assert_array_equal(trajectory.column(d, "attitude_ref", "psi_f"),
                                  run.z[:, z_layout.index("psi_f")])
    assert trajectory.columns(d, "delta_cmd", "delta_psi_cmd").shape == (4, 1)


# The loop and water ports as the derivation declares them: entry, its SI unit in the
# kernels, the scenario (or vehicle) key it is read from and that key's unit. Typed here
# once more on purpose: a check of derive/, which writes them into the manifest.
DERIVED_PORTS = {
    "env": [
        ("current_N", "m/s", "environment.current_N", "m/s"),
        ("current_E", "m/s", "environment.current_E", "m/s"),
        ("current_D", "m/s", "environment.current_D", "m/s"),
        ("wave_amplitude", "m", "environment.wave_amplitude", "m"),
        ("wave_period", "s", "environment.wave_period", "s"),
        ("wave_direction", "rad", "environment.wave_direction_deg", "deg"),
        ("wave_phase", "rad", "environment.wave_phase_deg", "deg")],
    "loop": [
        ("T_c", "s", "loop.control_rate_hz", "Hz"),
        ("delta_max", "rad", "vehicle.max_deflection", "rad"),
        ("gimbal_rate", "rad/s", "vehicle.deflection_rate_limit", "rad/s"),
        ("servo_tau", "s", "loop.servo_time_constant_s", "s"),
        ("theta_max", "rad", "loop.theta_max_deg", "deg"),
        ("dive_max", "rad", "loop.dive_max_deg", "deg"),
        ("psi_max", "rad", "loop.psi_max_deg", "deg"),
        ("psi_widen", "rad", "loop.psi_widen_deg", "deg"),
        ("psi_widen_rate", "rad/s", "loop.psi_widen_rate_deg_s", "deg/s"),
        ("psi_dive", "flag", "loop.psi_dive", "flag"),
        ("dtheta_max", "rad", "loop.dtheta_max_deg", "deg"),
        ("dpsi_max", "rad", "loop.dpsi_max_deg", "deg"),
        ("filter_omega", "rad/s", "loop.filter_omega", "rad/s"),
        ("filter_zeta", "1", "loop.filter_zeta", "1"),
        ("wave_filter", "flag", "loop.wave_filter", "flag"),
        ("wave_filter_width", "1", "loop.wave_filter_width", "1"),
        ("wave_filter_depth", "1", "loop.wave_filter_depth", "1"),
        ("law", "code", "controller.law", "law")],
}


def test_derived_loop_and_water_ports_name_their_units_and_sources():
    """derive/'s layouts of the loop and water ports, entry by entry."""
    from derive import discrete, environment

    for layout in (environment.ENV_LAYOUT, discrete.LOOP_LAYOUT):
        got = [(e.name, e.unit, e.source, e.source_unit) for e in layout.entries]
        assert got == DERIVED_PORTS[layout.name], layout.name
