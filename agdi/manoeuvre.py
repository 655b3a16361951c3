"""Open-loop manoeuvres: scenarios with a scheduled fin or gimbal command and no controller.

Kinds (scenarios/README.md): `open_loop` (the schedule rows as given), `turning_circle`
(the rudder held from the execute), `zigzag` (the rudder reversed each time the heading
change reaches the check angle). scenario.build gives them the kernels' `open_loop` law and
the schedule in the `schedule` block of the per-step input; every run steps through
driver.run like a closed-loop one (one controller sample per control period, the same stop
rule without the tracking-error bound) and agdi/runner.py writes its results.

The zig-zag's schedule depends on the vehicle's heading, so it is found by running: each
run is causal, so a reversal found in run j leaves the trajectory before it unchanged in
run j + 1. Reversals fall on the first control sample at or after the crossing. The summary
gives the final schedule: an `open_loop` scenario with it reproduces the run.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from agdi import driver, metrics, packing, scenario, trajectory
from agdi import manoeuvre_metrics as mm
from agdi.kernels import Kernels
from agdi.scenario import Rows


@dataclasses.dataclass(frozen=True)
class Plan:
    """An open-loop run ready for the driver: its inputs, the schedule rows they hold, and
    for a zig-zag the sign of the first turn (+1 starboard)."""

    inputs: driver.Inputs
    rows: Rows
    first_sign: float | None = None


def plan(sc: scenario.Scenario, kernels: Kernels, inputs: driver.Inputs) -> Plan:
    """The run of an open-loop scenario; for a zig-zag, its schedule found by running."""
    ref = sc.data["reference"]
    rows = scenario.schedule_rows(ref)
    if ref["kind"] != "zigzag":
        return Plan(inputs, rows)
    con = kernels.contract
    t = np.arange(inputs.reference.shape[0]) * inputs.dt

    def with_rows(schedule: Rows) -> driver.Inputs:
        return dataclasses.replace(
            inputs, reference=scenario.reference_table(sc, t, con.layout("ref"), schedule))

    def step(schedule: Rows) -> dict[str, np.ndarray]:
        run = driver.run(kernels, with_rows(schedule))
        return trajectory.arrays(run, con.layout("z"), con.layout("ref"))

    first_sign = rudder_turn_sign(kernels, inputs, ref["stern_plane_deg"], ref["rudder_deg"])
    rows = zigzag_rows(step, t, ref, inputs.steps_per_sample * inputs.dt, first_sign)
    return Plan(with_rows(rows), rows, first_sign)


def zigzag_rows(step: Callable[[Rows], Mapping[str, np.ndarray]], t: np.ndarray,
                ref: dict[str, Any], period: float, first_sign: float) -> Rows:
    """The zig-zag schedule: reverse the rudder at the first control sample at or after the
    heading change from the execute reaches the check angle on the side it turns to."""
    rows = scenario.schedule_rows(ref)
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


def rudder_turn_sign(kernels: Kernels, inputs: driver.Inputs, stern_deg: float,
                     rudder_deg: float) -> float:
    """+1 when the rudder angle accelerates the yaw rate r positive (a turn to starboard):
    the sign of its control derivative at the initial state, from the compiled plant."""
    con = kernels.contract
    plant = kernels.functions["plant"]
    x0 = inputs.z0[con.layout("z").indices("plant")]
    flow = np.zeros(con.kernels["plant"].input("flow").shape[0])
    r = con.layout("x").index("r")

    def r_dot(rudder: float) -> float:
        delta = packing.by_name(con.port_layout("plant", "delta"), {
            "delta_theta": math.radians(stern_deg), "delta_psi": math.radians(rudder)})
        return float(np.asarray(plant(x0, delta, inputs.p_plant, flow)).ravel()[r])

    return 1.0 if r_dot(rudder_deg) > r_dot(0.0) else -1.0


def summary(sc: scenario.Scenario, arrays: Mapping[str, np.ndarray], run_plan: Plan
            ) -> dict[str, Any]:
    """The fields of summary.json an open-loop run has instead of the tracking errors."""
    ref = sc.data["reference"]
    rows = run_plan.rows
    doc: dict[str, Any] = {
        "kind": ref["kind"], "schedule": rows,
        **mm.schedule_response(arrays, [row[0] for row in rows]),
    }
    if ref["kind"] == "turning_circle":
        doc["turning_circle"] = mm.turning_circle(arrays, ref["execute_s"])
    if ref["kind"] == "zigzag":
        executes = [ref["execute_s"], *(row[0] for row in rows if row[0] > ref["execute_s"])]
        doc["zigzag"] = {"check_deg": ref["check_deg"], "rudder_deg": ref["rudder_deg"],
                         **mm.zigzag(arrays, executes, ref["check_deg"], run_plan.first_sign)}
    return {**metrics.motion(arrays), "manoeuvre": doc}
