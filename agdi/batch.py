"""`agdi run SCENARIO --runs N`: N seeded variants of a scenario, batched.

Run i draws its Table I variations and its disturbances (wave phase, current direction)
from seed S + i. The runs go through the compiled batch kernel `batch_runs` at a time,
side by side in one call per chunk, the kernel's OpenMP loop putting each run on a core
(measured against worker processes in docs/performance.md). Each finished run writes its
summary at once; Ctrl-C keeps those and the aggregate of the runs finished so far.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from agdi import figures, metrics, results, runner, scenario, simulate
from agdi.errors import UserError
from agdi.kernels import Kernels


def _advance_group(k: Kernels, group: list[simulate.Inputs], progress: Any) -> list[
        simulate.Run]:
    """Step the runs of one group together through the batch kernel; pad with copies."""
    man = k.manifest
    width = man["batch_runs"]
    chunk, names = man["chunk_steps"], man["z"]
    nz = len(names)
    lead = group[0]
    n, padded, t, ref, sample = simulate.schedule(lead, chunk)
    members = group + [group[-1]] * (width - len(group))
    logs = [np.empty((padded + 1, nz)) for _ in members]
    for log, inp in zip(logs, members, strict=True):
        log[0] = inp.z0
    f = k.functions["batch"]
    buf, trigger = f.buffer()
    held = {
        "dt": np.array([lead.dt]), "gains": lead.gains, "loop": lead.loop, "p_ctrl": lead.p_ctrl,
        "env": np.concatenate([m.env for m in members]),
        "p_plant": np.concatenate([m.p_plant for m in members]),
    }
    held = {key: np.ascontiguousarray(v, dtype=float) for key, v in held.items()}
    for key, arr in held.items():
        buf.set_arg(f.index_in(key), memoryview(arr))
    z_in = np.empty(nz * width)
    out = np.empty(nz * chunk * width)
    buf.set_arg(f.index_in("z"), memoryview(z_in))
    buf.set_res(0, memoryview(out))
    i_t, i_s, i_ref = (f.index_in(key) for key in ("t", "sample", "ref"))
    flat_ref = memoryview(ref.reshape(-1))
    nr = ref.shape[1]
    ends = [n] * len(members)
    stopped: list[str | None] = [None] * len(members)
    start = time.perf_counter()
    for c in range(0, padded, chunk):
        for b, log in enumerate(logs):
            z_in[b * nz:(b + 1) * nz] = log[c]
        buf.set_arg(i_t, memoryview(t[c:c + chunk]))
        buf.set_arg(i_s, memoryview(sample[c:c + chunk]))
        buf.set_arg(i_ref, flat_ref[c * nr:(c + chunk) * nr])
        trigger()
        block = slice(c + 1, min(c + chunk, n) + 1)
        for b, log in enumerate(logs):
            log[c + 1:c + chunk + 1] = out[b * nz * chunk:(b + 1) * nz * chunk].reshape(chunk, nz)
            if stopped[b] is None:
                cause = simulate.divergence(log[block], ref[block], names, members[b].limits)
                if cause is not None:
                    ends[b] = block.start
                    stopped[b] = f"stopped near t = {t[block.start]:.1f} s: {cause}"
        if progress is not None:
            progress((block.stop - block.start) * len(group))
        if all(s is not None for s in stopped[:len(group)]):
            break
    wall = (time.perf_counter() - start) / len(group)  # each run's share of the group
    return [simulate.Run(t=t[:ends[b] + 1], z=logs[b][:ends[b] + 1], reference=ref[:ends[b] + 1],
                         stopped=stopped[b], wall_s=wall) for b in range(len(group))]


def aggregate(summaries: list[dict[str, Any]]) -> dict[str, Any]:
    """mean, p95 and max of every numeric metric over the runs."""
    keys = ("rms_error_m", "max_error_m", "max_abs_deflection_deg")
    out: dict[str, Any] = {}
    for key in keys:
        for sub in summaries[0][key]:
            values = np.array([s[key][sub] for s in summaries], dtype=float)
            out[f"{key}.{sub}"] = {"mean": float(values.mean()),
                                   "p95": float(np.percentile(values, 95)),
                                   "max": float(values.max())}
    for key in ("saturated_fraction", "along_track_m"):
        values = np.array([s[key] for s in summaries], dtype=float)
        out[key] = {"mean": float(values.mean()), "p95": float(np.percentile(values, 95)),
                    "max": float(values.max())}
    return out


def run_batch(path: str, out: Path | None, overrides: list[str], runs: int,
              seed: int | None) -> dict[str, Any]:
    """Run `runs` seeded variants; write run_NNN/summary.json, aggregate.json, spread.png."""
    base = scenario.load(path, overrides)
    kind = base.data["reference"]["kind"]
    if kind in scenario.OPEN_LOOP_KINDS:
        raise UserError(f"--runs with reference.kind {kind!r}; allowed: a closed-loop kind "
                        "(an open-loop run has no seeded variation)")
    first = seed if seed is not None else base.data["seed"]
    out = out or Path("results") / f"{base.name}-runs"
    k, _, _ = scenario.build(base)
    width = k.manifest["batch_runs"] if "batch" in k.functions else 1
    bar = runner.progress_bar(runs * round(base.data["time"]["duration"]
                                           / base.data["time"]["dt"]), k.mode)
    summaries: list[dict[str, Any]] = []
    errors: list[np.ndarray] = []
    start = time.perf_counter()
    stepping = 0.0  # seconds inside the kernels, the part batching speeds up
    interrupted = False
    try:
        for g in range(0, runs, width):
            ids = list(range(g, min(g + width, runs)))
            built = [scenario.build(scenario.with_seed(base, first + i), k,
                                    draw_disturbances=True) for i in ids]
            group = [inp for _, inp, _ in built]
            done = (_advance_group(k, group, bar.update if bar else None) if width > 1
                    else [simulate.run(k, group[0])])
            stepping += sum(run.wall_s for run in done)
            for i, (_, _, facts), run in zip(ids, built, done, strict=True):
                sc_i = scenario.with_seed(base, first + i)
                arrays = runner.trajectory_arrays(run, k.manifest["z"])
                summary = runner.summary_of(sc_i, run, arrays, facts, k.mode)
                results.write_json(out / f"run_{i:03d}" / "summary.json", summary)
                summaries.append(summary)
                e = metrics.tracking_errors(arrays["state"], arrays["reference"][:, 1:])[:, 2]
                errors.append(e)
    except KeyboardInterrupt:
        interrupted = True
    wall = time.perf_counter() - start
    if bar is not None:
        bar.close()
    if not summaries:
        raise KeyboardInterrupt
    doc = {
        "scenario": base.name, "runs": len(summaries), "runs_asked": runs, "first_seed": first,
        "interrupted": interrupted, "kernels": k.mode, "batch_runs": width,
        "wall_time_s": wall, "stepping_s": stepping,
        "stopped_runs": [s["seed"] for s in summaries if s["stopped"]],
        "metrics": aggregate(summaries),
    }
    if not interrupted:  # one more run, alone, as the serial reference
        serial = serial_wall_s(k, base, first)
        doc["serial_one_run_s"] = serial
        doc["speedup_over_serial"] = serial * len(summaries) / stepping
    results.write_json(out / "aggregate.json", doc)
    n = min(e.size for e in errors)
    t = np.arange(n) * base.data["time"]["dt"]
    figures.write_spread_figure(out, t, np.array([e[:n] for e in errors]),
                                np.array([s["rms_error_m"]["3d"] for s in summaries]),
                                title=f"{base.name}: {len(summaries)} seeded runs",
                                transient_s=base.data["time"]["transient"])
    if interrupted:
        raise KeyboardInterrupt
    return doc


def serial_wall_s(k: Kernels, base: scenario.Scenario, seed: int, repeats: int = 3) -> float:
    """Wall time of the first run alone on the single-run path (median of `repeats`): the
    serial reference of the speedup."""
    _, inputs, _ = scenario.build(scenario.with_seed(base, seed), k, draw_disturbances=True)
    return float(np.median([simulate.run(k, inputs).wall_s for _ in range(repeats)]))
