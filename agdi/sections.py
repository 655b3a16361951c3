"""Midbody sections: the MBARI vehicle is variable-length (modular midbody sections).

Inserting sections of given length and mass at the centre of the cylindrical midbody
lengthens the hull (its coefficients are then re-estimated from the new geometry by
agdi/hull.py), moves everything aft of the insertion aft, and changes mass, inertia, CG
and net buoyancy consistently:
- the base vehicle's mass is split at the insertion point in proportion to its displaced
  volume (uniform density: the only distribution Table I allows to assume); the two parts
  keep their own inertias and move apart by the inserted length (parallel-axis theorem);
- each section is a uniform solid cylinder of the hull radius on the axis;
- each section adds its own buoyancy minus its weight to the net buoyancy.
For a uniform-density vehicle this is exact (tests/test_sections.py checks it against the
inertia of the longer uniform hull).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

import numpy as np

from agdi import hull
from agdi.errors import UserError

_N = 20001  # stations for the volume split: fine, deterministic


@dataclass(frozen=True)
class Section:
    """A midbody section: its length [m] and mass [kg]."""

    length: float
    mass: float


def _split(body: hull.MyringHull, s_cut: float) -> tuple[float, float, float, float]:
    """Volume and centroid (station from the nose) of the hull before and after s_cut."""
    s = np.linspace(0.0, body.length, _N)
    area = np.pi * body.radius(s) ** 2
    parts = []
    for keep in (s <= s_cut, s >= s_cut):
        ss, aa = s[keep], area[keep]
        volume = float(np.trapezoid(aa, ss))
        parts += [volume, float(np.trapezoid(aa * ss, ss)) / volume]
    return parts[0], parts[1], parts[2], parts[3]


def insertion_station(body: hull.MyringHull) -> float:
    """Where sections go: the centre of the cylindrical midbody [m from the nose]."""
    return body.nose_length + (body.length - body.nose_length - body.tail_length) / 2


def insert_sections(data: dict[str, Any], sections: list[Section]) -> dict[str, Any]:
    """The checked vehicle table with `sections` inserted at the midbody centre."""
    if not sections:
        return data
    for i, sec in enumerate(sections):
        if sec.length <= 0 or sec.mass < 0:
            raise UserError(f"midbody_sections[{i}] has length {sec.length!r}, mass "
                            f"{sec.mass!r}; allowed: length > 0 [m], mass >= 0 [kg]")
    out = copy.deepcopy(data)
    t1, mp, env = out["table1"], out["mass_properties"], out["environment"]
    base = hull.MyringHull(length=t1["length"], diameter=t1["diameter"], **out["hull"])
    radius = t1["diameter"] / 2
    s_cut = insertion_station(base)
    v_fore, s_fore, v_aft, s_aft = _split(base, s_cut)
    m0 = t1["mass"]
    m_fore = m0 * v_fore / (v_fore + v_aft)
    m_aft = m0 - m_fore
    s_g0 = hull.buoyancy_centre(base) - mp["x_g"]  # x = origin_s - s
    # The volume split puts the base's CG at its CB; both parts carry the base's CG offset,
    # so that before the insertion they sum to the base's CG.
    offset = s_g0 - hull.buoyancy_centre(base)
    s_fore, s_aft = s_fore + offset, s_aft + offset
    inserted = sum(sec.length for sec in sections)
    # (mass, station) of every part after the insertion
    parts = [(m_fore, s_fore), (m_aft, s_aft + inserted)]
    start = s_cut
    for sec in sections:
        parts.append((sec.mass, start + sec.length / 2))
        start += sec.length
    mass = sum(m for m, _ in parts)
    s_g = sum(m * s for m, s in parts) / mass
    own = {}
    for key in ("J_y", "J_z"):
        own[key] = t1[key] - m_fore * (s_fore - s_g0) ** 2 - m_aft * (s_aft - s_g0) ** 2
        if own[key] < 0:
            raise UserError(f"table1.{key} is {t1[key]!r}: less than the uniform-density "
                            "split of the base vehicle needs; a midbody section cannot be "
                            "inserted consistently")
        t1[key] = (own[key] + sum(m * (s - s_g) ** 2 for m, s in parts)
                   + sum(sec.mass * (radius**2 / 4 + sec.length**2 / 12) for sec in sections))
    t1["J_x"] += sum(sec.mass * radius**2 / 2 for sec in sections)
    t1["length"] += inserted
    t1["mass"] = mass
    longer = hull.MyringHull(length=t1["length"], diameter=t1["diameter"], **out["hull"])
    mp["x_g"] = hull.buoyancy_centre(longer) - s_g
    mp["y_g"] *= m0 / mass  # the sections' CGs are on the axis
    mp["z_g"] *= m0 / mass
    mp["net_buoyancy"] += sum((env["rho"] * np.pi * radius**2 * sec.length - sec.mass)
                              * env["g"] for sec in sections)
    out["ring_wing"]["s_center"] += inserted  # aft of the insertion
    out["propulsion"]["gimbal_s"] += inserted
    return out
