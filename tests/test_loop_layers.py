"""The loop around the controllers against hand-written formulas: the command limits and
filter, the servo and its rate limit, the wave's phase, the pure-sign sliding branch in C,
and the VM kernels run end to end."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from agdi import driver, scenario, vehicle
from agdi import kernels as kn
from derive import closed_loop, controller, environment
from derive.layers import NumpyBackend
from derive.symbols import RING_WING

ROOT = Path(__file__).resolve().parent.parent
LOOP = closed_loop.LOOP_LAYOUT
BK = NumpyBackend()


def loop_values(**values: float) -> np.ndarray:
    base = {"T_c": 0.1, "delta_max": 0.26, "gimbal_rate": 0.35, "servo_tau": 0.1,
            "theta_max": 0.5, "dive_max": 0.5, "psi_max": 0.8, "psi_widen": 0.0,
            "psi_widen_rate": 0.0, "psi_dive": 0.0,
            "dtheta_max": 0.3, "dpsi_max": 0.6, "filter_omega": 1.0, "filter_zeta": 1.0,
            "wave_filter": 0.0, "wave_filter_width": 0.3, "wave_filter_depth": 0.1, "law": 0.0}
    base.update(values)
    return np.array([base[n] for n in LOOP.names])


def state(**values: float) -> np.ndarray:
    names = [str(s) for s in closed_loop.STATE]
    return np.array([values.get(n, 0.0) for n in names])


def test_command_limits_each_increment_and_angle_by_its_own_bound():
    """theta_d = clip(theta + clip(dtheta, dtheta_max), theta_max), and likewise for psi with
    their own bounds: four distinct limits, each binding in turn."""
    layer = closed_loop.layers()["command"]
    loop = loop_values(theta_max=0.5, psi_max=0.8, dtheta_max=0.3, dpsi_max=0.6)
    cases = [  # (theta, psi, u_dtheta, u_dpsi) -> (cmd_theta, cmd_psi, limited increments)
        ((0.0, 0.0, 2.0, -2.0), (0.3, -0.6, 0.3, -0.6)),    # the increment bounds bind
        ((0.4, 0.5, 0.2, 0.5), (0.5, 0.8, 0.2, 0.5)),      # the attitude bounds bind
        ((-0.1, 0.1, 0.05, -0.02), (-0.05, 0.08, 0.05, -0.02)),  # nothing binds
    ]
    for (th, ps, u_th, u_ps), (c_th, c_ps, l_th, l_ps) in cases:
        out = BK.call(layer, x=state(theta=th, psi=ps), u_o=[u_th, u_ps],
                      filter=np.zeros(4), loop=loop)
        np.testing.assert_allclose(out["cmd"], [c_th, c_ps], rtol=1e-14)
        np.testing.assert_allclose(out["u_o_limited"], [l_th, l_ps], rtol=1e-14)


def test_command_filter_is_a_critically_damped_second_order_model():
    """x_f'' = w^2 (cmd - x_f) - 2 zeta w x_f', and over a period the filter moves exactly for
    the held acceleration: x_f + T x_f' + T^2/2 x_f'', x_f' + T x_f''."""
    L = closed_loop.layers()
    command, hold, update = L["command"], L["hold"], L["update_printed"]
    w, zeta, T = 0.7, 0.8, 0.2
    loop = loop_values(filter_omega=w, filter_zeta=zeta, T_c=T)
    flt = np.array([0.1, -0.2, 0.03, 0.05])  # theta_f, psi_f, and their rates
    out = BK.call(command, x=state(), u_o=[0.2, 0.1], filter=flt, loop=loop)
    cmd = out["cmd"]
    accel = w**2 * (cmd - flt[:2]) - 2 * zeta * w * flt[2:]
    np.testing.assert_allclose(out["accel"], accel, rtol=1e-14)
    np.testing.assert_allclose(out["ref_i"], [*flt, *accel], rtol=1e-14)
    n_i, n_o = len(controller.INNER_STATES), len(controller.OUTER_STATES)
    new = BK.call(hold, filter=flt, accel=accel, u_i=[0.5, -0.1], loop=loop)
    np.testing.assert_allclose(new["filter_next"], [*(flt[:2] + T * flt[2:] + T**2 / 2 * accel),
                                                    *(flt[2:] + T * accel)], rtol=1e-14)
    np.testing.assert_allclose(new["delta_cmd"], [0.26, -0.1])  # saturated at delta_max
    states = BK.call(update, s=np.ones(n_i + n_o), s_dot=[*[2.0] * n_i, *[-1.0] * n_o],
                     loop=loop)["s_next"]
    np.testing.assert_allclose(states, [*[1 + T * 2.0] * n_i, *[1 - T] * n_o])  # Euler over T


def test_servo_is_a_rate_limited_first_order_lag():
    """delta' = clip((cmd - delta) / tau, +-rate), per axis."""
    servo = closed_loop.layers()["actuator"]
    loop = loop_values(servo_tau=0.3, gimbal_rate=0.2)
    out = BK.call(servo, delta=[0.0, 0.1], cmd=[0.03, -0.5], loop=loop)["delta_dot"]
    np.testing.assert_allclose(out, [0.03 / 0.3, -0.2], rtol=1e-14)


