"""Manoeuvre metrics on synthetic trajectories whose answers are known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agdi import manoeuvre_metrics as mm
from agdi import reference

DT = 0.01
STATE = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")


def traj(t: np.ndarray, state: np.ndarray) -> dict[str, np.ndarray]:
    """The arrays of trajectory.npz the metrics read: t and the named state columns."""
    return {"t": t, "state": state, "state_names": np.array(STATE)}


def turn(sign: float, radius: float, u0: float, u1: float, beta_deg: float, t_e: float,
         duration: float) -> tuple[np.ndarray, np.ndarray]:
    """North at u0 until t_e, then a circle of `radius` at u1 to starboard (sign +1) or
    port, the bow `beta_deg` into the turn (the drift angle) from the first sample on."""
    t = np.arange(round(duration / DT) + 1) * DT
    state = np.zeros((t.size, 12))
    before = t <= t_e
    state[before, 0] = u0 * t[before]
    arc = u1 * np.maximum(t - t_e, 0.0) / radius  # the course turned through [rad]
    state[~before, 0] = u0 * t_e + radius * np.sin(arc[~before])
    state[~before, 1] = sign * radius * (1 - np.cos(arc[~before]))
    beta = math.radians(beta_deg) * (~before)
    state[:, 5] = sign * (arc + beta)
    speed = np.where(before, u0, u1)
    state[:, 6], state[:, 7] = speed * np.cos(beta), -sign * speed * np.sin(beta)
    return t, state


@pytest.mark.parametrize("sign, name", [(1.0, "starboard"), (-1.0, "port")])
def test_turning_circle_of_a_known_circle(sign, name):
    """Advance R cos(beta), transfer R (1 - sin beta), tactical diameter R (1 + cos beta),
    steady diameter 2R, speed loss 1 - u1/u0, drift beta, yaw rate u1/R."""
    r, u0, u1, beta = 9.0, 1.5, 1.2, 4.0
    t, state = turn(sign, r, u0, u1, beta, 10.0, 10.0 + 2.2 * 2 * math.pi * r / u1)
    m = mm.turning_circle(traj(t, state), 10.0)
    b = math.radians(beta)
    assert m["direction"] == name
    assert m["advance_m"] == pytest.approx(r * math.cos(b), rel=1e-4)
    assert m["transfer_m"] == pytest.approx(r * (1 - math.sin(b)), rel=1e-3)
    assert m["tactical_diameter_m"] == pytest.approx(r * (1 + math.cos(b)), rel=1e-4)
    assert m["steady_turning_diameter_m"] == pytest.approx(2 * r, rel=1e-6)
    assert m["approach_speed_m_s"] == pytest.approx(u0)
    assert m["steady_speed_m_s"] == pytest.approx(u1)
    assert m["speed_loss"] == pytest.approx(1 - u1 / u0)
    assert m["drift_angle_deg"] == pytest.approx(beta, abs=1e-3)
    assert m["steady_yaw_rate_deg_s"] == pytest.approx(sign * math.degrees(u1 / r), rel=1e-4)
    assert m["t_90_deg_s"] == pytest.approx((math.pi / 2 - b) * r / u1, abs=DT)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_turning_circle_from_any_heading_and_place(sign):
    """The same circle begun at (120, -45) on a 30 deg course and descending at 0.05 m/s:
    every distance is measured from the execute along and across the original course;
    the times from the execute; the steady window the last 360 deg of heading."""
    r, u0, u1, beta, t_e = 9.0, 1.5, 1.2, 4.0, 10.0
    t, state = turn(sign, r, u0, u1, beta, t_e, t_e + 2.2 * 2 * math.pi * r / u1)
    psi0, x0, y0, wz = math.radians(30.0), 120.0, -45.0, 0.05
    x, y = state[:, 0].copy(), state[:, 1].copy()
    state[:, 0] = x0 + math.cos(psi0) * x - math.sin(psi0) * y
    state[:, 1] = y0 + math.sin(psi0) * x + math.cos(psi0) * y
    state[:, 5] += psi0
    state[:, 2] = 4.0 + wz * t
    m = mm.turning_circle(traj(t, state), t_e)
    b = math.radians(beta)
    turned = math.degrees(u1 * (t[-1] - t_e) / r + b)
    assert m["execute_s"] == pytest.approx(t_e)
    assert m["heading_change_deg"] == pytest.approx(turned)
    assert m["advance_m"] == pytest.approx(r * math.cos(b), rel=1e-4)
    assert m["transfer_m"] == pytest.approx(r * (1 - math.sin(b)), rel=1e-3)
    assert m["tactical_diameter_m"] == pytest.approx(r * (1 + math.cos(b)), rel=1e-4)
    assert m["t_180_deg_s"] == pytest.approx((math.pi - b) * r / u1, abs=DT)
    assert m["steady_turning_diameter_m"] == pytest.approx(2 * r, rel=1e-6)
    assert m["drift_angle_deg"] == pytest.approx(beta, abs=1e-3)
    assert m["steady_depth_rate_m_s"] == pytest.approx(wz)
    assert m["steady_window_s"] == pytest.approx([t[-1] - 2 * math.pi * r / u1, t[-1]],
                                                 abs=DT)


def test_turning_circle_needs_a_full_steady_turn():
    """Turned 400 deg: advance and tactical diameter, but no steady quantities."""
    r, u = 9.0, 1.5
    t, state = turn(1.0, r, u, u, 0.0, 5.0, 5.0 + math.radians(400) * r / u)
    m = mm.turning_circle(traj(t, state), 5.0)
    assert m["tactical_diameter_m"] == pytest.approx(2 * r, rel=1e-4)
    assert m["steady_turning_diameter_m"] is None and "540" in m["steady_note"]
    assert "turned 400 deg" in m["steady_note"]
    assert {k for k, v in m.items() if v is None} == {
        "steady_turning_diameter_m", "steady_speed_m_s", "speed_loss", "drift_angle_deg",
        "steady_yaw_rate_deg_s", "steady_depth_rate_m_s"}


def test_turning_circle_that_never_turns():
    """A straight run: no 90 deg point, every distance None."""
    t, state = turn(1.0, 9.0, 1.5, 1.5, 0.0, 100.0, 50.0)
    m = mm.turning_circle(traj(t, state), 10.0)
    assert m["advance_m"] is None and m["tactical_diameter_m"] is None


def test_circle_fit_exact():
    a = np.linspace(0.3, 5.0, 50)
    cx, cy, r = mm.circle_fit(3 + 7 * np.cos(a), -2 + 7 * np.sin(a))
    assert (cx, cy, r) == pytest.approx((3, -2, 7))


@pytest.mark.parametrize("first_sign", [1.0, -1.0])
def test_zigzag_of_a_sine_heading(first_sign):
    """psi = A sin(w (t - t0)) after the execute t0, check angle c: reversals at psi = +-c,
    overshoots A - c, time to check yaw (pi/2 - asin(c/A)) / w."""
    a, c, w, t0 = 25.0, 10.0, 0.3, 5.0
    t = np.arange(0, 60 + DT / 2, DT)
    state = np.zeros((t.size, 12))
    state[:, 5] = first_sign * np.radians(a * np.sin(w * np.maximum(t - t0, 0)))
    s = math.asin(c / a)
    executes = [t0, t0 + s / w, t0 + (math.pi + s) / w, t0 + (2 * math.pi + s) / w]
    m = mm.zigzag(traj(t, state), executes, c, first_sign)
    assert m["first_overshoot_deg"] == pytest.approx(a - c, abs=1e-3)
    assert m["second_overshoot_deg"] == pytest.approx(a - c, abs=1e-3)
    assert m["initial_turning_time_s"] == pytest.approx(s / w)
    assert m["first_time_to_check_yaw_s"] == pytest.approx((math.pi / 2 - s) / w, abs=DT)
    assert m["direction"] == ("starboard" if first_sign > 0 else "port")


@pytest.mark.parametrize("k", [0.2, -0.2])
def test_zigzag_first_and_second_overshoot_are_told_apart(k):
    """A decaying (growing) heading swing (a - k tau) sin(w tau): the first overshoot is the
    peak after the second execute, a - k pi/(2w) - c, the second the one after the third
    (and before the fourth), a - k 3pi/(2w) - c; with one reversal there is no second."""
    a, c, w, t0 = 25.0, 10.0, 0.3, 5.0
    t = np.arange(0, 60 + DT / 2, DT)
    tau = np.maximum(t - t0, 0)
    state = np.zeros((t.size, 12))
    state[:, 5] = np.radians((a - k * tau) * np.sin(w * tau))
    s = math.asin(c / a)
    executes = [t0, t0 + s / w, t0 + (math.pi + s) / w, t0 + (2 * math.pi + s) / w]
    m = mm.zigzag(traj(t, state), executes, c, 1.0)
    assert m["first_overshoot_deg"] == pytest.approx(a - k * math.pi / (2 * w) - c, abs=0.05)
    assert m["second_overshoot_deg"] == pytest.approx(a - 3 * k * math.pi / (2 * w) - c,
                                                      abs=0.05)
    one = mm.zigzag(traj(t, state), executes[:2], c, 1.0)
    assert one["second_overshoot_deg"] is None and one["second_time_to_check_yaw_s"] is None
    if k > 0:  # a decaying swing: the window to the end holds no larger peak
        assert one["first_overshoot_deg"] == pytest.approx(m["first_overshoot_deg"])
    assert mm.zigzag(traj(t, state), executes[:1], c, 1.0)["initial_turning_time_s"] is None


def test_first_crossing_interpolates_between_samples():
    """A ramp 0.7 per second sampled at 1 s reaches 1.0 at 10/7 s; at the first sample
    when it starts there; None when it never does."""
    t = np.arange(6.0)
    assert mm._first_crossing(t, 0.7 * t, 1.0) == pytest.approx(10 / 7)
    assert mm._first_crossing(t + 2, 0.7 * t + 1.5, 1.0) == pytest.approx(2.0)
    assert mm._first_crossing(t, 0.1 * t, 1.0) is None


def test_zigzag_not_checked_before_the_end():
    """The heading still grows when the run ends: no overshoot is claimed."""
    t = np.arange(0, 10 + DT / 2, DT)
    state = np.zeros((t.size, 12))
    state[:, 5] = np.radians(3.0 * t)
    m = mm.zigzag(traj(t, state), [0.0, 10.0 / 3.0], 10.0, 1.0)
    assert m["first_overshoot_deg"] is None and m["second_overshoot_deg"] is None


def test_schedule_response_segments_and_first_peak():
    """A yaw rate of 2 then -3 deg/s, a pitch pulse peaking at t = 4 s: the segments'
    mean rates and net heading changes, the first pitch peak and the depth there."""
    t = np.arange(0, 10 + DT / 2, DT)
    state = np.zeros((t.size, 12))
    rate = np.where(t < 5, 2.0, -3.0)
    state[:, 11] = np.radians(rate)
    state[:, 5] = np.radians(np.where(t < 5, 2.0 * t, 10.0 - 3.0 * (t - 5)))
    state[:, 4] = np.radians(12.0 * np.exp(-(((t - 4) / 0.8) ** 2)) * (t > 2))
    state[:, 2] = -0.1 * np.maximum(t - 2, 0)
    doc = mm.schedule_response(traj(t, state), [0.0, 2.0, 5.0])
    seg = doc["segments"]
    assert [s["mean_yaw_rate_deg_s"] for s in seg] == pytest.approx([2.0, 2.0, -3.0])
    assert seg[2]["net_heading_change_deg"] == pytest.approx(-15.0)
    peak = doc["after_first_change"]["first_pitch_peak"]
    assert peak["after_s"] == pytest.approx(2.0, abs=DT)
    assert peak["pitch_change_deg"] == pytest.approx(12.0, abs=1e-3)
    assert peak["depth_change_m"] == pytest.approx(-0.2, abs=1e-3)
    assert doc["after_first_change"]["depth_change_m"]["min"] == pytest.approx(-0.8)


def test_open_loop_schedule_holds_each_row():
    """Each row from its time to the next; zero before the first; boundaries exact."""
    t = np.arange(0, 5 + DT / 2, DT)
    cmd = reference.open_loop(t, [[1.0, 2.0, 0.0], [3.0, 0.0, -4.0]])
    deg = np.degrees(np.column_stack([cmd["delta_theta_sched"], cmd["delta_psi_sched"]]))
    assert np.all(deg[t < 1 - 1e-9] == 0)
    assert deg[100] == pytest.approx([2.0, 0.0])   # t = 1.00 s: the row starts here
    assert deg[299] == pytest.approx([2.0, 0.0])
    assert deg[300] == pytest.approx([0.0, -4.0])
    assert deg[-1] == pytest.approx([0.0, -4.0])
