"""Open-loop runs of the plant with held deflections (vehicle checks, no controller).

They step the same driver and kernels as every closed-loop run (agdi/driver.py), with the
kernels' `open_loop` law: at each sample the held command is the scheduled deflection, the
servo moves towards it, and no controller runs. Still water, the shipped loop defaults.
Open-loop scenarios (agdi/manoeuvre.py) take the same law from scenario.build, with the
scenario's water and loop settings and one sample per control period.
"""

from __future__ import annotations

import math

import numpy as np

from agdi import driver, packing, scenario
from agdi.errors import SimulationStoppedError
from agdi.kernels import Kernels, parameter_vector
from agdi.vehicle import Vehicle

# Divergence bounds of a vehicle check: generous, the vehicle is not controlled; no
# reference to track, so no tracking-error bound.
LIMITS = {"speed": 10.0, "rate": 3.0, "error": math.inf}


def inputs(kernels: Kernels, veh: Vehicle, x0: np.ndarray, schedule: np.ndarray, dt: float,
           p: np.ndarray | None = None) -> driver.Inputs:
    """The driver's inputs of an open-loop run: the plant from x0 (12 states) with the
    deflection command of each step given by `schedule` (N + 1 x 2, rad); one sample per
    step, so the command changes at the step it is scheduled."""
    con = kernels.contract
    base = scenario.defaults()
    sources = {f"{table}.{key}": value for table in ("controller", "loop", "environment")
               for key, value in base[table].items()} | veh.sources()
    sources["controller.law"] = "open_loop"
    sources["loop.control_rate_hz"] = 1.0 / dt
    sources["loop.dive_max_deg"] = base["loop"]["theta_max_deg"]  # no guidance runs here
    z_layout, ref_layout = con.layout("z"), con.layout("ref")
    plant = dict(zip(z_layout.block_names_of("plant"), x0, strict=True))
    first = dict(zip(z_layout.block_names_of("actuator"), schedule[0], strict=True))
    held = dict(zip(z_layout.block_names_of("command"), schedule[0], strict=True))
    ref = np.zeros((schedule.shape[0], len(ref_layout)))
    ref[:, ref_layout.indices("schedule")] = schedule
    p = parameter_vector(kernels, veh.params) if p is None else p
    return driver.Inputs(
        z0=packing.by_name(z_layout, {**plant, **first, **held}), reference=ref,
        gains=packing.pack(con.layout("gains"), sources),
        loop=packing.pack(con.layout("loop"), sources, con.laws),
        env=packing.pack(con.layout("env"), sources), p_plant=p, p_ctrl=p, dt=dt,
        steps_per_sample=1, limits=LIMITS)


def simulate(kernels: Kernels, veh: Vehicle, x0: np.ndarray, delta: np.ndarray, dt: float,
             duration: float, p: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The plant from x0 with the deflections held at `delta` [rad]; (t, states N x 12)."""
    n = round(duration / dt)
    schedule = np.tile(np.asarray(delta, dtype=float), (n + 1, 1))
    run = driver.run(kernels, inputs(kernels, veh, np.asarray(x0, dtype=float), schedule, dt, p))
    if run.stopped:
        raise SimulationStoppedError(f"open-loop run of vehicle {veh.name}: {run.stopped}")
    return run.t, run.z[:, kernels.contract.layout("z").indices("plant")]


def cruise_speed(kernels: Kernels, veh: Vehicle, duration: float = 300.0) -> float:
    """Steady forward speed with the deflections centred, from rest."""
    _, xs = simulate(kernels, veh, np.zeros(12), np.zeros(2), 0.05, duration)
    return float(xs[-1, kernels.contract.layout("x").index("u")])
