"""Reading and checking TOML input files against a schema, and dotted-key overrides.

A schema maps each key to a type (float, int, str, bool), to a nested schema (a TOML table),
to [schema] (a list of tables) or to [(type, ...)] (a list of rows of that many values, as
a schedule). Anything else in the file is an error naming the key and what is allowed.
"""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path
from typing import Any

from agdi.errors import UserError

Schema = dict[str, Any]


def read_toml(path: Path, what: str) -> dict[str, Any]:
    """Parse a TOML file, turning a missing or malformed file into a one-line UserError."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise UserError(f"{what} file {str(path)!r} does not exist") from None
    except IsADirectoryError:
        raise UserError(f"{what} file {str(path)!r} is a directory, not a TOML file") from None
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"{what} file {str(path)!r} is not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise UserError(f"{what} file {str(path)!r} is not UTF-8 text (byte {exc.start}); "
                        "allowed: a UTF-8 TOML file") from None
    except PermissionError:
        raise UserError(f"{what} file {str(path)!r} cannot be read (permission denied)") from None


def _type_name(kind: Any) -> str:
    return {float: "a number", int: "an integer", str: "a string",
            bool: "true or false"}.get(kind, "a table")


def check_value(where: str, value: Any, kind: Any) -> Any:
    """One value against its schema type; numbers must be finite. Returns the value as kind."""
    if isinstance(kind, dict):
        if not isinstance(value, dict):
            raise UserError(f"{where} is {value!r}; allowed: a table of {', '.join(kind)}")
        return check_table(value, kind, where)
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UserError(f"{where} is {value!r}; allowed: a number")
        if not math.isfinite(value):
            raise UserError(f"{where} is {value!r}; allowed: a finite number")
        return float(value)
    if isinstance(kind, list) and isinstance(kind[0], tuple):  # [(type, ...)]: rows
        row = kind[0]
        allowed = f"a list of rows of {len(row)} numbers"
        if not isinstance(value, list) or not value:
            raise UserError(f"{where} is {value!r}; allowed: {allowed}")
        for i, v in enumerate(value):
            if not isinstance(v, list) or len(v) != len(row):
                raise UserError(f"{where}[{i}] is {v!r}; allowed: {len(row)} numbers")
        return [[check_value(f"{where}[{i}][{j}]", x, kd) for j, (x, kd) in
                 enumerate(zip(v, row, strict=True))] for i, v in enumerate(value)]
    if isinstance(kind, list):  # [schema]: a list of tables, each checked against schema
        if not isinstance(value, list):
            raise UserError(f"{where} is {value!r}; allowed: a list of tables of "
                            f"{', '.join(kind[0])}")
        return [check_value(f"{where}[{i}]", v, kind[0]) for i, v in enumerate(value)]
    if kind is int and (isinstance(value, bool) or not isinstance(value, int)):
        raise UserError(f"{where} is {value!r}; allowed: an integer")
    if kind in (str, bool) and not isinstance(value, kind):
        raise UserError(f"{where} is {value!r}; allowed: {_type_name(kind)}")
    return value


def check_table(data: dict[str, Any], schema: Schema, where: str = "") -> dict[str, Any]:
    """Check every key of data against schema; unknown keys are errors."""
    out = {}
    for key, value in data.items():
        name = f"{where}.{key}" if where else key
        if key not in schema:
            allowed = ", ".join(sorted(schema)) or "no keys"
            raise UserError(f"unknown key {name!r}; allowed here: {allowed}")
        out[key] = check_value(name, value, schema[key])
    return out


def parse_override(text: str) -> tuple[list[str], Any]:
    """`a.b.c=VALUE` -> (['a', 'b', 'c'], value); VALUE is TOML, a bare word a string."""
    key, sep, raw = text.partition("=")
    if not sep or not key.strip():
        raise UserError(f"--set {text!r}; allowed: KEY=VALUE with a dotted KEY")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return key.strip().split("."), value


def apply_overrides(data: dict[str, Any], overrides: list[str]) -> dict[str, Any]:
    """A copy of data with each `KEY=VALUE` set (tables created on the way)."""
    out = copy.deepcopy(data)
    for text in overrides:
        keys, value = parse_override(text)
        node = out
        for k in keys[:-1]:
            nxt = node.setdefault(k, {})
            if not isinstance(nxt, dict):
                raise UserError(f"--set {text!r}: {k!r} is a value, not a table")
            node = nxt
        node[keys[-1]] = value
    return out
