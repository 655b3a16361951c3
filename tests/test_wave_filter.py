"""derive/wave_filter.py: the notch on the position feedback, against hand-written formulas,
and in closed loop."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from agdi import driver, runner, scenario, trajectory
from agdi.errors import UserError
from derive import closed_loop, environment, wave_filter
from derive.layers import NumpyBackend
from derive.outer_loop import REF_O

ROOT = Path(__file__).resolve().parent.parent
BK = NumpyBackend()
G = 9.81


def test_notch_is_unit_at_rest_and_its_depth_at_the_encounter_frequency():
    """q' = A q + B e, e_f = e + C q (one axis) is the notch
    (s^2 + 2 zeta_z w s + w^2) / (s^2 + 2 zeta_p w s + w^2), by hand."""
    s, w, zz, zp = sp.symbols("s omega zeta_z zeta_p", positive=True)
    e, q1, q2 = sp.symbols("e q1 q2")
    rates = sp.Matrix(wave_filter.notch_rates(e, q1, q2, w, zp))
    A, B = rates.jacobian([q1, q2]), rates.diff(e)
    C = sp.Matrix([wave_filter.notch_correction(q2, w, zz, zp)]).jacobian([q1, q2])
    H = 1 + (C * (s * sp.eye(2) - A).inv() * B)[0]
    by_hand = (s**2 + 2 * zz * w * s + w**2) / (s**2 + 2 * zp * w * s + w**2)
    assert sp.simplify(H - by_hand) == 0
    assert sp.simplify(H.subs(s, 0)) == 1


def _flow_env(period: float, direction_deg: float, amplitude: float = 0.5) -> np.ndarray:
    values = {"wave_amplitude": amplitude, "wave_period": period,
              "wave_direction": math.radians(direction_deg)}
    return np.array([values.get(n, 0.0) for n in environment.ENV_NAMES])


def _state(speed: float, heading_deg: float) -> np.ndarray:
    values = {"u": speed, "psi": math.radians(heading_deg), "z": 10.0}
    return np.array([values.get(str(n), 0.0) for n in closed_loop.STATE])


@pytest.mark.parametrize("heading, factor", [(0.0, -1.0), (180.0, 1.0), (90.0, 0.0)])
def test_encounter_frequency_is_the_wave_seen_from_the_moving_vehicle(heading, factor):
    """w_e = |w - w^2 U cos(chi - beta) / g|: following, head and beam seas of an 8 s
    wave towards north, the vehicle at 1.5 m/s."""
    omega_e = sp.lambdify([closed_loop.STATE, environment.ENV, environment.PARAM["g"]],
                          wave_filter.encounter_frequency())
    omega = 2 * math.pi / 8.0
    got = omega_e(_state(1.5, heading), _flow_env(8.0, 0.0), G)
    assert got == pytest.approx(omega + factor * omega**2 * 1.5 / G, rel=1e-12)


def _call(on: float, amplitude: float, q: np.ndarray) -> dict[str, np.ndarray]:
    layer = closed_loop.layers()["wave_filter"]
    loop = {n: 0.0 for n in closed_loop.LOOP_NAMES} | {
        "T_c": 0.1, "wave_filter": on, "wave_filter_width": 0.3, "wave_filter_depth": 0.1}
    ref = np.array([1.0, 12.0, 0.0, 0.0, 0.0, 0.0])  # y_d, z_d, their rates
    return BK.call(layer, x=_state(1.5, 0.0), ref=ref, q=q,
                   env=_flow_env(8.0, 0.0, amplitude), g=np.array([G]),
                   loop=np.array([loop[n] for n in closed_loop.LOOP_NAMES]))


def test_filter_off_or_in_still_water_passes_the_reference_and_holds_its_states():
    q = np.array([0.3, -0.2])
    for on, amplitude in ((0.0, 0.5), (1.0, 0.0)):
        out = _call(on, amplitude, q)
        np.testing.assert_array_equal(out["ref_seen"], [1.0, 12.0, 0.0, 0.0, 0.0, 0.0])
        np.testing.assert_array_equal(out["q_next"], q)
    assert len(REF_O) == 6


def test_filter_on_shifts_the_depth_reference_and_steps_its_states_by_euler():
    """z_d - 2 (zeta_z - zeta_p) w_e q2, y_d and the rates untouched; q + T q'."""
    q1, q2 = 0.3, -0.2
    out = _call(1.0, 0.5, np.array([q1, q2]))
    omega = 2 * math.pi / 8.0
    w_e = omega - omega**2 * 1.5 / G
    zeta_p, zeta_z = 0.3, 0.03
    error = 10.0 - 12.0  # the vehicle at z = 10 m
    assert out["ref_seen"][1] == pytest.approx(12.0 - 2 * (zeta_z - zeta_p) * w_e * q2,
                                               rel=1e-12)
    np.testing.assert_array_equal(out["ref_seen"][[0, 2, 3, 4, 5]], [1.0, 0, 0, 0, 0])
    np.testing.assert_allclose(out["q_next"], [
        q1 + 0.1 * q2, q2 + 0.1 * (error - w_e**2 * q1 - 2 * zeta_p * w_e * q2)], rtol=1e-12)


