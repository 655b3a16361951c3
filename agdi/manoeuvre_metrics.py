"""Manoeuvre metrics: pure functions of a trajectory (the arrays of trajectory.npz, read by
column name: `t`, and `state` with x y z phi theta psi u v w p q r; NED, radians).

The turning circle and the zig-zag are measured as the naval-architecture convention
defines them (ITTC Recommended Procedure 7.5-04-02-01, Full Scale Manoeuvring Trials; IMO
MSC.137(76), Standards for Ship Manoeuvrability, and its notes MSC/Circ.1053), in the
horizontal plane, at the body origin (for REMUS and MBARI the centre of buoyancy):
- advance: distance along the original course from the execute to where the heading has
  changed by 90 deg; transfer: distance normal to it, towards the turn, at the same point;
- tactical diameter: the distance normal to the original course at 180 deg;
- steady turning diameter, speed, drift angle, yaw rate: over the last full turn (360 deg
  of heading) of the run, which must begin after the 180 deg point;
- zig-zag: the rudder reversed each time the heading change from the execute reaches the
  check angle towards the rudder's turn; the first (second) overshoot is the heading
  change beyond the check angle after the second (third) execute; the initial turning
  time is the time from the first execute to the second.
Angles are reported in degrees, times in seconds, distances in metres.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from agdi.trajectory import column, columns

Data = Mapping[str, np.ndarray]

FULL_TURN = 360.0
STEADY_START = 180.0  # the steady window must begin after the tactical-diameter point


def index_at(t: np.ndarray, time: float) -> int:
    """The first sample at or after `time` (within 1e-9 s)."""
    return int(min(np.searchsorted(t, time - 1e-9), t.size - 1))


def _state(data: Data, name: str) -> np.ndarray:
    return column(data, "state", name)


def speed(data: Data) -> np.ndarray:
    """The speed through the water sqrt(u^2 + v^2 + w^2) [m/s]."""
    return np.linalg.norm(columns(data, "state", "u", "v", "w"), axis=1)


def heading_change_deg(data: Data, k0: int) -> np.ndarray:
    """The unwrapped heading minus its value at sample k0 [deg]."""
    psi = np.unwrap(_state(data, "psi"))
    return np.degrees(psi - psi[k0])


def _first_crossing(t: np.ndarray, values: np.ndarray, level: float) -> float | None:
    """The time where `values` first reaches `level` from below, linearly interpolated."""
    above = np.nonzero(values >= level)[0]
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return float(t[0])
    a, b = values[k - 1], values[k]
    return float(t[k - 1] + (level - a) / (b - a) * (t[k] - t[k - 1]))


def _value_at(t: np.ndarray, values: np.ndarray, time: float | None) -> float | None:
    return None if time is None else float(np.interp(time, t, values))


def circle_fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Least-squares circle through points (Kasa): centre x, centre y, radius."""
    a = np.column_stack([x, y, np.ones_like(x)])
    d, e, f = np.linalg.lstsq(a, -(x**2 + y**2), rcond=None)[0]
    cx, cy = -d / 2, -e / 2
    return float(cx), float(cy), float(np.sqrt(cx**2 + cy**2 - f))


def course_deg(data: Data) -> np.ndarray:
    """The direction of the horizontal velocity over ground [deg], from the positions."""
    t = data["t"]
    return np.degrees(np.arctan2(np.gradient(_state(data, "y"), t),
                                 np.gradient(_state(data, "x"), t)))


def _wrap_deg(a: np.ndarray) -> np.ndarray:
    return (a + 180.0) % 360.0 - 180.0


