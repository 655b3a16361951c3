"""Run metrics: tracking errors after the transient, deflections, saturation, settling."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from agdi.trajectory import column, columns


def tracking_errors(data: Mapping[str, np.ndarray]) -> np.ndarray:
    """e_y, e_z and the cross-track error sqrt(e_y^2 + e_z^2) (N x 3) [m] of a trajectory.

    The references fix y and z as functions of time; the along-track x is free (the paper's
    outer loop controls depth and east only), so the 3-D error is the distance to the
    reference point in the plane normal to the track.
    """
    e = columns(data, "state", "y", "z") - columns(data, "reference", "y_d", "z_d")
    return np.column_stack([e, np.hypot(e[:, 0], e[:, 1])])


def _stats(e: np.ndarray) -> tuple[dict[str, float], dict[str, float]]:
    keys = ("y", "z", "3d")
    rms = {k: float(np.sqrt(np.mean(e[:, i] ** 2))) for i, k in enumerate(keys)}
    peak = {k: float(np.max(np.abs(e[:, i]))) for i, k in enumerate(keys)}
    return rms, peak


# Settling: within this fraction of the step size, the usual 2% band of control texts.
SETTLING_BAND = 0.02


def settling_times(data: Mapping[str, np.ndarray], step_period: float, steps: int,
                   band: float = SETTLING_BAND) -> list[dict[str, Any]]:
    """Per staircase step: the time after the step when y and z enter, and stay in, the band
    of `band` times that axis's step size until the next step; None when they never do."""
    out = []
    t = data["t"]
    for j in range(steps):
        t0, t1 = j * step_period, (j + 1) * step_period
        window = (t >= t0) & (t < t1) if j < steps - 1 else t >= t0
        entry: dict[str, Any] = {"step": j + 1, "t_step_s": t0}
        if not np.any(window):  # the run stopped before this step
            out.append({**entry, "y": None, "z": None})
            continue
        for axis in ("y", "z"):
            ref = column(data, "reference", f"{axis}_d")
            before = ref[np.searchsorted(t, t0) - 1] if j > 0 else 0.0
            size = abs(ref[window][0] - before)
            err = np.abs(column(data, "state", axis)[window] - ref[window])
            outside = np.nonzero(err > band * size)[0]
            if outside.size == 0:
                entry[axis] = 0.0
            elif outside[-1] == err.size - 1:
                entry[axis] = None
            else:
                entry[axis] = round(float(t[window][outside[-1] + 1] - t0), 6)
        out.append(entry)
    return out


# A command counts as saturated at its limit, to round-off (the kernels clip it exactly).
SATURATION_TOLERANCE = 1e-9


def summarize(data: Mapping[str, np.ndarray], transient: float, max_deflection: float
              ) -> dict[str, Any]:
    """The metrics of summary.json (errors after `transient` seconds)."""
    t = data["t"]
    start = int(np.searchsorted(t, transient))  # t is increasing: a view, not a masked copy
    e = tracking_errors(data)[start:]
    rms, peak = _stats(e) if e.size else ({}, {})
    saturated = np.any(np.abs(data["delta_cmd"])
                       >= max_deflection * (1 - SATURATION_TOLERANCE), axis=1)
    return {"rms_error_m": rms, "max_error_m": peak, **motion(data),
            "saturated_fraction": float(np.mean(saturated))}


def motion(data: Mapping[str, np.ndarray]) -> dict[str, Any]:
    """The metrics of every run, open loop or closed: the largest deflections and the
    distance along x."""
    x = column(data, "state", "x")
    return {
        "max_abs_deflection_deg": {
            axis: float(np.degrees(np.max(np.abs(column(data, "delta", f"delta_{axis}")))))
            for axis in ("theta", "psi")
        },
        "along_track_m": float(x[-1] - x[0]),
    }
