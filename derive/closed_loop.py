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
from derive.layers import Backend, Layer, assemble, column
from derive.outer_loop import REF_O
from derive.ports import Block, Entry, Layout, block
from derive.symbols import PARAMETER_LAYOUT, STATE, STATE_BLOCK, psi, theta

# The control laws a sample can run, by code (the loop entry `law`): the scenario's
# controller.law names one; the manifest lists them in this order.
LAWS = ("agdi", "open_loop")


def _loop(name: str, unit: str, source: str, source_unit: str) -> Entry:
    return Entry(name, unit, source, source_unit)


# Loop settings, one value per run: from the scenario's [loop] table (in its units) or the
# vehicle (its actuator limits); the law by name.
LOOP_LAYOUT = Layout("loop", (Block("loop", (
    _loop("T_c", "s", "loop.control_rate_hz", "Hz"),
    _loop("delta_max", "rad", "vehicle.max_deflection", "rad"),
    _loop("gimbal_rate", "rad/s", "vehicle.deflection_rate_limit", "rad/s"),
    _loop("servo_tau", "s", "loop.servo_time_constant_s", "s"),
    _loop("theta_max", "rad", "loop.theta_max_deg", "deg"),
    _loop("psi_max", "rad", "loop.psi_max_deg", "deg"),
    _loop("dtheta_max", "rad", "loop.dtheta_max_deg", "deg"),
    _loop("dpsi_max", "rad", "loop.dpsi_max_deg", "deg"),
    _loop("filter_omega", "rad/s", "loop.filter_omega", "rad/s"),
    _loop("filter_zeta", "1", "loop.filter_zeta", "1"),
    _loop("law", "code", "controller.law", "law"),
)),))
LOOP_NAMES = LOOP_LAYOUT.names
LOOP = column(*LOOP_NAMES)
FILTER_STATES = ("theta_f", "psi_f", "theta_f_dot", "psi_f_dot")
DIAGNOSTICS = ("dtheta_d", "dpsi_d", "theta_cmd", "psi_cmd", "s_i", "s_o", "xi_i", "xi_o",
               "dsgi_i", "dsgi_o")
# The closed-loop state z: plant, gimbal, held command, controller states, and the last
# sample's diagnostics (logged with the state).
Z_LAYOUT = Layout("z", (
    STATE_BLOCK,
    block("actuator", ("delta_theta", "delta_psi"), "rad"),
    block("command", ("delta_theta_cmd", "delta_psi_cmd"), "rad"),
    block("filter", FILTER_STATES, ("rad", "rad", "rad/s", "rad/s")),
    *controller.INNER_LAYOUT.blocks,
    *controller.OUTER_LAYOUT.blocks,
    block("diagnostics", DIAGNOSTICS, ("rad", "rad", "rad", "rad", "rad^2/s", "m^2", "rad^2",
                                       "m^2", "1", "1")),
))
Z_NAMES = Z_LAYOUT.names
# The per-step input of the step kernel: the outer reference of (37)-(54) and, for the
# open-loop law, the scheduled deflection command.
REF_LAYOUT = Layout("ref", (
    block("outer", (str(s) for s in REF_O), ("m", "m", "m/s", "m/s", "m/s^2", "m/s^2")),
    block("schedule", ("delta_theta_sched", "delta_psi_sched"), "rad"),
))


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
    angles, rates = _filter_parts(flt)
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    d_theta = _clip(u_o[0], L["dtheta_max"])
    d_psi = _clip(u_o[1], L["dpsi_max"])
    cmd = sp.Matrix([_clip(theta + d_theta, L["theta_max"]), _clip(psi + d_psi, L["psi_max"])])
    w_f, zeta = L["filter_omega"], L["filter_zeta"]
    accel = w_f**2 * (cmd - angles) - 2 * zeta * w_f * rates
    return Layer(
        "command", {"x": sp.Matrix(STATE), "u_o": u_o, "filter": flt, "loop": LOOP},
        {"ref_i": sp.Matrix.vstack(angles, rates, accel), "accel": accel, "cmd": cmd,
         "u_o_limited": sp.Matrix([d_theta, d_psi])},
    )


