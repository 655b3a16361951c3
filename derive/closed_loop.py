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
- pid: the cascaded PID autopilot (derive/pid.py);
- open_loop: no controller, the held command is the scheduled deflection (manoeuvres).
Laws that differ only by gains share one sample function (LAW_FUNCTIONS); the step kernel
selects the function of the law's code at a sample, so only that law's code runs.

The closed-loop state z (Z_LAYOUT) holds the plant, the gimbal angles and command, the
command filter, every law's controller states and the last sample's diagnostics; a law's
sample returns the blocks and entries it changes, the others are held.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import sympy as sp

from derive import controller, corrected, environment, pid, step_shaping, wave_filter
from derive.discrete import (
    FILTER_BLOCK,
    FILTER_STATES,
    LOOP,
    LOOP_LAYOUT,
    LOOP_NAMES,
    clip,
    euler_layer,
    filter_parts,
    hold_layer,
    loop_symbols,
)
from derive.layers import Backend, Layer, assemble, column
from derive.outer_loop import REF_O
from derive.ports import Layout, block
from derive.symbols import PARAMETER_LAYOUT, STATE, STATE_BLOCK, psi, theta

__all__ = ["FILTER_STATES", "GAIN_LAYOUT", "LAWS", "LOOP_LAYOUT", "LOOP_NAMES", "REF_LAYOUT",
           "Z_LAYOUT", "advance", "sample"]

# The control laws a sample can run, by code (the loop entry `law`): the scenario's
# controller.law names one; the manifest lists them in this order.
LAWS = ("agdi", "agdi_printed", "gdi", "pid", "open_loop")
# The sample function of each law: gdi is the corrected law with other gains.
LAW_FUNCTIONS = {"agdi": "agdi", "agdi_printed": "agdi_printed", "gdi": "agdi", "pid": "pid",
                 "open_loop": "open_loop"}
DIAGNOSTICS = ("dtheta_d", "dpsi_d", "theta_cmd", "psi_cmd", "s_i", "s_o", "xi_i", "xi_o",
               "dsgi_i", "dsgi_o")
# The closed-loop state z: plant, gimbal, held command, command filter, each law's
# controller states, and the last sample's diagnostics (logged with the state).
Z_LAYOUT = Layout("z", (
    STATE_BLOCK,
    block("actuator", ("delta_theta", "delta_psi"), "rad"),
    block("command", ("delta_theta_cmd", "delta_psi_cmd"), "rad"),
    FILTER_BLOCK,
    *controller.INNER_LAYOUT.blocks,
    *controller.OUTER_LAYOUT.blocks,
    *corrected.CS_LAYOUT.blocks,
    *pid.CS_LAYOUT.blocks,
    wave_filter.WAVE_FILTER_BLOCK,
    wave_filter.WATER_NOTCH_BLOCK,
    step_shaping.SHAPING_BLOCK,
    block("diagnostics", DIAGNOSTICS, ("rad", "rad", "rad", "rad", "rad^2/s", "m^2", "rad^2",
                                       "m^2", "1", "1")),
))
Z_NAMES = Z_LAYOUT.names
# Every law's gains in one vector, a block per law (or loop of a law), each gain by name.
GAIN_LAYOUT = Layout("gains", (*controller.GAIN_LAYOUT.blocks, *corrected.GAIN_LAYOUT.blocks,
                               *pid.GAIN_LAYOUT.blocks))
FLAGS = (*controller.FLAGS, *corrected.FLAGS, *pid.FLAGS)
# The per-step input of the step kernel: the outer reference of (37)-(54) and, for the
# open-loop law, the scheduled deflection command.
REF_LAYOUT = Layout("ref", (
    block("outer", (str(s) for s in REF_O), ("m", "m", "m/s", "m/s", "m/s^2", "m/s^2")),
    block("schedule", ("delta_theta_sched", "delta_psi_sched"), "rad"),
))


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
    angles, rates = filter_parts(flt)
    L = loop_symbols()
    d_theta = clip(u_o[0], L["dtheta_max"])
    d_psi = clip(u_o[1], L["dpsi_max"])
    cmd = sp.Matrix([clip(theta + d_theta, L["theta_max"]), clip(psi + d_psi, L["psi_max"])])
    w_f, zeta = L["filter_omega"], L["filter_zeta"]
    accel = w_f**2 * (cmd - angles) - 2 * zeta * w_f * rates
    return Layer(
        "command", {"x": sp.Matrix(STATE), "u_o": u_o, "filter": flt, "loop": LOOP},
        {"ref_i": sp.Matrix.vstack(angles, rates, accel), "accel": accel, "cmd": cmd,
         "u_o_limited": sp.Matrix([d_theta, d_psi])},
    )


