"""Open-loop manoeuvres: scenarios with a scheduled fin or gimbal command and no controller.

Kinds (scenarios/README.md): `open_loop` (the schedule rows as given), `turning_circle`
(the rudder held from the execute), `zigzag` (the rudder reversed each time the heading
change reaches the check angle). The zig-zag's schedule depends on the vehicle's heading,
so it is found by running: each run is causal, so a reversal found in run j leaves the
trajectory before it unchanged in run j + 1. Reversals fall on the first control sample
at or after the crossing. The summary gives the final schedule: an `open_loop` scenario
with it reproduces the run. Every run goes through `openloop.run_schedule`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from agdi import manoeuvre_figures, openloop, reference, results, scenario, simulate
from agdi import manoeuvre_metrics as mm
from agdi.errors import SimulationStoppedError, UserError
from agdi.kernels import Kernels

Rows = list[list[float]]


def first_rows(ref: dict[str, Any]) -> Rows:
    """The schedule of a kind before any reversal: straight, then the rudder at the execute."""
    if ref["kind"] == "open_loop":
        return [list(row) for row in ref["schedule"]]
    stern, rudder, t_e = ref["stern_plane_deg"], ref["rudder_deg"], ref["execute_s"]
    execute = [t_e, stern, rudder]
    return [execute] if t_e == 0 else [[0.0, stern, 0.0], execute]


def check_limits(ref: dict[str, Any], rows: Rows, limit_deg: float) -> None:
    """Every scheduled angle within the vehicle's deflection limit."""
    allowed = f"within +-{limit_deg:g} deg (the vehicle's deflection limit)"
    if ref["kind"] == "open_loop":
        for i, row in enumerate(rows):
            for j in (1, 2):
                if abs(row[j]) > limit_deg + 1e-9:
                    raise UserError(f"reference.schedule[{i}][{j}] is {row[j]!r}; allowed: "
                                    f"{allowed}")
        return
    for key in ("rudder_deg", "stern_plane_deg"):
        if abs(ref[key]) > limit_deg + 1e-9:
            raise UserError(f"reference.{key} is {ref[key]!r}; allowed: {allowed}")


def zigzag_rows(step: Callable[[Rows], np.ndarray], t: np.ndarray, ref: dict[str, Any],
                period: float, first_sign: float) -> Rows:
    """The zig-zag schedule: reverse the rudder at the first control sample at or after the
    heading change from the execute reaches the check angle on the side it turns to."""
    rows = first_rows(ref)
    k_e = mm.index_at(t, ref["execute_s"])
    side = first_sign
    while True:
        dpsi = mm.heading_change_deg(step(rows), k_e)
        last = mm.index_at(t, rows[-1][0])
        hit = np.nonzero(side * dpsi[last + 1:] >= ref["check_deg"])[0]
        if hit.size == 0:
            return rows
        t_rev = math.ceil(t[last + 1 + hit[0]] / period - 1e-9) * period
        if t_rev >= t[-1]:
            return rows
        side = -side
        rows.append([round(t_rev, 9), ref["stern_plane_deg"], -rows[-1][2]])


def rudder_turn_sign(kernels: Kernels, p: np.ndarray, x0: np.ndarray, stern_deg: float,
                     rudder_deg: float) -> float:
    """+1 when the rudder angle accelerates the yaw rate r positive (a turn to starboard):
    the sign of its control derivative at the initial state, from the compiled plant."""
    plant = kernels.functions["plant"]
    flow = np.zeros(6)

    def r_dot(rudder: float) -> float:
        delta = np.radians([stern_deg, rudder])
        return float(np.asarray(plant(x0, delta, p, flow)).ravel()[11])

    return 1.0 if r_dot(rudder_deg) > r_dot(0.0) else -1.0


def first_divergence(states: np.ndarray, names: list[str], limits: dict[str, float]
                     ) -> tuple[int, str] | None:
    """The first sample where the run diverges (non-finite, or beyond the speed, rate or
    pitch bounds of simulate.divergence) and its cause; None when it never does. An
    open-loop run has no reference, so the tracking-error bound does not apply."""
    def cause(rows: slice) -> str | None:
        block = states[rows]
        return simulate.divergence(block, block[:, 1:3], names, limits)

    if cause(slice(None)) is None:
        return None
    lo, hi = 0, states.shape[0]  # the prefix [0, hi) diverges, [0, lo) does not
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if cause(slice(0, mid)) is None:
            lo = mid
        else:
            hi = mid
    return lo, cause(slice(lo, lo + 1)) or "diverged"


