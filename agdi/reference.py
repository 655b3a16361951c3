"""Per-step inputs at the step times: the outer loop's references y_d, z_d and their first
and second derivatives, and the scheduled deflection command of an open-loop run.

The paper's Section VII gives the shapes (a staircase of 50 m in depth and 25 m in east; a
descent to 30 m, then sinusoids of 10 m in y and z with a phase shift) but no timing; the
scenario files choose it. Each function returns the columns by the names of the kernels'
reference layout ("ref" in the manifest), so they are packed by name.
"""

from __future__ import annotations

import numpy as np

Columns = dict[str, np.ndarray]


def staircase(t: np.ndarray, step_y: float, step_z: float, step_period: float,
              steps: int) -> Columns:
    """Level j = 1..steps held for step_period each: y_d = j step_y, z_d = j step_z (Fig. 2)."""
    level = np.minimum(np.floor(t / step_period) + 1, steps)
    zero = np.zeros(t.size)
    return {"y_d": level * step_y, "z_d": level * step_z, "y_d_dot": zero, "z_d_dot": zero,
            "y_d_ddot": zero, "z_d_ddot": zero}


def helix(t: np.ndarray, depth: float, amplitude: float, period: float, phase_rad: float,
          start: float, ramp: float) -> Columns:
    """A descent to `depth`, then y_d = A(tau) sin(w tau), z_d = depth + A(tau) sin(w tau + phase)
    with tau = t - start (Fig. 3). A(tau) = amplitude * min(tau / ramp, 1): the circle grows
    over `ramp` seconds, so the reference is continuous where the sinusoids begin."""
    tau = np.maximum(t - start, 0.0)
    w = 2 * np.pi / period
    growing = tau < ramp
    a = amplitude * np.where(growing, tau / ramp, 1.0)
    a_dot = np.where((t > start) & growing, amplitude / ramp, 0.0)
    out: Columns = {}
    for axis, ph, base in (("y", 0.0, 0.0), ("z", phase_rad, depth)):
        s, c = np.sin(w * tau + ph), np.cos(w * tau + ph)  # a = a_dot = 0 before the start
        out[f"{axis}_d"] = base + a * s
        out[f"{axis}_d_dot"] = a_dot * s + a * w * c
        out[f"{axis}_d_ddot"] = 2 * a_dot * w * c - a * w**2 * s
    return out


def open_loop(t: np.ndarray, schedule: list[list[float]]) -> Columns:
    """The scheduled deflection command of the open-loop law at the times t [rad].

    schedule rows are [t_s, delta_theta_deg, delta_psi_deg] in increasing time; each row is
    held from its time until the next row's, the last to the end; before the first row the
    command is zero. A step time within 1e-9 s of a row's time already has that row.
    """
    rows = np.asarray(schedule, dtype=float).reshape(-1, 3)
    row = np.searchsorted(rows[:, 0], np.asarray(t, dtype=float) + 1e-9, side="right") - 1
    out = np.zeros((np.size(t), 2))
    started = row >= 0
    out[started] = np.radians(rows[row[started], 1:])
    return {"delta_theta_sched": out[:, 0], "delta_psi_sched": out[:, 1]}
