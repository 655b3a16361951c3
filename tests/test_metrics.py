"""Run metrics on trajectories whose answers are known: errors, settling, saturation."""

from __future__ import annotations

import numpy as np
import pytest

from agdi import metrics

STATE = np.array(["x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"])


def trajectory(t: np.ndarray, y: np.ndarray, z: np.ndarray, y_d: np.ndarray, z_d: np.ndarray,
               delta_cmd: np.ndarray | None = None) -> dict[str, np.ndarray]:
    state = np.zeros((t.size, 12))
    state[:, 0], state[:, 1], state[:, 2] = 1.5 * t + 7.0, y, z
    cmd = np.zeros((t.size, 2)) if delta_cmd is None else delta_cmd
    return {"t": t, "state": state, "state_names": STATE,
            "reference": np.column_stack([1.5 * t + 7.0, y_d, z_d]),
            "reference_names": np.array(["x", "y_d", "z_d"]),
            "delta": np.clip(cmd, -0.2, 0.2), "delta_names": np.array(["delta_theta",
                                                                        "delta_psi"]),
            "delta_cmd": cmd}


def step_response(t: np.ndarray, t_settle: float, size: float) -> np.ndarray:
    """Reaches size * (1 - 0.021) just before t_settle and size * (1 - 0.019) at it."""
    return np.where(t < t_settle, size * (1 - 0.021) * t / t_settle, size * (1 - 0.019))


def test_settling_time_is_the_entry_into_the_two_percent_band():
    """A response that enters the 2% band at 40 s (y) and 70 s (z) and stays: those times;
    a 20% band would have been entered at once."""
    t = np.arange(0, 300, 0.1)
    d = trajectory(t, step_response(t, 40.0, 25.0), step_response(t, 70.0, 50.0),
                   np.full(t.size, 25.0), np.full(t.size, 50.0))
    (entry,) = metrics.settling_times(d, 300.0, 1)
    assert entry["y"] == pytest.approx(40.0) and entry["z"] == pytest.approx(70.0)
    assert metrics.SETTLING_BAND == 0.02


def test_settling_never_when_the_band_is_left_at_the_end():
    """An error of 2.1% of the step at the end: never settled (None)."""
    t = np.arange(0, 100, 0.1)
    d = trajectory(t, np.full(t.size, 25.0 * 0.979), np.full(t.size, 50.0),
                   np.full(t.size, 25.0), np.full(t.size, 50.0))
    (entry,) = metrics.settling_times(d, 100.0, 1)
    assert entry["y"] is None and entry["z"] == 0.0


def test_settling_of_later_steps_uses_their_own_size_and_start():
    """Step 2 (from 25 to 35 m) settles 10 s after its start at t = 100 s."""
    t = np.arange(0, 200, 0.1)
    y_d = np.where(t < 100, 25.0, 35.0)
    y = np.where(t < 100, 25.0, np.where(t < 110, 30.0, 35.0))
    d = trajectory(t, y, np.zeros(t.size), y_d, np.zeros(t.size))
    first, second = metrics.settling_times(d, 100.0, 2)
    assert first["y"] == 0.0 and second["y"] == pytest.approx(10.0)
    assert second["t_step_s"] == 100.0


def test_saturated_fraction_counts_commands_at_the_limit():
    """Commands at the limit count; at half or 99.9% of it they do not."""
    t = np.arange(10.0)
    cmd = np.zeros((10, 2))
    cmd[0, 0], cmd[1, 1], cmd[2, 0] = 0.2, -0.2, 0.1
    cmd[3, 1] = 0.2 * 0.999
    d = trajectory(t, np.zeros(10), np.zeros(10), np.zeros(10), np.zeros(10), cmd)
    doc = metrics.summarize(d, 0.0, 0.2)
    assert doc["saturated_fraction"] == pytest.approx(0.2)
    assert doc["max_abs_deflection_deg"]["theta"] == pytest.approx(np.degrees(0.2))


def test_errors_after_the_transient():
    """RMS and max of e_y, e_z and their norm, over t >= transient only."""
    t = np.arange(0, 10, 1.0)
    y = np.where(t < 5, 100.0, 3.0)
    z = np.where(t < 5, 100.0, 4.0)
    d = trajectory(t, y, z, np.zeros(10), np.zeros(10))
    doc = metrics.summarize(d, 5.0, 0.2)
    assert doc["rms_error_m"] == {"y": 3.0, "z": 4.0, "3d": 5.0}
    assert doc["max_error_m"]["3d"] == 5.0
    assert doc["along_track_m"] == pytest.approx(13.5)


