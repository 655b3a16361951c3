"""The one driver of every run: the compiled chunk kernel stepped on a preallocated log.

Single runs, seeded variants, campaigns, open-loop manoeuvres and the bench all step through
`run` here, so they stop at the same step for the same cause. Calling a CasADi function
with NumPy arguments costs about 10-30 us of conversion; bound to preallocated float64
arrays through `Function.buffer()` the same call costs a fraction of a microsecond. The
state log is the buffer: a call reads row k and writes rows k + 1 ... k + chunk_steps, so
nothing is copied and Python runs once per chunk, not per step. The buffers are bound by
the chunk kernel's signature in the contract, port by port, by name.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from agdi.kernels import Kernels
from derive.ports import Layout

# Pitch beyond which a run stops: the Euler-angle kinematics (1) are singular at 90 deg.
PITCH_LIMIT_RAD = float(np.radians(85.0))


@dataclass(frozen=True)
class Inputs:
    """Everything one run needs, as arrays packed in contract order."""

    z0: np.ndarray          # closed-loop state (layout "z")
    reference: np.ndarray   # (N + 1) x n_ref per-step input at t_0..t_N (layout "ref")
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


def divergence(z: np.ndarray, ref: np.ndarray, z_layout: Layout, ref_layout: Layout,
               limits: dict[str, float]) -> str | None:
    """The likely cause if a block of states is not finite or out of its bounds, else None.

    Cheap reductions only (it runs once per chunk, on the hot path): a sum is finite only
    if every entry is.
    """
    if not np.isfinite(z.sum()):
        bad = [z_layout.names[i] for i in np.nonzero(~np.isfinite(z).all(axis=0))[0]]
        return f"non-finite {', '.join(bad[:6])} (a singular or unstable controller)"
    dy = z[:, z_layout.index("y")] - ref[:, ref_layout.index("y_d")]
    dz = z[:, z_layout.index("z")] - ref[:, ref_layout.index("z_d")]
    error2 = np.max(dy * dy + dz * dz)
    if error2 > limits["error"] ** 2:
        return (f"tracking error {np.sqrt(error2):.4g} m beyond {limits['error']:g} m "
                "(the loop is not tracking: unstable gains?)")
    vel = z[:, z_layout.indices("u", "v", "w")]
    speed2 = np.max(np.einsum("ij,ij->i", vel, vel))
    if speed2 > limits["speed"] ** 2:
        return f"speed {np.sqrt(speed2):.3g} m/s beyond {limits['speed']:g} m/s"
    rate = np.max(np.abs(z[:, z_layout.indices("p", "q", "r")]))
    if rate > limits["rate"]:
        return f"body rate {rate:.3g} rad/s beyond {limits['rate']:g} rad/s"
    if np.max(np.abs(z[:, z_layout.index("theta")])) > PITCH_LIMIT_RAD:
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
    sample schedule of those steps and writing their states straight into the log. A stop
    keeps the states up to the first bad step, and the time of that step.
    """
    con = kernels.contract
    z_layout, ref_layout = con.layout("z"), con.layout("ref")
    chunk = con.chunk_steps
    n, padded, t, ref, sample = schedule(inputs, chunk)
    nz = len(z_layout)
    log = np.empty((padded + 1, nz))
    log[0] = inputs.z0
    f = kernels.functions["chunk"]
    buf, trigger = f.buffer()
    held = {"dt": np.array([inputs.dt]), "gains": inputs.gains, "loop": inputs.loop,
            "env": inputs.env, "p_plant": inputs.p_plant, "p_ctrl": inputs.p_ctrl}
    per_step = {"t": (t, 1), "sample": (sample, 1), "ref": (ref, ref.shape[1])}
    keep = {}  # the held arrays must outlive the buffer
    views = {}
    for port in con.kernels["chunk"].inputs:
        if port.per_step:
            array, width = per_step[port.name]
            views[port.name] = (memoryview(array.reshape(-1)), width)
        elif port.name != "z":
            keep[port.name] = np.ascontiguousarray(held[port.name], dtype=float)
            if keep[port.name].size != port.shape[0] * port.shape[1]:
                raise ValueError(f"chunk input {port.name}: {keep[port.name].size} values, "
                                 f"the kernel takes {port.shape}")
            buf.set_arg(f.index_in(port.name), memoryview(keep[port.name]))
    index = {name: f.index_in(name) for name in (*views, "z")}
    flat_log = memoryview(log.reshape(-1))
    stopped = None
    start = time.perf_counter()
    for k in range(0, padded, chunk):
        buf.set_arg(index["z"], flat_log[k * nz:(k + 1) * nz])
        for name, (view, width) in views.items():
            buf.set_arg(index[name], view[k * width:(k + chunk) * width])
        buf.set_res(0, flat_log[(k + 1) * nz:(k + chunk + 1) * nz])
        trigger()
        block = slice(k + 1, min(k + chunk, n) + 1)
        cause = divergence(log[block], ref[block], z_layout, ref_layout, inputs.limits)
        if cause is not None:
            bad = k + 1 + _first_bad_row(log[block], ref[block], z_layout, ref_layout,
                                         inputs.limits)
            stopped = f"stopped at t = {t[bad]:.3f} s: {cause}"
            n = bad
            break
        if progress is not None:
            progress(block.stop - block.start)
    wall = time.perf_counter() - start
    return Run(t=t[:n + 1], z=log[:n + 1], reference=ref[:n + 1], stopped=stopped, wall_s=wall)


def _first_bad_row(block: np.ndarray, ref: np.ndarray, z_layout: Layout, ref_layout: Layout,
                   limits: dict[str, float]) -> int:
    for i in range(block.shape[0]):
        if divergence(block[i:i + 1], ref[i:i + 1], z_layout, ref_layout, limits) is not None:
            return i
    return block.shape[0] - 1
