"""The closed-loop run: the compiled step kernel driven through buffers on preallocated logs.

Calling a CasADi function with NumPy arguments costs about 10-30 us of conversion; bound to
preallocated float64 arrays through `Function.buffer()` the same call costs a fraction of a
microsecond. The state log is the buffer: a call reads row k and writes rows k + 1 ...
k + chunk_steps, so nothing is copied and Python runs once per chunk, not per step.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from agdi.kernels import Kernels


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
    """The likely cause if a block of states is not finite or out of its bounds, else None.

    Cheap reductions only (it runs once per chunk, on the hot path): a sum is finite only
    if every entry is.
    """
    idx = {n: i for i, n in enumerate(names)}
    if not np.isfinite(z.sum()):
        bad = [names[i] for i in np.nonzero(~np.isfinite(z).all(axis=0))[0]]
        return f"non-finite {', '.join(bad[:6])} (a singular or unstable controller)"
    dy, dz = z[:, idx["y"]] - ref[:, 0], z[:, idx["z"]] - ref[:, 1]
    error2 = np.max(dy * dy + dz * dz)
    if error2 > limits["error"] ** 2:
        return (f"tracking error {np.sqrt(error2):.4g} m beyond {limits['error']:g} m "
                "(the loop is not tracking: unstable gains?)")
    vel = z[:, idx["u"]:idx["w"] + 1]
    speed2 = np.max(np.einsum("ij,ij->i", vel, vel))
    if speed2 > limits["speed"] ** 2:
        return f"speed {np.sqrt(speed2):.3g} m/s beyond {limits['speed']:g} m/s"
    rate = np.max(np.abs(z[:, idx["p"]:idx["r"] + 1]))
    if rate > limits["rate"]:
        return f"body rate {rate:.3g} rad/s beyond {limits['rate']:g} rad/s"
    if np.max(np.abs(z[:, idx["theta"]])) > np.radians(85):
        return "pitch beyond 85 deg (Euler-angle singularity ahead)"
    return None


def schedule(inputs: Inputs, chunk: int) -> tuple[int, int, np.ndarray, np.ndarray,
                                                   np.ndarray]:
    """Steps n, steps padded to whole chunks, and for the padded run: times, reference
    (the last row repeated) and sample flags. The rows past n are dropped at the end."""
    n = inputs.reference.shape[0] - 1
    padded = -(-n // chunk) * chunk
    t = np.arange(padded + 1) * inputs.dt
    ref = np.empty((padded + 1, inputs.reference.shape[1]))
    ref[:n + 1] = inputs.reference
    ref[n + 1:] = inputs.reference[-1]
    sample = (np.arange(padded) % inputs.steps_per_sample == 0).astype(float)
    return n, padded, t, ref, sample


def run(kernels: Kernels, inputs: Inputs, progress: Callable[[int], None] | None = None) -> Run:
    """Step the closed loop over the reference's length; stop early on NaN or divergence.

    The chunk kernel advances `chunk_steps` steps per call, reading the reference and the
    sample schedule of those steps and writing their states straight into the log.
    """
    names = kernels.manifest["z"]
    chunk = kernels.manifest["chunk_steps"]
    n, padded, t, ref, sample = schedule(inputs, chunk)
    nz = len(names)
    log = np.empty((padded + 1, nz))
    log[0] = inputs.z0
    f = kernels.functions["chunk"]
    buf, trigger = f.buffer()
    fixed = {"dt": np.array([inputs.dt]), "gains": inputs.gains, "loop": inputs.loop,
             "env": inputs.env, "p_plant": inputs.p_plant, "p_ctrl": inputs.p_ctrl}
    keep = {k: np.ascontiguousarray(v, dtype=float) for k, v in fixed.items()}
    for name, arr in keep.items():
        buf.set_arg(f.index_in(name), memoryview(arr))
    i_z, i_t, i_s, i_ref = (f.index_in(k) for k in ("z", "t", "sample", "ref"))
    flat_log, flat_ref = memoryview(log.reshape(-1)), memoryview(ref.reshape(-1))
    flat_t, flat_s = memoryview(t), memoryview(sample)
    nr = ref.shape[1]
    stopped = None
    start = time.perf_counter()
    for k in range(0, padded, chunk):
        buf.set_arg(i_z, flat_log[k * nz:(k + 1) * nz])
        buf.set_arg(i_t, flat_t[k:k + chunk])
        buf.set_arg(i_s, flat_s[k:k + chunk])
        buf.set_arg(i_ref, flat_ref[k * nr:(k + chunk) * nr])
        buf.set_res(0, flat_log[(k + 1) * nz:(k + chunk + 1) * nz])
        trigger()
        block = slice(k + 1, min(k + chunk, n) + 1)
        cause = divergence(log[block], ref[block], names, inputs.limits)
        if cause is not None:
            bad = k + 1 + _first_bad_row(log[block], ref[block], names, inputs.limits)
            stopped = f"stopped at t = {t[bad]:.3f} s: {cause}"
            n = bad
            break
        if progress is not None:
            progress(block.stop - block.start)
    wall = time.perf_counter() - start
    return Run(t=t[:n + 1], z=log[:n + 1], reference=ref[:n + 1], stopped=stopped, wall_s=wall)


def _first_bad_row(block: np.ndarray, ref: np.ndarray, names: list[str],
                   limits: dict[str, float]) -> int:
    for i in range(block.shape[0]):
        if divergence(block[i:i + 1], ref[i:i + 1], names, limits) is not None:
            return i
    return block.shape[0] - 1