def _call_water(on: float, amplitude: float, w: np.ndarray, q: np.ndarray, t: float = 1.0
                ) -> dict[str, np.ndarray]:
    layer = closed_loop.layers()["water_notch"]
    loop = {n: 0.0 for n in closed_loop.LOOP_NAMES} | {
        "T_c": 0.1, "wave_filter": on, "wave_filter_width": 0.3, "wave_filter_depth": 0.1}
    return BK.call(layer, t=np.array([t]), x=_state(1.5, 0.0), w=w, q=q,
                   env=_flow_env(8.0, 0.0, amplitude),
                   g=np.array([G]), loop=np.array([loop[n] for n in closed_loop.LOOP_NAMES]))


def test_water_notch_is_the_depth_notch_on_each_axis_of_the_measurement():
    """steady_k = w_k + 2 (zeta_z - zeta_p) w_e q2_k and q_k + T q_k' per NED axis, q1 of
    N, E, D first; off (the switch or still water) the measurement as it is, the states
    held."""
    w, q = np.array([0.4, -0.3, 0.12]), np.array([0.3, -0.2, 0.1, -0.05, 0.07, 0.02])
    for on, amplitude in ((0.0, 0.5), (1.0, 0.0)):
        out = _call_water(on, amplitude, w, q)
        np.testing.assert_array_equal(out["steady"], w)
        np.testing.assert_array_equal(out["q_next"], q)
    out = _call_water(1.0, 0.5, w, q)
    omega = 2 * math.pi / 8.0
    w_e = omega - omega**2 * 1.5 / G
    zeta_p, zeta_z = 0.3, 0.03
    q1, q2 = q[:3], q[3:]
    np.testing.assert_allclose(out["steady"], w + 2 * (zeta_z - zeta_p) * w_e * q2, rtol=1e-12)
    np.testing.assert_allclose(out["q_next"], np.concatenate([
        q1 + 0.1 * q2, q2 + 0.1 * (w - w_e**2 * q1 - 2 * zeta_p * w_e * q2)]), rtol=1e-12)


