"""One block of runs, stepped inside a worker: the campaign's only call into the runtime.

A block is one scenario (a grid point, checked) and a few consecutive seeds. Each run is
built as `agdi run --runs` builds its variants (the seed draws the Table I variations and
the disturbances), stepped by the compiled chunk kernel, summarised by runner.summary_of,
and returned as a flat row of numbers. The kernels are loaded once per worker process.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from agdi import batch, results, scenario
from agdi.kernels import Kernels

# Summary fields that are not metrics of the run: labels, settings and timing.
NOT_METRICS = frozenset({"scenario", "scenario_file", "vehicle", "structure", "seed", "kernels",
                         "settings", "stopped", "wall_time_s", "us_per_step", "dt_s",
                         "transient_s", "law", "coefficient_set"})
STEP_LABELS = ("step", "t_step_s")  # a staircase step's number and start time

_KERNELS: dict[str, Kernels] = {}  # by model structure: loaded once per process


def flat_metrics(summary: dict[str, Any]) -> dict[str, Any]:
    """Every numeric metric of a summary, nested keys joined with `_`: rms_error_m_3d,
    p95_error_m_3d, saturated_fraction, rms_deflection_deg_theta, rate_limited_fraction,
    settling_time_s_2_y and overshoot_2_y (a staircase's step 2; null when unsettled)."""
    out: dict[str, Any] = {}

    def walk(name: str, value: Any) -> None:
        if isinstance(value, dict):
            for key, sub in value.items():
                walk(f"{name}_{key}", sub)
        elif isinstance(value, list):  # settling_time_s: one entry per staircase step
            for entry in value:
                walk(f"{name}_{entry['step']}",
                     {k: v for k, v in entry.items() if k not in STEP_LABELS})
        elif value is None or (isinstance(value, (int, float)) and not isinstance(value, bool)):
            out[name] = value

    for key, value in summary.items():
        if key not in NOT_METRICS:
            walk(key, value)
    return out


def _kernels(sc: scenario.Scenario) -> Kernels | None:
    return _KERNELS.get(sc.vehicle["structure"])


def run_block(sc: scenario.Scenario, seeds: Sequence[int], trajectories: Path | None = None
              ) -> list[dict[str, Any]]:
    """Run `sc` once per seed; one row per run: scenario, seed, the metrics, `stopped` (the
    stop cause or None) and `wall_time_s` (build, stepping and summary). With a
    `trajectories` folder, each run's trajectory.npz arrays go there, compressed, as
    seed_<seed>.npz."""
    rows = []
    for seed in seeds:
        start = time.perf_counter()
        v = batch.variant(sc, seed, _kernels(sc))
        _KERNELS.setdefault(sc.vehicle["structure"], v.kernels)
        if trajectories is not None:
            results.write_npz(trajectories / f"seed_{seed}.npz", v.arrays, compressed=True)
        rows.append({"scenario": sc.name, "seed": seed, **flat_metrics(v.summary),
                     "stopped": v.run.stopped, "wall_time_s": time.perf_counter() - start})
    return rows