def staircase_response(t: np.ndarray, levels: list[float], period: float,
                       settle: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """A reference of `levels` held `period` each and a response that sits on the previous
    level at each step's first sample, then 3% short of the new level until settle[j]
    after the step, then exactly on it."""
    ref = np.array(levels)[np.minimum((t // period).astype(int), len(levels) - 1)]
    y = ref.copy()
    for j, (level, after) in enumerate(zip(levels, settle, strict=True)):
        before = levels[j - 1] if j else 0.0
        start = j * period
        moving = (t >= start) & (t < start + after)
        y[moving] = level - 0.03 * (level - before)
        y[t == start] = before
    return y, ref


def test_settling_of_each_level_of_a_three_step_staircase():
    """Three levels, each with its own size and settling time; the first sample after each
    step (still on the old level) counts as outside the band."""
    t = np.round(np.arange(0, 300, 0.1), 10)
    y, y_d = staircase_response(t, [25.0, 35.0, 5.0], 100.0, [30.0, 40.0, 12.3])
    z, z_d = staircase_response(t, [50.0, 100.0, 150.0], 100.0, [70.0, 20.0, 0.1])
    entries = metrics.settling_times(trajectory(t, y, z, y_d, z_d), 100.0, 3)
    assert [e["step"] for e in entries] == [1, 2, 3]
    assert [e["t_step_s"] for e in entries] == [0.0, 100.0, 200.0]
    assert [e["y"] for e in entries] == [30.0, 40.0, 12.3]
    assert [e["z"] for e in entries] == [70.0, 20.0, 0.1]


def test_settling_reports_levels_a_stopped_run_did_not_reach():
    """A run that stopped at 150 s of a three-level staircase: the third level has no
    settling time for either axis."""
    t = np.round(np.arange(0, 150, 0.1), 10)
    y, y_d = staircase_response(t, [25.0, 35.0, 45.0], 100.0, [30.0, 30.0, 1.0])
    entries = metrics.settling_times(trajectory(t, y, y, y_d, y_d), 100.0, 3)
    assert entries[1]["y"] == 30.0
    assert entries[2] == {"step": 3, "t_step_s": 200.0, "y": None, "z": None}


def test_settling_needs_the_dwell_before_the_level_ends():
    """Entered 89 s into a 100 s level (in the band for 10.9 s, past the dwell of a tenth of
    the level): settled at 89 s; entered at 91 s (8.9 s before the last sample): not shown
    to settle (None), as an error that swings through the band with a wave and is inside it
    when the level ends. With no dwell, the last entry."""
    t = np.round(np.arange(0, 100, 0.1), 10)
    level = np.full(t.size, 25.0)
    early, late = (np.where(t < entry, 24.0, 25.0) for entry in (89.0, 91.0))
    d = trajectory(t, early, late, level, level)
    (entry,) = metrics.settling_times(d, 100.0, 1)
    assert entry["y"] == 89.0 and entry["z"] is None
    assert metrics.SETTLING_DWELL == 0.1
    assert metrics.settling_times(d, 100.0, 1, dwell=0.0)[0]["z"] == 91.0


def test_settling_dwell_counts_in_a_stopped_runs_last_level():
    """A run that stopped 5 s after its second level settled: the level is not shown to
    settle (None), its first level (settled with 70 s to spare) is."""
    t = np.round(np.arange(0, 145, 0.1), 10)
    y, y_d = staircase_response(t, [25.0, 35.0], 100.0, [30.0, 40.0])
    first, second = metrics.settling_times(trajectory(t, y, y, y_d, y_d), 100.0, 2)
    assert first["y"] == 30.0 and second["y"] is None


def test_level_residual_is_the_largest_error_over_the_levels_last_tenth():
    """A level of 100 s whose error swings +-0.3 m with an 8 s period about 25 m after 20 s,
    and is 2 m off before: the residual is 0.3 m (the swing over 90-100 s), not the 2 m of
    the level's start; the swing exceeds the 2% band (0.5 m) nowhere, so it also settles.
    The second level's error, 1 m until 95 s and then 0, leaves a residual of 1 m; a level
    the run did not reach, None."""
    t = np.round(np.arange(0, 200, 0.1), 10)
    y_d = np.where(t < 100, 25.0, 35.0)
    swing = 0.3 * np.sin(2 * np.pi * t / 8.0 + 0.4)
    y = np.where(t < 20, 23.0, 25.0 + swing)
    y = np.where(t >= 100, np.where(t < 195, 34.0, 35.0), y)
    d = trajectory(t, y, np.zeros(t.size), y_d, np.zeros(t.size))
    first, second, third = metrics.level_residuals(d, 100.0, 3)
    assert first["y"] == pytest.approx(np.abs(swing[(t >= 90) & (t < 100)]).max())
    assert first["y"] == pytest.approx(0.3, abs=1e-3) and first["z"] == 0.0
    assert second == {"step": 2, "y": 1.0, "z": 0.0}
    assert third == {"step": 3, "y": None, "z": None}
    assert metrics.settling_times(d, 100.0, 2)[0]["y"] == pytest.approx(20.0)


def test_settling_band_edge():
    """An error of exactly 2% of the step is inside the band."""
    t = np.arange(0, 10, 1.0)
    d = trajectory(t, np.full(10, 0.98 * 25.0), np.full(10, 50.0), np.full(10, 25.0),
                   np.full(10, 50.0))
    assert metrics.settling_times(d, 10.0, 1)[0]["y"] == 0.0


def test_p95_error_after_the_transient():
    """p95 of |e_y|, |e_z| and the 3-D error over t >= transient: 20 samples with errors
    1..20 m in y, the 95th percentile by linear interpolation is 19.05 m."""
    t = np.arange(30.0)
    y = np.where(t < 10, 100.0, t - 9.0)
    d = trajectory(t, y, np.zeros(30), np.zeros(30), np.zeros(30))
    doc = metrics.summarize(d, 10.0, 0.2)
    assert doc["p95_error_m"]["y"] == pytest.approx(19.05)
    assert doc["p95_error_m"]["z"] == 0.0 and doc["p95_error_m"]["3d"] == pytest.approx(19.05)


def test_gimbal_activity_by_hand():
    """delta_theta ramps at 0.2 rad/s for 1 s then holds; delta_psi is 0.1 rad constant.
    RMS deflection, RMS rate from the steps, and the steps at the rate limit (the command
    1 rad ahead while ramping: |cmd - delta| / tau = 10 > 0.35 rad/s)."""
    t = np.arange(21) * 0.1
    theta = np.minimum(t, 1.0) * 0.2
    delta = np.column_stack([theta, np.full_like(t, 0.1)])
    cmd = delta.copy()
    cmd[:10, 0] += 1.0
    d = {"t": t, "delta": delta, "delta_names": np.array(["delta_theta", "delta_psi"]),
         "delta_cmd": cmd[:, ::-1],  # columns by name, not by position
         "delta_cmd_names": np.array(["delta_psi_cmd", "delta_theta_cmd"])}
    out = metrics.gimbal_activity(d, servo_tau=0.1, rate_limit=0.35)
    assert np.isclose(out["rms_deflection_deg"]["theta"], np.degrees(np.sqrt(np.mean(theta**2))))
    assert np.isclose(out["rms_deflection_deg"]["psi"], np.degrees(0.1))
    assert np.isclose(out["rms_deflection_rate_deg_s"]["theta"], np.degrees(0.2 * np.sqrt(0.5)))
    assert out["rms_deflection_rate_deg_s"]["psi"] == 0.0
    assert np.isclose(out["rate_limited_fraction"], 10 / 20)


def test_overshoot_by_hand():
    """Two steps of +10 m (y) and +20 m (z): y passes the first level by 1 m, z never passes
    it; in the second step y passes by 0.5 m and z by 4 m; a step the run did not reach has
    none."""
    t = np.arange(0, 200, 1.0)
    y_d, z_d = np.where(t < 100, 10.0, 20.0), np.where(t < 100, 20.0, 40.0)
    y = np.where(t < 100, np.where(t == 50, 11.0, 9.0), np.where(t == 150, 20.5, 19.0))
    z = np.where(t < 100, 19.0, np.where(t == 150, 44.0, 39.0))
    out = metrics.overshoots(trajectory(t, y, z, y_d, z_d), 100.0, 3)
    assert out == [{"step": 1, "y": 0.1, "z": 0.0}, {"step": 2, "y": 0.05, "z": 0.2},
                   {"step": 3, "y": None, "z": None}]
