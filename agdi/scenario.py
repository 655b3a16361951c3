"""Scenario files: what to run (vehicle, reference, water, perturbation, gains) and checks.

The format is documented in scenarios/README.md. Defaults of the controller, loop and water
come from agdi/data/controller.toml; a scenario overrides any of them. The keys of
[controller], [loop] and [environment] are those the kernels' contract takes (the sources
of its layouts), so a key the kernels do not know is an error. Every mistake is a UserError
naming the field, the value and what is allowed, raised before anything runs.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from agdi import contract as ct
from agdi import driver, metrics, packing, reference, trim, vehicle
from agdi import kernels as kn
from agdi.config import apply_overrides, check_table, check_value, read_toml
from agdi.errors import UserError
from derive.ports import Layout

REFERENCE_KINDS = {
    "staircase": {"kind": str, "step_y": float, "step_z": float, "step_period": float,
                  "steps": int},
    "helix": {"kind": str, "depth": float, "amplitude": float, "period": float,
              "phase_deg": float, "start": float, "ramp": float},
    # Open-loop runs (agdi/manoeuvre.py): a scheduled actuator command, no controller.
    "open_loop": {"kind": str, "schedule": [(float, float, float)]},
    "turning_circle": {"kind": str, "execute_s": float, "rudder_deg": float,
                       "stern_plane_deg": float},
    "zigzag": {"kind": str, "execute_s": float, "rudder_deg": float, "check_deg": float,
               "stern_plane_deg": float},
}
# The kinds that run the kernels' `open_loop` law: the schedule block of the per-step input
# sets the held deflection command at each control sample, no controller runs.
OPEN_LOOP_KINDS = ("open_loop", "turning_circle", "zigzag")
REFERENCE_DEFAULTS = {"turning_circle": {"stern_plane_deg": 0.0},
                      "zigzag": {"stern_plane_deg": 0.0}}
Rows = list[list[float]]  # schedule rows [t_s, delta_theta_deg, delta_psi_deg]
INITIAL = {"speed": float, "depth": float, "east": float, "heading_deg": float,
           "pitch_deg": float, "roll_deg": float, "nu_i": float, "nu_o": float}
LIMITS = {"speed": float, "rate": float, "error": float, "memory_gib": float}
# The staircase metrics' definitions (agdi/metrics.py), overridable to measure how a
# verdict depends on them: the settling band (a fraction of the step) and its dwell (a
# fraction of the level).
METRICS = {"settling_band": float, "settling_dwell": float}
# Table I entries that the perturbed case varies in the plant (the controller keeps them).
VARIED = (("table1", "length"), ("table1", "diameter"), ("table1", "mass"), ("table1", "J_x"),
          ("table1", "J_y"), ("table1", "J_z"), ("table1", "thrust"))
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*")
# Memory a run takes per step (the state log, the reference, the trajectory arrays, the
# metrics, the figures and the .npz written from memory): the peak resident size of
# `agdi run scenarios/helix.toml` grew from 175 MiB at 67 000 steps to 866 MiB at 670 000,
# 1.2 kB per step (docs/performance.md). A run that would need more than limits.memory_gib
# is refused before anything is allocated.
BYTES_PER_STEP = 1200
# The wave filter's stability check (loop.wave_filter): a bound on the speed over ground
# through the wave field [m/s] (the vehicles here cruise at 1.5 m/s in currents up to
# 0.5 m/s).
WAVE_FILTER_SPEED = 5.0


def _sources(layout_name: str, prefix: str, con: ct.Contract) -> dict[str, Any]:
    """The scenario keys of one table that a layout takes, with their types."""
    keys = {}
    for entry in con.layout(layout_name).entries:
        table, _, key = entry.source.partition(".")
        if table == prefix:
            keys[key] = str if entry.source_unit == "law" else float
    return keys


def _schema(con: ct.Contract) -> dict[str, Any]:
    """The scenario format; [controller] holds the law, every law's gains and, per law, a
    [controller.<law>] table of gains that apply under that law only."""
    gains = _sources("gains", "controller", con)
    return {
        "name": str, "description": str, "vehicle": str, "seed": int,
        "vehicle_sections": [{"length": float, "mass": float}],
        "coefficient_set": str,
        "vehicle_coefficients": dict.fromkeys(con.plant_parameters, float),
        "time": {"duration": float, "dt": float, "transient": float},
        "initial": INITIAL,
        "reference": {k: v for kind in REFERENCE_KINDS.values() for k, v in kind.items()},
        "controller": {**gains, **_sources("loop", "controller", con),
                       **{law: gains for law in con.laws if law != "open_loop"}},
        "loop": _sources("loop", "loop", con),
        "environment": _sources("env", "environment", con),
        "perturbation": {"table1_variation": float},
        "limits": LIMITS,
        "metrics": METRICS,
    }


def _require(ok: bool, field: str, value: Any, allowed: str) -> None:
    if not ok:
        raise UserError(f"{field} is {value!r}; allowed: {allowed}")


@dataclass(frozen=True)
class Scenario:
    """A checked scenario with the defaults filled in, and its vehicle file's table."""

    path: Path
    data: dict[str, Any]
    vehicle: dict[str, Any]

    @property
    def name(self) -> str:
        return self.data["name"]

    @property
    def steps(self) -> int:
        return round(self.data["time"]["duration"] / self.data["time"]["dt"])

    @property
    def open_loop(self) -> bool:
        """A manoeuvre of the open-loop law (no controller), not a tracking run."""
        return self.data["reference"]["kind"] in OPEN_LOOP_KINDS


