"""The closed loop of Fig. 1: a control law -> gimbal command -> gimbal servo -> plant.

The controller is digital: at each sample (every control period T_c) it reads the state,
computes the selected law, holds the saturated gimbal command until the next sample, and
advances its own states over T_c. Between samples the plant and the gimbal servo are
integrated by fixed-step RK4 with the command held, in the water of derive/environment.py.

Laws (LAWS, in the order of their integer code, the loop entry `law`):
- agdi: the corrected AGDI (derive/corrected.py): per-axis constraints, signed sliding
  surfaces, a bounded adaptive gain, a current observer and track-centred guidance;
- agdi_printed: the AGDI of the paper as printed, corrected only where the derivation
  shows a typo (derive/controller.py), its command layer below;
- gdi: the corrected law with its sliding term off (per-law default gains);
- pid: the cascaded PID autopilot (derive/pid.py).
Laws that differ only by gains share one sample function (LAW_FUNCTIONS); the step kernel
selects the function of the law's code at a sample, so only that law's code runs.

The closed-loop state z (Z_NAMES) holds the plant, the gimbal angles and command, the
command filter, every law's controller states and the last sample's diagnostics; it is
indexed by name only (`parts`), and a law's sample returns the entries it changes.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import Any

import sympy as sp

from derive import controller, corrected, environment, pid
from derive.discrete import (
    COMMAND_DIAGNOSTICS,
    DELTA_CMD_NAMES,
    DELTA_NAMES,
    FILTER_STATES,
    LAYER_LOOP_NAMES,
    LOOP,
    LOOP_NAMES,
    X_NAMES,
    clip,
    euler_layer,
    hold_layer,
    loop_symbols,
)
from derive.layers import Backend, Layer, column, gather, parts
from derive.symbols import STATE, parameter_names, psi, theta

__all__ = ["GAIN_NAMES", "LAWS", "LOOP_NAMES", "Z_NAMES", "advance", "sample"]

LAWS = ("agdi", "agdi_printed", "gdi", "pid")
LAW_FUNCTIONS = {"agdi": "agdi", "agdi_printed": "agdi_printed", "gdi": "agdi", "pid": "pid"}
PRINTED_DIAGNOSTICS = ("s_i", "s_o", "xi_i", "xi_o", "dsgi_i", "dsgi_o")
Z_NAMES: tuple[str, ...] = tuple(dict.fromkeys((
    *X_NAMES, *DELTA_NAMES, *DELTA_CMD_NAMES, *FILTER_STATES, *controller.INNER_STATES,
    *controller.OUTER_STATES, *corrected.STATES, *pid.STATES, *COMMAND_DIAGNOSTICS,
    *PRINTED_DIAGNOSTICS, *corrected.DIAGNOSTICS)))
# Every law's gains in one vector; the printed law's come first, in its port order.
GAIN_NAMES: tuple[str, ...] = (*controller.GAIN_NAMES, *corrected.GAIN_NAMES,
                               *pid.GAIN_NAMES)
assert len(set(GAIN_NAMES)) == len(GAIN_NAMES), "gain names must be unique across laws"


def command_layer() -> Layer:
    """The printed law's outer increments to the inner loop's reference (Section III-C).

    theta_d = theta + dtheta_d, psi_d = psi + dpsi_d, the increments limited to the range
    where the linearisation (36) holds, the pitch command to +-theta_max and the heading
    command to +-psi_max about north, the along-track direction (M of (36) is singular at
    psi = +-90 deg: det M is proportional to cos psi); then a
    second-order command filter gives theta_d, psi_d and their first and second
    derivatives, which (11)-(17) need: x_f'' = w^2 (cmd - x_f) - 2 zeta w x_f'.
    """
    u_o = column("u_dtheta", "u_dpsi")
    flt = column(*FILTER_STATES)
    L = loop_symbols()
    d_theta = clip(u_o[0], L["dtheta_max"])
    d_psi = clip(u_o[1], L["dpsi_max"])
    cmd = sp.Matrix([clip(theta + d_theta, L["theta_max"]), clip(psi + d_psi, L["psi_max"])])
    w_f, zeta = L["filter_omega"], L["filter_zeta"]
    accel = w_f**2 * (cmd - flt[0:2, 0]) - 2 * zeta * w_f * flt[2:4, 0]
    return Layer(
        "command", {"x": sp.Matrix(STATE), "u_o": u_o, "filter": flt, "loop": LOOP},
        {"ref_i": sp.Matrix.vstack(flt, accel), "cmd": cmd,
         "u_o_limited": sp.Matrix([d_theta, d_psi])},
    )


def actuator_layer() -> Layer:
    """The double gimbal: a first-order servo towards the command, rate-limited."""
    delta, cmd = column(*DELTA_NAMES), column("cmd_theta", "cmd_psi")
    L = loop_symbols()
    rate = ((cmd - delta) / L["servo_tau"]).applyfunc(lambda c: clip(c, L["gimbal_rate"]))
    return Layer("actuator", {"delta": delta, "cmd": cmd, "loop": LOOP}, {"delta_dot": rate})


@cache
def layers() -> dict[str, Layer]:
    """The layers of the loop around the laws (derived once per process)."""
    built = [command_layer(), hold_layer(), actuator_layer(), environment.flow_layer(),
             euler_layer("update_printed", (*controller.INNER_STATES,
                                            *controller.OUTER_STATES))]
    return {layer.name: layer for layer in built}


def printed_sample(bk: Backend, structure: str, z: dict[str, Any], ref_o: Any,
                   g: dict[str, Any], lp: dict[str, Any], p_ctrl: Any) -> dict[str, Any]:
    """One sample of the printed AGDI: outer (67) -> command filter -> inner (61)."""
    L, C = layers(), controller.layers(structure)
    loop = gather(bk, lp, LAYER_LOOP_NAMES)
    gains = gather(bk, g, controller.GAIN_NAMES)
    x, delta = gather(bk, z, X_NAMES), gather(bk, z, DELTA_NAMES)
    flt = gather(bk, z, FILTER_STATES)
    cs_i, cs_o = gather(bk, z, controller.INNER_STATES), gather(bk, z, controller.OUTER_STATES)
    outer = controller.outer_control(bk, C, x, delta, ref_o, cs_o, gains, p_ctrl)
    cmd = bk.call(L["command"], x=x, u_o=outer["u"], filter=flt, loop=loop)
    inner = controller.inner_control(bk, C, x, delta, cmd["ref_i"], cs_i, gains, p_ctrl)
    hold = bk.call(L["hold"], filter=flt, accel=bk.take(cmd["ref_i"], [4, 5]), u_i=inner["u"],
                   loop=loop)
    states = bk.call(L["update_printed"], s=bk.vertcat(cs_i, cs_o),
                     s_dot=bk.vertcat(inner["cs_dot"], outer["cs_dot"]), loop=loop)["s_next"]
    diag = bk.vertcat(cmd["u_o_limited"], cmd["cmd"], inner["s"], outer["s"], inner["xi"],
                      outer["xi"], inner["delta_scale"], outer["delta_scale"])
    return {**parts(bk, hold["delta_cmd"], DELTA_CMD_NAMES),
            **parts(bk, hold["filter_next"], FILTER_STATES),
            **parts(bk, states, (*controller.INNER_STATES, *controller.OUTER_STATES)),
            **parts(bk, diag, (*COMMAND_DIAGNOSTICS, *PRINTED_DIAGNOSTICS))}


SampleFunction = Callable[[Backend, str, dict[str, Any], Any, dict[str, Any],
                           dict[str, Any], Any], dict[str, Any]]
SAMPLE_FUNCTIONS: dict[str, SampleFunction] = {
    "agdi": corrected.sample, "agdi_printed": printed_sample, "pid": pid.sample,
}


def sample(bk: Backend, structure: str, law: str, z: Any, ref_o: Any, gains: Any, loop: Any,
           p_ctrl: Any) -> Any:
    """One controller sample of `law`: the new z (held command, its states, diagnostics)."""
    if law not in LAW_FUNCTIONS:
        raise ValueError(f"law {law!r}; allowed: {', '.join(LAWS)}")
    named = parts(bk, z, Z_NAMES)
    updates = SAMPLE_FUNCTIONS[LAW_FUNCTIONS[law]](
        bk, structure, named, ref_o, parts(bk, gains, GAIN_NAMES),
        parts(bk, loop, LOOP_NAMES), p_ctrl)
    unknown = set(updates) - set(Z_NAMES)
    if unknown:
        raise AssertionError(f"law {law} writes unknown states {sorted(unknown)}")
    return bk.vertcat(*[updates.get(n, named[n]) for n in Z_NAMES])


def advance(bk: Backend, structure: str, z: Any, t: Any, dt: Any, loop: Any, env: Any,
            p: Any) -> Any:
    """Classical RK4 over dt of the plant and gimbal, the command held, in the water `env`."""
    plant = controller.layers(structure)["plant"]
    flow, servo = layers()["flow"], layers()["actuator"]
    named = parts(bk, z, Z_NAMES)
    cmd = gather(bk, named, DELTA_CMD_NAMES)
    g = bk.take(p, [parameter_names().index("g")])
    lp = gather(bk, parts(bk, loop, LOOP_NAMES), LAYER_LOOP_NAMES)
    n_x = len(X_NAMES)

    def rate(s: Any, time: Any) -> Any:
        x, delta = bk.take(s, list(range(n_x))), bk.take(s, [n_x, n_x + 1])
        water = bk.call(flow, t=time, x=x, env=env, g=g)["flow"]
        x_dot = bk.call(plant, x=x, delta=delta, p=p, flow=water)["x_dot"]
        return bk.vertcat(x_dot, bk.call(servo, delta=delta, cmd=cmd, loop=lp)["delta_dot"])

    moving = (*X_NAMES, *DELTA_NAMES)
    s0 = gather(bk, named, moving)
    k1 = rate(s0, t)
    k2 = rate(s0 + dt / 2 * k1, t + dt / 2)
    k3 = rate(s0 + dt / 2 * k2, t + dt / 2)
    k4 = rate(s0 + dt * k3, t + dt)
    s1 = parts(bk, s0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4), moving)
    return bk.vertcat(*[s1.get(n, named[n]) for n in Z_NAMES])
