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
The glue below only routes values between layers, by name; every formula lives in a layer.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from derive import attitude, controller, current_observer, guidance, inverse, sliding
from derive.discrete import LOOP_LAYOUT, euler_layer, hold_layer
from derive.layers import Backend, Layer, assemble
from derive.ports import Layout, block, gain_block
from derive.symbols import PARAMETER_LAYOUT, STATE_LAYOUT

# The law's states in z: the observer's velocity and current estimates, the scaling
# factors nu of the two matrix DSGIs (55) with the integrals of the signed errors, the
# adaptive gains, the last sample's signed surfaces (the adaptive law's s_prev), the
# time since each loop's adaptation was last frozen (sliding.freeze_layer's hold), and the
# turn rate the vehicle has shown with its yaw command at the limit (guidance.turn_rate_layer).
# nu has the unit of A A^T: A = H B_r [1/s^2] inner, A = M [m/s per rad] outer.
CS_LAYOUT = Layout("cs_agdi", (
    block("observer", ("nu_hat_u", "nu_hat_v", "nu_hat_w", "c_N", "c_E", "c_D"), "m/s"),
    block("attitude", ("nu_att", "I_theta", "I_psi"), ("1/s^4", "rad s", "rad s")),
    block("position", ("nu_pos", "I_y", "I_z"), ("m^2/s^2", "m s", "m s")),
    block("adaptive", ("C_hat_theta", "C_hat_psi", "C_hat_y", "C_hat_z"),
          ("rad/s^2", "rad/s^2", "m/s", "m/s")),
    block("surfaces", ("s_theta", "s_psi", "s_y", "s_z"), ("rad/s", "rad/s", "m", "m")),
    block("freeze_hold", ("since_i", "since_o"), "s"),
    block("turn", ("r_shown",), "rad/s"),
))
# The states forward Euler moves (the adaptive gains have their projected update).
EULER_LAYOUT = CS_LAYOUT.sub("observer", "attitude", "position")

OBSERVER_GAINS = ("obs_L_v", "obs_L_c", "obs_on", "obs_water", "obs_L_m", "obs_start",
                  "obs_sea", "obs_prior")
ATTITUDE_GAINS = ("att_c1", "att_c2", "att_gamma", "att_nu_floor", "att_eta", "att_lambda",
                  "att_k", "att_leak", "att_C_max", "att_sliding", "att_adapt", "att_cross")
POSITION_GAINS = ("pos_c3", "pos_gamma", "pos_nu_floor", "pos_eta", "pos_lambda", "pos_k",
                  "pos_leak", "pos_C_max", "pos_sliding", "pos_adapt", "pos_course",
                  "pos_ff", "pos_ff_accel", "pos_u_min", "pos_filter_omega", "pos_filter_zeta",
                  "pos_shape", "pos_shape_omega", "pos_shape_max")
ADAPTATION_GAINS = ("att_freeze", "pos_freeze", "att_freeze_hold", "pos_freeze_hold")
# Switches of this law: 0 or 1 (att_cross: the model's sway and heave through the water).
FLAGS = ("obs_on", "obs_water", "obs_start", "obs_sea", "att_sliding", "att_adapt", "att_cross",
         "pos_sliding", "pos_adapt", "pos_course", "pos_ff", "pos_ff_accel", "pos_shape",
         "att_freeze", "pos_freeze")
GAIN_LAYOUT = Layout("gains[observer,attitude,position,adaptation]", tuple(
    gain_block(name, names, [f for f in FLAGS if f in names]) for name, names in (
        ("observer", OBSERVER_GAINS), ("attitude", ATTITUDE_GAINS),
        ("position", POSITION_GAINS), ("adaptation", ADAPTATION_GAINS))))


