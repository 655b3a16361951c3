"""The cascaded PID autopilot: the baseline every AGDI law is compared with.

Two decoupled cascades, the usual AUV autopilot (Fossen 2011, ch. 12 and 15):
- depth PI -> pitch PID -> delta_theta: theta_d = theta_ff + k_pz e_z + I_z, with
  e_z = z - z_d (too deep: nose up) and the flight-path feed-forward
  theta_ff = -asin(z_d' / U) of the reference's descent rate;
  delta_theta = k_pt (theta_d - theta) - k_dt q + I_theta;
- integral line of sight -> heading PID -> delta_psi (Borhaug, Pavlov and Pettersen 2008):
  psi_d = chi_p - atan((e_y + sigma y_int) / Delta), y_int' = Delta e_y / ((e_y +
  sigma y_int)^2 + Delta^2) while |e_y| <= band (conditional integration: the integral
  does not wind up across a large step), e_y = y - y_d, with the path angle
  chi_p = asin(y_d' / U) of the reference's lateral rate (the track runs north, x is
  free); the integral holds the crab
  angle of a cross current; then the yaw effort k_pp e_psi - k_dp r + I_psi, e_psi =
  psi_d - psi wrapped to (-pi, pi], turns the nose to starboard, and delta_psi is minus it:
  in both model structures a positive delta_theta pitches the nose up and a positive
  delta_psi yaws it to port (docs/derivation.md; tests/test_pid.py checks the signs against
  the derived B_r of each vehicle).
Limits: theta_d to +-theta_max, psi_d to chi_p +-psi_max (about the track), the deflections
to +-delta_max. Anti-windup by back-calculation: each integral contribution I moves with
k_i e + (limited - unlimited) / t_aw, so it stops growing while its output is limited.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import sympy as sp

from derive.discrete import FILTER_LAYOUT, LOOP_LAYOUT, clip, euler_layer
from derive.layers import Backend, Layer, assemble, column
from derive.outer_loop import REF_O, X_OD, X_OD_DOT
from derive.ports import Layout, block, gain_block
from derive.symbols import STATE, STATE_LAYOUT, psi, q, r, theta, u, v, w, y, z

# The integrators in z: the depth and pitch integral contributions [rad], the ILOS
# integral y_int (its rate is dimensionless, sigma y_int is metres) and the heading one.
CS_LAYOUT = Layout("cs_pid", (block("pid", ("pid_I_z", "pid_I_theta", "pid_y_int",
                                             "pid_I_psi"), ("rad", "rad", "s", "rad")),))
STATES = CS_LAYOUT.names
GAIN_NAMES = ("pid_kp_z", "pid_ki_z", "pid_kp_theta", "pid_ki_theta", "pid_kd_theta",
              "pid_los_delta", "pid_los_sigma", "pid_los_band", "pid_kp_psi", "pid_ki_psi",
              "pid_kd_psi", "pid_t_aw", "pid_ff")
FLAGS = ("pid_ff",)
GAIN_LAYOUT = Layout("gains[pid]", (gain_block("pid", GAIN_NAMES, FLAGS),))
LIMITS = ("theta_max", "psi_max", "delta_max")


def feed_forward_angle(rate: sp.Expr, speed: sp.Expr, bound: sp.Expr) -> sp.Expr:
    """asin(rate / speed), the ratio limited to +-sin(bound): the angle of the velocity
    vector that gives the reference's rate across the track at the vehicle's speed."""
    return sp.asin(clip(rate / speed, sp.sin(bound)))


def pid_layer() -> Layer:
    """Attitude commands, deflections and the integrators' rates of the cascaded PID."""
    g = dict(zip(GAIN_NAMES, column(*GAIN_NAMES), strict=True))
    s = dict(zip(STATES, column(*STATES), strict=True))
    lim = dict(zip(LIMITS, column(*LIMITS), strict=True))
    speed = sp.sqrt(u**2 + v**2 + w**2)
    e_y, e_z = y - X_OD[0], z - X_OD[1]
    # depth PI -> theta_d
    theta_ff = g["pid_ff"] * -feed_forward_angle(X_OD_DOT[1], speed, lim["theta_max"])
    theta_free = theta_ff + g["pid_kp_z"] * e_z + s["pid_I_z"]
    theta_d = clip(theta_free, lim["theta_max"])
    # integral line of sight -> psi_d, limited about the track
    chi_p = g["pid_ff"] * feed_forward_angle(X_OD_DOT[0], speed, lim["psi_max"])
    delta_los, sigma = g["pid_los_delta"], g["pid_los_sigma"]
    shifted = e_y + sigma * s["pid_y_int"]
    psi_d = chi_p + clip(-sp.atan(shifted / delta_los), lim["psi_max"])
    y_int_dot = sp.Piecewise((delta_los * e_y / (shifted**2 + delta_los**2),
                              sp.Abs(e_y) <= g["pid_los_band"]), (0, True))
    # attitude PIDs -> deflections
    e_theta = theta_d - theta
    e_psi = sp.atan2(sp.sin(psi_d - psi), sp.cos(psi_d - psi))
    pitch_free = g["pid_kp_theta"] * e_theta - g["pid_kd_theta"] * q + s["pid_I_theta"]
    yaw_free = g["pid_kp_psi"] * e_psi - g["pid_kd_psi"] * r + s["pid_I_psi"]
    pitch, yaw = clip(pitch_free, lim["delta_max"]), clip(yaw_free, lim["delta_max"])
    t_aw = g["pid_t_aw"]
    rates = sp.Matrix([
        g["pid_ki_z"] * e_z + (theta_d - theta_free) / t_aw,
        g["pid_ki_theta"] * e_theta + (pitch - pitch_free) / t_aw,
        y_int_dot,
        g["pid_ki_psi"] * e_psi + (yaw - yaw_free) / t_aw,
    ])
    return Layer(
        "pid", {"x": sp.Matrix(STATE), "ref": REF_O, "states": column(*STATES),
                "limits": column(*LIMITS), "gains": column(*GAIN_NAMES)},
        {"delta_cmd": sp.Matrix([pitch, -yaw]), "states_dot": rates,
         "attitude_cmd": sp.Matrix([theta_d, psi_d])},
    )


