"""An observer of the horizontal current, derived beside the corrected controller.

The vehicle measures its velocity over ground nu = [u, v, w] (a DVL in bottom lock, the
plant's state) but not the water's. The model says how that velocity changes in a current
v_c: nu' = a(x, delta, v_c) (the u, v, w rows of the plant, derive/eom.py, with the
hydrodynamics on the velocity through the water). The observer runs that model with its
estimate c = [c_N, c_E, c_D] (a uniform current) and corrects both from the mismatch
of the measured velocity, a Luenberger observer with the current as an unknown constant:

    nu_hat' = a(x, delta, c) + L_v (nu - nu_hat)
    c'      = on L_c T_1 (nu - nu_hat)

The model is evaluated at the measured state, not at nu_hat, so nu_hat' has no stiff
feedback through the drag; the error eps = nu - nu_hat then obeys
eps' = -L_v eps + J (v_c - c) with J = da/dv_c, which damps the drag on the velocity
through the water (positive), and c' = L_c T_1 eps closes a loop that is stable for any
L_v, L_c > 0 (a second-order system with positive coefficients). What the observer cannot
tell apart (a thrust error from a current along the heading, a vertical current from a
buoyancy error) it reports as current: it is an estimate of the disturbance that the model
explains as moving water. Forward Euler at the control rate is stable for T L_v < 2.
"""

from __future__ import annotations

import sympy as sp

from derive.kinematics import T1
from derive.layers import Layer, column
from derive.symbols import STATE, u, v, w

NU_HAT = column("nu_hat_u", "nu_hat_v", "nu_hat_w")
CURRENT = column("c_N", "c_E", "c_D")
GAINS = column("L_v", "L_c", "on")


def observer_layer() -> Layer:
    """nu_hat' and c' from the measured state and the model's acceleration a(x, delta, c)."""
    L_v, L_c, on = GAINS
    accel = column("a_u", "a_v", "a_w")
    mismatch = sp.Matrix([u, v, w]) - NU_HAT
    ned = T1() * mismatch
    return Layer(
        "current_observer",
        {"x": sp.Matrix(STATE), "nu_hat": NU_HAT, "a": accel, "gains": GAINS},
        {"nu_hat_dot": accel + L_v * mismatch,
         "current_dot": on * L_c * ned},
    )


def flow_of(current: sp.Matrix) -> sp.Matrix:
    """The plant's flow input (NED velocity, acceleration) of a steady horizontal current."""
    return sp.Matrix([current[0], current[1], current[2], 0, 0, 0])


def flow_layer() -> Layer:
    """The estimated current as the plant layer's flow input."""
    return Layer("observer_flow", {"current": CURRENT}, {"flow": flow_of(CURRENT)})