def _filter_parts(flt: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """[theta_f, psi_f] and their rates from the command filter's states, by name."""
    F = dict(zip(FILTER_STATES, flt, strict=True))
    return (sp.Matrix([F["theta_f"], F["psi_f"]]),
            sp.Matrix([F["theta_f_dot"], F["psi_f_dot"]]))


def update_layer() -> Layer:
    """The controller's states over one control period, and the held gimbal command.

    Forward Euler for x_rd, nu, C_hat and the integrals (their rates are those of the
    sample). The command filter moves with its acceleration held over the period,
    x_f + T x_f' + T^2/2 x_f'': the reference the inner loop sees then has, between
    samples, exactly the derivatives it was given at the sample. The gimbal command is
    saturated at +-delta_max.
    """
    flt, accel = column(*FILTER_STATES), column("a_theta", "a_psi")
    cs_i, cs_i_dot = column(*controller.INNER_STATES), column(*controller.INNER_STATES,
                                                               prefix="d_")
    cs_o, cs_o_dot = column(*controller.OUTER_STATES), column(*controller.OUTER_STATES,
                                                               prefix="d_")
    u_i = column("u_theta", "u_psi")
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    T = L["T_c"]
    angles, rates = _filter_parts(flt)
    F = dict(zip(FILTER_STATES, [*(angles + T * rates + T**2 / 2 * accel), *(rates + T * accel)],
                 strict=True))
    return Layer(
        "update",
        {"filter": flt, "accel": accel, "cs_i": cs_i, "cs_i_dot": cs_i_dot, "cs_o": cs_o,
         "cs_o_dot": cs_o_dot, "u_i": u_i, "loop": LOOP},
        {"filter_next": sp.Matrix([F[n] for n in FILTER_STATES]),
         "cs_i_next": cs_i + T * cs_i_dot, "cs_o_next": cs_o + T * cs_o_dot,
         "delta_cmd": u_i.applyfunc(lambda c: _clip(c, L["delta_max"]))},
    )


def actuator_layer() -> Layer:
    """The double gimbal: a first-order servo towards the command, rate-limited."""
    delta, cmd = column("delta_theta", "delta_psi"), column("cmd_theta", "cmd_psi")
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    rate = ((cmd - delta) / L["servo_tau"]).applyfunc(lambda c: _clip(c, L["gimbal_rate"]))
    return Layer("actuator", {"delta": delta, "cmd": cmd, "loop": LOOP}, {"delta_dot": rate})


def open_loop_layer() -> Layer:
    """The open-loop law: the held command is the scheduled deflection, saturated."""
    sched = column("sched_theta", "sched_psi")
    L = dict(zip(LOOP_NAMES, LOOP, strict=True))
    return Layer("open_loop", {"sched": sched, "loop": LOOP},
                 {"delta_cmd": sched.applyfunc(lambda c: _clip(c, L["delta_max"]))})


@cache
def layers() -> dict[str, Layer]:
    """The layers of the loop around the two controllers (derived once per process)."""
    built = [command_layer(), update_layer(), actuator_layer(), open_loop_layer(),
             environment.flow_layer()]
    return {layer.name: layer for layer in built}


def _part(bk: Backend, z: Any, name: str) -> Any:
    """One block (or entry) of z, by name."""
    return bk.take(z, Z_LAYOUT.indices(name))


def sample(bk: Backend, structure: str, law: str, z: Any, ref: Any, gains: Any, loop: Any,
           p_ctrl: Any) -> Any:
    """One controller sample of `law` (one of LAWS): the new z (held command, controller
    states, diagnostics); the plant and gimbal blocks are passed through."""
    if law == "agdi":
        return _sample_agdi(bk, structure, z, ref, gains, loop, p_ctrl)
    if law == "open_loop":
        cmd = bk.call(layers()["open_loop"], sched=bk.take(ref, REF_LAYOUT.indices("schedule")),
                      loop=loop)["delta_cmd"]
        return assemble(bk, Z_LAYOUT, {
            **{b: _part(bk, z, b) for b in Z_LAYOUT.block_names if b != "command"},
            "command": cmd})
    raise ValueError(f"law {law!r}; allowed: {', '.join(LAWS)}")


def _sample_agdi(bk: Backend, structure: str, z: Any, ref: Any, gains: Any, loop: Any,
                 p_ctrl: Any) -> Any:
    """The two AGDI loops of Fig. 1 at one sample."""
    L, C = layers(), controller.layers(structure)
    x, delta = _part(bk, z, "plant"), _part(bk, z, "actuator")
    ref_o = bk.take(ref, REF_LAYOUT.indices("outer"))
    outer = controller.outer_control(bk, C, x, delta, ref_o, _part(bk, z, "outer"), gains,
                                     p_ctrl)
    cmd = bk.call(L["command"], x=x, u_o=outer["u"], filter=_part(bk, z, "filter"), loop=loop)
    inner = controller.inner_control(bk, C, x, delta, cmd["ref_i"], _part(bk, z, "inner"),
                                     gains, p_ctrl)
    new = bk.call(L["update"], filter=_part(bk, z, "filter"), accel=cmd["accel"],
                  cs_i=_part(bk, z, "inner"), cs_i_dot=inner["cs_dot"],
                  cs_o=_part(bk, z, "outer"), cs_o_dot=outer["cs_dot"], u_i=inner["u"],
                  loop=loop)
    diag = assemble(bk, Z_LAYOUT.sub("diagnostics"), {
        ("dtheta_d", "dpsi_d"): cmd["u_o_limited"], ("theta_cmd", "psi_cmd"): cmd["cmd"],
        "s_i": inner["s"], "s_o": outer["s"], "xi_i": inner["xi"], "xi_o": outer["xi"],
        "dsgi_i": inner["delta_scale"], "dsgi_o": outer["delta_scale"]})
    return assemble(bk, Z_LAYOUT, {
        "plant": x, "actuator": delta, "command": new["delta_cmd"],
        "filter": new["filter_next"], "inner": new["cs_i_next"], "outer": new["cs_o_next"],
        "diagnostics": diag})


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