def test_compiled_advance_moves_the_gimbal_at_its_rate_limit():
    """In C, one RK4 step of 0.1 s towards a far command moves the gimbal by rate * dt
    exactly (the limited rate is constant over the step); a near command by the lag, as
    RK4 integrates it: 1 - R(-dt/tau), R(h) = 1 + h + h^2/2 + h^3/6 + h^4/24."""
    k = kn.load_kernels(RING_WING)
    sc = scenario.load(ROOT / "scenarios" / "staircase.toml", ["time.duration=1"])
    _, inp, _ = scenario.build(sc, k)
    z_layout = k.contract.layout("z")
    z = inp.z0.copy()
    z[z_layout.indices("command")] = [0.2, 0.001]
    loop = loop_values(servo_tau=0.1, gimbal_rate=0.35)
    out = np.asarray(k.functions["advance"](z, 0.0, 0.1, loop, inp.env, inp.p_plant)).ravel()
    moved = out[z_layout.indices("actuator")]
    assert moved[0] == pytest.approx(0.035, rel=1e-12)
    h = -0.1 / 0.1
    assert moved[1] == pytest.approx(0.001 * (1 - (1 + h + h**2 / 2 + h**3 / 6 + h**4 / 24)),
                                     rel=1e-12)


def test_wave_phase_and_direction():
    """At the origin, t = 0, at the surface, the wave's orbital velocity is
    a w (cos(beta) cos(phase), sin(beta) cos(phase), -sin(phase)) on top of the current."""
    flow = environment.flow_layer()
    a, period, beta, phase = 0.8, 9.0, math.radians(75), math.radians(33)
    w = 2 * math.pi / period
    values = {"current_N": 0.1, "current_E": -0.2, "current_D": 0.03, "wave_amplitude": a,
              "wave_period": period, "wave_direction": beta, "wave_phase": phase}
    env = np.array([values[n] for n in environment.ENV_NAMES])
    out = BK.call(flow, t=[0.0], x=state(), env=env, g=[9.81])["flow"]
    want = [0.1 + a * w * math.cos(beta) * math.cos(phase),
            -0.2 + a * w * math.sin(beta) * math.cos(phase),
            0.03 - a * w * math.sin(phase)]
    np.testing.assert_allclose(out[:3], want, rtol=1e-12)


def test_pure_sign_sliding_branch_in_c():
    """boundary = 0 selects sign(s) in (61): the compiled inner kernel equals the lambdified
    layers there, and the sliding term is C A* sign(s)."""
    k = kn.load_kernels(RING_WING)
    veh = vehicle.load_vehicle("mbari", k.contract.plant_parameters)
    p = kn.parameter_vector(k, veh.params)
    gains = scenario.defaults()["controller"]
    gains.update(boundary_i=0.0, eta_i=0.05, sliding_on_i=1.0)
    g = np.array([gains[n] for n in controller.GAIN_NAMES])
    L = controller.layers(RING_WING)
    x = state(u=1.5, theta=0.1, psi=-0.2, q=0.02, r=-0.01, z=10.0)
    args = dict(x=x, delta=np.array([0.01, -0.02]),
                ref=np.array([0.2, 0.1, 0.0, 0.0, 0.0, 0.0]),
                cs=np.array([0.01, 0.0, 1e-3, 0.0, 0.5]), gains=g, p=p)
    c_out = k.functions["inner"](**args)
    want = controller.inner_control(BK, L, args["x"], args["delta"], args["ref"], args["cs"],
                                    g, p)
    np.testing.assert_allclose(np.asarray(c_out["u"]).ravel(), want["u"], rtol=1e-12)
    gains["sliding_on_i"] = 0.0
    g0 = np.array([gains[n] for n in controller.GAIN_NAMES])
    u_eq = np.asarray(k.functions["inner"](**{**args, "gains": g0})["u"]).ravel()
    s = float(np.asarray(c_out["s"]).ravel()[0])
    slide = np.asarray(c_out["u"]).ravel() - u_eq
    # C = ||u_eq|| C_hat + eta with C_hat = 0 here, A* = A^T / (A A^T + nu) (56), nu = 1e-3:
    # the term is -eta A* sign(s)
    A = np.asarray(c_out["A"]).ravel()
    a_star = A / (A @ A + 1e-3)
    assert abs(s) > 0 and np.linalg.norm(a_star) > 0
    np.testing.assert_allclose(slide, -0.05 * np.sign(s) * a_star, rtol=1e-10)


def test_vm_kernels_run_a_scenario_like_the_compiled_ones():
    """The whole staircase's first minute on the CasADi VM equals the compiled run."""
    sc = scenario.load(ROOT / "scenarios" / "staircase.toml", ["time.duration=60"])
    compiled = kn.load_kernels(RING_WING)
    vm = kn.load_kernels(RING_WING, mode="vm")
    _, inp, _ = scenario.build(sc, compiled)
    a, b = driver.run(compiled, inp), driver.run(vm, inp)
    assert vm.mode == "vm" and a.stopped is None and b.stopped is None
    scale = np.maximum(np.abs(a.z), 1.0)
    assert np.max(np.abs(a.z - b.z) / scale) < 1e-9
