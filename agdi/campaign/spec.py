"""The campaign file: scenarios, seeds and a grid of dotted scenario keys, checked whole.

Every grid point of every scenario is loaded through agdi/scenario.py with its overrides
applied and built once (first seed), so a bad value is a one-line error naming the key
before any run starts. A scenario that has no such key (a staircase has no
`reference.amplitude`) runs once for that key's values, its column null.
"""

from __future__ import annotations

import hashlib
import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agdi import scenario
from agdi.config import check_value, read_toml
from agdi.errors import UserError
from agdi.kernels import Kernels

TOP_KEYS = {"name": str, "description": str, "scenarios": list, "seeds": int, "seed": int,
            "grid": dict, "heatmap": list}
RESERVED = {"seed": "the campaign's `seed` and `seeds` set it",
            "name": "the runs are named by their scenario"}
_MISSING = object()


@dataclass(frozen=True)
class Point:
    """One scenario at one grid point: checked, the grid values applied."""

    scenario: scenario.Scenario
    grid: dict[str, Any]  # every grid key: its value here, None where the scenario lacks it


@dataclass(frozen=True)
class Campaign:
    """A checked campaign file with its plan: every point runs every seed."""

    name: str
    path: Path
    seeds: range
    grid: dict[str, list[Any]]
    heatmap: tuple[str, str] | None  # two grid keys for the heat map, None with fewer
    points: list[Point]
    fingerprint: dict[str, str]  # scenario name: hash of its checked data (resume check)

    @property
    def runs(self) -> int:
        return len(self.points) * len(self.seeds)


