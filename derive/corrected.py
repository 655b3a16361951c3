"""The corrected AGDI law (the default): its states, gains and one sample, composed.

Per sample (docs/derivation.md, "The corrected AGDI"):
1. current observer (derive/current_observer.py): the still-water model of the printed law
   is replaced by the model in the estimated current c = [c_N, c_E];
2. outer loop (derive/guidance.py): per-axis constraint e_o' + c_3 e_o = 0 in the current,
   its DSGI (derive/inverse.py matrix form), the signed sliding term of order 1 with its
   bounded adaptive gain (derive/sliding.py); the command limited about the track and
   filtered with the rate feed-forward;
3. inner loop (derive/attitude.py): the attitude-rate model in the current, the per-axis
   constraint e_i'' + c_1 e_i' + c_2 e_i = 0, its DSGI and the signed sliding term of
   order 2 with its bounded adaptive gain.
The square per-axis constraints leave no null space (P = I - A* A -> 0 for invertible A),
so the null controls (33), (54) have nothing to act on and are not part of this law.
The glue below only routes values between layers; every formula lives in a layer.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from derive import attitude, controller, current_observer, guidance, inverse, sliding
from derive.discrete import (
    DELTA_CMD_NAMES,
    DELTA_NAMES,
    FILTER_STATES,
    LAYER_LOOP_NAMES,
    X_NAMES,
    euler_layer,
    hold_layer,
)
from derive.layers import Backend, Layer, gather, parts

OBSERVER_STATES = ("nu_hat_u", "nu_hat_v", "nu_hat_w", "c_N", "c_E", "c_D")
ATTITUDE_STATES = ("nu_att", "I_theta", "I_psi")
POSITION_STATES = ("nu_pos", "I_y", "I_z")
ADAPTIVE_STATES = ("C_hat_theta", "C_hat_psi", "C_hat_y", "C_hat_z")
STATES = (*OBSERVER_STATES, *ATTITUDE_STATES, *POSITION_STATES, *ADAPTIVE_STATES)
DIAGNOSTICS = ("s_theta", "s_psi", "s_y", "s_z", "dsgi_i", "dsgi_o")
OBSERVER_GAINS = ("obs_L_v", "obs_L_c", "obs_on")
ATTITUDE_GAINS = ("att_c1", "att_c2", "att_gamma", "att_nu_floor", "att_eta", "att_lambda",
                  "att_k", "att_leak", "att_C_max", "att_sliding", "att_adapt", "att_cross")
POSITION_GAINS = ("pos_c3", "pos_gamma", "pos_nu_floor", "pos_eta", "pos_lambda", "pos_k",
                  "pos_leak", "pos_C_max", "pos_sliding", "pos_adapt", "pos_course",
                  "pos_ff", "pos_filter_omega", "pos_filter_zeta")
GAIN_NAMES = (*OBSERVER_GAINS, *ATTITUDE_GAINS, *POSITION_GAINS)


@cache
def layers(structure: str) -> dict[str, Layer]:
    """The corrected law's layers of a model structure (derived once per process)."""
    built = [
        controller.layers(structure)["plant"], current_observer.observer_layer(),
        current_observer.flow_layer(), guidance.guidance_layer(), guidance.command_layer(),
        inverse.matrix_inverse_layer("position_inverse"),
        sliding.vector_sliding_layer("position_sliding", order=1),
        attitude.model_layer(structure), attitude.constraint_layer(),
        inverse.matrix_inverse_layer("attitude_inverse"),
        sliding.vector_sliding_layer("attitude_sliding", order=2),
        hold_layer(), sliding.projection_layer("adaptive_update"),
        euler_layer("update_corrected", (*OBSERVER_STATES, *ATTITUDE_STATES,
                                         *POSITION_STATES)),
    ]
    return {layer.name: layer for layer in built}