def run_scenario(sc: scenario.Scenario, out: Path | None, with_figures: bool = True
                 ) -> dict[str, Any]:
    """Run an open-loop scenario; write DIR/summary.json, DIR/trajectory.npz and figures."""
    kernels, inputs, facts = scenario.build(sc)
    d, ref = sc.data, sc.data["reference"]
    out = out or Path("results") / sc.name
    t = np.arange(inputs.reference.shape[0]) * inputs.dt
    period = 1.0 / d["loop"]["control_rate_hz"]
    rows = first_rows(ref)
    check_limits(ref, rows, math.degrees(facts["max_deflection_rad"]))

    def step(schedule: Rows) -> tuple[np.ndarray, np.ndarray]:
        return openloop.run_schedule(kernels, inputs.p_plant, inputs.z0, t,
                                     reference.open_loop_schedule(t, schedule), inputs.loop,
                                     inputs.env)

    first_sign = None
    if ref["kind"] == "zigzag":
        first_sign = rudder_turn_sign(kernels, inputs.p_plant, inputs.z0[:12],
                                      ref["stern_plane_deg"], ref["rudder_deg"])
        rows = zigzag_rows(lambda r: step(r)[0], t, ref, period, first_sign)
    start = time.perf_counter()
    states, delta = step(rows)
    wall = time.perf_counter() - start
    cmd = reference.open_loop_schedule(t, rows)
    stopped = None
    bad = first_divergence(states, kernels.manifest["z"][:12], inputs.limits)
    if bad is not None:
        n, cause = bad
        stopped = f"stopped at t = {t[n]:.3f} s: {cause}"
        t, states, delta, cmd = t[:n + 1], states[:n + 1], delta[:n + 1], cmd[:n + 1]
    arrays = {"t": t, "state": states, "delta": delta, "delta_cmd": cmd}
    summary = summary_of(sc, arrays, rows, first_sign, facts, kernels.mode, wall, stopped)
    results.write_npz(out / "trajectory.npz", arrays)
    if with_figures:
        manoeuvre_figures.write_figures(out, arrays, title=f"{sc.name} ({facts['vehicle']})",
                                        executes=[row[0] for row in rows[1:]],
                                        turning=summary["manoeuvre"].get("turning_circle"))
    results.write_json(out / "summary.json", summary)
    if stopped:
        raise SimulationStoppedError(f"{stopped} (results so far in {out})")
    return summary


def summary_of(sc: scenario.Scenario, arrays: dict[str, np.ndarray], rows: Rows,
               first_sign: float | None, facts: dict[str, Any], mode: str, wall: float,
               stopped: str | None) -> dict[str, Any]:
    """summary.json of an open-loop run: the fields every run has, and the manoeuvre."""
    t, state, delta = arrays["t"], arrays["state"], arrays["delta"]
    d, ref = sc.data, sc.data["reference"]
    steps = len(t) - 1
    manoeuvre: dict[str, Any] = {
        "kind": ref["kind"], "schedule": rows,
        **mm.schedule_response(t, state, [row[0] for row in rows]),
    }
    if ref["kind"] == "turning_circle":
        manoeuvre["turning_circle"] = mm.turning_circle(t, state, ref["execute_s"])
    if ref["kind"] == "zigzag":
        executes = [ref["execute_s"], *(row[0] for row in rows if row[0] > ref["execute_s"])]
        manoeuvre["zigzag"] = {"check_deg": ref["check_deg"], "rudder_deg": ref["rudder_deg"],
                               **mm.zigzag(t, state, executes, ref["check_deg"], first_sign)}
    return {
        "scenario": sc.name, "scenario_file": str(sc.path), "vehicle": facts["vehicle"],
        "coefficient_set": facts["coefficient_set"], "seed": d["seed"], "kernels": mode,
        "steps": steps, "dt_s": d["time"]["dt"], "sim_time_s": float(t[-1]),
        "wall_time_s": wall, "us_per_step": wall / max(steps, 1) * 1e6, "stopped": stopped,
        "max_abs_deflection_deg": {
            "theta": float(np.degrees(np.max(np.abs(delta[:, 0])))),
            "psi": float(np.degrees(np.max(np.abs(delta[:, 1])))),
        },
        "along_track_m": float(state[-1, 0] - state[0, 0]),
        "manoeuvre": manoeuvre,
        "settings": {k: d[k] for k in ("time", "initial", "reference", "environment", "loop",
                                       "coefficient_set", "vehicle_coefficients") if k in d},
    }
