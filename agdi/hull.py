"""Hydrodynamic coefficients of an axisymmetric AUV hull from its geometry.

Semi-empirical estimates after T. Prestero, "Verification of a six-degree of
freedom simulation model for the REMUS AUV", MIT/WHOI 2001, chapter 3: strip
theory for added mass and cross-flow drag, a frontal-area axial drag and a
Hoerner-style body lift. The hull profile is M. Myring's (1976) nose/midbody/
tail body of revolution; the axial added mass uses Lamb's exact coefficients
for the prolate spheroid of the same length and diameter (H. Lamb,
"Hydrodynamics", 6th ed., art. 373).

Conventions (Fossen/Prestero): body x forward, z down, origin at the station
``origin_s`` measured from the nose tip, so a station ``s`` sits at body
``x = origin_s - s``. Forces are ``X = X_uu*u*|u|`` etc.; added-mass
coefficients are the negative acceleration derivatives (``Z_wdot < 0``).
A force ``F_z`` applied at body station ``x`` gives pitch moment
``M = -x*F_z`` and a force ``F_y`` gives yaw moment ``N = x*F_y``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

# A fixed fine grid keeps every estimate deterministic; it is fine because the
# nose radius has an infinite slope at the tip, which slows trapezoid convergence.
_N_STATIONS = 4001


def _require(ok: bool, field: str, value: object, allowed: str) -> None:
    if not ok:
        raise ValueError(f"{field} is {value!r}; allowed: {allowed}")


def _require_positive(obj: object, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        _require(value > 0, name, value, "> 0")


class Hull(Protocol):
    """Any body of revolution: overall length, max diameter and r(s)."""

    @property
    def length(self) -> float: ...

    @property
    def diameter(self) -> float: ...

    def radius(self, s: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class MyringHull:
    """Myring (1976) hull: elliptic-power nose, cylinder, cubic tail.

    ``s`` is the distance from the nose tip; the midbody length is
    ``b = length - nose_length - tail_length``.
    """

    length: float
    diameter: float
    nose_length: float
    tail_length: float
    nose_exponent: float = 2.0
    tail_half_angle_deg: float = 20.0

    def __post_init__(self) -> None:
        _require_positive(self, "length", "diameter", "nose_length", "tail_length",
                          "nose_exponent")
        midbody = self.length - self.nose_length - self.tail_length
        _require(midbody >= 0, "nose_length + tail_length",
                 self.nose_length + self.tail_length,
                 f"<= length ({self.length}) so the midbody is >= 0")
        _require(0 <= self.tail_half_angle_deg < 90, "tail_half_angle_deg",
                 self.tail_half_angle_deg, "in [0, 90)")

    def radius(self, s: np.ndarray) -> np.ndarray:
        """Myring radius at stations ``s`` (0 outside [0, length])."""
        s = np.asarray(s, dtype=float)
        d, a, c = self.diameter, self.nose_length, self.tail_length
        l_f = self.length - c
        tan_t = math.tan(math.radians(self.tail_half_angle_deg))
        # Clip the base so stations outside the nose never hit a negative power.
        nose_base = np.clip(1.0 - ((s - a) / a) ** 2, 0.0, 1.0)
        nose = 0.5 * d * nose_base ** (1.0 / self.nose_exponent)
        t = s - l_f
        tail = (0.5 * d - (1.5 * d / c**2 - tan_t / c) * t**2
                + (d / c**3 - tan_t / c**2) * t**3)
        r = np.where(s < a, nose, np.where(s <= l_f, 0.5 * d, tail))
        r = np.where((s < 0) | (s > self.length), 0.0, r)
        return np.clip(r, 0.0, None)


@dataclass(frozen=True)
class SpheroidHull:
    """Prolate spheroid r = b*sqrt(1 - ((s - a)/a)^2), a = L/2, b = d/2."""

    length: float
    diameter: float

    def __post_init__(self) -> None:
        _require_positive(self, "length", "diameter")

    def radius(self, s: np.ndarray) -> np.ndarray:
        """Spheroid radius at stations ``s`` (0 outside [0, length])."""
        a = 0.5 * self.length
        base = np.clip(1.0 - ((np.asarray(s, dtype=float) - a) / a) ** 2, 0.0, None)
        return 0.5 * self.diameter * np.sqrt(base)


@dataclass(frozen=True)
class RingWing:
    """Annular (ring) wing; lift slope is based on the projected area d*c."""

    chord: float
    diameter: float
    lift_slope_per_rad: float
    s_center: float

    def __post_init__(self) -> None:
        _require_positive(self, "chord", "diameter")

    @property
    def area(self) -> float:
        """Projected area diameter*chord [m^2]."""
        return self.diameter * self.chord


def _stations(hull: Hull) -> tuple[np.ndarray, np.ndarray]:
    s = np.linspace(0.0, hull.length, _N_STATIONS)
    return s, hull.radius(s)


def hull_volume(hull: Hull) -> float:
    """Displaced volume int pi R^2 ds [m^3] (trapezoid on the fixed grid)."""
    s, r = _stations(hull)
    return float(np.trapezoid(np.pi * r**2, s))


def buoyancy_centre(hull: Hull) -> float:
    """Volume centroid, as distance from the nose tip [m]."""
    s, r = _stations(hull)
    area = np.pi * r**2
    return float(np.trapezoid(s * area, s) / np.trapezoid(area, s))


def ring_wing_station(wing: RingWing, origin_s: float) -> float:
    """Body x of the wing's centre of pressure for a frame at ``origin_s``."""
    return origin_s - wing.s_center


