"""Packing user values into the kernels' vectors by the contract's layouts.

Each entry of a layout names its source (a dotted scenario key such as
"loop.theta_max_deg", or "vehicle.max_deflection") and the source's unit; the value is
converted to the entry's SI unit here, in one place. Nothing is packed by position.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from derive.ports import Layout

# (source unit, SI unit) -> conversion; equal units need none.
CONVERSIONS: dict[tuple[str, str], Callable[[float], float]] = {
    ("deg", "rad"): math.radians,
    ("deg/s", "rad/s"): math.radians,
    ("Hz", "s"): lambda f: 1.0 / f,   # a rate to its period
}


def convert(value: float, source_unit: str, unit: str) -> float:
    """value in source_unit, in unit."""
    if source_unit == unit:
        return float(value)
    try:
        return CONVERSIONS[(source_unit, unit)](float(value))
    except KeyError:
        raise ValueError(f"no conversion from {source_unit!r} to {unit!r}") from None


def pack(layout: Layout, sources: Mapping[str, Any], laws: tuple[str, ...] = ()) -> np.ndarray:
    """The vector of a layout whose entries all have sources, from values by source key.

    A source of unit "law" is a law name, packed as its code (its index in `laws`).
    """
    out = np.empty(len(layout))
    for i, entry in enumerate(layout.entries):
        if not entry.source:
            raise ValueError(f"{layout.name}.{entry.name} has no source to pack from")
        value = sources[entry.source]
        if entry.source_unit == "law":
            out[i] = laws.index(value)
        else:
            out[i] = convert(value, entry.source_unit, entry.unit)
    return out


def by_name(layout: Layout, values: Mapping[str, float], default: float = 0.0) -> np.ndarray:
    """The vector of a layout from values by entry name; entries not given take `default`."""
    unknown = sorted(set(values) - set(layout.names))
    if unknown:
        raise KeyError(f"{layout.name} has no entries {unknown}")
    return np.array([values.get(n, default) for n in layout.names], dtype=float)
