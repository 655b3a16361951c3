"""`agdi run`: one scenario from file to results (trajectory, summary, figures)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from agdi import figures, metrics, results, scenario, simulate
from agdi.errors import SimulationStoppedError

# Measured cost of a step (docs/performance.md), to show a progress bar only for runs that
# take more than a couple of seconds.
US_PER_STEP = {"compiled": 3.0, "vm": 40.0}
PROGRESS_MIN_S = 2.0


def trajectory_arrays(run: simulate.Run, names: list[str]) -> dict[str, np.ndarray]:
    """The arrays of trajectory.npz: t, state, delta, reference and the controller states."""
    i = {n: k for k, n in enumerate(names)}
    z = run.z
    ref = np.column_stack([z[:, i["x"]], run.reference[:, 0], run.reference[:, 1]])
    out = {
        "t": run.t, "state": z[:, :12], "delta": z[:, [i["delta_theta"], i["delta_psi"]]],
        "reference": ref,
        "delta_cmd": z[:, [i["delta_theta_cmd"], i["delta_psi_cmd"]]],
        "attitude_cmd": z[:, [i["theta_cmd"], i["psi_cmd"]]],
        "attitude_ref": z[:, [i["theta_f"], i["psi_f"]]],
        "controller_states": z[:, 14:], "controller_state_names": np.array(names[14:]),
    }
    return out


def progress_bar(total: int, mode: str) -> Any:
    """A tqdm bar over `total` steps when the run should take more than PROGRESS_MIN_S."""
    if total * US_PER_STEP[mode] * 1e-6 < PROGRESS_MIN_S:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="step", unit_scale=True, mininterval=0.5, leave=False)


def stop_message(run: simulate.Run, names: list[str]) -> str:
    """The time, the state and the likely cause of an early stop."""
    last = run.z[-1]
    shown = ", ".join(f"{n}={last[k]:.4g}" for k, n in enumerate(names[:14]))
    return f"{run.stopped}; state: {shown}"


def run_scenario(path: str, out: Path | None, overrides: list[str],
                 with_figures: bool = True) -> dict[str, Any]:
    """Run a scenario and write DIR/summary.json, DIR/trajectory.npz and the figures."""
    sc = scenario.load(path, overrides)
    kernels, inputs, facts = scenario.build(sc)
    out = out or Path("results") / sc.name
    names = kernels.manifest["z"]
    bar = progress_bar(inputs.reference.shape[0] - 1, kernels.mode)
    run = simulate.run(kernels, inputs, progress=bar.update if bar else None)
    if bar is not None:
        bar.close()
    arrays = trajectory_arrays(run, names)
    summary = summary_of(sc, run, arrays, facts, kernels.mode)
    results.write_npz(out / "trajectory.npz", arrays)
    if with_figures:
        figures.write_figures(out, arrays, title=f"{sc.name} ({facts['vehicle']})",
                              max_deflection_deg=math.degrees(facts["max_deflection_rad"]),
                              transient_s=sc.data["time"]["transient"])
    results.write_json(out / "summary.json", summary)
    if run.stopped:
        raise SimulationStoppedError(stop_message(run, names) + f" (results so far in {out})")
    return summary


def summary_of(sc: scenario.Scenario, run: simulate.Run, arrays: dict[str, np.ndarray],
               facts: dict[str, Any], mode: str) -> dict[str, Any]:
    """summary.json: the scenario, the vehicle, timing and the metrics."""
    steps = len(run.t) - 1
    doc: dict[str, Any] = {
        "scenario": sc.name, "scenario_file": str(sc.path), "vehicle": facts["vehicle"],
        "seed": sc.data["seed"], "kernels": mode, "steps": steps,
        "dt_s": sc.data["time"]["dt"], "sim_time_s": float(run.t[-1]),
        "wall_time_s": run.wall_s, "us_per_step": run.wall_s / max(steps, 1) * 1e6,
        "transient_s": sc.data["time"]["transient"], "stopped": run.stopped,
        **metrics.summarize(arrays["t"], arrays["state"], arrays["delta"], arrays["delta_cmd"],
                            arrays["reference"][:, 1:], sc.data["time"]["transient"],
                            facts["max_deflection_rad"]),
        **metrics.gimbal_activity(arrays["t"], arrays["delta"], arrays["delta_cmd"],
                                  facts["servo_tau_s"], facts["gimbal_rate_rad_s"]),
        "law": sc.data["controller"]["law"],
    }
    ref = sc.data["reference"]
    if ref["kind"] == "staircase":
        steps = (arrays["t"], arrays["state"], arrays["reference"][:, 1:], ref["step_period"],
                 ref["steps"])
        doc["settling_time_s"] = metrics.settling_times(*steps)
        doc["overshoot"] = metrics.overshoots(*steps)
    doc["settings"] = {k: sc.data[k] for k in ("time", "initial", "reference", "environment",
                                               "perturbation", "controller", "loop")}
    return doc

