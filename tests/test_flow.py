"""The water: the plant in a current and in waves (derive/hydrodynamics.py, environment.py)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from derive import environment
from derive.eom import mass_matrix, state_derivative
from derive.kinematics import T1
from derive.symbols import DELTA, FLOW, MINV, PARAM, STATE, x, y

P = PARAM
RNG = np.random.default_rng(11)


def numeric_plant(params: dict) -> sp.Matrix:
    """The plant's state derivative with M^-1 and the parameters substituted."""
    m_num = np.array(mass_matrix().xreplace(params), dtype=float)
    inverse = dict(zip(MINV, np.linalg.inv(m_num).ravel(), strict=True))
    return state_derivative(with_flow=True).xreplace(inverse).xreplace(params)


def neutral_vehicle() -> dict:
    """Positive inertia, negative added-mass diagonals, no thrust, B = W, CG = CB = origin."""
    vals = {s: RNG.uniform(-1, 1) for s in P.values()}
    for name in ("m", "J_x", "J_y", "J_z", "rho", "g", "S_w", "CLa_w"):
        vals[P[name]] = RNG.uniform(1, 3)
    for name in ("X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot"):
        vals[P[name]] = -RNG.uniform(0.1, 1)
    for name in ("x_g", "y_g", "z_g", "x_b", "y_b", "z_b", "T_p", "K_prop"):
        vals[P[name]] = 0.0
    vals[P["B"]] = vals[P["m"]] * vals[P["g"]]
    return vals


def test_vehicle_drifting_with_a_uniform_current_feels_nothing():
    """At the water's velocity (nu = [T_1^T v_c; 0]), no thrust, neutral and trimmed: the body
    accelerations vanish, whatever the attitude and the current."""
    f = numeric_plant(neutral_vehicle())
    for _ in range(5):
        angles = RNG.uniform(-0.6, 0.6, 3)
        v_c = RNG.uniform(-0.5, 0.5, 3)
        rot = np.array(T1().xreplace(dict(zip(STATE[3:6], angles, strict=True))), dtype=float)
        nu = rot.T @ v_c
        state = dict(zip(STATE, [0, 0, 0, *angles, *nu, 0, 0, 0], strict=True))
        flow = dict(zip(FLOW, [*v_c, 0, 0, 0], strict=True))
        acc = np.array(f[6:, 0].xreplace({**state, **flow, **dict.fromkeys(DELTA, 0)}),
                       dtype=float)
        np.testing.assert_allclose(acc.ravel(), 0.0, atol=1e-12)


def test_neutral_body_accelerates_with_the_water():
    """Moving with uniformly accelerating water (nu_r = 0, omega = 0), a body with m = B/g
    takes the water's acceleration: added mass and Froude-Krylov forces together."""
    f = numeric_plant(neutral_vehicle())
    angles = RNG.uniform(-0.6, 0.6, 3)
    v_c, a_c = RNG.uniform(-0.5, 0.5, 3), RNG.uniform(-0.2, 0.2, 3)
    rot = np.array(T1().xreplace(dict(zip(STATE[3:6], angles, strict=True))), dtype=float)
    state = dict(zip(STATE, [0, 0, 0, *angles, *(rot.T @ v_c), 0, 0, 0], strict=True))
    flow = dict(zip(FLOW, [*v_c, *a_c], strict=True))
    acc = np.array(f[6:, 0].xreplace({**state, **flow, **dict.fromkeys(DELTA, 0)}),
                   dtype=float).ravel()
    np.testing.assert_allclose(acc[:3], rot.T @ a_c, atol=1e-12)
    np.testing.assert_allclose(acc[3:], 0.0, atol=1e-12)


def test_wave_field_is_a_linear_deep_water_wave():
    """The orbital velocity is divergence-free (the potential solves Laplace's equation with
    k = omega^2 / g) and its speed is a omega exp(-k z)."""
    t, depth = sp.symbols("t depth", real=True)
    phi = environment.wave_potential(t, depth)
    laplace = phi.diff(x, 2) + phi.diff(y, 2) + phi.diff(depth, 2)
    assert sp.simplify(laplace) == 0
    _, _, _, a, period, _, _ = environment.ENV
    omega = 2 * sp.pi / period
    k = omega**2 / P["g"]
    vel = sp.Matrix([phi.diff(x), phi.diff(y), phi.diff(depth)])
    gap = sp.lambdify(sorted(phi.free_symbols, key=str),
                      vel.dot(vel) - (a * omega * sp.exp(-k * depth)) ** 2)
    for _ in range(50):  # numerically: simplify needs about 30 s for this identity
        assert abs(gap(*RNG.uniform(0.5, 2.0, len(phi.free_symbols)))) < 1e-12


def _flow_layer() -> tuple:
    """The flow layer as a numeric function, its flat argument list and its inputs."""
    layer = environment.flow_layer()
    ins = layer.inputs
    args = [s for key in ins for s in ins[key]]
    return sp.lambdify(args, list(layer.outputs["flow"])), args, ins


def _random_point(args: list, ins: dict) -> np.ndarray:
    """Arguments of the flow layer drawn at random: a depth of 0-30 m, a period of 4-12 s,
    g = 9.81, the rest in [-1, 1]."""
    vals = RNG.uniform(-1, 1, len(args))
    vals[args.index(ins["x"][2])] = RNG.uniform(0, 30)   # depth
    vals[args.index(ins["env"][4])] = RNG.uniform(4, 12)  # period
    vals[args.index(ins["g"][0])] = 9.81
    return vals


def test_orbital_speed_squared_is_the_flow_layers_at_any_phase():
    """orbital_speed_squared (taken at phase 0) is a^2 w^2 exp(-2 k z) by hand and the
    squared orbital velocity of the flow layer at random positions and times."""
    depth = sp.Symbol("depth", real=True)
    _, _, _, a, period, _, _ = environment.ENV
    omega = 2 * sp.pi / period
    by_hand = (a * omega * sp.exp(-omega**2 / P["g"] * depth)) ** 2
    got = environment.orbital_speed_squared(depth)
    assert sp.simplify(got - by_hand) == 0
    flow, args, ins = _flow_layer()
    speed2 = sp.lambdify([depth, a, period, P["g"]], got)
    for _ in range(20):
        vals = _random_point(args, ins)
        vals[args.index(ins["env"][3])] = RNG.uniform(0.2, 2)  # amplitude
        for k in range(3):  # no current: the velocity is the orbital one
            vals[args.index(ins["env"][k])] = 0.0
        v = np.array(flow(*vals)[:3], dtype=float)
        want = speed2(vals[args.index(ins["x"][2])], vals[args.index(ins["env"][3])],
                      vals[args.index(ins["env"][4])], 9.81)
        assert v @ v == pytest.approx(want, rel=1e-12)


def test_flow_layer_acceleration_is_the_time_derivative():
    """The layer's water acceleration is the time derivative of its velocity at a fixed
    point (central differences), with the current added to the velocity only."""
    flow, args, ins = _flow_layer()
    i_t = args.index(ins["t"][0])
    h = 1e-5
    for _ in range(20):
        vals = _random_point(args, ins)
        plus, minus = vals.copy(), vals.copy()
        plus[i_t] += h
        minus[i_t] -= h
        fd = (np.array(flow(*plus))[:3] - np.array(flow(*minus))[:3]) / (2 * h)
        np.testing.assert_allclose(np.array(flow(*vals))[3:], fd, rtol=1e-6, atol=1e-9)
