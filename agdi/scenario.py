"""Scenario files: what to run (vehicle, reference, water, perturbation, gains) and checks.

The format is documented in scenarios/README.md. Defaults of the controller and loop come
from agdi/data/controller.toml; a scenario overrides any of them. Every mistake is a
UserError naming the field, the value and what is allowed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from agdi import kernels as kn
from agdi import reference, simulate, vehicle
from agdi.config import apply_overrides, check_table, read_toml
from agdi.errors import UserError

REFERENCE_KINDS = {
    "staircase": {"kind": str, "step_y": float, "step_z": float, "step_period": float,
                  "steps": int},
    "helix": {"kind": str, "depth": float, "amplitude": float, "period": float,
              "phase_deg": float, "start": float, "ramp": float},
}
LOOP_KEYS = ("control_rate_hz", "theta_max_deg", "psi_max_deg", "dtheta_max_deg",
             "dpsi_max_deg", "filter_omega", "filter_zeta", "servo_time_constant_s")
ENV_KEYS = ("current_N", "current_E", "current_D", "wave_amplitude", "wave_period",
            "wave_direction_deg", "wave_phase_deg")
# Table I entries that the perturbed case varies in the plant (the controller keeps them).
VARIED = (("table1", "length"), ("table1", "diameter"), ("table1", "mass"), ("table1", "J_x"),
          ("table1", "J_y"), ("table1", "J_z"), ("table1", "thrust"))


def _schema(gain_names: list[str], laws: list[str]) -> dict[str, Any]:
    gains = dict.fromkeys(gain_names, float)
    return {
        "name": str, "description": str, "vehicle": str, "seed": int,
        "vehicle_sections": [{"length": float, "mass": float}],
        "time": {"duration": float, "dt": float, "transient": float},
        "initial": {"speed": float, "depth": float, "east": float, "heading_deg": float,
                    "pitch_deg": float, "nu_i": float, "nu_o": float},
        "reference": {k: v for kind in REFERENCE_KINDS.values() for k, v in kind.items()},
        "controller": {"law": str, **gains, **{law: gains for law in laws}},
        "loop": dict.fromkeys(LOOP_KEYS, float),
        "environment": dict.fromkeys(ENV_KEYS, float),
        "perturbation": {"table1_variation": float},
        "limits": {"speed": float, "rate": float, "error": float},
    }


def _require(ok: bool, field: str, value: Any, allowed: str) -> None:
    if not ok:
        raise UserError(f"{field} is {value!r}; allowed: {allowed}")


@dataclass(frozen=True)
class Scenario:
    """A checked scenario with the defaults filled in."""

    path: Path
    data: dict[str, Any]

    @property
    def name(self) -> str:
        return self.data["name"]


def defaults() -> dict[str, Any]:
    """The shipped controller and loop defaults (agdi/data/controller.toml)."""
    return read_toml(Path(str(resources.files("agdi.data") / "controller.toml")), "defaults")


def load(path: str | Path, overrides: list[str] | None = None) -> Scenario:
    """Read a scenario file, apply `--set` overrides, fill defaults and check every value."""
    path = Path(path)
    raw = apply_overrides(read_toml(path, "scenario"), overrides or [])
    veh = _vehicle_table(raw)
    manifest = kn.read_manifest(veh["name"])
    schema = _schema(manifest.get("gains", []), manifest.get("laws", []))
    data = check_table(raw, schema)
    own = check_table(veh.get("controller", {}), schema["controller"], "vehicle controller")
    base = defaults()
    data["loop"] = {**base["loop"], **data.get("loop", {})}
    data["controller"] = controller_settings(
        [base["controller"], own, data.get("controller", {})], manifest.get("laws", []))
    data.setdefault("environment", {})
    data["environment"] = {**dict.fromkeys(ENV_KEYS, 0.0), "wave_period": 8.0,
                           **data["environment"]}
    data.setdefault("perturbation", {"table1_variation": 0.0})
    data.setdefault("limits", {})
    # divergence bounds: several times what a working run reaches (docs: scenarios/README.md)
    data["limits"] = {"speed": 10.0, "rate": 3.0, "error": 500.0, **data["limits"]}
    data.setdefault("seed", 0)
    _check(data)
    return Scenario(path, data)


def controller_settings(tables: list[dict[str, Any]], laws: list[str]) -> dict[str, Any]:
    """The law and its gains from the [controller] tables of the defaults
    (agdi/data/controller.toml), the vehicle file and the scenario, in that order: each
    table's shared gains, then its [controller.<law>] table, override what came before;
    last come the scenario's own shared gains again, so that `--set controller.GAIN=...`
    always wins. The law is the last table's that names one."""
    law = next(t["law"] for t in reversed(tables) if "law" in t)
    where = "controller.law"
    _require(law in laws, where, law, ", ".join(laws))
    out: dict[str, Any] = {}
    for table in tables:
        flat = {k: v for k, v in table.items() if k != "law" and not isinstance(v, dict)}
        out.update({**flat, **table.get(law, {})})
    out.update({k: v for k, v in tables[-1].items() if k != "law" and not isinstance(v, dict)})
    return {"law": law, **out}


