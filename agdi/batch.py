"""`agdi run SCENARIO --runs N`: N seeded variants of a scenario, one after the other.

Run i draws its Table I variations and its disturbances (wave phase, current direction)
from seed S + i, and steps through the same driver as a single run (agdi/driver.py), so a
variant stops where it would stop alone, for the same cause. Memory stays bounded: each
run's summary is written as it finishes and only a decimated error trace of it is kept for
the spread figure. Ctrl-C or SIGTERM keeps the finished runs and their aggregate. For many
runs on every core, or on a cluster, `agdi campaign` runs the same variants on Dask.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agdi import driver, figures, metrics, results, runner, scenario, trajectory
from agdi.errors import UserError
from agdi.kernels import Kernels

# Points of each run's error trace kept for the spread figure (the figure shows at most
# figures.MAX_POINTS per line anyway).
TRACE_POINTS = 2000


@dataclass(frozen=True)
class Variant:
    """One seeded variant of a scenario, run: the kernels it ran on, its scenario (with its
    seed), the run, its trajectory arrays and its summary."""

    kernels: Kernels
    scenario: scenario.Scenario
    run: driver.Run
    arrays: dict[str, np.ndarray]
    summary: dict[str, Any]


def variant(base: scenario.Scenario, seed: int, kernels: Kernels | None = None,
            progress: Callable[[int], None] | None = None) -> Variant:
    """Run the variant of `base` drawn with `seed`: its Table I variations and disturbances
    (wave phase, current direction) from the seed, stepped by the one driver. Every seeded
    run takes this path (`agdi run --runs`, `agdi compare --runs`, campaign blocks)."""
    sc = scenario.with_seed(base, seed)
    k, inputs, facts = scenario.build(sc, kernels, draw_disturbances=True)
    run = driver.run(k, inputs, progress=progress)
    arrays = trajectory.arrays(run, k.contract.layout("z"), k.contract.layout("ref"))
    return Variant(k, sc, run, arrays, runner.summary_of(sc, run, arrays, facts, k.mode))


# The metrics aggregated over the runs: per axis, and scalar.
PER_AXIS = ("rms_error_m", "p95_error_m", "max_error_m", "max_abs_deflection_deg",
            "rms_deflection_deg", "rms_deflection_rate_deg_s")
SCALARS = ("saturated_fraction", "rate_limited_fraction", "along_track_m")


def aggregate(summaries: list[dict[str, Any]]) -> dict[str, Any]:
    """mean, p95 and max of every numeric metric over the runs that were not stopped, with
    the keys of the first finished run."""
    finished = [s for s in summaries if not s["stopped"]]
    out: dict[str, Any] = {}
    if not finished:
        return out
    first = finished[0]
    for key in (k for k in PER_AXIS if k in first):
        for sub in first[key]:
            out[f"{key}.{sub}"] = _stats([s[key][sub] for s in finished])
    for key in (k for k in SCALARS if k in first):
        out[key] = _stats([s[key] for s in finished])
    return out


def _stats(values: list[float]) -> dict[str, float]:
    v = np.array(values, dtype=float)
    return {"mean": float(v.mean()), "p95": float(np.percentile(v, 95)), "max": float(v.max())}


def run_batch(path: str, out: Path | None, overrides: list[str], runs: int,
              seed: int | None) -> dict[str, Any]:
    """Run `runs` seeded variants; write run_NNN/summary.json, aggregate.json, spread.png.

    Returns the aggregate; raises KeyboardInterrupt after writing what finished when
    interrupted.
    """
    base = scenario.load(path, overrides)
    if base.open_loop:
        raise UserError(f"--runs with reference.kind {base.data['reference']['kind']!r}; "
                        "allowed: a closed-loop kind (an open-loop run has no seeded variation)")
    first = seed if seed is not None else base.data["seed"]
    out = out or Path("results") / f"{base.name}-runs"
    k, _, _ = scenario.build(base)
    bar = runner.progress_bar(runs * base.steps, k.mode)
    summaries: list[dict[str, Any]] = []
    traces: list[np.ndarray] = []
    every = max(1, base.steps // TRACE_POINTS)
    interrupted = False
    start = time.perf_counter()
    with results.staged(out) as stage:
        try:
            for i in range(runs):
                v = variant(base, first + i, k, progress=bar.update if bar else None)
                results.write_json(stage / f"run_{i:03d}" / "summary.json", v.summary)
                summaries.append(v.summary)
                traces.append(metrics.tracking_errors(v.arrays)[::every, 2].copy())
                del v  # a run's log is not kept past its summary
        except KeyboardInterrupt:
            interrupted = True
        if bar is not None:
            bar.close()
        if not summaries:
            raise KeyboardInterrupt
        doc = {
            "scenario": base.name, "runs": len(summaries), "runs_asked": runs,
            "first_seed": first, "interrupted": interrupted, "kernels": k.mode,
            "wall_time_s": time.perf_counter() - start,
            "stopped_runs": [s["seed"] for s in summaries if s["stopped"]],
            "metrics": aggregate(summaries),
        }
        results.write_json(stage / "aggregate.json", doc)
        n = max(e.size for e in traces)
        padded = np.full((len(traces), n), np.nan)  # NaN after a run stopped
        for row, e in zip(padded, traces, strict=True):
            row[:e.size] = e
        figures.write_spread_figure(
            stage, np.arange(n) * base.data["time"]["dt"] * every, padded,
            np.array([np.nan if s["stopped"] else s["rms_error_m"]["3d"] for s in summaries]),
            title=f"{base.name}: {len(summaries)} seeded runs",
            transient_s=base.data["time"]["transient"])
    if interrupted:
        raise KeyboardInterrupt
    return doc
