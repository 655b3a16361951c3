"""The cascaded PID baseline (derive/pid.py): its law typed by hand, its signs against the
derived control effectiveness of both vehicles."""

from __future__ import annotations

import numpy as np
import pytest

from agdi import kernels as kn
from agdi import vehicle
from derive import attitude, pid
from derive.layers import NumpyBackend

BK = NumpyBackend()
RNG = np.random.default_rng(77)
GAINS = dict(zip(pid.GAIN_NAMES, [0.07, 0.003, 1.3, 0.2, 0.6, 9.0, 0.8, 4.0, 1.2, 0.15,
                                  0.5, 2.0, 1.0], strict=True))
LIMITS = np.radians([30.0, 45.0, 15.0])


def hand_pid(x, ref, states, g, lim):
    """The law of derive/pid.py's docstring, typed by hand."""
    theta_max, psi_max, delta_max = lim
    U = np.linalg.norm(x[6:9])
    e_y, e_z = x[1] - ref[0], x[2] - ref[1]
    I_z, I_theta, y_int, I_psi = states
    theta_ff = -np.arcsin(np.clip(ref[3] / U, -np.sin(theta_max), np.sin(theta_max)))
    theta_free = theta_ff + g["pid_kp_z"] * e_z + I_z
    theta_d = np.clip(theta_free, -theta_max, theta_max)
    chi = np.arcsin(np.clip(ref[2] / U, -np.sin(psi_max), np.sin(psi_max)))
    shifted = e_y + g["pid_los_sigma"] * y_int
    psi_d = chi + np.clip(-np.arctan(shifted / g["pid_los_delta"]), -psi_max, psi_max)
    y_int_dot = (g["pid_los_delta"] * e_y / (shifted**2 + g["pid_los_delta"] ** 2)
                 if abs(e_y) <= g["pid_los_band"] else 0.0)
    e_theta = theta_d - x[4]
    e_psi = (psi_d - x[5] + np.pi) % (2 * np.pi) - np.pi
    pitch_free = g["pid_kp_theta"] * e_theta - g["pid_kd_theta"] * x[10] + I_theta
    yaw_free = g["pid_kp_psi"] * e_psi - g["pid_kd_psi"] * x[11] + I_psi
    pitch, yaw = (np.clip(v, -delta_max, delta_max) for v in (pitch_free, yaw_free))
    t = g["pid_t_aw"]
    rates = [g["pid_ki_z"] * e_z + (theta_d - theta_free) / t,
             g["pid_ki_theta"] * e_theta + (pitch - pitch_free) / t, y_int_dot,
             g["pid_ki_psi"] * e_psi + (yaw - yaw_free) / t]
    return np.array([pitch, -yaw]), np.array(rates), np.array([theta_d, psi_d])


@pytest.mark.parametrize("far", [False, True])
def test_pid_layer_is_the_cascade(far):
    """Near the reference (unlimited, integrating) and far from it (limited, anti-windup)."""
    layer = pid.pid_layer()
    for _ in range(5):
        x = np.concatenate([RNG.uniform(-5, 5, 3), RNG.uniform(-0.3, 0.3, 3),
                            [RNG.uniform(1.2, 1.8)], RNG.uniform(-0.1, 0.1, 5)])
        offset = RNG.uniform(-60, 60, 2) if far else RNG.uniform(-2, 2, 2)
        ref = np.concatenate([x[1:3] + offset, RNG.uniform(-0.3, 0.3, 4)])
        states = RNG.uniform(-0.1, 0.1, 4)
        g = np.array([GAINS[n] for n in pid.GAIN_NAMES])
        out = BK.call(layer, x=x, ref=ref, states=states, limits=LIMITS, gains=g)
        cmd, rates, attitude_cmd = hand_pid(x, ref, states, GAINS, LIMITS)
        np.testing.assert_allclose(out["delta_cmd"], cmd, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(out["states_dot"], rates, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(out["attitude_cmd"], attitude_cmd, rtol=1e-12)


@pytest.mark.parametrize("name", ["mbari", "remus"])
def test_pid_signs_match_the_derived_control_effectiveness(name):
    """The PID's fixed signs (delta_theta > 0 pitches the nose up, delta_psi > 0 yaws it to
    port) are those of the derived B_r of each vehicle at cruise: q' rises with
    delta_theta, r' falls with delta_psi, and the cross terms are small."""
    k = kn.load_kernels(vehicle.read_vehicle_file(name)["structure"])
    veh = vehicle.load_vehicle(name, k.contract.plant_parameters)
    x = np.zeros(12)
    x[6] = 1.5
    B_r = BK.call(attitude.model_layer(veh.structure), x=x, current=np.zeros(3),
                  p=kn.parameter_vector(k, veh.params), gains=[1.0])["B_r"].reshape(2, 2)
    assert B_r[0, 0] > 0 and B_r[1, 1] < 0
    assert abs(B_r[0, 1]) + abs(B_r[1, 0]) < 0.01 * abs(B_r[0, 0])