def defaults() -> dict[str, Any]:
    """The shipped controller, loop and water defaults (agdi/data/controller.toml)."""
    return read_toml(Path(str(resources.files("agdi.data") / vehicle.DEFAULTS_FILE)), "defaults")


def load(path: str | Path, overrides: list[str] | None = None) -> Scenario:
    """Read a scenario file, apply `--set` overrides, fill defaults and check every value."""
    path = Path(path)
    raw = apply_overrides(read_toml(path, "scenario"), overrides or [])
    name = raw.get("vehicle")
    _require(isinstance(name, str), "vehicle", name, "a vehicle name such as 'mbari' or a path")
    veh = vehicle.read_vehicle_file(name)
    if raw.get("vehicle_sections"):  # midbody sections added for this scenario
        veh = {**veh, "midbody_sections": [*veh.get("midbody_sections", []),
                                           *raw["vehicle_sections"]]}
    con = kn.read_contract(veh["structure"])
    schema = _schema(con)
    data = check_table(raw, schema)
    try:
        own = check_value("controller", veh.get("controller", {}), schema["controller"])
    except UserError as exc:  # a gain of the vehicle file's [controller]
        raise UserError(f"vehicle {veh['name']}: {exc}") from None
    veh = vehicle.with_options(veh, data.get("coefficient_set"), data.get("vehicle_coefficients"))
    base = defaults()
    for table in ("loop", "environment"):
        data[table] = {**base[table], **data.get(table, {})}
    data["controller"] = controller_settings([base["controller"], own,
                                              data.get("controller", {})])
    data.setdefault("perturbation", {"table1_variation": 0.0})
    # divergence bounds: several times what a working run reaches (docs: scenarios/README.md)
    data["limits"] = {"speed": 10.0, "rate": 3.0, "error": 500.0, "memory_gib": 4.0,
                      **data.get("limits", {})}
    data["metrics"] = {"settling_band": metrics.SETTLING_BAND,
                       "settling_dwell": metrics.SETTLING_DWELL, **data.get("metrics", {})}
    data.setdefault("seed", 0)
    _check(data, con, veh["environment"]["g"])
    return Scenario(path, data, veh)


