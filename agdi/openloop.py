"""Open-loop runs of the plant with fixed gimbal angles (vehicle checks, no controller).

They use the generated RK4 step of the closed loop, `advance`, with the deflection held at
its command (the servo then does not move) in still water: the same integrator as every
closed-loop run, not a second one.
"""

from __future__ import annotations

import numpy as np

from agdi.kernels import Kernels


def simulate(kernels: Kernels, p: np.ndarray, x0: np.ndarray, delta: np.ndarray,
             dt: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """RK4 of the plant x' = f(x, delta, p) with delta held; returns (t, states N x 12)."""
    man = kernels.manifest
    names = {n: i for i, n in enumerate(man["z"])}
    n = round(duration / dt)
    z = np.zeros((n + 1, len(names)))
    z[0, :12] = x0
    z[:, [names["delta_theta"], names["delta_psi"]]] = delta
    z[:, [names["delta_theta_cmd"], names["delta_psi_cmd"]]] = delta
    loop = np.ones(len(man["loop"]))  # positive servo settings; the servo rate is zero here
    env = np.zeros(len(man["env"]))
    env[man["env"].index("wave_period")] = 1.0  # no wave (zero amplitude), a valid period
    f = kernels.functions["advance"]
    buf, trigger = f.buffer()
    t_now, step = np.zeros(1), np.array([dt])
    for name, arr in {"t": t_now, "dt": step, "loop": loop, "env": env,
                      "p": np.ascontiguousarray(p, dtype=float)}.items():
        buf.set_arg(f.index_in(name), memoryview(arr))
    flat, nz = memoryview(z.reshape(-1)), z.shape[1]
    for k in range(n):
        t_now[0] = k * dt
        buf.set_arg(f.index_in("z"), flat[k * nz:(k + 1) * nz])
        buf.set_res(0, flat[(k + 1) * nz:(k + 2) * nz])
        trigger()
    return np.arange(n + 1) * dt, z[:, :12].copy()


def cruise_speed(kernels: Kernels, p: np.ndarray, duration: float = 300.0) -> float:
    """Steady forward speed with the gimbal centred, from rest."""
    _, xs = simulate(kernels, p, np.zeros(12), np.zeros(2), 0.05, duration)
    return float(xs[-1, 6])