def _vehicle_table(raw: dict[str, Any]) -> dict[str, Any]:
    name = raw.get("vehicle")
    _require(isinstance(name, str), "vehicle", name, "a vehicle name such as 'mbari'")
    return vehicle.read_vehicle_file(name)


def _check(data: dict[str, Any]) -> None:
    for key in ("name", "vehicle", "time", "initial", "reference"):
        if key not in data:
            raise UserError(f"scenario misses {key!r}")
    tm = data["time"]
    for key in ("nu_i", "nu_o"):
        if key in data["initial"]:
            _require(data["initial"][key] > 0, f"initial.{key}", data["initial"][key], "> 0")
    for key in ("duration", "dt", "transient"):
        _require(key in tm, f"time.{key}", None, "a number (it is required)")
    _require(tm["dt"] > 0, "time.dt", tm["dt"], "> 0 [s]")
    _require(tm["duration"] > 0, "time.duration", tm["duration"], "> 0 [s]")
    _require(0 <= tm["transient"] < tm["duration"], "time.transient", tm["transient"],
             f">= 0 and < time.duration ({tm['duration']})")
    rate = data["loop"]["control_rate_hz"]
    _require(rate > 0, "loop.control_rate_hz", rate, "> 0")
    period = 1.0 / rate
    _require(tm["dt"] <= period * (1 + 1e-12), "time.dt", tm["dt"],
             f"<= the control period {period:g} s (loop.control_rate_hz = {rate:g})")
    ratio = period / tm["dt"]
    _require(abs(ratio - round(ratio)) < 1e-9, "time.dt", tm["dt"],
             f"a divisor of the control period {period:g} s")
    ref = data["reference"]
    kind = ref.get("kind")
    _require(kind in REFERENCE_KINDS, "reference.kind", kind, " or ".join(REFERENCE_KINDS))
    need = set(REFERENCE_KINDS[kind]) - {"kind"}
    extra, missing = sorted(set(ref) - set(REFERENCE_KINDS[kind])), sorted(need - set(ref))
    if extra:
        raise UserError(f"unknown key 'reference.{extra[0]}' for kind {kind!r}; allowed: "
                        f"{', '.join(sorted(need))}")
    if missing:
        raise UserError(f"reference.{missing[0]} is missing; it is required for kind {kind!r}")
    if kind == "staircase":
        _require(ref["steps"] >= 1, "reference.steps", ref["steps"], ">= 1")
        _require(ref["step_period"] > 0, "reference.step_period", ref["step_period"], "> 0")
    else:
        for key in ("period", "ramp"):
            _require(ref[key] > 0, f"reference.{key}", ref[key], "> 0 [s]")
    env = data["environment"]
    _require(env["wave_amplitude"] >= 0, "environment.wave_amplitude", env["wave_amplitude"],
             ">= 0 [m]")
    _require(env["wave_period"] > 0, "environment.wave_period", env["wave_period"], "> 0 [s]")
    var = data["perturbation"]["table1_variation"]
    _require(0 <= var < 0.5, "perturbation.table1_variation", var, "in [0, 0.5)")
    for key, value in data["loop"].items():
        ok = value >= 0 if key == "filter_zeta" else value > 0
        _require(ok, f"loop.{key}", value, ">= 0" if key == "filter_zeta" else "> 0")
    for key, value in data["limits"].items():
        _require(value > 0, f"limits.{key}", value, "> 0")


def reference_table(sc: Scenario, t: np.ndarray) -> np.ndarray:
    """The outer reference at the times t (N x 6)."""
    ref = dict(sc.data["reference"])
    kind = ref.pop("kind")
    if kind == "staircase":
        return reference.staircase(t, ref["step_y"], ref["step_z"], ref["step_period"],
                                   ref["steps"])
    return reference.helix(t, ref["depth"], ref["amplitude"], ref["period"],
                           math.radians(ref["phase_deg"]), ref["start"], ref["ramp"])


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
    return Scenario(sc.path, {**sc.data, "seed": seed})