def controller_settings(tables: list[dict[str, Any]]) -> dict[str, Any]:
    """The law and its gains from the [controller] tables of the defaults
    (agdi/data/controller.toml), the vehicle file and the scenario, in that order: each
    table's shared gains, then its [controller.<law>] table, override what came before;
    last come the scenario's own shared gains again, so that `--set controller.GAIN=...`
    always wins. The law is the last table's that names one (checked with the rest)."""
    law = next(t["law"] for t in reversed(tables) if "law" in t)
    out: dict[str, Any] = {}
    for table in tables:
        shared = {k: v for k, v in table.items() if k != "law" and not isinstance(v, dict)}
        out.update({**shared, **table.get(law, {})})
    out.update({k: v for k, v in tables[-1].items() if k != "law" and not isinstance(v, dict)})
    return {"law": law, **out}


def _check(data: dict[str, Any], con: ct.Contract, g: float) -> None:
    """Every field of a scenario against what is allowed; g: the vehicle's gravity."""
    for key in ("name", "vehicle", "time", "initial", "reference"):
        if key not in data:
            raise UserError(f"scenario misses {key!r}")
    _require(NAME.fullmatch(data["name"]) is not None, "name", data["name"],
             "letters, digits, '.', '_' and '-', starting with a letter or digit (it names "
             "the results folder)")
    _require(data["seed"] >= 0, "seed", data["seed"], ">= 0")
    for key, value in data["limits"].items():
        _require(value > 0, f"limits.{key}", value, "> 0")
    band, dwell = data["metrics"]["settling_band"], data["metrics"]["settling_dwell"]
    _require(0 < band < 1, "metrics.settling_band", band, "in (0, 1): a fraction of the step")
    _require(0 <= dwell < 1, "metrics.settling_dwell", dwell,
             "in [0, 1): a fraction of the level")
    _check_time(data)
    _check_loop(data, con, g)
    _check_reference(data)
    _check_initial(data)
    env = data["environment"]
    _require(env["wave_amplitude"] >= 0, "environment.wave_amplitude", env["wave_amplitude"],
             ">= 0 [m]")
    _require(env["wave_period"] > 0, "environment.wave_period", env["wave_period"], "> 0 [s]")
    var = data["perturbation"]["table1_variation"]
    _require(0 <= var < 0.5, "perturbation.table1_variation", var, "in [0, 0.5)")


def _check_time(data: dict[str, Any]) -> None:
    tm = data["time"]
    for key in ("duration", "dt", "transient"):
        _require(key in tm, f"time.{key}", None, "a number (it is required)")
    _require(tm["dt"] > 0, "time.dt", tm["dt"], "> 0 [s]")
    _require(tm["duration"] > 0, "time.duration", tm["duration"], "> 0 [s]")
    _require(0 <= tm["transient"] < tm["duration"], "time.transient", tm["transient"],
             f">= 0 and < time.duration ({tm['duration']:g})")
    steps = tm["duration"] / tm["dt"]
    _require(steps >= 1, "time.duration", tm["duration"], f">= time.dt ({tm['dt']:g} s)")
    memory = steps * BYTES_PER_STEP / 2**30
    limit = data["limits"]["memory_gib"]
    most = limit * 2**30 / BYTES_PER_STEP * tm["dt"]
    _require(memory <= limit, "time.duration", tm["duration"],
             f"at most {most:.4g} s at time.dt = {tm['dt']:g} s: {steps:.3g} steps would take "
             f"about {memory:.3g} GiB of memory, above limits.memory_gib = {limit:g}")