def actuator_layer() -> Layer:
    """The double gimbal: a first-order servo towards the command, rate-limited."""
    delta, cmd = column("delta_theta", "delta_psi"), column("cmd_theta", "cmd_psi")
    L = loop_symbols()
    rate = ((cmd - delta) / L["servo_tau"]).applyfunc(lambda c: clip(c, L["gimbal_rate"]))
    return Layer("actuator", {"delta": delta, "cmd": cmd, "loop": LOOP}, {"delta_dot": rate})


def open_loop_layer() -> Layer:
    """The open-loop law: the held command is the scheduled deflection, saturated."""
    sched = column("sched_theta", "sched_psi")
    L = loop_symbols()
    return Layer("open_loop", {"sched": sched, "loop": LOOP},
                 {"delta_cmd": sched.applyfunc(lambda c: clip(c, L["delta_max"]))})


@cache
def layers() -> dict[str, Layer]:
    """The layers of the loop around the laws (derived once per process)."""
    built = [command_layer(), hold_layer(), actuator_layer(), open_loop_layer(),
             environment.flow_layer(), wave_filter.wave_filter_layer(),
             wave_filter.water_notch_layer(), step_shaping.step_shaping_layer(),
             euler_layer("update_printed", (*controller.INNER_STATES,
                                            *controller.OUTER_STATES))]
    return {layer.name: layer for layer in built}


def _part(bk: Backend, z: Any, *names: str) -> Any:
    """Blocks or entries of z, by name."""
    return bk.take(z, Z_LAYOUT.indices(*names))


def sample(bk: Backend, structure: str, law: str, z: Any, ref: Any, gains: Any, loop: Any,
           p_ctrl: Any, t: Any, env: Any) -> Any:
    """One controller sample of `law` (one of LAWS) at time t in the water `env`: the new z.
    The law returns the blocks and entries it changes (held command, its states,
    diagnostics); every other entry of z (the plant, the gimbal, the other laws' states) is
    passed through. The water's velocity at the vehicle (current and wave orbital motion)
    is what a water-track sensor measures; the corrected law may use it (obs_water), its
    steady current from the measurement through the same notch (water_notch_layer).
    Every closed-loop law is given the outer reference through the wave filter
    (derive/wave_filter.py, loop.wave_filter: the depth feedback with the wave's
    encounter frequency notched out; with the filter off, the reference as it is); the
    corrected law's reference has its steps shaped first (derive/step_shaping.py), so
    that the notch filters the error to the reference the law follows."""
    if law not in LAW_FUNCTIONS:
        raise ValueError(f"law {law!r}; allowed: {', '.join(LAWS)}")
    kind = LAW_FUNCTIONS[law]
    if kind == "open_loop":
        return _with(bk, z, {"command": bk.call(
            layers()["open_loop"], sched=bk.take(ref, REF_LAYOUT.indices("schedule")),
            loop=loop)["delta_cmd"]})
    x, delta, flt = _part(bk, z, "plant"), _part(bk, z, "actuator"), _part(bk, z, "filter")
    g = bk.take(p_ctrl, PARAMETER_LAYOUT.indices("g"))
    ref_o, changed = bk.take(ref, REF_LAYOUT.indices("outer")), {}
    if kind == "agdi":
        shaping = bk.call(layers()["step_shaping"], t=t, x=x, ref=ref_o,
                          state=_part(bk, z, "shaping"), loop=loop, gains=bk.take(
                              gains, GAIN_LAYOUT.indices("pos_shape_omega", "pos_shape",
                                                         "pos_shape_max")))
        ref_o, changed = shaping["ref_shaped"], {"shaping": shaping["state_next"]}
    notch = bk.call(layers()["wave_filter"], x=x, ref=ref_o, q=_part(bk, z, "wave_filter"),
                    env=env, g=g, loop=loop)
    ref_o = notch["ref_seen"]
    if kind == "agdi":
        law_gains = bk.take(gains, GAIN_LAYOUT.indices(*corrected.GAIN_LAYOUT.block_names))
        water = bk.take(bk.call(layers()["flow"], t=t, x=x, env=env, g=g)["flow"], [0, 1, 2])
        track = bk.call(layers()["water_notch"], t=t, x=x, w=water,
                        q=_part(bk, z, "water_notch"), env=env, g=g, loop=loop)
        changed |= {**corrected.sample(
            bk, structure, x, delta, flt, _part(bk, z, *corrected.CS_LAYOUT.block_names),
            ref_o, law_gains, loop, bk.take(loop, LOOP_LAYOUT.indices("T_c")), p_ctrl, water,
            track["steady"], t, env), "water_notch": track["q_next"]}
    elif kind == "agdi_printed":
        changed = _sample_printed(bk, structure, z, ref_o, gains, loop, p_ctrl)
    else:
        changed = pid.sample(bk, x, _part(bk, z, *pid.CS_LAYOUT.block_names), ref_o,
                             bk.take(gains, GAIN_LAYOUT.indices(*pid.GAIN_LAYOUT.block_names)),
                             loop)
    return _with(bk, z, {**changed, "wave_filter": notch["q_next"]})


