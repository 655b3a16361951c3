"""Open-loop runs of the plant kernel with fixed gimbal angles (vehicle checks, no controller)."""

from __future__ import annotations

import numpy as np

from agdi.kernels import Kernels


def simulate(kernels: Kernels, p: np.ndarray, x0: np.ndarray, delta: np.ndarray,
             dt: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """RK4 of the plant x' = f(x, delta, p) with delta held; returns (t, states N x 12)."""
    f = kernels.functions["plant"]
    n = round(duration / dt)
    out = np.empty((n + 1, 12))
    out[0] = x0
    x = np.array(x0, dtype=float)
    xin = np.empty(12)
    xdot = np.empty(12)
    d = np.array(delta, dtype=float)
    still_water = np.zeros(6)
    buf, trigger = f.buffer()
    buf.set_arg(0, memoryview(xin))
    buf.set_arg(1, memoryview(d))
    buf.set_arg(2, memoryview(p))
    buf.set_arg(3, memoryview(still_water))
    buf.set_res(0, memoryview(xdot))

    def rate(state: np.ndarray) -> np.ndarray:
        xin[:] = state
        trigger()
        return xdot.copy()

    for i in range(n):
        k1 = rate(x)
        k2 = rate(x + 0.5 * dt * k1)
        k3 = rate(x + 0.5 * dt * k2)
        k4 = rate(x + dt * k3)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[i + 1] = x
    return np.linspace(0.0, n * dt, n + 1), out


def cruise_speed(kernels: Kernels, p: np.ndarray, duration: float = 300.0) -> float:
    """Steady forward speed with the gimbal centred, from rest."""
    _, xs = simulate(kernels, p, np.zeros(12), np.zeros(2), 0.05, duration)
    return float(xs[-1, 6])