def _check_loop(data: dict[str, Any], con: ct.Contract, g: float) -> None:
    tm, lp, ctrl = data["time"], data["loop"], data["controller"]
    rate = lp["control_rate_hz"]
    _require(rate > 0, "loop.control_rate_hz", rate, "> 0 [Hz]")
    period = 1.0 / rate
    _require(period <= tm["duration"], "loop.control_rate_hz", rate,
             f">= {1 / tm['duration']:g} Hz (at least one sample in time.duration)")
    _require(tm["dt"] <= period * (1 + 1e-12), "time.dt", tm["dt"],
             f"<= the control period {period:g} s (loop.control_rate_hz = {rate:g})")
    ratio = period / tm["dt"]
    _require(abs(ratio - round(ratio)) < 1e-9, "time.dt", tm["dt"],
             f"a divisor of the control period {period:g} s")
    # a switch of the loop port (unit "flag") takes 0 or 1, every other setting is positive
    # (the filter's damping, the heading limit's widening and its gate may be 0)
    switches = {e.source.removeprefix("loop.") for e in con.layout("loop").entries
                if e.unit == "flag"}
    may_be_zero = ("filter_zeta", "psi_widen_deg", "psi_widen_rate_deg_s")
    for key, value in lp.items():
        if key in switches:
            _require(value in (0.0, 1.0), f"loop.{key}", value, "0 or 1")
            continue
        ok = value >= 0 if key in may_be_zero else value > 0
        _require(ok, f"loop.{key}", value, ">= 0" if key in may_be_zero else "> 0")
    _require(lp["wave_filter_depth"] < 1, "loop.wave_filter_depth", lp["wave_filter_depth"],
             "> 0 and < 1 (the notch's gain at the encounter frequency)")
    if lp["wave_filter"] and data["environment"]["wave_amplitude"] > 0:
        # forward Euler of the notch is stable for T w_e < 2 (derive/wave_filter.py); w_e is
        # below w (1 + w U / g) for speeds U through the wave field up to WAVE_FILTER_SPEED
        # (g of the dispersion relation: the vehicle file's, as derive/wave_filter.py's)
        omega = 2 * math.pi / data["environment"]["wave_period"]
        highest = omega * (1 + omega * WAVE_FILTER_SPEED / g)
        _require(period * highest < 2, "loop.control_rate_hz", rate,
                 f"> {highest / 2:g} Hz with loop.wave_filter = 1 (the notch's Euler step "
                 f"at the encounter frequency of the {data['environment']['wave_period']:g} s "
                 "wave)")
    # RK4 integrates the servo lag: stable and accurate for a time constant of at least dt
    tau = lp["servo_time_constant_s"]
    _require(tau >= tm["dt"], "loop.servo_time_constant_s", tau,
             f">= time.dt ({tm['dt']:g} s)")
    # the command filter moves exactly for an acceleration held over the control period;
    # its time constant 1/omega must be at least that period to follow the command
    for where, omega in (("loop.filter_omega", lp["filter_omega"]),
                         ("controller.pos_filter_omega", ctrl["pos_filter_omega"])):
        _require(omega > 0 and omega * period <= 1.0, where, omega,
                 f"> 0 and <= {rate:g} rad/s (1 / the control period)")
    # the current observer's and the water track's low-pass forward Euler steps are stable
    # for T L < 2 (derive/current_observer.py)
    for gain in ("obs_L_v", "obs_L_m"):
        _require(0 < ctrl[gain] * period < 2.0, f"controller.{gain}", ctrl[gain],
                 f"> 0 and < {2.0 / period:g} 1/s (2 / the control period)")
    # the planned surge of the corrected guidance stays on the positive side of the
    # singularity of (36) at u_r = 0 (derive/guidance.py planned_velocity)
    _require(ctrl["pos_u_min"] > 0, "controller.pos_u_min", ctrl["pos_u_min"], "> 0 [m/s]")
    # the sea state's prior on the water track's start divides by its square
    # (derive/current_observer.py sea_prior_time)
    _require(ctrl["obs_prior"] > 0, "controller.obs_prior", ctrl["obs_prior"], "> 0 [m/s]")
    # the freeze's hold is a number of the loop's time constants (derive/sliding.py)
    for gain in ("att_freeze_hold", "pos_freeze_hold"):
        _require(ctrl[gain] >= 0, f"controller.{gain}", ctrl[gain], ">= 0 (time constants)")
    # the pitch command stays inside the run's stop rule, the heading command short of the
    # singularity of (36) at +-90 deg
    _require(lp["theta_max_deg"] < math.degrees(driver.PITCH_LIMIT_RAD), "loop.theta_max_deg",
             lp["theta_max_deg"], f"> 0 and < {math.degrees(driver.PITCH_LIMIT_RAD):g} [deg]")
    _require(lp["psi_max_deg"] < 90, "loop.psi_max_deg", lp["psi_max_deg"], "> 0 and < 90 [deg]")
    _require(lp["psi_widen_deg"] <= lp["psi_max_deg"], "loop.psi_widen_deg",
             lp["psi_widen_deg"], f">= 0 and <= loop.psi_max_deg ({lp['psi_max_deg']:g}) [deg]")
    if "dive_max_deg" in lp:  # else derived from the vehicle (dive_max_deg below)
        _require(lp["dive_max_deg"] < 90, "loop.dive_max_deg", lp["dive_max_deg"],
                 "> 0 and < 90 [deg]")
    laws = [law for law in con.laws if law != "open_loop"]
    _require(ctrl["law"] in laws, "controller.law", ctrl["law"], " or ".join(laws))
    for entry in con.layout("gains").entries:
        if entry.unit == "flag":
            value = ctrl[entry.name]
            _require(value in (0.0, 1.0), f"controller.{entry.name}", value, "0 or 1")