def build(sc: Scenario, kernels: kn.Kernels | None = None, draw_disturbances: bool = False
          ) -> tuple[kn.Kernels, simulate.Inputs, dict[str, Any]]:
    """Kernels, run inputs and run facts (vehicle, parameters) of a scenario.

    draw_disturbances (batched runs): besides the Table I variations, the seed also draws
    the wave's phase, uniform over a period, and turns the current about the vertical by
    up to +-45 deg.
    """
    d = sc.data
    raw = vehicle.read_vehicle_file(d["vehicle"])
    if d.get("vehicle_sections"):  # midbody sections added for this scenario
        raw = {**raw, "midbody_sections": [*raw.get("midbody_sections", []),
                                           *d["vehicle_sections"]]}
    k = kernels or kn.load_kernels(raw["name"])
    man = k.manifest
    nominal = vehicle.vehicle_from_table(raw, man["plant_parameters"])
    rng = np.random.default_rng(d["seed"])
    fraction = d["perturbation"]["table1_variation"]
    plant = nominal
    if fraction > 0 and "table1" not in raw:
        raise UserError(f"perturbation.table1_variation is {fraction!r}; allowed: 0 for vehicle "
                        f"{raw['name']!r}, whose file has no [table1] to vary")
    if fraction > 0:
        plant = vehicle.vehicle_from_table(perturbed_vehicle_table(raw, fraction, rng),
                                           man["plant_parameters"])
    p_ctrl = kn.parameter_vector(k, nominal.params)
    p_plant = kn.parameter_vector(k, plant.params)
    tm, lp = d["time"], d["loop"]
    dt = tm["dt"]
    n = round(tm["duration"] / dt)
    t = np.arange(n + 1) * dt
    period = 1.0 / lp["control_rate_hz"]
    loop_values = {
        "T_c": period, "delta_max": nominal.max_deflection_rad,
        "gimbal_rate": nominal.gimbal_rate_limit_rad_s,
        "servo_tau": lp["servo_time_constant_s"],
        "theta_max": math.radians(lp["theta_max_deg"]), "psi_max": math.radians(lp["psi_max_deg"]),
        "dtheta_max": math.radians(lp["dtheta_max_deg"]),
        "dpsi_max": math.radians(lp["dpsi_max_deg"]),
        "filter_omega": lp["filter_omega"], "filter_zeta": lp["filter_zeta"],
        "law": float(man["laws"].index(d["controller"]["law"])),
    }
    env = dict(d["environment"])
    if draw_disturbances:
        env["wave_phase_deg"] = rng.uniform(0.0, 360.0)
        turn = rng.uniform(-np.pi / 4, np.pi / 4)
        north, east = env["current_N"], env["current_E"]
        env["current_N"] = north * math.cos(turn) - east * math.sin(turn)
        env["current_E"] = north * math.sin(turn) + east * math.cos(turn)
    env_values = {**env, "wave_direction": math.radians(env["wave_direction_deg"]),
                  "wave_phase": math.radians(env["wave_phase_deg"])}
    inputs = simulate.Inputs(
        z0=initial_state(man["z"], d["initial"]),
        reference=reference_table(sc, t),
        gains=np.array([d["controller"][g] for g in man["gains"]], dtype=float),
        loop=np.array([loop_values[n_] for n_ in man["loop"]], dtype=float),
        env=np.array([env_values[n_] for n_ in man["env"]], dtype=float),
        p_plant=p_plant, p_ctrl=p_ctrl, dt=dt, steps_per_sample=round(period / dt),
        limits=d["limits"],
    )
    facts = {"vehicle": nominal.name, "plant_parameters": plant.params,
             "max_deflection_rad": nominal.max_deflection_rad,
             "gimbal_rate_rad_s": nominal.gimbal_rate_limit_rad_s,
             "servo_tau_s": lp["servo_time_constant_s"]}
    return k, inputs, facts


def initial_state(names: list[str], init: dict[str, float]) -> np.ndarray:
    """z at t = 0: the vehicle at cruise on the given heading and pitch, controller at rest.

    The command filter starts at the current attitude. (55) and (59) allow any nu(0) > 0;
    nu relaxes to gamma / ||e||^2 in about a second, and while it is large the scaled
    inverse hardly acts (delta = A A*), so the default starts it small, 1e-6.
    """
    z = np.zeros(len(names))
    i = {n: k for k, n in enumerate(names)}
    theta = math.radians(init.get("pitch_deg", 0.0))
    psi = math.radians(init.get("heading_deg", 0.0))
    z[i["u"]] = init.get("speed", 1.5)
    z[i["z"]] = init.get("depth", 0.0)
    z[i["y"]] = init.get("east", 0.0)
    z[i["theta"]] = z[i["theta_f"]] = z[i["theta_cmd"]] = theta
    z[i["psi"]] = z[i["psi_f"]] = z[i["psi_cmd"]] = psi
    z[i["nu_i"]] = init.get("nu_i", 1e-6)
    z[i["nu_o"]] = init.get("nu_o", 1e-6)
    return z