def sample(bk: Backend, structure: str, z: dict[str, Any], ref_o: Any, g: dict[str, Any],
           lp: dict[str, Any], p: Any) -> dict[str, Any]:
    """One sample of the corrected AGDI: the entries of z it changes."""
    L = layers(structure)
    x, delta = gather(bk, z, X_NAMES), gather(bk, z, DELTA_NAMES)
    current, flt = gather(bk, z, ("c_N", "c_E", "c_D")), gather(bk, z, FILTER_STATES)
    loop = gather(bk, lp, LAYER_LOOP_NAMES)

    def gains(*names: str) -> Any:
        return gather(bk, g, names)

    flow = bk.call(L["observer_flow"], current=current)["flow"]
    accel = bk.take(bk.call(L["plant"], x=x, delta=delta, p=p, flow=flow)["x_dot"], [6, 7, 8])
    obs = bk.call(L["current_observer"], x=x, nu_hat=gather(bk, z, OBSERVER_STATES[:3]),
                  a=accel, gains=gains(*OBSERVER_GAINS))
    # outer loop
    gd = bk.call(L["guidance"], x=x, ref=ref_o, current=current, loop=loop,
                 gains=gains("pos_c3", "pos_course"))
    inv_o = bk.call(L["position_inverse"], A=gd["A"], nu=z["nu_pos"], e=gd["e"],
                    gains=gains("pos_gamma", "pos_nu_floor"))
    slide_o = bk.call(L["position_sliding"], e=gd["e"], e_dot=gd["e_dot"],
                      I=gather(bk, z, ("I_y", "I_z")), dsgi=inv_o["dsgi"], B=gd["B"],
                      C_hat=gather(bk, z, ("C_hat_y", "C_hat_z")),
                      s_prev=gather(bk, z, ("s_y", "s_z")), T=lp["T_c"],
                      gains=gains("pos_c3", "pos_eta", "pos_lambda", "pos_k", "pos_leak",
                                  "pos_C_max", "pos_sliding", "pos_adapt"))
    cmd = bk.call(L["guidance_command"], x=x, u_o=slide_o["u"], demand_rate=gd["demand_rate"],
                  dsgi=inv_o["dsgi"], filter=flt, psi_track=gd["psi_track"], loop=loop,
                  gains=gains("pos_ff", "pos_filter_omega", "pos_filter_zeta"))
    # inner loop
    model = bk.call(L["attitude_model"], x=x, current=current, p=p, gains=gains("att_cross"))
    con = bk.call(L["attitude_constraint"], x=x, ref=cmd["ref_i"], A_r=model["A_r"],
                  B_r=model["B_r"], gains=gains("att_c1", "att_c2"))
    inv_i = bk.call(L["attitude_inverse"], A=con["A"], nu=z["nu_att"], e=con["e"],
                    gains=gains("att_gamma", "att_nu_floor"))
    slide_i = bk.call(L["attitude_sliding"], e=con["e"], e_dot=con["e_dot"],
                      I=gather(bk, z, ("I_theta", "I_psi")), dsgi=inv_i["dsgi"], B=con["B"],
                      C_hat=gather(bk, z, ("C_hat_theta", "C_hat_psi")),
                      s_prev=gather(bk, z, ("s_theta", "s_psi")), T=lp["T_c"],
                      gains=gains("att_c1", "att_c2", "att_eta", "att_lambda", "att_k",
                                  "att_leak", "att_C_max", "att_sliding", "att_adapt"))
    # the states over one period
    hold = bk.call(L["hold"], filter=flt, accel=bk.take(cmd["ref_i"], [4, 5]),
                   u_i=slide_i["u"], loop=loop)
    euler_states = (*OBSERVER_STATES, *ATTITUDE_STATES, *POSITION_STATES)
    rates = bk.vertcat(obs["nu_hat_dot"], obs["current_dot"], inv_i["nu_dot"],
                       slide_i["I_dot"], inv_o["nu_dot"], slide_o["I_dot"])
    moved = bk.call(L["update_corrected"], s=gather(bk, z, euler_states), s_dot=rates,
                    loop=loop)["s_next"]
    T = lp["T_c"]
    adapt_i = bk.call(L["adaptive_update"], C_hat=gather(bk, z, ADAPTIVE_STATES[:2]),
                      C_hat_dot=slide_i["C_hat_dot"], T=T, C_max=g["att_C_max"])
    adapt_o = bk.call(L["adaptive_update"], C_hat=gather(bk, z, ADAPTIVE_STATES[2:]),
                      C_hat_dot=slide_o["C_hat_dot"], T=T, C_max=g["pos_C_max"])
    diag = bk.vertcat(cmd["u_o_limited"], cmd["cmd"], slide_i["s"], slide_o["s"],
                      inv_i["delta"], inv_o["delta"])
    return {**parts(bk, hold["delta_cmd"], DELTA_CMD_NAMES),
            **parts(bk, hold["filter_next"], FILTER_STATES),
            **parts(bk, moved, euler_states),
            **parts(bk, bk.vertcat(adapt_i["C_hat_next"], adapt_o["C_hat_next"]),
                    ADAPTIVE_STATES),
            **parts(bk, diag, ("dtheta_d", "dpsi_d", "theta_cmd", "psi_cmd", "s_theta",
                               "s_psi", "s_y", "s_z", "dsgi_i", "dsgi_o"))}