@cache
def layers() -> dict[str, Layer]:
    """The PID layer and its integrator update (derived once per process)."""
    built = [pid_layer(), euler_layer("update_pid", STATES)]
    return {layer.name: layer for layer in built}


def sample(bk: Backend, x: Any, cs: Any, ref_o: Any, gains: Any, loop: Any) -> dict[str, Any]:
    """One PID sample: the held deflections, the integrators after one period (forward
    Euler) and the attitude command, keyed as z's blocks and entries. The command filter's
    states show the attitude command (the PID has no filter). The PID needs no model.
    x: the plant state; cs: CS_LAYOUT; gains: GAIN_LAYOUT; loop: the loop settings."""
    L = layers()
    out = bk.call(L["pid"], x=x, ref=ref_o, states=cs,
                  limits=bk.take(loop, LOOP_LAYOUT.indices(*LIMITS)), gains=gains)
    states = bk.call(L["update_pid"], s=cs, s_dot=out["states_dot"], loop=loop)["s_next"]
    attitude = bk.take(x, STATE_LAYOUT.indices("theta", "psi"))
    return {"command": out["delta_cmd"], "pid": states,
            ("theta_cmd", "psi_cmd"): out["attitude_cmd"],
            ("dtheta_d", "dpsi_d"): out["attitude_cmd"] - attitude,
            "filter": assemble(bk, FILTER_LAYOUT, {("theta_f", "psi_f"): out["attitude_cmd"],
                                                   ("theta_f_dot", "psi_f_dot"):
                                                       bk.vertcat(0.0, 0.0)})}