def _check_reference(data: dict[str, Any]) -> None:
    ref = data["reference"]
    kind = ref.get("kind")
    _require(kind in REFERENCE_KINDS, "reference.kind", kind, " or ".join(REFERENCE_KINDS))
    data["reference"] = ref = {**REFERENCE_DEFAULTS.get(kind, {}), **ref}
    need = set(REFERENCE_KINDS[kind]) - {"kind"}
    extra, missing = sorted(set(ref) - set(REFERENCE_KINDS[kind])), sorted(need - set(ref))
    if extra:
        raise UserError(f"unknown key 'reference.{extra[0]}' for kind {kind!r}; allowed: "
                        f"{', '.join(sorted(need))}")
    if missing:
        raise UserError(f"reference.{missing[0]} is missing; it is required for kind {kind!r}")
    if kind == "staircase":
        _require(ref["step_period"] > 0, "reference.step_period", ref["step_period"], "> 0")
        _require(ref["steps"] >= 1, "reference.steps", ref["steps"], ">= 1")
    elif kind == "helix":
        for key in ("period", "ramp"):
            _require(ref[key] > 0, f"reference.{key}", ref[key], "> 0 [s]")
        for key in ("amplitude", "start"):
            _require(ref[key] >= 0, f"reference.{key}", ref[key], ">= 0")
    else:
        _check_open_loop(ref, data["time"]["duration"], 1.0 / data["loop"]["control_rate_hz"])


def _on_sample(value: float, period: float) -> bool:
    return abs(value / period - round(value / period)) < 1e-9


def _check_open_loop(ref: dict[str, Any], duration: float, period: float) -> None:
    """Schedule times (and execute times) in [0, duration), on control samples, increasing:
    the open-loop law takes the command at the samples only."""
    sample = f"a multiple of the control period {period:g} s"
    if ref["kind"] == "open_loop":
        times = [row[0] for row in ref["schedule"]]
        for i, t_i in enumerate(times):
            where = f"reference.schedule[{i}][0]"
            _require(0 <= t_i < duration, where, t_i, f">= 0 and < time.duration ({duration:g})")
            _require(_on_sample(t_i, period), where, t_i, sample)
            if i:
                _require(t_i > times[i - 1], where, t_i, f"> the previous row's {times[i - 1]:g}")
        return
    t_e = ref["execute_s"]
    _require(0 <= t_e < duration, "reference.execute_s", t_e,
             f">= 0 and < time.duration ({duration:g})")
    _require(_on_sample(t_e, period), "reference.execute_s", t_e, sample)
    _require(ref["rudder_deg"] != 0, "reference.rudder_deg", ref["rudder_deg"], "not 0")
    if ref["kind"] == "zigzag":
        _require(ref["check_deg"] > 0, "reference.check_deg", ref["check_deg"], "> 0 [deg]")