def _with(bk: Backend, z: Any, changed: dict[Any, Any]) -> Any:
    """z with the `changed` blocks and entries (keys as for layers.assemble) replaced."""
    covered = {Z_NAMES[i] for key in changed
               for i in Z_LAYOUT.indices(*(key if isinstance(key, tuple) else (key,)))}
    kept = {}
    for b in Z_LAYOUT.block_names:
        names = Z_LAYOUT.block_names_of(b)
        if not covered & set(names):
            kept[b] = _part(bk, z, b)
        else:
            kept.update({n: _part(bk, z, n) for n in names if n not in covered})
    return assemble(bk, Z_LAYOUT, {**kept, **changed})


def _sample_printed(bk: Backend, structure: str, z: Any, ref_o: Any, gains: Any, loop: Any,
                    p_ctrl: Any) -> dict[Any, Any]:
    """The two AGDI loops of Fig. 1 at one sample, as printed: outer (67) -> command
    filter -> inner (61)."""
    L, C = layers(), controller.layers(structure)
    x, delta, flt = _part(bk, z, "plant"), _part(bk, z, "actuator"), _part(bk, z, "filter")
    g = bk.take(gains, GAIN_LAYOUT.indices(*controller.GAIN_LAYOUT.block_names))
    outer = controller.outer_control(bk, C, x, delta, ref_o, _part(bk, z, "outer"), g, p_ctrl)
    cmd = bk.call(L["command"], x=x, u_o=outer["u"], filter=flt, loop=loop)
    inner = controller.inner_control(bk, C, x, delta, cmd["ref_i"], _part(bk, z, "inner"), g,
                                     p_ctrl)
    hold = bk.call(L["hold"], filter=flt, accel=cmd["accel"], u_i=inner["u"], loop=loop)
    states = Z_LAYOUT.sub("inner", "outer")
    moved = bk.call(L["update_printed"], s=_part(bk, z, "inner", "outer"),
                    s_dot=bk.vertcat(inner["cs_dot"], outer["cs_dot"]), loop=loop)["s_next"]
    return {
        "command": hold["delta_cmd"], "filter": hold["filter_next"],
        "inner": bk.take(moved, states.indices("inner")),
        "outer": bk.take(moved, states.indices("outer")),
        "diagnostics": assemble(bk, Z_LAYOUT.sub("diagnostics"), {
            ("dtheta_d", "dpsi_d"): cmd["u_o_limited"], ("theta_cmd", "psi_cmd"): cmd["cmd"],
            "s_i": inner["s"], "s_o": outer["s"], "xi_i": inner["xi"], "xi_o": outer["xi"],
            "dsgi_i": inner["delta_scale"], "dsgi_o": outer["delta_scale"]}),
    }


def advance(bk: Backend, structure: str, z: Any, t: Any, dt: Any, loop: Any, env: Any,
            p: Any) -> Any:
    """Classical RK4 over dt of the plant and gimbal, the command held, in the water `env`."""
    plant = controller.layers(structure)["plant"]
    flow, servo = layers()["flow"], layers()["actuator"]
    cmd = _part(bk, z, "command")
    g = bk.take(p, PARAMETER_LAYOUT.indices("g"))
    moving = Z_LAYOUT.sub("plant", "actuator")  # what RK4 integrates; the rest is held

    def rate(s: Any, time: Any) -> Any:
        x, delta = bk.take(s, moving.indices("plant")), bk.take(s, moving.indices("actuator"))
        water = bk.call(flow, t=time, x=x, env=env, g=g)["flow"]
        x_dot = bk.call(plant, x=x, delta=delta, p=p, flow=water)["x_dot"]
        return bk.vertcat(x_dot, bk.call(servo, delta=delta, cmd=cmd, loop=loop)["delta_dot"])

    s0 = bk.take(z, Z_LAYOUT.indices(*moving.block_names))
    k1 = rate(s0, t)
    k2 = rate(s0 + dt / 2 * k1, t + dt / 2)
    k3 = rate(s0 + dt / 2 * k2, t + dt / 2)
    k4 = rate(s0 + dt * k3, t + dt)
    s1 = s0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    held = [b for b in Z_LAYOUT.block_names if b not in moving.block_names]
    return assemble(bk, Z_LAYOUT, {**{b: bk.take(s1, moving.indices(b))
                                      for b in moving.block_names},
                                   **{b: _part(bk, z, b) for b in held}})
