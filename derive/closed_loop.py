"""The closed loop of Fig. 1: outer AGDI -> command filter -> inner AGDI -> gimbal -> plant.

The controller is digital: at each sample (every control period T_c) it reads the state,
computes the outer and inner laws, holds the saturated gimbal command until the next
sample, and advances its own states (command filter, x_rd, nu, C_hat, the integrals of xi)
over T_c. Between samples the plant and the gimbal servo are integrated by fixed-step RK4
with the command held, in the water given by derive/environment.py.

The closed-loop state z (Z_NAMES) holds the plant, the gimbal angles and command, the
controller states and the last sample's diagnostics.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import sympy as sp

from derive import controller, environment
from derive.layers import Backend, Layer, column
from derive.symbols import STATE, parameter_names, psi, theta

LOOP_NAMES = ("T_c", "delta_max", "gimbal_rate", "servo_tau", "theta_max", "psi_max",
              "dtheta_max", "dpsi_max", "filter_omega", "filter_zeta")
LOOP = column(*LOOP_NAMES)
FILTER_STATES = ("theta_f", "psi_f", "theta_f_dot", "psi_f_dot")
DIAGNOSTICS = ("dtheta_d", "dpsi_d", "theta_cmd", "psi_cmd", "s_i", "s_o", "xi_i", "xi_o",
               "dsgi_i", "dsgi_o")
Z_NAMES: tuple[str, ...] = (
    *(str(s) for s in STATE), "delta_theta", "delta_psi", "delta_theta_cmd", "delta_psi_cmd",
    *FILTER_STATES, *controller.INNER_STATES, *controller.OUTER_STATES, *DIAGNOSTICS,
)
SLICES = {
    "x": range(0, 12), "delta": range(12, 14), "delta_cmd": range(14, 16),
    "filter": range(16, 20), "cs_i": range(20, 25), "cs_o": range(25, 28),
    "diag": range(28, 38),
}


def _clip(value: sp.Expr, bound: sp.Expr) -> sp.Expr:
    return sp.Min(sp.Max(value, -bound), bound)


def command_layer() -> Layer:
    """Outer-loop increments to the inner loop's reference (Section III-C).

    theta_d = theta + dtheta_d, psi_d = psi + dpsi_d, the increments limited to the range
    where the linearisation (36) holds, the pitch command to +-theta_max and the heading
    command to +-psi_max about north, the along-track direction (M of (36) is singular at
    psi = +-90 deg: det M is proportional to cos psi); then a
    second-order command filter gives theta_d, psi_d and their first and second
    derivatives, which (11)-(17) need: x_f'' = w^2 (cmd - x_f) - 2 zeta w x_f'.
    """
    u_o = column("u_dtheta", "u_dpsi")
    flt = column(*FILTER_STATES)
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    d_theta = _clip(u_o[0], L["dtheta_max"])
    d_psi = _clip(u_o[1], L["dpsi_max"])
    cmd = sp.Matrix([_clip(theta + d_theta, L["theta_max"]), _clip(psi + d_psi, L["psi_max"])])
    w_f, zeta = L["filter_omega"], L["filter_zeta"]
    accel = w_f**2 * (cmd - flt[0:2, 0]) - 2 * zeta * w_f * flt[2:4, 0]
    return Layer(
        "command", {"x": sp.Matrix(STATE), "u_o": u_o, "filter": flt, "loop": LOOP},
        {"ref_i": sp.Matrix.vstack(flt, accel), "cmd": cmd,
         "u_o_limited": sp.Matrix([d_theta, d_psi])},
    )


def update_layer() -> Layer:
    """The controller's states over one control period, and the held gimbal command.

    Forward Euler for x_rd, nu, C_hat and the integrals (their rates are those of the
    sample). The command filter moves with its acceleration held over the period,
    x_f + T x_f' + T^2/2 x_f'': the reference the inner loop sees then has, between
    samples, exactly the derivatives it was given at the sample. The gimbal command is
    saturated at +-delta_max.
    """
    n_i, n_o = len(controller.INNER_STATES), len(controller.OUTER_STATES)
    flt, accel = column(*FILTER_STATES), column("a_theta", "a_psi")
    cs_i, cs_i_dot = column(*controller.INNER_STATES), column(*controller.INNER_STATES,
                                                               prefix="d_")
    cs_o, cs_o_dot = column(*controller.OUTER_STATES), column(*controller.OUTER_STATES,
                                                               prefix="d_")
    u_i = column("u_theta", "u_psi")
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    T = L["T_c"]
    rates = flt[2:4, 0] + T * accel
    angles = flt[0:2, 0] + T * flt[2:4, 0] + T**2 / 2 * accel
    assert len(cs_i) == n_i and len(cs_o) == n_o
    return Layer(
        "update",
        {"filter": flt, "accel": accel, "cs_i": cs_i, "cs_i_dot": cs_i_dot, "cs_o": cs_o,
         "cs_o_dot": cs_o_dot, "u_i": u_i, "loop": LOOP},
        {"filter_next": sp.Matrix.vstack(angles, rates),
         "cs_i_next": cs_i + T * cs_i_dot, "cs_o_next": cs_o + T * cs_o_dot,
         "delta_cmd": u_i.applyfunc(lambda c: _clip(c, L["delta_max"]))},
    )


def actuator_layer() -> Layer:
    """The double gimbal: a first-order servo towards the command, rate-limited."""
    delta, cmd = column("delta_theta", "delta_psi"), column("cmd_theta", "cmd_psi")
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    rate = ((cmd - delta) / L["servo_tau"]).applyfunc(lambda c: _clip(c, L["gimbal_rate"]))
    return Layer("actuator", {"delta": delta, "cmd": cmd, "loop": LOOP}, {"delta_dot": rate})


@cache
def layers() -> dict[str, Layer]:
    """The layers of the loop around the two controllers (derived once per process)."""
    built = [command_layer(), update_layer(), actuator_layer(), environment.flow_layer()]
    return {layer.name: layer for layer in built}


def _part(bk: Backend, z: Any, name: str) -> Any:
    return bk.take(z, list(SLICES[name]))


def sample(bk: Backend, structure: str, z: Any, ref_o: Any, gains: Any, loop: Any,
           p_ctrl: Any) -> Any:
    """One controller sample: the new z (held command, controller states, diagnostics)."""
    L, C = layers(), controller.layers(structure)
    x, delta = _part(bk, z, "x"), _part(bk, z, "delta")
    outer = controller.outer_control(bk, C, x, delta, ref_o, _part(bk, z, "cs_o"), gains,
                                     p_ctrl)
    cmd = bk.call(L["command"], x=x, u_o=outer["u"], filter=_part(bk, z, "filter"), loop=loop)
    inner = controller.inner_control(bk, C, x, delta, cmd["ref_i"], _part(bk, z, "cs_i"),
                                     gains, p_ctrl)
    new = bk.call(L["update"], filter=_part(bk, z, "filter"),
                  accel=bk.take(cmd["ref_i"], [4, 5]), cs_i=_part(bk, z, "cs_i"),
                  cs_i_dot=inner["cs_dot"], cs_o=_part(bk, z, "cs_o"), cs_o_dot=outer["cs_dot"],
                  u_i=inner["u"], loop=loop)
    diag = bk.vertcat(cmd["u_o_limited"], cmd["cmd"], inner["s"], outer["s"], inner["xi"],
                      outer["xi"], inner["delta_scale"], outer["delta_scale"])
    return bk.vertcat(x, delta, new["delta_cmd"], new["filter_next"], new["cs_i_next"],
                      new["cs_o_next"], diag)


def advance(bk: Backend, structure: str, z: Any, t: Any, dt: Any, loop: Any, env: Any,
            p: Any) -> Any:
    """Classical RK4 over dt of the plant and gimbal, the command held, in the water `env`."""
    plant = controller.layers(structure)["plant"]
    flow, servo = layers()["flow"], layers()["actuator"]
    cmd = _part(bk, z, "delta_cmd")
    g = bk.take(p, [parameter_names().index("g")])

    def rate(s: Any, time: Any) -> Any:
        x, delta = bk.take(s, list(range(12))), bk.take(s, [12, 13])
        water = bk.call(flow, t=time, x=x, env=env, g=g)["flow"]
        x_dot = bk.call(plant, x=x, delta=delta, p=p, flow=water)["x_dot"]
        return bk.vertcat(x_dot, bk.call(servo, delta=delta, cmd=cmd, loop=loop)["delta_dot"])

    s0 = bk.take(z, list(range(14)))
    k1 = rate(s0, t)
    k2 = rate(s0 + dt / 2 * k1, t + dt / 2)
    k3 = rate(s0 + dt / 2 * k2, t + dt / 2)
    k4 = rate(s0 + dt * k3, t + dt)
    s1 = s0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return bk.vertcat(s1, bk.take(z, list(range(14, len(Z_NAMES)))))
