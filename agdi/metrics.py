"""Run metrics: tracking errors after the transient, deflections, saturation, settling,
overshoot and the gimbal's activity; every column read by name."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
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
# ... and held there for at least this fraction of the level's time before the next step (or
# the run's end): an entry in the level's last tenth is not shown to be a settling. Where a
# wave heaves the vehicle by more than the band, every law's error passes in and out of it
# with the wave, and without this the last entry, decided by the wave's phase at the level's
# end, was reported (REMUS's first depth level in a 0.4-1 m wave: `agdi` at 146.7-149.5 s of
# its 150 s on 23 rows of the held-out sets, the PID and `gdi` likewise; docs/comparison.md,
# "The settling dwell").
SETTLING_DWELL = 0.1
# A command counts as saturated (or the servo at its rate limit) at its limit, to round-off
# (the kernels clip it exactly).
SATURATION_TOLERANCE = 1e-9


def _steps(data: Mapping[str, np.ndarray], step_period: float, steps: int
           ) -> Iterator[tuple[dict[str, Any], dict[str, tuple[np.ndarray, np.ndarray, float]]]]:
    """Per staircase step: its entry (step number and start) and, per axis y and z, the
    step's times, the error state - reference over the step and the step (new level minus
    the one before); no axes when the run stopped before the step."""
    t = data["t"]
    for j in range(steps):
        t0, t1 = j * step_period, (j + 1) * step_period
        window = (t >= t0) & (t < t1) if j < steps - 1 else t >= t0
        entry: dict[str, Any] = {"step": j + 1, "t_step_s": t0}
        axes = {}
        if np.any(window):
            for axis in ("y", "z"):
                ref = column(data, "reference", f"{axis}_d")
                before = ref[np.searchsorted(t, t0) - 1] if j > 0 else 0.0
                err = column(data, "state", axis)[window] - ref[window]
                axes[axis] = (t[window], err, float(ref[window][0] - before))
        yield entry, axes


def settling_times(data: Mapping[str, np.ndarray], step_period: float, steps: int,
                   band: float = SETTLING_BAND, dwell: float = SETTLING_DWELL
                   ) -> list[dict[str, Any]]:
    """Per staircase step: the time after the step when y and z enter, and stay in, the band
    of `band` times that axis's step size until the next step (or the run's end), staying
    there for at least `dwell` times the step period; None when they never do."""
    def settled(t_step: float, t: np.ndarray, err: np.ndarray, size: float) -> float | None:
        outside = np.nonzero(np.abs(err) > band * abs(size))[0]
        if outside.size == 0:
            return 0.0
        last = outside[-1]
        if last == err.size - 1 or t[-1] - t[last + 1] < dwell * step_period - 1e-9:
            return None  # outside at the end, or inside for less than the dwell
        return round(float(t[last + 1] - t_step), 6)

    return _per_step_axis(data, step_period, steps, settled, with_start=True)


def _per_step_axis(data: Mapping[str, np.ndarray], step_period: float, steps: int,
                   value: Callable[[float, np.ndarray, np.ndarray, float], Any],
                   with_start: bool = False) -> list[dict[str, Any]]:
    """Per staircase step: {"step", "y", "z"} ("t_step_s" after "step" too, with_start),
    each axis's value(t_step, t, err, size) over the step (_steps), None for an axis of a
    step the run stopped before."""
    out = []
    for entry, axes in _steps(data, step_period, steps):
        head = entry if with_start else {"step": entry["step"]}
        out.append({**head, **{axis: value(entry["t_step_s"], *axes[axis])
                               if axis in axes else None for axis in ("y", "z")}})
    return out


def level_residuals(data: Mapping[str, np.ndarray], step_period: float, steps: int,
                    dwell: float = SETTLING_DWELL) -> list[dict[str, Any]]:
    """Per staircase step and axis: the largest |error| over the level's last `dwell` of
    the step period (the window a settling must hold through) [m]; None when the run
    stopped before the step. Where a wave heaves the vehicle by more than the band, the
    level never settles under any law and this is what tells them apart."""
    def residual(t_step: float, t: np.ndarray, err: np.ndarray, _size: float) -> float | None:
        tail = t >= t_step + (1 - dwell) * step_period - 1e-9
        return round(float(np.abs(err[tail]).max()), 6) if np.any(tail) else None

    return _per_step_axis(data, step_period, steps, residual)


def overshoots(data: Mapping[str, np.ndarray], step_period: float, steps: int
               ) -> list[dict[str, Any]]:
    """Per staircase step and axis: the largest excursion past the new level, in the step's
    direction, as a fraction of the step size (0 when it never passes it or the step is 0;
    None when the run stopped before the step)."""
    def overshoot(_t_step: float, _t: np.ndarray, err: np.ndarray, size: float) -> float:
        past = np.sign(size) * err
        return round(float(max(past.max(), 0.0) / abs(size)), 6) if size else 0.0

    return _per_step_axis(data, step_period, steps, overshoot)


def deflection_rates(data: Mapping[str, np.ndarray]) -> np.ndarray:
    """The deflections' rates between samples [rad/s], one row per step (theta, psi)."""
    t = data["t"]
    delta = columns(data, "delta", "delta_theta", "delta_psi")
    return np.diff(delta, axis=0) / np.diff(t)[:, None] if t.size > 1 else np.zeros((0, 2))


def gimbal_activity(data: Mapping[str, np.ndarray], servo_tau: float, rate_limit: float
                    ) -> dict[str, Any]:
    """RMS deflection and RMS deflection rate per channel [deg, deg/s] over the run, and the
    fraction of steps with a channel at the servo's rate limit: the servo moves at
    clip((cmd - delta) / tau, +-limit) (derive/closed_loop.py actuator_layer), at its limit
    when |cmd - delta| / tau >= limit at the step's start."""
    delta = columns(data, "delta", "delta_theta", "delta_psi")
    cmd = columns(data, "delta_cmd", "delta_theta_cmd", "delta_psi_cmd")
    rate = deflection_rates(data)
    demanded = np.abs(cmd[:-1] - delta[:-1]) / servo_tau
    limited = np.any(demanded >= rate_limit * (1 - SATURATION_TOLERANCE), axis=1)

    def per_channel(values: np.ndarray) -> dict[str, float]:
        rms = np.sqrt(np.mean(values**2, axis=0)) if values.size else np.zeros(2)
        return {"theta": float(np.degrees(rms[0])), "psi": float(np.degrees(rms[1]))}

    return {"rms_deflection_deg": per_channel(delta),
            "rms_deflection_rate_deg_s": per_channel(rate),
            "rate_limited_fraction": float(np.mean(limited)) if limited.size else 0.0}


def summarize(data: Mapping[str, np.ndarray], transient: float, max_deflection: float
              ) -> dict[str, Any]:
    """The metrics of summary.json (errors after `transient` seconds)."""
    t = data["t"]
    start = int(np.searchsorted(t, transient))  # t is increasing: a view, not a masked copy
    e = tracking_errors(data)[start:]
    rms, peak = _stats(e) if e.size else ({}, {})
    p95 = ({k: float(np.percentile(np.abs(e[:, i]), 95)) for i, k in enumerate(("y", "z", "3d"))}
           if e.size else {})
    saturated = np.any(np.abs(data["delta_cmd"])
                       >= max_deflection * (1 - SATURATION_TOLERANCE), axis=1)
    return {"rms_error_m": rms, "p95_error_m": p95, "max_error_m": peak, **motion(data),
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