def turning_circle(data: Data, t_execute: float) -> dict[str, Any]:
    """Advance, transfer, tactical and steady diameters, speed loss and drift angle.

    The turn direction is the sign of the run's final heading change: starboard when the
    heading grows (NED, clockwise from north). Steady quantities are None, with a note,
    when the run has not turned through STEADY_START + FULL_TURN degrees.
    """
    t, x, y, psi = data["t"], _state(data, "x"), _state(data, "y"), _state(data, "psi")
    k0 = index_at(t, t_execute)
    dpsi = heading_change_deg(data, k0)
    sign = 1.0 if dpsi[-1] >= 0 else -1.0
    turned = sign * dpsi
    psi0 = psi[k0]
    dx, dy = x - x[k0], y - y[k0]
    along = np.cos(psi0) * dx + np.sin(psi0) * dy
    normal = sign * (-np.sin(psi0) * dx + np.cos(psi0) * dy)  # positive towards the turn
    after = slice(k0, None)
    out: dict[str, Any] = {
        "execute_s": float(t[k0]), "direction": "starboard" if sign > 0 else "port",
        "heading_change_deg": float(turned[-1]),
    }
    t90 = _first_crossing(t[after], turned[after], 90.0)
    t180 = _first_crossing(t[after], turned[after], 180.0)
    out.update(
        advance_m=_value_at(t, along, t90), transfer_m=_value_at(t, normal, t90),
        tactical_diameter_m=_value_at(t, normal, t180),
        t_90_deg_s=None if t90 is None else t90 - float(t[k0]),
        t_180_deg_s=None if t180 is None else t180 - float(t[k0]),
    )
    u = speed(data)
    out["approach_speed_m_s"] = float(u[k0])
    steady = {"steady_turning_diameter_m": None, "steady_speed_m_s": None,
              "speed_loss": None, "drift_angle_deg": None, "steady_yaw_rate_deg_s": None,
              "steady_depth_rate_m_s": None}
    if turned[-1] < STEADY_START + FULL_TURN:
        out.update(steady, steady_note=f"the run turned {turned[-1]:.0f} deg; the steady "
                   f"turn needs {STEADY_START + FULL_TURN:.0f} (the last full turn after "
                   f"the {STEADY_START:.0f} deg point)")
        return out
    window = (np.arange(t.size) >= k0) & (turned >= turned[-1] - FULL_TURN)
    _, _, radius = circle_fit(x[window], y[window])
    tw = t[window]
    drift = sign * _wrap_deg(np.degrees(psi[window]) - course_deg(data)[window])
    steady.update(
        steady_turning_diameter_m=2 * radius,
        steady_speed_m_s=float(np.mean(u[window])),
        speed_loss=float(1 - np.mean(u[window]) / u[k0]),
        drift_angle_deg=float(np.mean(drift)),
        steady_yaw_rate_deg_s=float((dpsi[window][-1] - dpsi[window][0]) / (tw[-1] - tw[0])),
        steady_depth_rate_m_s=float(np.polyfit(tw, _state(data, "z")[window], 1)[0]),
    )
    out.update(steady, steady_window_s=[float(tw[0]), float(tw[-1])])
    return out


def zigzag(data: Data, executes: list[float], check_deg: float, first_sign: float
           ) -> dict[str, Any]:
    """Overshoot angles, initial turning time and time to check yaw of a zig-zag.

    executes: the times of the first execute and of each rudder reversal; first_sign: the
    sign of the heading change the first rudder drives (+1 starboard). The overshoot after
    reversal j is the largest heading change beyond the check angle, on the side the
    vehicle was turning to, before the next reversal; None if the yaw is not checked
    (the heading change still grows) when that window ends.
    """
    t = data["t"]
    k0 = index_at(t, executes[0])
    dpsi = heading_change_deg(data, k0)
    out: dict[str, Any] = {
        "execute_times_s": [float(e) for e in executes],
        "initial_turning_time_s": float(executes[1] - executes[0]) if len(executes) > 1 else None,
        "direction": "starboard" if first_sign > 0 else "port",
    }
    for j, name in ((1, "first"), (2, "second")):
        overshoot = check_time = None
        if len(executes) > j:
            side = first_sign * (-1) ** (j - 1)
            start = index_at(t, executes[j])
            stop = index_at(t, executes[j + 1]) if len(executes) > j + 1 else t.size - 1
            turned = side * dpsi[start:stop + 1]
            peak = int(np.argmax(turned))
            if peak < turned.size - 1:  # the yaw was checked inside the window
                overshoot = float(turned[peak] - check_deg)
                check_time = float(t[start + peak] - executes[j])
        out[f"{name}_overshoot_deg"] = overshoot
        out[f"{name}_time_to_check_yaw_s"] = check_time
    return out