def _toml(value: Any) -> str:
    """A grid value as the TOML text of a `--set` override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    return repr(value)


def _lookup(data: dict[str, Any], key: str) -> Any:
    node: Any = data
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return _MISSING
        node = node[part]
    return node


def _load(where: str, path: Path, overrides: list[str]) -> scenario.Scenario:
    try:
        sc = scenario.load(path, overrides)
    except UserError as exc:
        raise UserError(f"{where}: {exc}") from None
    if sc.open_loop:  # a manoeuvre has no tracking metrics to compare across seeds
        raise UserError(f"{where}: reference.kind is {sc.data['reference']['kind']!r}; "
                        "allowed: a closed-loop scenario (an open-loop manoeuvre is run "
                        "with `agdi run`)")
    return sc


def _check_top(raw: dict[str, Any], where: str) -> None:
    for key, value in raw.items():
        if key not in TOP_KEYS:
            raise UserError(f"{where}: unknown key {key!r}; allowed: {', '.join(TOP_KEYS)}")
        kind = TOP_KEYS[key]
        if kind in (list, dict):
            if not isinstance(value, kind):
                what = "a list" if kind is list else "a table"
                raise UserError(f"{where}: {key} is {value!r}; allowed: {what}")
        else:
            check_value(f"{where}: {key}", value, kind)
    for key in ("name", "scenarios", "seeds"):
        if key not in raw:
            raise UserError(f"{where}: {key!r} is missing; it is required")
    if not raw["scenarios"] or not all(isinstance(s, str) for s in raw["scenarios"]):
        raise UserError(f"{where}: scenarios is {raw['scenarios']!r}; allowed: a non-empty "
                        "list of scenario file paths (relative to the campaign file)")
    if raw["seeds"] < 1:
        raise UserError(f"{where}: seeds is {raw['seeds']}; allowed: an integer >= 1")
    if raw.get("seed", 0) < 0:
        raise UserError(f"{where}: seed is {raw['seed']}; allowed: an integer >= 0")


def _check_grid(grid: dict[str, Any], where: str) -> None:
    for key, values in grid.items():
        if key in RESERVED:
            raise UserError(f"{where}: grid key {key!r} is not allowed: {RESERVED[key]}")
        if not isinstance(values, list) or not values:
            raise UserError(f"{where}: grid key {key!r} is {values!r}; allowed: a non-empty "
                            "list of values")
        for value in values:
            if isinstance(value, (dict, list)):
                raise UserError(f"{where}: grid key {key!r} has {value!r}; allowed: numbers, "
                                "strings or booleans")


def _keys_of(base: scenario.Scenario, grid: dict[str, list[Any]]) -> list[str]:
    """The grid keys this scenario has: in its checked data, or accepted by its loader."""
    has = []
    for key, values in grid.items():
        if _lookup(base.data, key) is not _MISSING or any(
                _accepts(base.path, f"{key}={_toml(v)}") for v in values):
            has.append(key)
    return has


def _accepts(path: Path, override: str) -> bool:
    try:
        scenario.load(path, [override])
    except UserError:
        return False
    return True


def _points(base: scenario.Scenario, grid: dict[str, list[Any]], keys: list[str],
            first_seed: int, where: str) -> list[Point]:
    points = []
    loaded: dict[str, Kernels] = {}  # by model structure (`vehicle` may be a grid key)
    for combo in itertools.product(*(grid[k] for k in keys)):
        overrides = [f"{k}={_toml(v)}" for k, v in zip(keys, combo, strict=True)]
        at = ", ".join(f"{k} = {v!r}" for k, v in zip(keys, combo, strict=True))
        here = f"{where}: {base.path.name} at {at}" if at else f"{where}: {base.path.name}"
        sc = _load(here, base.path, overrides)
        try:  # the vehicle-dependent checks of build (e.g. a Table I variation on REMUS)
            k, _, _ = scenario.build(scenario.with_seed(sc, first_seed),
                                     loaded.get(sc.vehicle["structure"]), draw_disturbances=True)
            loaded[sc.vehicle["structure"]] = k
        except UserError as exc:
            raise UserError(f"{here}: {exc}") from None
        values = dict.fromkeys(grid)
        values.update({k: _lookup(sc.data, k) for k in keys})
        points.append(Point(sc, values))
    seen: set[tuple[Any, ...]] = set()
    for p in points:  # 0 and 0.0 are the same run once loaded
        key = tuple(p.grid.values())
        if key in seen:
            raise UserError(f"{where}: grid lists the same point twice for {base.path.name}: "
                            + ", ".join(f"{k} = {v!r}" for k, v in p.grid.items()))
        seen.add(key)
    return points


def _fingerprint(sc: scenario.Scenario) -> str:
    data = {k: v for k, v in sc.data.items() if k != "seed"}
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def _heatmap(raw: dict[str, Any], grid: dict[str, list[Any]], where: str
             ) -> tuple[str, str] | None:
    if "heatmap" not in raw:
        varied = [k for k, v in grid.items() if len(v) > 1]
        return (varied[0], varied[1]) if len(varied) >= 2 else None
    keys = raw["heatmap"]
    if len(keys) != 2 or len(set(keys)) != 2 or not all(k in grid for k in keys):
        raise UserError(f"{where}: heatmap is {keys!r}; allowed: two different grid keys of "
                        f"{', '.join(grid) or '(none: the grid is empty)'}")
    return keys[0], keys[1]


def read(path: str | Path) -> Campaign:
    """Read and check a campaign file and every grid point of its scenarios."""
    path = Path(path)
    where = f"campaign {path.name}"
    raw = read_toml(path, "campaign")
    _check_top(raw, where)
    grid = raw.get("grid", {})
    _check_grid(grid, where)
    first = raw.get("seed", 0)
    bases = [_load(f"{where}: scenarios", path.parent / s, []) for s in raw["scenarios"]]
    names = [b.name for b in bases]
    for name in names:
        if names.count(name) > 1:
            raise UserError(f"{where}: scenarios: two files are named {name!r}; allowed: "
                            "scenarios of different names (the table's `scenario` column)")
    keys = {b.name: _keys_of(b, grid) for b in bases}
    for key in grid:
        if not any(key in k for k in keys.values()):
            try:  # the loader's own word on the key, from the first scenario
                scenario.load(bases[0].path, [f"{key}={_toml(grid[key][0])}"])
            except UserError as exc:
                raise UserError(f"{where}: grid key {key!r}: no scenario has it "
                                f"({bases[0].path.name}: {exc})") from None
    points = [p for b in bases for p in _points(b, grid, keys[b.name], first, where)]
    return Campaign(name=raw["name"], path=path, seeds=range(first, first + raw["seeds"]),
                    grid=grid, heatmap=_heatmap(raw, grid, where), points=points,
                    fingerprint={b.name: _fingerprint(b) for b in bases})
