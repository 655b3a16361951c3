"""`agdi run`: one scenario from file to results (trajectory, summary, figures).

Closed-loop and open-loop scenarios (agdi/manoeuvre.py) take the same path: built by
scenario.build, stepped by driver.run, written into a staged results folder; they differ
in their metrics and figures only.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from agdi import (
    driver,
    figures,
    manoeuvre,
    manoeuvre_figures,
    metrics,
    results,
    scenario,
    trajectory,
)
from agdi.errors import SimulationStoppedError
from derive.ports import Layout

# Measured cost of a step (docs/performance.md), to show a progress bar only for runs that
# take more than a couple of seconds.
US_PER_STEP = {"compiled": 3.0, "vm": 40.0}
PROGRESS_MIN_S = 2.0
# A run whose log takes more memory than this says so before it starts.
ANNOUNCE_GIB = 1.0


def progress_bar(total: int, mode: str) -> Any:
    """A tqdm bar over `total` steps when the run should take more than PROGRESS_MIN_S."""
    if total * US_PER_STEP[mode] * 1e-6 < PROGRESS_MIN_S:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="step", unit_scale=True, mininterval=0.5, leave=False)


def stop_message(run: driver.Run, z_layout: Layout) -> str:
    """The time, the state and the likely cause of an early stop."""
    last = run.z[-1]
    shown = ", ".join(f"{z_layout.names[k]}={last[k]:.4g}"
                      for k in z_layout.indices(*trajectory.PLANT_BLOCKS))
    return f"{run.stopped}; state: {shown}"


def run_scenario(path: str, out: Path | None, overrides: list[str],
                 with_figures: bool = True) -> dict[str, Any]:
    """Run a scenario and write DIR/summary.json, DIR/trajectory.npz and the figures."""
    sc = scenario.load(path, overrides)
    memory = sc.steps * scenario.BYTES_PER_STEP / 2**30
    if memory > ANNOUNCE_GIB:
        print(f"agdi: {sc.steps} steps: this run takes about {memory:.1f} GiB of memory",
              file=sys.stderr)
    kernels, inputs, facts = scenario.build(sc)
    plan = manoeuvre.plan(sc, kernels, inputs) if sc.open_loop else None
    if plan is not None:
        inputs = plan.inputs
    out = out or Path("results") / sc.name
    con = kernels.contract
    with results.staged(out) as stage:
        bar = progress_bar(inputs.reference.shape[0] - 1, kernels.mode)
        run = driver.run(kernels, inputs, progress=bar.update if bar else None)
        if bar is not None:
            bar.close()
        arrays = trajectory.arrays(run, con.layout("z"), con.layout("ref"))
        summary = summary_of(sc, run, arrays, facts, kernels.mode, plan)
        results.write_npz(stage / "trajectory.npz", arrays)
        if with_figures:
            title = f"{sc.name} ({facts['vehicle']})"
            if plan is None:
                figures.write_figures(stage, arrays, title=title,
                                      max_deflection_deg=math.degrees(facts["max_deflection_rad"]),
                                      transient_s=sc.data["time"]["transient"])
            else:
                manoeuvre_figures.write_figures(
                    stage, arrays, title=title, executes=[row[0] for row in plan.rows[1:]],
                    turning=summary["manoeuvre"].get("turning_circle"))
        results.write_json(stage / "summary.json", summary)
    if run.stopped:
        raise SimulationStoppedError(stop_message(run, con.layout("z"))
                                     + f" (results so far in {out})")
    return summary


def closed_loop_run(sc: scenario.Scenario
                    ) -> tuple[driver.Run, dict[str, np.ndarray], dict[str, Any]]:
    """One run of a closed-loop scenario as it is (no seeded draws, nothing written): the
    run, its trajectory arrays and its summary."""
    k, inputs, facts = scenario.build(sc)
    run = driver.run(k, inputs)
    arrays = trajectory.arrays(run, k.contract.layout("z"), k.contract.layout("ref"))
    return run, arrays, summary_of(sc, run, arrays, facts, k.mode)


def staircase_levels(sc: scenario.Scenario) -> int | None:
    """The staircase levels a summary reports: those that begin within the scenario's
    duration (a stopped run reports the ones it did not reach as never settled); None for
    another reference."""
    ref = sc.data["reference"]
    if ref["kind"] != "staircase":
        return None
    return min(ref["steps"], math.ceil(sc.data["time"]["duration"] / ref["step_period"]))


def summary_of(sc: scenario.Scenario, run: driver.Run, arrays: dict[str, np.ndarray],
               facts: dict[str, Any], mode: str, plan: manoeuvre.Plan | None = None
               ) -> dict[str, Any]:
    """summary.json: the scenario, the vehicle, timing and the metrics (of an open-loop run,
    those of its manoeuvre)."""
    steps = len(run.t) - 1
    doc: dict[str, Any] = {
        "scenario": sc.name, "scenario_file": str(sc.path), "vehicle": facts["vehicle"],
        "structure": facts["structure"], "coefficient_set": facts["coefficient_set"],
        "seed": sc.data["seed"], "kernels": mode, "steps": steps,
        "dt_s": sc.data["time"]["dt"], "sim_time_s": float(run.t[-1]),
        "wall_time_s": run.wall_s, "us_per_step": run.wall_s / max(steps, 1) * 1e6,
        "stopped": run.stopped,
        "law": "open_loop" if plan is not None else sc.data["controller"]["law"],
    }
    settings = ["time", "initial", "reference", "environment", "perturbation", "loop",
                "coefficient_set", "vehicle_coefficients", "metrics"]
    if plan is not None:  # no controller runs
        doc.update(manoeuvre.summary(sc, arrays, plan))
        doc["settings"] = {k: sc.data[k] for k in settings if k in sc.data}
        return doc
    doc["transient_s"] = sc.data["time"]["transient"]
    doc.update(metrics.summarize(arrays, sc.data["time"]["transient"],
                                 facts["max_deflection_rad"]))
    doc.update(metrics.gimbal_activity(arrays, facts["servo_tau_s"],
                                       facts["deflection_rate_limit_rad_s"]))
    levels = staircase_levels(sc)
    if levels is not None:
        period, defined = sc.data["reference"]["step_period"], sc.data["metrics"]
        dwell = defined["settling_dwell"]
        doc["settling_time_s"] = metrics.settling_times(arrays, period, levels,
                                                        defined["settling_band"], dwell)
        doc["overshoot"] = metrics.overshoots(arrays, period, levels)
        doc["level_residual_m"] = metrics.level_residuals(arrays, period, levels, dwell)
    doc["settings"] = {k: sc.data[k] for k in [*settings, "controller"] if k in sc.data}
    # the guidance's dive limit as run: the scenario's, or derived from the vehicle
    doc["settings"]["loop"] = {**sc.data["loop"], "dive_max_deg": facts["dive_max_deg"]}
    return doc