@cache
def layers(structure: str) -> dict[str, Layer]:
    """The corrected law's layers of a model structure (derived once per process)."""
    built = [
        controller.layers(structure)["plant"], current_observer.observer_layer(),
        current_observer.model_water_layer(),
        current_observer.flow_layer(), guidance.straight_flight_layer(), guidance.guidance_layer(),
        guidance.dive_fade_layer(), guidance.command_layer(), guidance.turn_rate_layer(),
        inverse.matrix_inverse_layer("position_inverse"),
        sliding.vector_sliding_layer("position_sliding", order=1),
        attitude.model_layer(structure), attitude.constraint_layer(),
        inverse.matrix_inverse_layer("attitude_inverse"),
        sliding.vector_sliding_layer("attitude_sliding", order=2),
        hold_layer(), sliding.freeze_layer(), sliding.projection_layer("adaptive_update"),
        euler_layer("update_corrected", EULER_LAYOUT.names),
    ]
    return {layer.name: layer for layer in built}


def sample(bk: Backend, structure: str, x: Any, delta: Any, flt: Any, cs: Any, ref_o: Any,
           gains: Any, loop: Any, T: Any, p: Any, measured: Any, steady: Any, t: Any,
           env: Any) -> dict[str, Any]:
    """One sample of the corrected AGDI at time t.

    x, delta: the plant state and gimbal angles; flt: the command filter (FILTER_LAYOUT);
    cs: this law's states (CS_LAYOUT); gains: this law's gains (GAIN_LAYOUT);
    loop: the loop settings, T their control period; measured: the NED velocity of the water
    at the vehicle as a water-track sensor measures it, steady: that measurement with the
    wave's encounter frequency notched out (derive/wave_filter.water_notch_layer); env: the
    water's settings (the sea state the water track's start may weigh). Returns
    the new command filter, held command, states, and the diagnostics it writes, keyed as
    z's blocks and entries.
    """
    L = layers(structure)

    def state(*names: str) -> Any:
        return bk.take(cs, CS_LAYOUT.indices(*names))

    def gain(*names: str) -> Any:
        return bk.take(gains, GAIN_LAYOUT.indices(*names))

    estimate = state("c_N", "c_E", "c_D")
    flow = bk.call(L["observer_flow"], current=estimate)["flow"]
    x_dot = bk.call(L["plant"], x=x, delta=delta, p=p, flow=flow)["x_dot"]
    obs = bk.call(L["current_observer"], x=x,
                  nu_hat=state("nu_hat_u", "nu_hat_v", "nu_hat_w"),
                  a=bk.take(x_dot, STATE_LAYOUT.indices("u", "v", "w")),
                  gains=gain("obs_L_v", "obs_L_c", "obs_on"))
    seen = bk.call(L["model_water"], t=t, x=x, estimate=estimate, measured=measured,
                   steady=steady, observed_rate=obs["current_dot"], loop=loop, env=env,
                   g=bk.take(p, PARAMETER_LAYOUT.indices("g")),
                   gains=gain("obs_water", "obs_L_m", "obs_start", "obs_sea", "obs_prior"))
    water = seen["water"]
    # outer loop; the feed-forward's change of speed: the model in straight flight through
    # the water the law sees (measured, orbital motion included; its own acceleration 0)
    straight = bk.call(L["straight_flight"], x=x, water=water)
    through = bk.call(L["plant"], x=straight["x_straight"], delta=straight["delta"], p=p,
                      flow=bk.call(L["observer_flow"], current=water)["flow"])["x_dot"]
    gd = bk.call(L["guidance"], x=x, u_dot=bk.take(through, STATE_LAYOUT.indices("u")),
                 ref=ref_o, current=estimate, water=water, turn=state("r_shown"), loop=loop,
                 gains=gain("pos_c3", "pos_course", "pos_ff_accel", "pos_u_min",
                            "pos_filter_omega", "pos_filter_zeta"))
    inv_o = bk.call(L["position_inverse"], A=gd["A"], nu=state("nu_pos"), e=gd["e"],
                    gains=gain("pos_gamma", "pos_nu_floor"))
    slide_o = bk.call(L["position_sliding"], e=gd["e"], e_dot=gd["e_dot"],
                      I=state("I_y", "I_z"), dsgi=inv_o["dsgi"], B=gd["B"],
                      C_hat=state("C_hat_y", "C_hat_z"), s_prev=state("s_y", "s_z"), T=T,
                      gains=gain("pos_c3", "pos_eta", "pos_lambda", "pos_k", "pos_leak",
                                 "pos_C_max", "pos_sliding", "pos_adapt"))
    cmd = bk.call(L["guidance_command"], x=x, u_o=slide_o["u"], B_rate=gd["B_rate"],
                  dsgi=inv_o["dsgi"], filter=flt, psi_track=gd["psi_track"],
                  psi_widen=gd["psi_widen"],
                  east_fade=bk.call(L["dive_fade"], e=gd["e"], e_dot=gd["e_dot"],
                                    near=gd["near"])["east_fade"], loop=loop,
                  gains=gain("pos_ff", "pos_filter_omega", "pos_filter_zeta"))
    # inner loop
    model = bk.call(L["attitude_model"], x=x, current=water, p=p, gains=gain("att_cross"))
    con = bk.call(L["attitude_constraint"], x=x, ref=cmd["ref_i"], A_r=model["A_r"],
                  B_r=model["B_r"], gains=gain("att_c1", "att_c2"))
    inv_i = bk.call(L["attitude_inverse"], A=con["A"], nu=state("nu_att"), e=con["e"],
                    gains=gain("att_gamma", "att_nu_floor"))
    slide_i = bk.call(L["attitude_sliding"], e=con["e"], e_dot=con["e_dot"],
                      I=state("I_theta", "I_psi"), dsgi=inv_i["dsgi"], B=con["B"],
                      C_hat=state("C_hat_theta", "C_hat_psi"),
                      s_prev=state("s_theta", "s_psi"), T=T,
                      gains=gain("att_c1", "att_c2", "att_eta", "att_lambda", "att_k",
                                 "att_leak", "att_C_max", "att_sliding", "att_adapt"))
    # the states over one period
    hold = bk.call(L["hold"], filter=flt, accel=cmd["accel"], u_i=slide_i["u"], loop=loop)
    rates = assemble(bk, EULER_LAYOUT, {
        ("nu_hat_u", "nu_hat_v", "nu_hat_w"): obs["nu_hat_dot"],
        ("c_N", "c_E", "c_D"): seen["current_dot"], "nu_att": inv_i["nu_dot"],
        ("I_theta", "I_psi"): slide_i["I_dot"], "nu_pos": inv_o["nu_dot"],
        ("I_y", "I_z"): slide_o["I_dot"]})
    moved = bk.call(L["update_corrected"], s=state(*EULER_LAYOUT.block_names), s_dot=rates,
                    loop=loop)["s_next"]
    freeze = bk.call(L["adaptation_freeze"],
                     limited_o=bk.vertcat(gd["limited"], cmd["limited"]), u_i=slide_i["u"],
                     delta_max=bk.take(loop, LOOP_LAYOUT.indices("delta_max")),
                     since=state("since_i", "since_o"), T=T,
                     gains=gain(*ADAPTATION_GAINS, "att_c2", "pos_c3"))
    turn = bk.call(L["turn_rate"], x=x, turn=state("r_shown"),
                   u_psi=bk.take(slide_i["u"], [1]), loop=loop)
    adapt_i = bk.call(L["adaptive_update"], C_hat=state("C_hat_theta", "C_hat_psi"),
                      growth=slide_i["growth"], leakage=slide_i["leakage"],
                      free=freeze["free_i"], T=T, C_max=gain("att_C_max"))
    adapt_o = bk.call(L["adaptive_update"], C_hat=state("C_hat_y", "C_hat_z"),
                      growth=slide_o["growth"], leakage=slide_o["leakage"],
                      free=freeze["free_o"], T=T, C_max=gain("pos_C_max"))
    return {
        "command": hold["delta_cmd"], "filter": hold["filter_next"],
        **{b: bk.take(moved, EULER_LAYOUT.indices(b)) for b in EULER_LAYOUT.block_names},
        ("C_hat_theta", "C_hat_psi"): adapt_i["C_hat_next"],
        ("C_hat_y", "C_hat_z"): adapt_o["C_hat_next"],
        ("s_theta", "s_psi"): slide_i["s"], ("s_y", "s_z"): slide_o["s"],
        ("dtheta_d", "dpsi_d"): cmd["u_o_limited"], ("theta_cmd", "psi_cmd"): cmd["cmd"],
        "dsgi_i": inv_i["delta"], "dsgi_o": inv_o["delta"],
        ("since_i", "since_o"): freeze["since_next"], "r_shown": turn["r_next"],
    }
