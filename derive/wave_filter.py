"""A wave filter on the depth feedback of every closed-loop law (on by default), and the
same notch on the water track's measurement before the corrected law's steady current is
taken from it (water_notch_layer).

A vehicle under a wave is carried round the wave's orbit: its depth swings at the wave's
encounter frequency, and a depth loop that feeds this swing back chases a motion it cannot
remove and passes it on to the planes (docs/comparison.md: the REMUS helix in a 0.5 m wave
turns on the command filter). Marine autopilots filter the first-order wave motion out of
the feedback ("wave filtering", e.g. T. I. Fossen, Handbook of Marine Craft Hydrodynamics
and Motion Control, 2011, whose wave filters include the notch used here). On the depth
error e = z - z_d a notch at the encounter frequency w_e,

    e_f / e = (s^2 + 2 zeta_z w_e s + w_e^2) / (s^2 + 2 zeta_p w_e s + w_e^2),

unit gain at s = 0, zeta_z / zeta_p (the notch's depth) at w_e, its width set by zeta_p
(a narrower notch lags less below w_e: the phase it adds at a loop's crossover w_c << w_e
is about 2 (zeta_z - zeta_p) w_c / w_e). Realised as e_f = e + 2 (zeta_z - zeta_p) w_e q2
with q1' = q2, q2' = e - w_e^2 q1 - 2 zeta_p w_e q2 (q2 / e = s / (s^2 + 2 zeta_p w_e s +
w_e^2)), the output reads the states only, so the filter sits in front of any law: the law
is given the depth reference shifted by the correction, z_d - (e_f - e), and computes its
own error e_f from it. The depth only: the vertical orbital motion is there whatever the
wave's direction, and the same notch on the east error slowed the staircases' east steps
and destabilised the MBARI PID's heading loop at its tuned gains (docs/comparison.md,
"The wave filter").

The encounter frequency of the wave of environment.py, phase k (x cos beta + y sin beta)
- w t, seen from the vehicle moving at [x', y'] over ground: w_e = |w - k (x' cos beta +
y' sin beta)|, k = w^2 / g. The filter takes the wave's period and direction as known (a
wave buoy or the vehicle's own estimate of the dominant sea), as the scenario gives them;
it acts only where there is a wave (a nonzero amplitude), so still-water runs, the
tuning's among them, are unchanged. Forward Euler over the control period T; stable for
T w_e < 2 (agdi/scenario.py checks it).
"""

from __future__ import annotations

import sympy as sp

from derive.discrete import LOOP, first_sample, loop_symbols
from derive.environment import ENV, E, wave_frequency
from derive.kinematics import T1
from derive.layers import Layer, column
from derive.outer_loop import REF_O, X_OD
from derive.ports import block
from derive.symbols import PARAM, STATE, u, v, w, z

# The notch's states per axis, q1 and q2 of the module docstring.
WAVE_FILTER_NAMES = ("wf_q1", "wf_q2")
WAVE_FILTER_BLOCK = block("wave_filter", WAVE_FILTER_NAMES, ("m s^2", "m s"))
# The same notch on each axis of the water track's measurement (water_notch_layer): q1 of
# N, E, D, then q2 of N, E, D.
WATER_NOTCH_NAMES = (*(f"wn_q1_{a}" for a in "NED"), *(f"wn_q2_{a}" for a in "NED"))
WATER_NOTCH_BLOCK = block("water_notch", WATER_NOTCH_NAMES, ("m s",) * 3 + ("m",) * 3)


def encounter_frequency() -> sp.Expr:
    """w_e [rad/s] of the scenario's wave seen from the vehicle, moving over ground."""
    omega = wave_frequency()
    k = omega**2 / PARAM["g"]
    ground = T1() * sp.Matrix([u, v, w])
    beta = E["wave_direction"]
    return sp.Abs(omega - k * (ground[0] * sp.cos(beta) + ground[1] * sp.sin(beta)))


def notch_rates(e: sp.Expr, q1: sp.Expr, q2: sp.Expr, omega: sp.Expr, zeta_p: sp.Expr
                ) -> tuple[sp.Expr, sp.Expr]:
    """(q1', q2') of one axis's notch at omega, pole damping zeta_p, driven by e."""
    return q2, e - omega**2 * q1 - 2 * zeta_p * omega * q2


