"""What every control law's sample shares: the loop settings, the command filter and the
held gimbal command, forward Euler over one control period, and the clip.

Plain layers and layouts; derive/closed_loop.py composes them with the laws
(derive/controller.py, derive/corrected.py, derive/pid.py).
"""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column
from derive.ports import Block, Entry, Layout, block


def _loop(name: str, unit: str, source: str, source_unit: str) -> Entry:
    return Entry(name, unit, source, source_unit)


# Loop settings, one value per run: from the scenario's [loop] table (in its units) or the
# vehicle (its actuator limits); the law by name (its code selects the sample function
# and no layer reads it).
LOOP_LAYOUT = Layout("loop", (Block("loop", (
    _loop("T_c", "s", "loop.control_rate_hz", "Hz"),
    _loop("delta_max", "rad", "vehicle.max_deflection", "rad"),
    _loop("gimbal_rate", "rad/s", "vehicle.deflection_rate_limit", "rad/s"),
    _loop("servo_tau", "s", "loop.servo_time_constant_s", "s"),
    _loop("theta_max", "rad", "loop.theta_max_deg", "deg"),
    _loop("dive_max", "rad", "loop.dive_max_deg", "deg"),
    _loop("psi_max", "rad", "loop.psi_max_deg", "deg"),
    _loop("psi_widen", "rad", "loop.psi_widen_deg", "deg"),
    _loop("psi_widen_rate", "rad/s", "loop.psi_widen_rate_deg_s", "deg/s"),
    _loop("psi_dive", "flag", "loop.psi_dive", "flag"),
    _loop("dtheta_max", "rad", "loop.dtheta_max_deg", "deg"),
    _loop("dpsi_max", "rad", "loop.dpsi_max_deg", "deg"),
    _loop("filter_omega", "rad/s", "loop.filter_omega", "rad/s"),
    _loop("filter_zeta", "1", "loop.filter_zeta", "1"),
    _loop("wave_filter", "flag", "loop.wave_filter", "flag"),
    _loop("wave_filter_width", "1", "loop.wave_filter_width", "1"),
    _loop("wave_filter_depth", "1", "loop.wave_filter_depth", "1"),
    _loop("law", "code", "controller.law", "law"),
)),))
LOOP_NAMES = LOOP_LAYOUT.names
LOOP = column(*LOOP_NAMES)
# The command filter's states: the attitude reference of the inner loop and its rates.
FILTER_BLOCK = block("filter", ("theta_f", "psi_f", "theta_f_dot", "psi_f_dot"),
                     ("rad", "rad", "rad/s", "rad/s"))
FILTER_LAYOUT = Layout("filter", (FILTER_BLOCK,))
FILTER_STATES = FILTER_LAYOUT.names


def loop_symbols() -> dict[str, sp.Symbol]:
    """The loop settings' symbols by name (the entries of LOOP)."""
    return dict(zip(LOOP_NAMES, LOOP, strict=True))


def clip(value: sp.Expr, bound: sp.Expr) -> sp.Expr:
    """value limited to [-bound, bound]."""
    return clip_between(value, -bound, bound)


def clip_between(value: sp.Expr, low: sp.Expr, high: sp.Expr) -> sp.Expr:
    """value limited to [low, high] (low <= high)."""
    return sp.Min(sp.Max(value, low), high)


def between(value: sp.Expr, low: sp.Expr, high: sp.Expr) -> sp.Expr:
    """low <= value <= high, as one comparison about the middle of the range (the code
    generator translates single comparisons); |value| <= high when low = -high."""
    return sp.Abs(value - (high + low) / 2) <= (high - low) / 2


def first_sample(t: sp.Expr) -> sp.Expr:
    """1 at the controller's first sample (t < T_c / 2), else 0: where a filter or model
    starts its states from the first measurement instead of from zero."""
    return sp.Piecewise((1, t < loop_symbols()["T_c"] / 2), (0, True))


def dive_limit() -> sp.Expr:
    """The steepest pitch down the corrected guidance asks for: min(theta_max, dive_max)
    (dive_max: agdi/trim.py)."""
    L = loop_symbols()
    return sp.Min(L["theta_max"], L["dive_max"])


def filter_parts(flt: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """[theta_f, psi_f] and their rates from the command filter's states, by name."""
    F = dict(zip(FILTER_STATES, flt, strict=True))
    return (sp.Matrix([F["theta_f"], F["psi_f"]]),
            sp.Matrix([F["theta_f_dot"], F["psi_f_dot"]]))


def euler_layer(name: str, states: tuple[str, ...]) -> Layer:
    """Forward Euler over one control period: s + T_c s' (the rates of the sample)."""
    s, s_dot = column(*states), column(*states, prefix="d_")
    return Layer(name, {"s": s, "s_dot": s_dot, "loop": LOOP},
                 {"s_next": s + loop_symbols()["T_c"] * s_dot})


def hold_layer() -> Layer:
    """The command filter over one control period, and the held gimbal command.

    The filter moves with its acceleration held over the period,
    x_f + T x_f' + T^2/2 x_f'': the reference the inner loop sees then has, between
    samples, exactly the derivatives it was given at the sample. The gimbal command is
    saturated at +-delta_max.
    """
    flt, accel = column(*FILTER_STATES), column("a_theta", "a_psi")
    u_i = column("u_theta", "u_psi")
    L = loop_symbols()
    T = L["T_c"]
    angles, rates = filter_parts(flt)
    F = dict(zip(FILTER_STATES, [*(angles + T * rates + T**2 / 2 * accel), *(rates + T * accel)],
                 strict=True))
    return Layer(
        "hold", {"filter": flt, "accel": accel, "u_i": u_i, "loop": LOOP},
        {"filter_next": sp.Matrix([F[n] for n in FILTER_STATES]),
         "delta_cmd": u_i.applyfunc(lambda c: clip(c, L["delta_max"]))},
    )
