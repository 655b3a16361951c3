"""Open-loop runs of the plant: a scheduled fin or gimbal command and no controller.

`run_schedule` is the one place that steps an open-loop run. It uses the generated RK4 step
of the closed loop, `advance` (plant and servo with the command held, in the water `env`):
the same integrator as every closed-loop run, not a second one. At each step the command
is the scheduled one, `delta_cmd[k]`; the servo and its rate limit then move the fins (or
the gimbal) towards it. Scenario schedules change only at control samples
(agdi/scenario.py), so a kernel that reads the command once per sample gives the same run.
"""

from __future__ import annotations

import numpy as np

from agdi.kernels import Kernels


def run_schedule(kernels: Kernels, p: np.ndarray, z0: np.ndarray, t: np.ndarray,
                 delta_cmd: np.ndarray, loop: np.ndarray, env: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Step the plant over the uniform times t with the command delta_cmd (N x 2, rad).

    z0 is a closed-loop state (manifest "z"; only the plant and the deflections move).
    Returns the plant states (N x 12) and the deflections (N x 2).
    """
    man = kernels.manifest
    names = {n: i for i, n in enumerate(man["z"])}
    n = len(t)
    z = np.zeros((n, len(names)))
    z[0] = z0
    z[:, [names["delta_theta_cmd"], names["delta_psi_cmd"]]] = delta_cmd
    f = kernels.functions["advance"]
    buf, trigger = f.buffer()
    t_now = np.zeros(1)
    step = np.array([t[1] - t[0] if n > 1 else 0.0])
    for name, arr in {"t": t_now, "dt": step, "loop": loop, "env": env, "p": p}.items():
        buf.set_arg(f.index_in(name), memoryview(np.ascontiguousarray(arr, dtype=float)))
    flat, nz = memoryview(z.reshape(-1)), z.shape[1]
    held = slice(names["delta_theta_cmd"], names["delta_psi_cmd"] + 1)
    for k in range(n - 1):
        t_now[0] = t[k]
        buf.set_arg(f.index_in("z"), flat[k * nz:(k + 1) * nz])
        buf.set_res(0, flat[(k + 1) * nz:(k + 2) * nz])
        trigger()
        z[k + 1, held] = delta_cmd[k + 1]  # advance carried row k's command; the next holds
    return z[:, :12].copy(), z[:, [names["delta_theta"], names["delta_psi"]]].copy()


def simulate(kernels: Kernels, p: np.ndarray, x0: np.ndarray, delta: np.ndarray,
             dt: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """The plant x' = f(x, delta, p) with delta held from t = 0 (the servo does not move),
    in still water; returns (t, states N x 12)."""
    man = kernels.manifest
    names = {n: i for i, n in enumerate(man["z"])}
    t = np.arange(round(duration / dt) + 1) * dt
    z0 = np.zeros(len(names))
    z0[:12] = x0
    z0[[names["delta_theta"], names["delta_psi"]]] = delta
    loop = np.ones(len(man["loop"]))  # positive servo settings; the servo rate is zero here
    states, _ = run_schedule(kernels, p, z0, t, np.tile(np.asarray(delta, float), (t.size, 1)),
                             loop, still_water(kernels))
    return t, states


def still_water(kernels: Kernels) -> np.ndarray:
    """The env vector of still water: no current, no wave (zero amplitude, a valid period)."""
    env = np.zeros(len(kernels.manifest["env"]))
    env[kernels.manifest["env"].index("wave_period")] = 1.0
    return env


def cruise_speed(kernels: Kernels, p: np.ndarray, duration: float = 300.0) -> float:
    """Steady forward speed with the gimbal centred, from rest."""
    _, xs = simulate(kernels, p, np.zeros(12), np.zeros(2), 0.05, duration)
    return float(xs[-1, 6])
