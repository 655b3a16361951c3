"""Run metrics: tracking errors after the transient, deflections, saturation, settling,
overshoot and the gimbal's activity."""

from __future__ import annotations

from typing import Any

import numpy as np


def tracking_errors(state: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """e_y, e_z and the cross-track error sqrt(e_y^2 + e_z^2) (N x 3) [m].

    The references fix y and z as functions of time; the along-track x is free (the paper's
    outer loop controls depth and east only), so the 3-D error is the distance to the
    reference point in the plane normal to the track.
    """
    e = state[:, 1:3] - reference[:, 0:2]
    return np.column_stack([e, np.hypot(e[:, 0], e[:, 1])])


def _stats(e: np.ndarray) -> tuple[dict[str, float], dict[str, float]]:
    keys = ("y", "z", "3d")
    rms = {k: float(np.sqrt(np.mean(e[:, i] ** 2))) for i, k in enumerate(keys)}
    peak = {k: float(np.max(np.abs(e[:, i]))) for i, k in enumerate(keys)}
    return rms, peak


def settling_times(t: np.ndarray, state: np.ndarray, reference: np.ndarray,
                   step_period: float, steps: int, band: float = 0.02) -> list[dict[str, Any]]:
    """Per staircase step: the time after the step when y and z enter, and stay in, the band
    of `band` times that axis's step size until the next step; None when they never do."""
    out = []
    ref_y, ref_z = reference[:, 0], reference[:, 1]
    for j in range(steps):
        t0, t1 = j * step_period, (j + 1) * step_period
        window = (t >= t0) & (t < t1) if j < steps - 1 else t >= t0
        entry: dict[str, Any] = {"step": j + 1, "t_step_s": t0}
        if not np.any(window):  # the run stopped before this step
            out.append({**entry, "y": None, "z": None})
            continue
        for axis, col, ref in (("y", 1, ref_y), ("z", 2, ref_z)):
            before = ref[np.searchsorted(t, t0) - 1] if j > 0 else 0.0
            size = abs(ref[window][0] - before)
            err = np.abs(state[window, col] - ref[window])
            outside = np.nonzero(err > band * size)[0]
            if outside.size == 0:
                entry[axis] = 0.0
            elif outside[-1] == err.size - 1:
                entry[axis] = None
            else:
                entry[axis] = round(float(t[window][outside[-1] + 1] - t0), 6)
        out.append(entry)
    return out


def overshoots(t: np.ndarray, state: np.ndarray, reference: np.ndarray, step_period: float,
               steps: int) -> list[dict[str, Any]]:
    """Per staircase step and axis: the largest excursion past the new level, in the step's
    direction, as a fraction of the step size (0 when it never passes it; None when the run
    stopped before the step)."""
    out = []
    for j in range(steps):
        t0, t1 = j * step_period, (j + 1) * step_period
        window = (t >= t0) & (t < t1) if j < steps - 1 else t >= t0
        entry: dict[str, Any] = {"step": j + 1}
        for axis, col in (("y", 0), ("z", 1)):
            if not np.any(window):
                entry[axis] = None
                continue
            ref = reference[window, col]
            before = reference[np.searchsorted(t, t0) - 1, col] if j > 0 else 0.0
            size = ref[0] - before
            past = np.sign(size) * (state[window, col + 1] - ref)
            entry[axis] = round(float(max(past.max(), 0.0) / abs(size)), 6) if size else 0.0
        out.append(entry)
    return out


def gimbal_activity(t: np.ndarray, delta: np.ndarray, delta_cmd: np.ndarray,
                    servo_tau: float, rate_limit: float) -> dict[str, Any]:
    """RMS deflection and RMS deflection rate per channel [deg, deg/s] over the run, and the
    fraction of steps with a channel at the servo's rate limit: the servo moves at
    clip((cmd - delta) / tau, +-limit) (derive/closed_loop.py), at its limit when
    |cmd - delta| / tau >= limit at the step's start."""
    rate = np.diff(delta, axis=0) / np.diff(t)[:, None] if t.size > 1 else np.zeros((0, 2))
    demanded = np.abs(delta_cmd[:-1] - delta[:-1]) / servo_tau
    limited = np.any(demanded >= rate_limit * (1 - 1e-9), axis=1)

    def per_channel(values: np.ndarray) -> dict[str, float]:
        rms = np.sqrt(np.mean(values**2, axis=0)) if values.size else np.zeros(2)
        return {"theta": float(np.degrees(rms[0])), "psi": float(np.degrees(rms[1]))}

    return {"rms_deflection_deg": per_channel(delta),
            "rms_deflection_rate_deg_s": per_channel(rate),
            "rate_limited_fraction": float(np.mean(limited)) if limited.size else 0.0}


def summarize(t: np.ndarray, state: np.ndarray, delta: np.ndarray, delta_cmd: np.ndarray,
              reference: np.ndarray, transient: float, max_deflection: float) -> dict[str, Any]:
    """The metrics of summary.json (errors after `transient` seconds)."""
    window = t >= transient
    e = tracking_errors(state[window], reference[window])
    rms, peak = _stats(e) if e.size else ({}, {})
    p95 = ({k: float(np.percentile(np.abs(e[:, i]), 95)) for i, k in enumerate(("y", "z", "3d"))}
           if e.size else {})
    saturated = np.any(np.abs(delta_cmd) >= max_deflection * (1 - 1e-9), axis=1)
    return {
        "rms_error_m": rms,
        "p95_error_m": p95,
        "max_error_m": peak,
        "max_abs_deflection_deg": {
            "theta": float(np.degrees(np.max(np.abs(delta[:, 0])))),
            "psi": float(np.degrees(np.max(np.abs(delta[:, 1])))),
        },
        "saturated_fraction": float(np.mean(saturated)),
        "along_track_m": float(state[-1, 0] - state[0, 0]),
    }
