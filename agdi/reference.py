"""References at the step times: the outer loop's [y_d, z_d, y_d', z_d', y_d'', z_d''], and
the held actuator command of an open-loop run.

The paper's Section VII gives the shapes (a staircase of 50 m in depth and 25 m in east; a
descent to 30 m, then sinusoids of 10 m in y and z with a phase shift) but no timing; the
scenario files choose it.
"""

from __future__ import annotations

import numpy as np


def staircase(t: np.ndarray, step_y: float, step_z: float, step_period: float,
              steps: int) -> np.ndarray:
    """Level j = 1..steps held for step_period each: y_d = j step_y, z_d = j step_z (Fig. 2)."""
    level = np.minimum(np.floor(t / step_period) + 1, steps)
    out = np.zeros((t.size, 6))
    out[:, 0] = level * step_y
    out[:, 1] = level * step_z
    return out


def helix(t: np.ndarray, depth: float, amplitude: float, period: float, phase_rad: float,
          start: float, ramp: float) -> np.ndarray:
    """A descent to `depth`, then y_d = A(tau) sin(w tau), z_d = depth + A(tau) sin(w tau + phase)
    with tau = t - start (Fig. 3). A(tau) = amplitude * min(tau / ramp, 1): the circle grows
    over `ramp` seconds, so the reference is continuous where the sinusoids begin."""
    tau = np.maximum(t - start, 0.0)
    w = 2 * np.pi / period
    growing = tau < ramp
    a = amplitude * np.where(growing, tau / ramp, 1.0)
    a_dot = np.where((t > start) & growing, amplitude / ramp, 0.0)
    out = np.zeros((t.size, 6))
    for col, ph, base in ((0, 0.0, 0.0), (1, phase_rad, depth)):
        s, c = np.sin(w * tau + ph), np.cos(w * tau + ph)  # a = a_dot = 0 before the start
        out[:, col] = base + a * s
        out[:, 2 + col] = a_dot * s + a * w * c
        out[:, 4 + col] = 2 * a_dot * w * c - a * w**2 * s
    return out


def open_loop_schedule(t: np.ndarray, schedule: list[list[float]]) -> np.ndarray:
    """The held command [delta_theta, delta_psi] [rad] at the times t (N x 2).

    schedule rows are [t_s, delta_theta_deg, delta_psi_deg] in increasing time; each row is
    held from its time until the next row's, the last to the end; before the first row the
    command is zero. A step time within 1e-9 s of a row's time already has that row.
    """
    rows = np.asarray(schedule, dtype=float).reshape(-1, 3)
    row = np.searchsorted(rows[:, 0], np.asarray(t, dtype=float) + 1e-9, side="right") - 1
    out = np.zeros((np.size(t), 2))
    started = row >= 0
    out[started] = np.radians(rows[row[started], 1:])
    return out
