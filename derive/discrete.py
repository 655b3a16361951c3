"""What every control law's sample shares: the names of the closed-loop state's plant part
and gimbal command, the loop settings, and forward Euler over one control period."""

from __future__ import annotations

import sympy as sp

from derive.layers import Layer, column
from derive.symbols import STATE

# The loop settings; `law` (the integer code of the law) selects the sample function and
# is read by no layer, the others are LAYER_LOOP_NAMES, in the column LOOP.
LOOP_NAMES = ("T_c", "delta_max", "gimbal_rate", "servo_tau", "theta_max", "psi_max",
              "dtheta_max", "dpsi_max", "filter_omega", "filter_zeta", "law")
LAYER_LOOP_NAMES = tuple(n for n in LOOP_NAMES if n != "law")
LOOP = column(*LAYER_LOOP_NAMES)
X_NAMES = tuple(str(s) for s in STATE)
DELTA_NAMES = ("delta_theta", "delta_psi")
DELTA_CMD_NAMES = ("delta_theta_cmd", "delta_psi_cmd")
FILTER_STATES = ("theta_f", "psi_f", "theta_f_dot", "psi_f_dot")
# Diagnostics every law writes: the attitude increments and the attitude command.
COMMAND_DIAGNOSTICS = ("dtheta_d", "dpsi_d", "theta_cmd", "psi_cmd")


def loop_symbols() -> dict[str, sp.Symbol]:
    """The loop settings' symbols by name (the entries of LOOP)."""
    return dict(zip(LAYER_LOOP_NAMES, LOOP, strict=True))


def clip(value: sp.Expr, bound: sp.Expr) -> sp.Expr:
    """value limited to [-bound, bound]."""
    return sp.Min(sp.Max(value, -bound), bound)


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
    rates = flt[2:4, 0] + T * accel
    angles = flt[0:2, 0] + T * flt[2:4, 0] + T**2 / 2 * accel
    return Layer(
        "hold", {"filter": flt, "accel": accel, "u_i": u_i, "loop": LOOP},
        {"filter_next": sp.Matrix.vstack(angles, rates),
         "delta_cmd": u_i.applyfunc(lambda c: clip(c, L["delta_max"]))},
    )
