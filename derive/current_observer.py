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

from derive.discrete import LOOP, loop_symbols
from derive.environment import ENV, orbital_speed_squared, vehicle_depth, wave_frequency
from derive.kinematics import T1
from derive.layers import Layer, column
from derive.symbols import PARAM, STATE, u, v, w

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
    """A steady water velocity as the plant layer's flow input: the estimated current (the
    observer's model), or the water the corrected law sees (its straight-flight model)."""
    return Layer("observer_flow", {"current": CURRENT}, {"flow": flow_of(CURRENT)})


def model_water_layer() -> Layer:
    """The water the corrected law's model sees, observed or measured (`measured` = 1).

    Observed: the current c of observer_layer, a steady, uniform estimate, is both the
    water at the vehicle (which sets the speed through it, derive/guidance.py and
    derive/attitude.py) and the steady current (the guidance's offsets). Measured: a
    water-track sensor (a DVL's water track) gives the water's velocity w at the vehicle,
    wave orbital motion included; it sets the speed through the water, and the steady
    current follows its low-pass, c' = L_m (w - c) (L_m well below the wave's frequency;
    the running mean until t = 1/L_m with `start`, water_track_rate), in place of the
    observer's. Under waves near the surface the orbital velocity (1.6 m/s
    at the surface in a 2 m, 8 s wave) is as large as the vehicle's speed, and the
    velocity over ground less a steady estimate is then no measure of the flow the fins
    and the hull see; the orbital part is kept out of the offsets, where the inversion
    would chase it: the low-pass takes `steady`, the measurement with the wave's encounter
    frequency notched out (derive/wave_filter.water_notch_layer; the measurement itself
    with the wave filter off or in still water)."""
    estimate, measured = CURRENT, column("w_N", "w_E", "w_D")
    steady = column("ws_N", "ws_E", "ws_D")
    observed_rate = column("co_N", "co_E", "co_D")
    k, L_m, start, sea, prior = sp.symbols("measured L_m start sea prior", real=True)
    t = sp.Symbol("t", real=True)
    rate = water_track_rate(t, L_m, start, sea * sea_prior_time(prior))
    return Layer("model_water", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE),
                                 "estimate": estimate, "measured": measured, "steady": steady,
                                 "observed_rate": observed_rate, "loop": LOOP, "env": ENV,
                                 "g": sp.Matrix([PARAM["g"]]),
                                 "gains": sp.Matrix([k, L_m, start, sea, prior])},
                 {"water": (1 - k) * estimate + k * measured,
                  "current_dot": (1 - k) * observed_rate + k * rate * (steady - estimate)})


def water_track_rate(t: sp.Expr, L_m: sp.Expr, start: sp.Expr, tau: sp.Expr) -> sp.Expr:
    """The rate of the steady current's low-pass c' = rate (w_s - c): L_m, or with `start`
    = 1 max(L_m, 1 / (t + T_c + tau)), the running mean of the measurement until
    t = 1/L_m - T_c - tau, started as if tau seconds of c = 0 had been seen (tau = 0: from
    the first sample; sea_prior_time gives the sea state's).

    The water was moving before t = 0 and the estimate starts at c = 0, so from L_m alone a
    current already there is learnt in 1/L_m (on the REMUS staircase of 1.6 m / 2.5 m steps
    in a 0.2 m/s cross current the estimate was 0.127 m/s at 10 s and 0.173 at 20 s, and
    the first east step settled in 39 s against the PID's 33). Under forward Euler at the
    control period T_c the gain T_c / (t + T_c) = 1 / (n + 1) at the n-th sample makes c the
    mean of the samples so far, the least-squares estimate of a constant, whose gain falls
    until it meets the low-pass's L_m, where the rate is continuous. Its cost: the first
    sample sets c to the first measurement, a wave's orbital velocity at its phase at t = 0
    included, and a wave period's samples are far from independent, so near the surface
    in a wave the estimate starts wrong by up to the orbital speed (tau = 0 on the
    perturbed helix, from the surface in a 1 m wave: c_E 0.78 m/s at 1 s against the true
    0.15, back within 0.05 by 20 s; with sea_prior_time's tau 0.13 m/s; docs/derivation.md
    6.5)."""
    return sp.Max(L_m, start / (t + loop_symbols()["T_c"] + tau))


def sea_prior_time(prior: sp.Expr) -> sp.Expr:
    """tau of water_track_rate for the sea state (`obs_sea` = 1, the default): the
    weight of the prior c = 0 against the measurements, in seconds of them.

    The least-squares estimate of a constant c from y_n = c + v_n with a prior c ~ (0,
    prior^2) and a noise of variance R per independent sample is the mean with the prior
    counted as R / prior^2 samples. The noise here is the wave's orbital velocity at the
    vehicle, a sinusoid of squared amplitude |grad phi_w|^2 (derive/environment.py
    orbital_speed_squared: its mean square R = |v|^2 / 2 per axis), and its samples are
    independent once per half period pi / w, not once per control period: so the prior
    counts as tau = (pi / w) R / prior^2 = pi |v|^2 / (2 w prior^2) seconds of
    measurement. In still water tau = 0 (the running mean from the first sample); at the
    surface of the shipped 1 m, 8 s wave with prior = 0.5 m/s tau = 4.9 s, at 30 m 0.11 s.
    It needs the wave's height at the vehicle as known, as the notch takes its period
    and direction (a buoy's or the vehicle's own estimate of the sea)."""
    return (sp.pi * orbital_speed_squared(vehicle_depth())
            / (2 * wave_frequency() * prior**2))
