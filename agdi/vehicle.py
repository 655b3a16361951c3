"""Vehicle files: from a TOML description to the plant parameter values of the kernels.

A vehicle file gives the paper's Table I, a hull geometry and the assumptions of the
coefficient estimate (agdi/hull.py); every coefficient can also be overridden by value in
its [coefficients] table. The body origin is the centre of buoyancy of the hull.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from agdi import hull
from agdi.config import check_table, read_toml
from agdi.errors import UserError
from agdi.sections import Section, insert_sections

SCHEMA: dict[str, Any] = {
    "name": str, "structure": str, "description": str,
    "environment": {"rho": float, "g": float},
    "table1": {"length": float, "diameter": float, "mass": float, "J_x": float, "J_y": float,
               "J_z": float, "thrust": float, "max_deflection_deg": float},
    "hull": {"nose_length": float, "tail_length": float, "nose_exponent": float,
             "tail_half_angle_deg": float},
    "hydrodynamics": {"axial_drag_coefficient": float, "crossflow_drag_coefficient": float,
                      "body_lift_coefficient": float, "body_lift_centre_fraction": float,
                      "K_pp": float, "K_pdot": float},
    "ring_wing": {"chord": float, "diameter": float, "lift_slope_per_rad": float,
                  "s_center": float},
    "mass_properties": {"x_g": float, "y_g": float, "z_g": float, "net_buoyancy": float},
    "propulsion": {"gimbal_s": float, "K_prop": float, "gimbal_rate_limit_deg_s": float},
    "midbody_sections": [{"length": float, "mass": float}],
    "coefficients": {},  # filled with the model's parameter names at load time
    "controller": dict,  # the vehicle's gains, checked by agdi/scenario.py against the manifest
}
REQUIRED = ("name", "structure", "environment", "table1", "hull", "hydrodynamics", "ring_wing",
            "mass_properties", "propulsion")
RING_WING, FINS = "thrust_vector_ring_wing", "fixed_thrust_fins"

# A vehicle with fins gives its coefficients directly (Prestero's REMUS tables).
FINS_COEFFICIENTS = {
    "added_mass": ("X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot", "M_wdot",
                   "N_vdot"),
    "crossflow_drag": ("X_uu", "Y_vv", "Z_ww", "Y_rr", "Z_qq", "M_ww", "N_vv", "M_qq", "N_rr",
                       "K_pp"),
    "body_lift": ("Y_uvl", "Z_uwl", "M_uwl", "N_uvl"),
}
FINS_SCHEMA: dict[str, Any] = {
    "name": str, "structure": str, "description": str, "coefficient_set": str,
    "environment": {"rho": float, "g": float},
    "mass_properties": {"mass": float, "J_x": float, "J_y": float, "J_z": float, "x_g": float,
                        "y_g": float, "z_g": float, "buoyancy": float},
    **{table: dict.fromkeys(names, float) for table, names in FINS_COEFFICIENTS.items()},
    "adjustment": dict.fromkeys((n for names in FINS_COEFFICIENTS.values() for n in names),
                                float),
    "fins": {"x_fin": float, "lift": float},
    "propulsion": {"X_prop": float, "K_prop": float},
    "limits": {"max_deflection_deg": float, "fin_rate_limit_deg_s": float},
    "coefficients": {},
    "controller": dict,
}
FINS_REQUIRED = tuple(k for k in FINS_SCHEMA if k not in (
    "description", "coefficient_set", "adjustment", "coefficients", "controller"))
# coefficient_set: the file's tables as they are, or multiplied by the factors of its
# [adjustment] table (REMUS: Prestero's Table 8.2); "adjusted" is the default.
COEFFICIENT_SETS = ("adjusted", "unadjusted")
# The file format of each model structure: (schema, required tables).
FORMATS: dict[str, tuple[dict[str, Any], tuple[str, ...]]] = {
    RING_WING: (SCHEMA, REQUIRED), FINS: (FINS_SCHEMA, FINS_REQUIRED)}


@dataclass(frozen=True)
class Vehicle:
    """A vehicle ready for the kernels: plant parameters by name and the actuator limits."""

    name: str
    structure: str
    params: dict[str, float]
    max_deflection_rad: float
    deflection_rate_limit_rad_s: float
    estimated: dict[str, float] = field(default_factory=dict)
    coefficient_set: str | None = None  # for a file with [adjustment]: which set is used

    def sources(self) -> dict[str, float]:
        """The vehicle's values the kernels' loop settings take (their `vehicle.` sources)."""
        return {"vehicle.max_deflection": self.max_deflection_rad,
                "vehicle.deflection_rate_limit": self.deflection_rate_limit_rad_s}


# The shipped data file that is not a vehicle: the controller, loop and water defaults.
DEFAULTS_FILE = "controller.toml"


def builtin_vehicles() -> list[str]:
    """Names of the vehicle files shipped with the package."""
    return sorted(p.name[:-5] for p in resources.files("agdi.data").iterdir()
                  if p.name.endswith(".toml") and p.name != DEFAULTS_FILE)


def vehicle_path(name_or_path: str) -> Path:
    """A shipped vehicle by name, or a path to a vehicle file."""
    if name_or_path in builtin_vehicles():
        return Path(str(resources.files("agdi.data") / f"{name_or_path}.toml"))
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return path
    raise UserError(f"vehicle {name_or_path!r} is unknown; allowed: "
                    f"{', '.join(builtin_vehicles())} or a path to a vehicle .toml file")


def plant_parameters(data: dict[str, Any]) -> tuple[dict[str, float], dict[str, float]]:
    """(parameters by plant-parameter name, the geometry estimate) from a checked vehicle table."""
    env, t1, hy = data["environment"], data["table1"], data["hydrodynamics"]
    mp, rw, pr = data["mass_properties"], data["ring_wing"], data["propulsion"]
    try:
        body = hull.MyringHull(length=t1["length"], diameter=t1["diameter"], **data["hull"])
        wing = hull.RingWing(**rw)
        est = hull.estimate_coefficients(
            body, rho=env["rho"], axial_drag_coefficient=hy["axial_drag_coefficient"],
            crossflow_drag_coefficient=hy["crossflow_drag_coefficient"],
            body_lift_coefficient=hy["body_lift_coefficient"],
            body_lift_centre_fraction=hy["body_lift_centre_fraction"])
    except ValueError as exc:
        raise UserError(f"vehicle {data['name']}: {exc}") from None
    origin = est["origin_s"]
    keep = ("X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot", "M_wdot", "N_vdot", "X_uu",
            "Y_vv", "Z_ww", "Y_rr", "Z_qq", "M_ww", "N_vv", "M_qq", "N_rr", "Y_uvl", "Z_uwl",
            "M_uwl", "N_uvl")
    params = {
        "rho": env["rho"], "g": env["g"], "m": t1["mass"],
        "J_x": t1["J_x"], "J_y": t1["J_y"], "J_z": t1["J_z"],
        "x_g": mp["x_g"], "y_g": mp["y_g"], "z_g": mp["z_g"],
        "x_b": 0.0, "y_b": 0.0, "z_b": 0.0,  # origin at the centre of buoyancy
        "B": t1["mass"] * env["g"] + mp["net_buoyancy"],
        "K_pdot": hy["K_pdot"], "K_pp": hy["K_pp"],
        **{k: est[k] for k in keep},
        "x_w": hull.ring_wing_station(wing, origin), "S_w": wing.area,
        "CLa_w": wing.lift_slope_per_rad,
        "T_p": t1["thrust"], "x_R": origin - pr["gimbal_s"], "K_prop": pr["K_prop"],
    }
    return params, est


def read_vehicle_file(name_or_path: str) -> dict[str, Any]:
    """The TOML table of a vehicle file (a shipped name or a path), with its name and model
    structure checked: the structure picks the file format and the kernels."""
    path = vehicle_path(name_or_path)
    raw = read_toml(path, "vehicle")
    if not isinstance(raw.get("name"), str):
        raise UserError(f"vehicle file {str(path)!r}: name is {raw.get('name')!r}; "
                        "allowed: a string")
    if raw.get("structure") not in FORMATS:
        raise UserError(f"vehicle file {str(path)!r}: structure is {raw.get('structure')!r}; "
                        f"allowed: {', '.join(FORMATS)}")
    return raw


def load_vehicle(name_or_path: str, plant_parameter_names: tuple[str, ...] | list[str]
                 ) -> Vehicle:
    """Read, check and evaluate a vehicle file; [coefficients] overrides apply last."""
    return vehicle_from_table(read_vehicle_file(name_or_path), plant_parameter_names)


def coefficient_set(data: dict[str, Any]) -> str:
    """The checked coefficient set of a vehicle table with fins ("adjusted" by default)."""
    chosen = data.get("coefficient_set", "adjusted")
    where = f"vehicle {data['name']}"
    if chosen not in COEFFICIENT_SETS:
        raise UserError(f"{where}: coefficient_set is {chosen!r}; allowed: "
                        f"{' or '.join(map(repr, COEFFICIENT_SETS))}")
    if chosen == "adjusted" and "adjustment" not in data:
        raise UserError(f"{where}: coefficient_set is 'adjusted' but the file has no "
                        "[adjustment] table of factors; allowed: 'unadjusted'")
    return chosen


def fins_parameters(data: dict[str, Any]) -> dict[str, float]:
    """Plant parameters of a vehicle with fins from its checked table.

    The fin lift k = rho/2 S_w CLa_w enters the model as the tail-surface lift at x_w; the
    propeller thrust is T_p along the axis (no moment arm: x_R = 0 is unused). The adjusted
    set multiplies each coefficient named in [adjustment] by its factor.
    """
    env, mp = data["environment"], data["mass_properties"]
    coefficients = {n: data[table][n] for table, names in FINS_COEFFICIENTS.items()
                    for n in names}
    if coefficient_set(data) == "adjusted":
        coefficients = {n: c * data["adjustment"].get(n, 1.0) for n, c in coefficients.items()}
    return {
        "rho": env["rho"], "g": env["g"], "m": mp["mass"], "J_x": mp["J_x"],
        "J_y": mp["J_y"], "J_z": mp["J_z"], "x_g": mp["x_g"], "y_g": mp["y_g"],
        "z_g": mp["z_g"], "x_b": 0.0, "y_b": 0.0, "z_b": 0.0, "B": mp["buoyancy"],
        **coefficients,
        "x_w": data["fins"]["x_fin"], "S_w": 2.0 * data["fins"]["lift"] / env["rho"],
        "CLa_w": 1.0, "T_p": data["propulsion"]["X_prop"], "x_R": 0.0,
        "K_prop": data["propulsion"]["K_prop"],
    }


def with_options(raw: dict[str, Any], coefficient_set: str | None = None,
                 coefficients: dict[str, float] | None = None) -> dict[str, Any]:
    """A vehicle table with a scenario's choices: the coefficient set, parameter overrides.

    Only a file with an [adjustment] table has two coefficient sets to choose from.
    """
    out = dict(raw)
    if coefficient_set is not None:
        if "adjustment" not in raw:
            raise UserError(f"coefficient_set is {coefficient_set!r}; allowed: only with a "
                            f"vehicle whose file has an [adjustment] table (not "
                            f"{raw['name']!r})")
        out["coefficient_set"] = coefficient_set
    if coefficients:
        out["coefficients"] = {**raw.get("coefficients", {}), **coefficients}
    return out


def _checked(raw: dict[str, Any], schema: dict[str, Any], required: tuple[str, ...],
             names: list[str]) -> dict[str, Any]:
    """The vehicle table checked against its format: known keys, required tables complete."""
    where = f"vehicle {raw['name']}"
    try:
        data = check_table(raw, {**schema, "coefficients": dict.fromkeys(names, float)}, "")
    except UserError as exc:  # say which format the key was checked against
        raise UserError(f"{where} (structure {raw['structure']}): {exc}") from None
    for key in required:
        if key not in data:
            raise UserError(f"{where}: missing {key!r}")
        if isinstance(schema[key], dict):
            missing = sorted(set(schema[key]) - set(data[key]))
            if missing:
                raise UserError(f"{where}: [{key}] misses {', '.join(missing)}")
    return data


def _complete(data: dict[str, Any], params: dict[str, float],
              names: tuple[str, ...] | list[str]) -> dict[str, float]:
    """The parameters with the [coefficients] overrides, in manifest order, all present."""
    params = {**params, **data.get("coefficients", {})}
    if sorted(params) != sorted(names):
        raise UserError(f"vehicle {data['name']}: structure {data['structure']!r} needs "
                        f"parameters {sorted(set(names) - set(params))}")
    for name in POSITIVE_PARAMETERS:  # an override must be physical too
        if name in params and not params[name] > 0:
            raise UserError(f"vehicle {data['name']}: coefficients.{name} is {params[name]!r}; "
                            "allowed: > 0")
    return {k: params[k] for k in names}


# Plant parameters that only a positive value makes physical, whatever set them.
POSITIVE_PARAMETERS = ("rho", "g", "m", "J_x", "J_y", "J_z", "B")


# The physical checks of each format: (table, key, test, what is allowed).
POSITIVE = (lambda v: v > 0, "> 0")
DEFLECTION = (lambda v: 0 < v < 90, "> 0 and < 90 [deg]")
PHYSICS: dict[str, tuple[tuple[str, str, Any], ...]] = {
    RING_WING: (
        ("environment", "rho", POSITIVE), ("environment", "g", POSITIVE),
        *(("table1", k, POSITIVE) for k in ("length", "diameter", "mass", "J_x", "J_y", "J_z",
                                           "thrust")),
        ("table1", "max_deflection_deg", DEFLECTION),
        ("propulsion", "gimbal_rate_limit_deg_s", POSITIVE),
        *(("ring_wing", k, POSITIVE) for k in ("chord", "diameter", "lift_slope_per_rad")),
    ),
    FINS: (
        ("environment", "rho", POSITIVE), ("environment", "g", POSITIVE),
        *(("mass_properties", k, POSITIVE) for k in ("mass", "J_x", "J_y", "J_z",
                                                     "buoyancy")),
        ("propulsion", "X_prop", POSITIVE),
        ("limits", "max_deflection_deg", DEFLECTION),
        ("limits", "fin_rate_limit_deg_s", POSITIVE),
    ),
}


def _check_physics(data: dict[str, Any]) -> None:
    """Refuse a vehicle no physics allows (a negative mass, g = 0, a 90 deg deflection)."""
    for table, key, (ok, allowed) in PHYSICS[data["structure"]]:
        value = data[table][key]
        if not ok(value):
            raise UserError(f"vehicle {data['name']}: {table}.{key} is {value!r}; "
                            f"allowed: {allowed}")


def vehicle_from_table(raw: dict[str, Any], plant_parameter_names: tuple[str, ...] | list[str]
                       ) -> Vehicle:
    """Check a vehicle table and evaluate its parameters for the kernels."""
    schema, required = FORMATS[raw["structure"]]
    data = _checked(raw, schema, required, list(plant_parameter_names))
    _check_physics(data)
    if data["structure"] == FINS:
        limits = data["limits"]
        return Vehicle(
            name=data["name"], structure=FINS,
            params=_complete(data, fins_parameters(data), plant_parameter_names),
            max_deflection_rad=math.radians(limits["max_deflection_deg"]),
            deflection_rate_limit_rad_s=math.radians(limits["fin_rate_limit_deg_s"]),
            coefficient_set=coefficient_set(data),
        )
    for i, sec in enumerate(data.get("midbody_sections", [])):
        if set(sec) != {"length", "mass"}:
            raise UserError(f"vehicle {data['name']}: midbody_sections[{i}] is {sec!r}; "
                            "allowed: a table with length [m] and mass [kg]")
    sections = [Section(**s) for s in data.get("midbody_sections", [])]
    params, est = plant_parameters(insert_sections(data, sections))
    return Vehicle(
        name=data["name"], structure=data["structure"],
        params=_complete(data, params, plant_parameter_names),
        max_deflection_rad=math.radians(data["table1"]["max_deflection_deg"]),
        deflection_rate_limit_rad_s=math.radians(
            data["propulsion"]["gimbal_rate_limit_deg_s"]),
        estimated=est,
    )