def schedule_rows(ref: dict[str, Any]) -> Rows:
    """The schedule of an open-loop kind before any zig-zag reversal: the rows as given, or
    straight, then the rudder from the execute."""
    if ref["kind"] == "open_loop":
        return [list(row) for row in ref["schedule"]]
    stern, rudder, t_e = ref["stern_plane_deg"], ref["rudder_deg"], ref["execute_s"]
    execute = [t_e, stern, rudder]
    return [execute] if t_e == 0 else [[0.0, stern, 0.0], execute]


def _check_deflections(ref: dict[str, Any], limit_deg: float) -> None:
    """Every scheduled angle within the vehicle's deflection limit."""
    allowed = f"within +-{limit_deg:g} deg (the vehicle's deflection limit)"
    if ref["kind"] == "open_loop":
        for i, row in enumerate(ref["schedule"]):
            for j in (1, 2):
                if abs(row[j]) > limit_deg + 1e-9:
                    raise UserError(f"reference.schedule[{i}][{j}] is {row[j]!r}; allowed: "
                                    f"{allowed}")
        return
    for key in ("rudder_deg", "stern_plane_deg"):
        if abs(ref[key]) > limit_deg + 1e-9:
            raise UserError(f"reference.{key} is {ref[key]!r}; allowed: {allowed}")


def _check_initial(data: dict[str, Any]) -> None:
    init, limits = data["initial"], data["limits"]
    speed = init.get("speed", 1.5)
    _require(0 <= speed < limits["speed"], "initial.speed", speed,
             f">= 0 and < limits.speed ({limits['speed']:g} m/s)")
    _require(init.get("depth", 0.0) >= 0, "initial.depth", init.get("depth"),
             ">= 0 [m] (z is down; the model has no free surface)")
    pitch = init.get("pitch_deg", 0.0)
    _require(abs(pitch) < math.degrees(driver.PITCH_LIMIT_RAD), "initial.pitch_deg", pitch,
             "between -85 and 85 [deg]")
    _require(abs(init.get("roll_deg", 0.0)) < 90, "initial.roll_deg", init.get("roll_deg"),
             "between -90 and 90 [deg]")
    for key in ("nu_i", "nu_o"):
        if key in init:
            _require(init[key] > 0, f"initial.{key}", init[key], "> 0")


def reference_table(sc: Scenario, t: np.ndarray, layout: Layout, rows: Rows | None = None
                    ) -> np.ndarray:
    """The per-step input of the kernels at the times t (N x the "ref" layout): the outer
    reference of a closed-loop kind, or the schedule block of an open-loop kind from `rows`
    (default: schedule_rows); the block a kind does not use is zero."""
    ref = dict(sc.data["reference"])
    kind = ref.pop("kind")
    if kind in OPEN_LOOP_KINDS:
        columns = reference.open_loop(t, schedule_rows(sc.data["reference"]) if rows is None
                                      else rows)
    elif kind == "staircase":
        columns = reference.staircase(t, ref["step_y"], ref["step_z"], ref["step_period"],
                                      ref["steps"])
    else:
        columns = reference.helix(t, ref["depth"], ref["amplitude"], ref["period"],
                                  math.radians(ref["phase_deg"]), ref["start"], ref["ramp"])
    zero = np.zeros(t.size)
    return np.column_stack([columns.get(n, zero) for n in layout.names])


_LAST_REFERENCE: dict[str, np.ndarray] = {}


def _shared_reference(sc: Scenario, t: np.ndarray, layout: Layout) -> np.ndarray:
    """reference_table, computed once for the seeded variants of one scenario (the seed
    does not move the reference; about a tenth of a helix run's cost outside the kernels).
    Read-only: the driver copies it into its own padded table."""
    key = json.dumps([sc.data["reference"], t.size, float(t[-1]), layout.names], sort_keys=True)
    if key not in _LAST_REFERENCE:
        _LAST_REFERENCE.clear()
        table = reference_table(sc, t, layout)
        table.flags.writeable = False
        _LAST_REFERENCE[key] = table
    return _LAST_REFERENCE[key]