def lamb_coefficients(length: float, diameter: float) -> tuple[float, float, float]:
    """Lamb's added-mass coefficients (k1, k2, k_rot) of a prolate spheroid.

    With a = L/2 > b = d/2 and V = 4/3 pi a b^2 the exact added masses are
    axial k1*rho*V, lateral k2*rho*V and rotational k_rot*rho*V*(a^2+b^2)/5
    (Lamb, "Hydrodynamics", art. 373).
    """
    _require(diameter > 0, "diameter", diameter, "> 0")
    _require(length > diameter, "length", length, f"> diameter ({diameter}), prolate")
    e = math.sqrt(1.0 - (diameter / length) ** 2)
    log_term = math.log((1.0 + e) / (1.0 - e))
    alpha0 = 2.0 * (1.0 - e**2) / e**3 * (0.5 * log_term - e)
    beta0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * log_term
    k1 = alpha0 / (2.0 - alpha0)
    k2 = beta0 / (2.0 - beta0)
    diff = beta0 - alpha0
    k_rot = e**4 * diff / ((2.0 - e**2) * (2.0 * e**2 - (2.0 - e**2) * diff))
    return k1, k2, k_rot


def estimate_coefficients(
    hull: Hull,
    *,
    rho: float,
    axial_drag_coefficient: float,
    crossflow_drag_coefficient: float,
    body_lift_coefficient: float,
    body_lift_centre_fraction: float,
    origin_s: float | None = None,
) -> dict[str, float]:
    """Bare-hull coefficients by Prestero (2001) chapter 3, SI units.

    Added mass: Prestero's slender-body strip theory with section added mass
    m_a = rho*pi*R^2, so Z_wdot = -int m_a dx, M_wdot = Z_qdot = int x m_a dx,
    N_vdot = Y_rdot = -int x m_a dx, M_qdot = N_rdot = -int x^2 m_a dx.
    X_udot = -k1*rho*V_e uses Lamb's k1 for the equivalent spheroid
    (V_e = 4/3 pi (L/2)(d/2)^2) instead of Prestero's ellipsoid fit; K_pdot is
    zero for a body of revolution.

    Drag: X_uu = -1/2 rho c_d A_f (Prestero 3.3). Cross-flow drag (3.4) integrates
    a cylinder's c_dc over the local velocity w - x q (v + x r), split into
    w|w| and q|q| terms. Prestero prints x^3 in M_qq/N_rr; x^2|x| is used here
    so that both the nose and tail halves damp rotation.

    Body lift (3.5, after Hoerner): Z = Z_uwl*u*w with
    Z_uwl = Y_uvl = -1/2 rho d^2 c_yd acting at x_cp, the body x of the station
    body_lift_centre_fraction*L. Since M = -x*F_z, M_uwl = -x_cp*Z_uwl and
    N_uvl = x_cp*Y_uvl = -M_uwl. (Prestero prints M_uwl = -1/2 rho d^2 c_yd x_cp,
    the opposite sign for this x_cp.)
    """
    _require(rho > 0, "rho", rho, "> 0")
    length, d = hull.length, hull.diameter
    s, r = _stations(hull)
    s_cb = buoyancy_centre(hull)
    if origin_s is None:
        origin_s = s_cb
    x = origin_s - s

    # int f dx over the hull is a length integral, so it equals int f ds.
    def integral(f: np.ndarray) -> float:
        return float(np.trapezoid(f, s))

    m_a = rho * np.pi * r**2
    k1, _, _ = lamb_coefficients(length, d)
    spheroid_volume = 4.0 / 3.0 * math.pi * (0.5 * length) * (0.5 * d) ** 2
    lateral = -integral(m_a)
    coupling = integral(x * m_a)
    rotational = -integral(x**2 * m_a)
    half_cdc = 0.5 * rho * crossflow_drag_coefficient
    m_ww = half_cdc * integral(2.0 * r * x)
    y_rr = -half_cdc * integral(2.0 * r * x * np.abs(x))
    m_qq = -half_cdc * integral(2.0 * r * x**2 * np.abs(x))
    cross_ww = -half_cdc * integral(2.0 * r)
    z_uwl = -0.5 * rho * d**2 * body_lift_coefficient
    x_cp = origin_s - body_lift_centre_fraction * length
    m_uwl = -x_cp * z_uwl

    return {
        "X_udot": -k1 * rho * spheroid_volume, "K_pdot": 0.0,
        "Y_vdot": lateral, "Z_wdot": lateral,
        "M_wdot": coupling, "Z_qdot": coupling,
        "N_vdot": -coupling, "Y_rdot": -coupling,
        "M_qdot": rotational, "N_rdot": rotational,
        "X_uu": -0.5 * rho * axial_drag_coefficient * math.pi * d**2 / 4.0,
        "Y_vv": cross_ww, "Z_ww": cross_ww,
        "M_ww": m_ww, "N_vv": -m_ww,
        "Y_rr": y_rr, "Z_qq": -y_rr,
        "M_qq": m_qq, "N_rr": m_qq,
        "Z_uwl": z_uwl, "Y_uvl": z_uwl,
        "M_uwl": m_uwl, "N_uvl": -m_uwl,
        "volume": hull_volume(hull), "x_cb": origin_s - s_cb, "origin_s": origin_s,
    }
