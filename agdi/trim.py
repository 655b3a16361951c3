"""Steady straight flight in the vertical plane, and the steepest dive a vehicle holds.

In steady flight at pitch theta (no roll, no turn, still water) the surge, heave and
pitch rates of the generated plant vanish: u' = w' = q' = 0, solved here for the speed u,
the heave w and the stern-plane (or gimbal) angle delta_theta, at fixed thrust. The
vehicle then descends at z' = -u sin(theta) + w cos(theta).

A positively buoyant vehicle slows as it dives (REMUS 100: B - W = 7 N against 3.86 N of
thrust): at 20 deg of pitch it flies at 0.95 m/s, at 25 deg at 0.75 m/s with 20 deg of
stern plane, beyond its 13.6 deg. Past some pitch, diving steeper descends slower and
needs more plane than it has. The steepest useful dive is the pitch of the fastest
steady descent whose plane angle is within the limit; the corrected guidance asks for
no steeper descent than that (derive/guidance.py). A neutrally buoyant vehicle (MBARI)
descends faster the steeper it dives: its steepest dive is the command limit itself.
"""

from __future__ import annotations

import math

import numpy as np

from agdi import packing
from agdi.kernels import Kernels
from agdi.linearise import cruise_speed
from agdi.vehicle import Vehicle

STEP_DEG = 0.1  # the pitch grid of the search
TOLERANCE = 1e-10  # on the residual [m/s^2, rad/s^2]


def _residual(kernels: Kernels, p: np.ndarray, theta: float, z: np.ndarray) -> np.ndarray:
    """[u', w', q'] of the plant at pitch theta, (u, w, delta_theta) = z, still water."""
    con = kernels.contract
    layout = con.layout("x")
    x = packing.by_name(layout, {"u": z[0], "w": z[1], "theta": theta})
    delta = packing.by_name(con.port_layout("plant", "delta"), {"delta_theta": z[2]})
    flow = np.zeros(con.kernels["plant"].input("flow").shape[0])
    x_dot = np.asarray(kernels.functions["plant"](x, delta, p, flow), dtype=float).ravel()
    return x_dot[list(layout.indices("u", "w", "q"))]


def steady_flight(kernels: Kernels, p: np.ndarray, theta: float, guess: np.ndarray
                  ) -> np.ndarray | None:
    """(u, w, delta_theta) of steady straight flight at pitch theta [rad], by Newton's
    method with a forward-difference Jacobian from `guess`; None when it does not converge."""
    z = np.array(guess, dtype=float)
    for _ in range(30):
        r = _residual(kernels, p, theta, z)
        if np.max(np.abs(r)) < TOLERANCE:
            return z
        jac = np.empty((3, 3))
        for k in range(3):
            h = 1e-7 * max(1.0, abs(z[k]))
            dz = z.copy()
            dz[k] += h
            jac[:, k] = (_residual(kernels, p, theta, dz) - r) / h
        try:
            z = z - np.linalg.solve(jac, r)
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(z)) or z[0] <= 0:
            return None
    return None


def descent_rate(theta: float, flight: np.ndarray) -> float:
    """z' [m/s, positive down] of steady flight (u, w, .) at pitch theta, no roll."""
    return -flight[0] * math.sin(theta) + flight[1] * math.cos(theta)


def vehicle_dive(kernels: Kernels, p: np.ndarray, veh: Vehicle, theta_max: float
                 ) -> float | None:
    """steepest_dive of a vehicle from its cruise speed, within its plane limit; p: the
    kernels' parameter vector of `veh`."""
    return steepest_dive(kernels, p, cruise_speed(veh.params), veh.max_deflection_rad,
                         theta_max)


def steepest_dive(kernels: Kernels, p: np.ndarray, speed: float, delta_max: float,
                  theta_max: float) -> float | None:
    """The pitch magnitude [rad] of the fastest steady descent in (0, theta_max] whose
    plane angle is within +-delta_max (module docstring); None when the descent is still
    speeding up at theta_max (no dive limit short of the command's).

    p: the kernels' parameter vector of the nominal vehicle; speed: the cruise speed, where
    the search starts (level flight). None too when the dive's first step already needs
    more plane than the limit (no steady dive to measure). Searched once per process for
    each vehicle and limits (a campaign builds many runs of one vehicle).
    """
    key = (kernels.structure, p.tobytes(), speed, delta_max, theta_max)
    if key not in _SEARCHED:
        _SEARCHED[key] = _search(kernels, p, speed, delta_max, theta_max)
    return _SEARCHED[key]


_SEARCHED: dict[tuple[str, bytes, float, float, float], float | None] = {}


def _search(kernels: Kernels, p: np.ndarray, speed: float, delta_max: float,
            theta_max: float) -> float | None:
    """A scan in steps of 1 deg, then one of STEP_DEG from the coarse scan's last point
    before its best (the steady descent rate has one peak in pitch)."""
    level = steady_flight(kernels, p, 0.0, np.array([speed, 0.0, 0.0]))
    if level is None:
        return None
    coarse = _scan(kernels, p, [(0.0, level)], math.radians(1.0), delta_max, theta_max)
    stop = min(theta_max, coarse[-1][0] + math.radians(1.0))
    fine = _scan(kernels, p, coarse[-2:-1] or coarse, math.radians(STEP_DEG), delta_max, stop)
    best = fine[-1][0]
    return None if best <= 0 or best >= theta_max else best


def _scan(kernels: Kernels, p: np.ndarray, path: list[tuple[float, np.ndarray]], step: float,
          delta_max: float, stop: float) -> list[tuple[float, np.ndarray]]:
    """From the last (pitch magnitude [rad], flight) of `path`, step deeper while the
    descent speeds up, the plane angle stays within delta_max and the pitch within `stop`;
    the path with every point taken (its last the best)."""
    path = list(path)
    first, flight = path[-1]
    for i in range(1, math.ceil((stop - first) / step - 1e-9) + 1):
        theta = min(first + i * step, stop)
        nxt = steady_flight(kernels, p, -theta, flight)
        if (nxt is None or abs(nxt[2]) > delta_max
                or descent_rate(-theta, nxt) <= descent_rate(-path[-1][0], path[-1][1])):
            break
        path.append((theta, nxt))
        flight = nxt
    return path