def perturbed_vehicle_table(raw: dict[str, Any], fraction: float,
                            rng: np.random.Generator) -> dict[str, Any]:
    """The vehicle file with each Table I entry of VARIED scaled by 1 + U(-fraction, fraction).

    The buoyancy follows the mass (the vehicle is ballasted to the same net buoyancy): a 10%
    heavier vehicle with the same displacement would sink with ~1 kN against 52 N of thrust.
    Geometry changes re-estimate every hydrodynamic coefficient of the plant.
    """
    out = {k: (dict(v) if isinstance(v, dict) else v) for k, v in raw.items()}
    for table, key in VARIED:
        out[table][key] = raw[table][key] * (1 + rng.uniform(-fraction, fraction))
    return out


def with_seed(sc: Scenario, seed: int) -> Scenario:
    """The same scenario drawn with another seed."""
    return Scenario(sc.path, {**sc.data, "seed": seed}, sc.vehicle)


def turned_current(env: dict[str, float], angle: float) -> dict[str, float]:
    """The water with its horizontal current turned by `angle` [rad] about the vertical."""
    north, east = env["current_N"], env["current_E"]
    return {**env, "current_N": north * math.cos(angle) - east * math.sin(angle),
            "current_E": north * math.sin(angle) + east * math.cos(angle)}


def build(sc: Scenario, kernels: kn.Kernels | None = None, draw_disturbances: bool = False
          ) -> tuple[kn.Kernels, driver.Inputs, dict[str, Any]]:
    """Kernels, run inputs and run facts (vehicle, parameters) of a scenario.

    draw_disturbances (seeded variants): besides the Table I variations, the seed also draws
    the wave's phase, uniform over a period, and turns the current about the vertical by
    up to +-45 deg.
    """
    d, raw = sc.data, sc.vehicle
    k = kernels or kn.load_kernels(raw["structure"])
    con = k.contract
    if con.structure != raw["structure"]:
        raise UserError(f"vehicle {raw['name']!r} has structure {raw['structure']!r}; the "
                        f"kernels given are for {con.structure!r}")
    nominal = vehicle.vehicle_from_table(raw, con.plant_parameters)
    rng = np.random.default_rng(d["seed"])
    fraction = d["perturbation"]["table1_variation"]
    plant = nominal
    if fraction > 0 and "table1" not in raw:
        raise UserError(f"perturbation.table1_variation is {fraction!r}; allowed: 0 for vehicle "
                        f"{raw['name']!r}, whose file has no [table1] to vary")
    if fraction > 0:
        plant = vehicle.vehicle_from_table(perturbed_vehicle_table(raw, fraction, rng),
                                           con.plant_parameters)
    if sc.open_loop:
        _check_deflections(d["reference"], math.degrees(nominal.max_deflection_rad))
    env = dict(d["environment"])
    if draw_disturbances:
        env["wave_phase_deg"] = rng.uniform(0.0, 360.0)
        env = turned_current(env, rng.uniform(-np.pi / 4, np.pi / 4))
    p_ctrl = kn.parameter_vector(k, nominal.params)
    loop = {**d["loop"], "dive_max_deg": dive_max_deg(k, p_ctrl, nominal, d["loop"])}
    sources = {f"{table}.{key}": value for table, values in
               (("controller", d["controller"]), ("loop", loop), ("environment", env))
               for key, value in values.items()} | nominal.sources()
    limits = d["limits"]
    if sc.open_loop:  # no controller, and no reference to track: the error bound is off
        sources["controller.law"] = "open_loop"
        limits = {**limits, "error": math.inf}
    tm, lp = d["time"], d["loop"]
    t = np.arange(sc.steps + 1) * tm["dt"]
    env_vec = packing.pack(con.layout("env"), sources)
    p_plant = kn.parameter_vector(k, plant.params)
    inputs = driver.Inputs(
        z0=initial_state(con.layout("z"), d["initial"],
                         start_water(k, d["initial"], env_vec, p_plant)),
        reference=_shared_reference(sc, t, con.layout("ref")),
        gains=packing.pack(con.layout("gains"), sources),
        loop=packing.pack(con.layout("loop"), sources, con.laws),
        env=env_vec, p_plant=p_plant, p_ctrl=p_ctrl, dt=tm["dt"],
        steps_per_sample=round(1.0 / lp["control_rate_hz"] / tm["dt"]),
        limits=limits,
    )
    facts = {"vehicle": nominal.name, "structure": con.structure,
             "plant_parameters": plant.params, "max_deflection_rad": nominal.max_deflection_rad,
             "deflection_rate_limit_rad_s": nominal.deflection_rate_limit_rad_s,
             "servo_tau_s": lp["servo_time_constant_s"], "dive_max_deg": loop["dive_max_deg"],
             "coefficient_set": nominal.coefficient_set}
    return k, inputs, facts


