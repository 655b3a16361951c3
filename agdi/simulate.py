"""The closed-loop run: the compiled step kernel driven through buffers on preallocated logs.

Calling a CasADi function with NumPy arguments costs about 10-30 us of conversion; bound to
preallocated float64 arrays through `Function.buffer()` the same call costs a fraction of a
microsecond (docs in ../shared/design/ARCHITECTURE.md). The state log is the buffer: step k
reads row k and writes row k + 1, so nothing is copied.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from agdi.kernels import Kernels

CHECK_EVERY = 500  # steps between NaN/divergence checks (vectorised over the block)


@dataclass(frozen=True)
class Inputs:
    """Everything one run needs, as arrays in manifest order."""

    z0: np.ndarray          # closed-loop state (manifest "z")
    reference: np.ndarray   # (N + 1) x 6 outer reference at t_0..t_N: y, z, rates, accels
    gains: np.ndarray
    loop: np.ndarray
    env: np.ndarray
    p_plant: np.ndarray
    p_ctrl: np.ndarray
    dt: float
    steps_per_sample: int
    limits: dict[str, float]  # divergence bounds: "speed", "rate", "error"


@dataclass(frozen=True)
class Run:
    """What a run produced: times, states (N x nz), and why it stopped early (or None)."""

    t: np.ndarray
    z: np.ndarray
    reference: np.ndarray
    stopped: str | None
    wall_s: float


def divergence(z: np.ndarray, ref: np.ndarray, names: list[str],
               limits: dict[str, float]) -> str | None:
    """The likely cause if a block of states is not finite or out of its bounds, else None."""
    idx = {n: i for i, n in enumerate(names)}
    if not np.all(np.isfinite(z)):
        bad = [names[i] for i in np.nonzero(~np.isfinite(z).all(axis=0))[0]]
        return f"non-finite {', '.join(bad[:6])} (a singular or unstable controller)"
    error = np.hypot(z[:, idx["y"]] - ref[:, 0], z[:, idx["z"]] - ref[:, 1])
    if np.max(error) > limits["error"]:
        return (f"tracking error {np.max(error):.4g} m beyond {limits['error']:g} m "
                "(the loop is not tracking: unstable gains?)")
    speed = np.linalg.norm(z[:, [idx["u"], idx["v"], idx["w"]]], axis=1)
    if np.max(speed) > limits["speed"]:
        return f"speed {np.max(speed):.3g} m/s beyond {limits['speed']:g} m/s"
    rates = np.abs(z[:, [idx["p"], idx["q"], idx["r"]]])
    if np.max(rates) > limits["rate"]:
        return f"body rate {np.max(rates):.3g} rad/s beyond {limits['rate']:g} rad/s"
    if np.max(np.abs(z[:, idx["theta"]])) > np.radians(85):
        return "pitch beyond 85 deg (Euler-angle singularity ahead)"
    return None


def run(kernels: Kernels, inputs: Inputs, progress: Callable[[int], None] | None = None) -> Run:
    """Step the closed loop over the reference's length; stop early on NaN or divergence."""
    names = kernels.manifest["z"]
    n = inputs.reference.shape[0] - 1
    log = np.empty((n + 1, len(names)))
    log[0] = inputs.z0
    t = np.arange(n + 1) * inputs.dt
    ref = np.ascontiguousarray(inputs.reference, dtype=float)
    f = kernels.functions["step"]
    buf, trigger = f.buffer()
    t_now, flag, dt = np.zeros(1), np.zeros(1), np.array([inputs.dt])
    fixed = {"t": t_now, "sample": flag, "dt": dt, "gains": inputs.gains, "loop": inputs.loop,
             "env": inputs.env, "p_plant": inputs.p_plant, "p_ctrl": inputs.p_ctrl}
    for name, arr in fixed.items():
        buf.set_arg(f.index_in(name), memoryview(np.ascontiguousarray(arr, dtype=float)))
    i_z, i_ref = f.index_in("z"), f.index_in("ref")
    flat_log, flat_ref = memoryview(log.reshape(-1)), memoryview(ref.reshape(-1))
    nz, nr = log.shape[1], ref.shape[1]
    every = inputs.steps_per_sample
    stopped = None
    start = time.perf_counter()
    k = 0
    while k < n:
        block_end = min(k + CHECK_EVERY, n)
        first = k
        for k in range(first, block_end):
            t_now[0] = t[k]
            flag[0] = 1.0 if k % every == 0 else 0.0
            buf.set_arg(i_z, flat_log[k * nz:(k + 1) * nz])
            buf.set_arg(i_ref, flat_ref[k * nr:(k + 1) * nr])
            buf.set_res(0, flat_log[(k + 1) * nz:(k + 2) * nz])
            trigger()
        k = block_end
        block = slice(first + 1, k + 1)
        cause = divergence(log[block], ref[block], names, inputs.limits)
        if cause is not None:
            bad = first + 1 + _first_bad_row(log[block], ref[block], names, inputs.limits)
            stopped = f"stopped at t = {t[bad]:.3f} s: {cause}"
            log, t, ref = log[:bad + 1], t[:bad + 1], ref[:bad + 1]
            break
        if progress is not None:
            progress(k - first)
    wall = time.perf_counter() - start
    return Run(t=t, z=log, reference=ref, stopped=stopped, wall_s=wall)


def _first_bad_row(block: np.ndarray, ref: np.ndarray, names: list[str],
                   limits: dict[str, float]) -> int:
    for i in range(block.shape[0]):
        if divergence(block[i:i + 1], ref[i:i + 1], names, limits) is not None:
            return i
    return block.shape[0] - 1