def test_water_notch_starts_at_the_steady_state_of_its_first_measurement():
    """At the first sample (t < T_c / 2) the states become q1 = w / w_e^2, q2 = 0 whatever
    they were, so the output is the measurement and the states stay (the Euler step of
    the steady state is 0); from the second sample on the states given are stepped; off,
    the states are held at the first sample too."""
    w, q = np.array([0.4, -0.3, 0.12]), np.array([0.3, -0.2, 0.1, -0.05, 0.07, 0.02])
    omega = 2 * math.pi / 8.0
    w_e = omega - omega**2 * 1.5 / G
    first = _call_water(1.0, 0.5, w, q, t=0.0)
    np.testing.assert_allclose(first["steady"], w, rtol=1e-12)
    np.testing.assert_allclose(first["q_next"], np.concatenate([w / w_e**2, np.zeros(3)]),
                               rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(_call_water(1.0, 0.5, w, q, t=0.04)["q_next"], first["q_next"],
                               rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(_call_water(1.0, 0.5, w, q, t=0.1)["q_next"],
                                  _call_water(1.0, 0.5, w, q)["q_next"])
    np.testing.assert_array_equal(_call_water(0.0, 0.5, w, q, t=0.0)["q_next"], q)


def test_a_current_there_at_the_start_does_not_ring_the_notch():
    """MBARI staircase in a 0.5 m/s cross current and a 0.1 m wave: the law's east current
    at 5 s through the notch is the low-pass's alone (loop.wave_filter = 0: 0.197 m/s
    measured; 0.199 with the notch started at its steady state, 0.157 started from 0)."""
    def estimate(sets: list[str]) -> float:
        sc = scenario.load(ROOT / "scenarios" / "staircase.toml",
                           ["environment.current_E=0.5", "environment.wave_amplitude=0.1",
                            "time.duration=6", *sets])
        k, inputs, _ = scenario.build(sc)
        run = driver.run(k, inputs)
        c_E = run.z[:, k.contract.layout("z").index("c_E")]
        return float(c_E[np.searchsorted(run.t, 5.0)])

    assert estimate(["loop.wave_filter=1"]) == pytest.approx(
        estimate(["loop.wave_filter=0"]), abs=0.01)


def test_water_notch_passes_a_steady_current_and_cuts_the_wave():
    """Driven at the control rate by a steady 0.3 m/s plus a 0.15 m/s swing at the
    encounter frequency on one axis, the notch's output keeps the 0.3 m/s and passes at
    most a tenth of the swing (its designed depth, 0.1; the forward Euler step at the
    control rate makes it deeper: 0.017 of the swing measured), and all of a swing at a
    tenth of that frequency (a current that changes slowly)."""
    omega = 2 * math.pi / 8.0
    w_e = omega - omega**2 * 1.5 / G
    q, out = np.zeros(6), []
    for n in range(3000):
        w = np.array([0.0, 0.0, 0.3 + 0.15 * math.sin(w_e * 0.1 * n)])
        step = _call_water(1.0, 0.5, w, q)
        q = step["q_next"]
        out.append(step["steady"][2])
    tail = np.array(out[-1000:])
    assert tail.mean() == pytest.approx(0.3, abs=2e-3)
    assert 0.5 * np.ptp(tail) < 0.1 * 0.15
    q, slow = np.zeros(6), []
    for n in range(6000):
        step = _call_water(1.0, 0.5, np.array([0.15 * math.sin(0.1 * w_e * 0.1 * n), 0, 0]), q)
        q = step["q_next"]
        slow.append(step["steady"][0])
    assert 0.5 * np.ptp(slow[-3000:]) == pytest.approx(0.15, rel=0.05)


def test_the_steady_current_keeps_the_wave_out_with_the_filter():
    """REMUS staircase in a 0.35 m wave, the law's vertical current over 100-150 s at 10 m:
    the low-pass alone (loop.wave_filter = 0) lets the orbital heave through (0.042 m/s
    peak to peak measured); through the notch under 0.005 m/s (0.0019 measured)."""
    def swing(sets: list[str]) -> float:
        sc = scenario.load(ROOT / "scenarios" / "remus-staircase.toml",
                           ["environment.wave_amplitude=0.35", "time.duration=150", *sets])
        k, inputs, _ = scenario.build(sc)
        run = driver.run(k, inputs)
        c_D = run.z[:, k.contract.layout("z").index("c_D")]
        return float(np.ptp(c_D[run.t >= 100.0]))

    assert swing(["loop.wave_filter=1"]) < 0.005
    assert swing(["loop.wave_filter=0"]) > 0.02


def _run(sets: list[str]) -> tuple[dict, np.ndarray]:
    sc = scenario.load(ROOT / "scenarios" / "remus-helix.toml", sets)
    k, inputs, facts = scenario.build(sc)
    run = driver.run(k, inputs)
    arrays = trajectory.arrays(run, k.contract.layout("z"), k.contract.layout("ref"))
    return runner.summary_of(sc, run, arrays, facts, k.mode), run.z


def test_in_still_water_the_filter_changes_nothing():
    _, off = _run(["time.duration=300", "loop.wave_filter=0"])
    _, on = _run(["time.duration=300", "loop.wave_filter=1"])
    np.testing.assert_array_equal(on, off)


def test_in_a_wave_the_filter_keeps_the_wave_out_of_the_helix():
    """The REMUS helix in a 0.5 m wave (docs/comparison.md: 0.203 m without, 0.162 m with)."""
    wave = ["environment.wave_amplitude=0.5"]
    off, _ = _run([*wave, "loop.wave_filter=0"])
    on, _ = _run([*wave, "loop.wave_filter=1"])
    assert on["rms_error_m"]["3d"] < 0.85 * off["rms_error_m"]["3d"]


def test_a_control_rate_too_slow_for_the_notch_is_refused():
    sets = ["environment.wave_amplitude=0.5", "environment.wave_period=1.0",
            "loop.wave_filter=1"]
    with pytest.raises(UserError, match=r"loop.control_rate_hz is 10.0; allowed: > 13.2\d* Hz "
                                        r"with loop.wave_filter = 1"):
        scenario.load(ROOT / "scenarios" / "staircase.toml", sets)
    scenario.load(ROOT / "scenarios" / "staircase.toml", [*sets[:2], "loop.wave_filter=0"])


def test_the_rate_check_takes_the_vehicles_gravity(tmp_path):
    """The encounter frequency's bound w (1 + w U / g) with the vehicle file's g: at half
    the g (a made-up vehicle) the 1 s wave needs 6.28 (1 + 6.28 x 5 / 4.905) / 2 = 23.3 Hz."""
    text = (ROOT / "agdi" / "data" / "mbari.toml").read_text()
    assert "\ng = 9.81 " in text
    (tmp_path / "light.toml").write_text(text.replace("\ng = 9.81 ", "\ng = 4.905 ", 1))
    sets = [f"vehicle={tmp_path / 'light.toml'}", "environment.wave_amplitude=0.5",
            "environment.wave_period=1.0", "loop.wave_filter=1"]
    fast = ["loop.control_rate_hz=20", "time.dt=0.05"]  # above the 13.2 Hz of g = 9.81
    with pytest.raises(UserError, match=r"allowed: > 23.2\d* Hz with loop.wave_filter = 1"):
        scenario.load(ROOT / "scenarios" / "staircase.toml", [*sets, *fast])
    scenario.load(ROOT / "scenarios" / "staircase.toml", [*sets[1:], *fast])


def test_the_filter_is_on_by_default_for_every_vehicle():
    """The default judged on held-out set J (docs/comparison.md, "The wave filter")."""
    for name in ("helix.toml", "remus-helix.toml"):
        assert scenario.load(ROOT / "scenarios" / name).data["loop"]["wave_filter"] == 1.0