def dive_max_deg(k: kn.Kernels, p_ctrl: np.ndarray, nominal: vehicle.Vehicle,
                 loop: dict[str, float]) -> float:
    """The guidance's steepest dive [deg]: the scenario's loop.dive_max_deg, else the
    nominal vehicle's steepest steady dive within its plane limit and loop.theta_max_deg
    (agdi/trim.py; the controller's model, not the perturbed plant)."""
    if "dive_max_deg" in loop:
        return loop["dive_max_deg"]
    dive = trim.vehicle_dive(k, p_ctrl, nominal, math.radians(loop["theta_max_deg"]))
    return loop["theta_max_deg"] if dive is None else math.degrees(dive)


def _pose(init: dict[str, float]) -> dict[str, float]:
    """The plant's position and attitude at t = 0 (x = 0)."""
    return {"z": init.get("depth", 0.0), "y": init.get("east", 0.0),
            "phi": math.radians(init.get("roll_deg", 0.0)),
            "theta": math.radians(init.get("pitch_deg", 0.0)),
            "psi": math.radians(init.get("heading_deg", 0.0))}


def start_water(k: kn.Kernels, init: dict[str, float], env: np.ndarray, p: np.ndarray
                ) -> np.ndarray:
    """nu_c at t = 0: the water's velocity (current and wave orbital motion) at the
    vehicle's start, in its body axes (the `water` kernel, derive/environment.py
    water_body_layer)."""
    x = packing.by_name(k.contract.layout("x"), _pose(init))
    return np.asarray(k.functions["water"](x, 0.0, env, p), dtype=float).ravel()


def initial_state(layout: Layout, init: dict[str, float], nu_c: np.ndarray) -> np.ndarray:
    """z at t = 0: the vehicle at cruise through the water on the given heading, pitch and
    roll, the command filter and the held attitude command at that attitude, the
    controller at rest.

    `initial.speed` is the surge through the water, which the thrust holds: the body
    velocity is nu(0) = [speed, 0, 0] + nu_c, nu_c the water's velocity at the vehicle in
    body axes at t = 0 (start_water). Taken over the ground instead, a vehicle starting at
    the surface under a 1.9 m, 8 s wave that travels with it starts at 0.01 m/s through the
    water (docs/comparison.md, "The start through the water").

    (55) and (59) allow any nu(0) > 0; nu relaxes to gamma / ||e||^2 in about a second,
    and while it is large the scaled inverse hardly acts (delta = A A*), so the default
    starts it small, 1e-6.
    """
    pose = _pose(init)
    return packing.by_name(layout, {
        **pose, "u": init.get("speed", 1.5) + nu_c[0], "v": nu_c[1], "w": nu_c[2],
        "theta_f": pose["theta"], "theta_cmd": pose["theta"],
        "psi_f": pose["psi"], "psi_cmd": pose["psi"],
        "nu_i": init.get("nu_i", 1e-6), "nu_o": init.get("nu_o", 1e-6),
    })
