"""The laws of a campaign side by side: compare.json and compare.md of `agdi compare`.

When a campaign's grid varies `controller.law`, every other grid point is a case run under
each law with the same seeds (the seed draws the same plant and disturbances whatever the
law), so the campaign is a comparison at scale. Its rows are those of `agdi compare`: the
metrics over a case's seeds by compare.row_metrics (mean RMS, the worst settling time per
step, mean saturated fraction ...), in the same files, which tools/criteria.py judges as it
judges a comparison set.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

from agdi import compare, results, runner
from agdi.campaign.table import RunTable, by_point

LAW = "controller.law"
# The summary fields row_metrics reads that block.flat_metrics flattened: a channel table
# (name_<channel>) each, and a staircase's per-step entries (name_<step>_<axis>).
CHANNELS = {name: re.compile(rf"{name}_([a-z0-9]+)$") for name in (
    "rms_error_m", "p95_error_m", "max_error_m", "rms_deflection_deg",
    "rms_deflection_rate_deg_s")}
PER_STEP = ("settling_time_s", "overshoot", "level_residual_m")
SCALARS = ("saturated_fraction", "rate_limited_fraction")


def summary(row: dict[str, Any], steps: int | None) -> dict[str, Any]:
    """The part of a run's summary that compare.row_metrics reads, rebuilt from its flat
    row; `steps` the staircase's levels as the summary has them (runner.staircase_levels;
    None: another reference, no per-step fields). A
    channel whose values are all null (a run stopped before its metrics) is empty."""
    out: dict[str, Any] = {"stopped": row["stopped"], **{k: row.get(k) for k in SCALARS}}
    for name, channel in CHANNELS.items():
        out[name] = {m[1]: v for k, v in row.items() if (m := channel.match(k)) and v is not None}
    if steps is not None:
        for name in PER_STEP:
            out[name] = [{axis: row.get(f"{name}_{step}_{axis}") for axis in ("y", "z")}
                         for step in range(1, steps + 1)]
    return out


def _case_name(scenario_name: str, grid: dict[str, Any], seeds: list[int]) -> str:
    at = ", ".join(f"{k.split('.')[-1]}={v:g}" if isinstance(v, float) else
                   f"{k.split('.')[-1]}={v}" for k, v in grid.items()
                   if k != LAW and v is not None)
    return (f"{scenario_name}{', ' + at if at else ''} "
            f"({len(seeds)} seeds from {min(seeds)})")


def rows(table: RunTable) -> list[dict[str, Any]]:
    """One row per case (a grid point less the law) and law, over the seeds in the table,
    as compare.json has them: the cases in plan order, each under the laws in the grid's
    order."""
    out = []
    for point, runs in by_point(table):
        if not runs:
            continue
        steps = runner.staircase_levels(point.scenario)
        summaries = [summary(r, steps) for r in runs]
        # a run that failed (an exception in the worker) has no metrics: stopped, and out
        # of the means; a case none of whose runs has metrics has no row
        measured = [s for s in summaries if s["saturated_fraction"] is not None]
        if not measured:
            continue
        metrics = {**compare.row_metrics(measured), "runs": len(summaries),
                   "stopped": sum(1 for s in summaries if s["stopped"])}
        out.append({
            "case": _case_name(point.scenario.name, point.grid, [r["seed"] for r in runs]),
            # as the campaign file names it: no machine's path in the results
            "scenario": os.path.relpath(point.scenario.path, table.campaign.path.parent),
            "set": [f"{k}={v}" for k, v in point.grid.items() if k != LAW and v is not None],
            "law": point.grid[LAW], "metrics": metrics,
            "per_run": [{"seed": r["seed"], "rms_m": r.get("rms_error_m_3d"),
                         "saturated": r.get("saturated_fraction"), "stopped": r["stopped"]}
                        for r in runs],
        })
    # the plan varies the law within a case in the grid's order: a stable sort by case
    cases = list(dict.fromkeys(r["case"] for r in out))
    return sorted(out, key=lambda r: cases.index(r["case"]))


def write(folder: Path, table: RunTable) -> list[Path]:
    """compare.json and compare.md in the campaign's folder (atomically), when its grid
    varies the law; else nothing. Returns the paths written."""
    if LAW not in table.campaign.grid:
        return []
    found = rows(table)
    laws = list(dict.fromkeys(r["law"] for r in found))
    results.write_json(folder / "compare.json", {"laws": laws, "rows": found})
    results.write_bytes(folder / "compare.md", compare.markdown(found).encode())
    return [folder / "compare.json", folder / "compare.md"]
