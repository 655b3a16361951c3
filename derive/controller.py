"""The two AGDI loops composed from the derived layers (Fig. 1), against any backend.

Inner loop, per sample: model (10) -> constraint (11)-(17) -> inverse (19)-(20), (55)-(56)
-> reference model (26) and Delta_i (28) -> null control (33) -> sliding term (61)-(64).
(26) and (28) are printed with A_i^+; they are fed the scaled inverse A_i* of the applied
law (57) instead: A_i^+ B_i is unbounded as A_i -> 0 and x_rd then diverges
(docs/controller.md).
Outer loop: kinematics (34)-(36) -> constraint (37)-(43) -> inverse (58)-(59)
-> null control (46)/(54) -> sliding term (67)-(70).
The glue below only routes values between layers; every formula lives in a layer.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from derive import eom, inner_loop, inverse, outer_loop, sliding
from derive.layers import Backend, Layer, assemble
from derive.ports import Layout, block, gain_block
from derive.symbols import STATE_LAYOUT

# Controller states, advanced at each sample: the reference rates x_rd of (26), the DSGI
# factor nu of (55), the adaptive gain C_hat of (63) and the integral of xi in (64).
INNER_LAYOUT = Layout("cs_i", (block("inner", ("q_d", "r_d", "nu_i", "C_hat_i", "xi_int_i"),
                                     ("rad/s", "rad/s", "rad^2", "1", "rad^2 s")),))
OUTER_LAYOUT = Layout("cs_o", (block("outer", ("nu_o", "C_hat_o", "xi_int_o"),
                                     ("m^2", "1", "m^2 s")),))
INNER_STATES = INNER_LAYOUT.names
OUTER_STATES = OUTER_LAYOUT.names

# Which global gain feeds each gain port, in port order.
GAIN_PORTS: dict[str, tuple[str, ...]] = {
    "inner_model": ("printed_B_r",),
    "inner_constraint": ("a_1", "a_2", "c_1", "c_2"),
    "inner_inverse": ("gamma_i", "nu_floor_i", "pinv_floor_i"),
    "inner_reference": ("u_limit_i",),
    "inner_null": ("eps_i", "Q_i1", "Q_i2", "null_on_i", "null_projected_i"),
    "inner_sliding": ("c_1", "c_2", "eta_i", "k_1", "k_2", "eps_si", "boundary_i",
                      "sliding_on_i"),
    "outer_constraint": ("a_3", "a_4", "c_3", "c_4", "printed_outer"),
    "outer_inverse": ("gamma_o", "nu_floor_o", "pinv_floor_o"),
    "outer_null": ("R_1", "R_2", "Qo_1", "Qo_2", "null_on_o", "null_projected_o",
                   "null_printed_o"),
    "outer_sliding": ("c_3", "c_4", "printed_outer", "eta_o", "k_3", "k_4", "eps_so",
                      "boundary_o", "sliding_on_o"),
}
GAIN_NAMES: tuple[str, ...] = tuple(dict.fromkeys(g for port in GAIN_PORTS.values() for g in port))
# Gains that select a variant: 0 or 1, blended as (1 - flag) a + flag b in the layers.
FLAGS = ("printed_B_r", "null_on_i", "null_projected_i", "sliding_on_i", "printed_outer",
         "null_on_o", "null_projected_o", "null_printed_o", "sliding_on_o")
# The printed law's block of the gain vector (derive/closed_loop.py GAIN_LAYOUT holds every
# law's blocks; the inner and outer kernels take this one).
GAIN_LAYOUT = Layout("gains[printed]", (gain_block("printed", GAIN_NAMES, FLAGS),))


@cache
def layers(structure: str) -> dict[str, Layer]:
    """Every layer of the plant and both loops of a model structure, by name (derived once
    per process and structure)."""
    built = [
        eom.plant_layer(structure), eom.mass_matrix_layer(),
        inner_loop.model_layer(structure), inner_loop.constraint_layer(),
        inverse.inverse_layer("inner_inverse"), inner_loop.reference_rate_layer(),
        inner_loop.null_control_layer(), sliding.sliding_layer("inner_sliding", order=2),
        outer_loop.kinematics_layer(), outer_loop.constraint_layer(),
        inverse.inverse_layer("outer_inverse"), outer_loop.null_control_layer(),
        sliding.sliding_layer("outer_sliding", order=None),
    ]
    for layer in built:
        ports = GAIN_PORTS.get(layer.name)
        if ports is not None and len(layer.inputs["gains"]) != len(ports):
            raise AssertionError(f"gain ports of {layer.name} do not match its layer")
    return {layer.name: layer for layer in built}


def _gains(bk: Backend, gains: Any, layer: str) -> Any:
    return bk.take(gains, [GAIN_NAMES.index(g) for g in GAIN_PORTS[layer]])


def inner_control(bk: Backend, L: dict[str, Layer], x: Any, delta: Any, ref: Any, cs: Any,
                  gains: Any, p: Any) -> dict[str, Any]:
    """Inner AGDI (61): gimbal command u_i* and the rates of the inner controller states.

    ref = [theta_d, psi_d] and their first and second derivatives (command filter);
    cs = INNER_STATES; delta = measured gimbal angles (for B_r-dot); L = layers(structure).
    """
    x_r = bk.take(x, STATE_LAYOUT.indices("q", "r"))
    x_rd, nu, c_hat, xi_int = (bk.take(cs, INNER_LAYOUT.indices(*n)) for n in (
        ("q_d", "r_d"), ("nu_i",), ("C_hat_i",), ("xi_int_i",)))
    model = bk.call(L["inner_model"], x=x, delta=delta, x_rd=x_rd, p=p,
                    gains=_gains(bk, gains, "inner_model"))
    common = dict(x=x, ref=ref, A_r=model["A_r"], B_r=model["B_r"], B_r_dot=model["B_r_dot"],
                  gains=_gains(bk, gains, "inner_constraint"))
    con = bk.call(L["inner_constraint"], x_r=x_r, **common)
    con_d = bk.call(L["inner_constraint"], x_r=x_rd, **{**common, "A_r": model["A_r_d"]})
    inv = bk.call(L["inner_inverse"], A=con["A"], A_dot=con["A_dot"], nu=nu, e=con["e"],
                  gains=_gains(bk, gains, "inner_inverse"))
    ref_model = bk.call(L["inner_reference"], A_r=model["A_r"], A_r_d=model["A_r_d"],
                        B_r=model["B_r"], A_pinv=inv["dsgi"], B_i=con["B"], B_i_d=con_d["B"],
                        gains=_gains(bk, gains, "inner_reference"))
    null = bk.call(L["inner_null"], P=inv["P"], P_dot=inv["P_dot"], B_r=model["B_r"],
                   Delta=ref_model["Delta"], x_r=x_r, x_rd=x_rd,
                   gains=_gains(bk, gains, "inner_null"))
    slide = bk.call(L["inner_sliding"], xi=con["xi"], xi_dot=con["xi_dot"], xi_int=xi_int,
                    dsgi=inv["dsgi"], B=con["B"], w=null["w_used"], C_hat=c_hat,
                    gains=_gains(bk, gains, "inner_sliding"))
    cs_dot = assemble(bk, INNER_LAYOUT, {("q_d", "r_d"): ref_model["x_rd_dot"],
                                         "nu_i": inv["nu_dot"], "C_hat_i": slide["C_hat_dot"],
                                         "xi_int_i": con["xi"]})
    return {"u": slide["u"], "cs_dot": cs_dot, "s": slide["s"], "xi": con["xi"],
            "A": con["A"], "B": con["B"], "delta_scale": inv["delta"]}


def outer_control(bk: Backend, L: dict[str, Layer], x: Any, delta: Any, ref: Any, cs: Any,
                  gains: Any, p: Any) -> dict[str, Any]:
    """Outer AGDI (67): attitude increments u_o* = [dtheta_d, dpsi_d] and controller rates.

    ref = [y_d, z_d] and their first and second derivatives; cs = OUTER_STATES.
    """
    nu, c_hat, xi_int = (bk.take(cs, OUTER_LAYOUT.indices(n)) for n in OUTER_STATES)
    still_water = bk.vertcat(*[0.0] * 6)  # the controller's model knows no current
    x_dot = bk.call(L["plant"], x=x, delta=delta, p=p, flow=still_water)["x_dot"]
    kin = bk.call(L["outer_kinematics"], x=x, nu_dot=bk.take(
        x_dot, STATE_LAYOUT.indices("u", "v", "w", "p", "q", "r")))
    con = bk.call(L["outer_constraint"], x=x, ref=ref, M=kin["M"], N=kin["N"],
                  gains=_gains(bk, gains, "outer_constraint"))
    inv = bk.call(L["outer_inverse"], A=con["A"], A_dot=bk.vertcat(0.0, 0.0), nu=nu,
                  e=con["e"], gains=_gains(bk, gains, "outer_inverse"))
    null = bk.call(L["outer_null"], M=kin["M"], N=kin["N"], pinv=inv["pinv"],
                   B=con["B"], x_o_ddot=kin["x_o_ddot"], ref=ref, P=inv["P"],
                   gains=_gains(bk, gains, "outer_null"))
    slide = bk.call(L["outer_sliding"], xi=con["xi"], xi_dot=con["xi_dot"], xi_int=xi_int,
                    dsgi=inv["dsgi"], B=con["B"], w=null["w_used"], C_hat=c_hat,
                    gains=_gains(bk, gains, "outer_sliding"))
    cs_dot = assemble(bk, OUTER_LAYOUT, {"nu_o": inv["nu_dot"], "C_hat_o": slide["C_hat_dot"],
                                         "xi_int_o": con["xi"]})
    return {"u": slide["u"], "cs_dot": cs_dot, "s": slide["s"], "xi": con["xi"],
            "A": con["A"], "B": con["B"], "delta_scale": inv["delta"]}
