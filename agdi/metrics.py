"""Run metrics: tracking errors after the transient, deflections, saturation, settling."""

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


def summarize(t: np.ndarray, state: np.ndarray, delta: np.ndarray, delta_cmd: np.ndarray,
              reference: np.ndarray, transient: float, max_deflection: float) -> dict[str, Any]:
    """The metrics of summary.json (errors after `transient` seconds)."""
    start = int(np.searchsorted(t, transient))  # t is increasing: views, not masked copies
    e = tracking_errors(state[start:], reference[start:])
    rms, peak = _stats(e) if e.size else ({}, {})
    saturated = np.any(np.abs(delta_cmd) >= max_deflection * (1 - 1e-9), axis=1)
    return {
        "rms_error_m": rms,
        "max_error_m": peak,
        "max_abs_deflection_deg": {
            "theta": float(np.degrees(np.max(np.abs(delta[:, 0])))),
            "psi": float(np.degrees(np.max(np.abs(delta[:, 1])))),
        },
        "saturated_fraction": float(np.mean(saturated)),
        "along_track_m": float(state[-1, 0] - state[0, 0]),
    }