def notch_correction(q2: sp.Expr, omega: sp.Expr, zeta_z: sp.Expr, zeta_p: sp.Expr
                     ) -> sp.Expr:
    """e_f - e of one axis: the notch's output less its input."""
    return 2 * (zeta_z - zeta_p) * omega * q2


def notch_step(e: sp.Expr, q1: sp.Expr, q2: sp.Expr, start: sp.Expr | int = 0
               ) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """One axis of the loop's notch driven by e: (e_f - e, q1 and q2 after one control
    period by forward Euler). Off (loop.wave_filter = 0, or no wave in the water) the
    correction is 0 and the states are held. On, start > 0 first sets the states to the
    notch's steady state for a constant e, q1 = e / w_e^2 and q2 = 0 (a filter started as
    if its input had always been the first one, as scipy's lfilter_zi starts one)."""
    L = loop_symbols()
    on = L["wave_filter"] * sp.Piecewise((1, E["wave_amplitude"] > 0), (0, True))
    omega, zeta_p = encounter_frequency(), L["wave_filter_width"]
    started = start * on  # 0 or 1
    q1 = q1 + started * (sp.Piecewise((e / omega**2, omega > 0), (q1, True)) - q1)
    q2 = (1 - started) * q2
    zeta_z = L["wave_filter_depth"] * zeta_p
    rates = notch_rates(e, q1, q2, omega, zeta_p)
    return (on * notch_correction(q2, omega, zeta_z, zeta_p),
            q1 + L["T_c"] * on * rates[0], q2 + L["T_c"] * on * rates[1])


def wave_filter_layer() -> Layer:
    """The reference a law is given (z_d shifted by the notch's correction, the rest as it
    is) and the notch's states after one control period."""
    q1, q2 = column(*WAVE_FILTER_NAMES)
    correction, q1_next, q2_next = notch_step(z - X_OD[1], q1, q2)
    seen = sp.Matrix(REF_O)
    seen[1] = REF_O[1] - correction
    moved = sp.Matrix([q1_next, q2_next])
    return Layer("wave_filter", {"x": sp.Matrix(STATE), "ref": REF_O,
                                 "q": sp.Matrix([q1, q2]), "env": ENV,
                                 "g": sp.Matrix([PARAM["g"]]), "loop": LOOP},
                 {"ref_seen": seen, "q_next": moved})


def water_notch_layer() -> Layer:
    """The water track's measurement w through the same notch, per NED axis, and the
    notch's states after one control period.

    The corrected law's steady current is the measurement's low-pass c' = L_m (w - c)
    (derive/current_observer.model_water_layer). The low-pass alone lets L_m / w_e of the
    orbital motion through (a seventh at L_m = 0.1 /s under the shipped 8 s wave seen at
    0.69 rad/s), and in the guidance's offsets that part is inverted at once: on the REMUS
    staircase in a 0.35 m wave the estimated vertical current swung by 0.042 m/s peak to
    peak at 10 m, the pitch command by 1.9 deg, and the vehicle's heave was 1.13 times the
    water's (the PID's 1.03). The notch takes the wave's encounter frequency out before
    the low-pass, as the depth feedback's does (same settings); a steady current passes
    at unit gain. The speed through the water keeps the measurement itself.
    The first sample (t < T_c / 2) starts the notch at its steady state for the first
    measurement: the water was moving before t = 0, and started from zero states a current
    already there rang it (on the MBARI staircase in a 0.5 m/s cross current and a 0.1 m
    wave the estimate was 0.157 m/s at 5 s against 0.197 m/s without the notch).
    """
    w = column("w_N", "w_E", "w_D")
    q = column(*WATER_NOTCH_NAMES)
    t = sp.Symbol("t", real=True)
    axes = [notch_step(w[k], q[k], q[3 + k], first_sample(t)) for k in range(3)]
    steady = [w[k] + axes[k][0] for k in range(3)]
    q1_next, q2_next = [a[1] for a in axes], [a[2] for a in axes]
    return Layer("water_notch", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE), "w": w, "q": q,
                                 "env": ENV, "g": sp.Matrix([PARAM["g"]]), "loop": LOOP},
                 {"steady": sp.Matrix(steady), "q_next": sp.Matrix(q1_next + q2_next)})