def schedule_response(data: Data, row_times: list[float]) -> dict[str, Any]:
    """Per schedule row (held until the next row or the end): the response of the vehicle.

    Per segment: net heading change; mean yaw rate r, roll and speed over its second half
    (the steadiest part), and the turn radius they give (speed / |r|, None under 0.1
    deg/s); speed at its end; the extremes of the pitch and depth changes from
    the segment's start. after_first_change: the same extremes from the second row's time
    to the end of the run (the response to the first step of the schedule), and the pitch
    and depth changes at the first extreme of the pitch and at the first of the depth.
    """
    t, r, u = data["t"], _state(data, "r"), speed(data)
    segments = []
    bounds = [*row_times, float(t[-1])]
    for a, b in itertools.pairwise(bounds):
        i, j = index_at(t, a), index_at(t, b)
        half = slice((i + j) // 2, max(j, (i + j) // 2 + 1))  # sample j starts the next row
        rate = float(np.mean(r[half]))
        mean_speed = float(np.mean(u[half]))
        segments.append({
            "t_start_s": float(t[i]), "t_end_s": float(t[j]),
            "net_heading_change_deg": float(heading_change_deg(data, i)[j]),
            "mean_yaw_rate_deg_s": math.degrees(rate),
            "mean_roll_deg": float(np.degrees(np.mean(_state(data, "phi")[half]))),
            "mean_speed_m_s": mean_speed,
            "turn_radius_m": mean_speed / abs(rate) if abs(rate) > math.radians(0.1) else None,
            "speed_m_s": float(u[j]),
            **_extremes(data, i, j),
        })
    out: dict[str, Any] = {"segments": segments}
    if len(row_times) > 1:
        i = index_at(t, row_times[1])
        pitch, depth = np.degrees(_state(data, "theta")), _state(data, "z")
        peaks = {}
        for name, values in (("first_pitch_peak", pitch), ("first_depth_peak", depth)):
            k = first_peak(values, i)
            peaks[name] = {"after_s": float(t[k] - t[i]),
                           "pitch_change_deg": float(pitch[k] - pitch[i]),
                           "depth_change_m": float(depth[k] - depth[i])}
        out["after_first_change"] = {"t_start_s": float(t[i]),
                                     **_extremes(data, i, t.size - 1), **peaks}
    return out


def first_peak(values: np.ndarray, i: int, departure: float = 0.01) -> int:
    """The sample of the first extreme of values after sample i: the change from values[i]
    departs (exceeds `departure` times its largest magnitude), then stops growing; the last
    sample if it never does."""
    change = values[i:] - values[i]
    size = np.max(np.abs(change))
    if size == 0:
        return i
    j = int(np.argmax(np.abs(change) > departure * size))
    growth = np.sign(change[j]) * np.diff(change[j:])
    stops = np.nonzero(growth < 0)[0]
    return i + j + (int(stops[0]) if stops.size else change.size - 1 - j)


def _extremes(data: Data, i: int, j: int) -> dict[str, dict[str, float]]:
    """min and max of the pitch [deg], depth [m], heading [deg] changes and of r [deg/s]
    over samples i..j, relative to sample i."""
    part = slice(i, j + 1)
    theta, z = _state(data, "theta"), _state(data, "z")
    pitch = np.degrees(theta[part] - theta[i])
    depth = z[part] - z[i]
    heading = heading_change_deg(data, i)[part]
    rate = np.degrees(_state(data, "r")[part])
    return {name: {"min": float(v.min()), "max": float(v.max())}
            for name, v in (("pitch_change_deg", pitch), ("depth_change_m", depth),
                            ("heading_change_deg", heading), ("yaw_rate_deg_s", rate))}
