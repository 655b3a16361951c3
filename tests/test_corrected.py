"""The corrected AGDI (docs/derivation.md, section 4): each derived layer against formulas
typed by hand, and the discrete adaptive law's boundedness."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from agdi import kernels as kn
from agdi import vehicle
from agdi.packing import by_name
from derive import attitude, current_observer, guidance, inner_loop, inverse, sliding
from derive.discrete import LOOP_LAYOUT
from derive.environment import ENV_LAYOUT
from derive.eom import plant_layer
from derive.layers import NumpyBackend
from derive.rigid_body import rigid_body_coriolis
from derive.symbols import MINV, RING_WING, STATE_LAYOUT, STRUCTURES, w

RNG = np.random.default_rng(909)
BK = NumpyBackend()


def _p(name: str) -> np.ndarray:
    k = kn.load_kernels(vehicle.read_vehicle_file(name)["structure"])
    return kn.parameter_vector(k, vehicle.load_vehicle(name, k.contract.plant_parameters).params)


@pytest.fixture(scope="module")
def p_mbari() -> np.ndarray:
    return _p("mbari")


def loop_settings(theta_max: float, psi_max: float, dive_max: float | None = None
                  ) -> np.ndarray:
    """The loop vector by name: 10 Hz, +-15 deg, the attitude limits given (the dive limit
    theta_max unless given)."""
    return by_name(LOOP_LAYOUT, {"T_c": 0.1, "delta_max": 0.26, "gimbal_rate": 0.35,
                                 "servo_tau": 0.1, "theta_max": theta_max, "psi_max": psi_max,
                                 "dive_max": theta_max if dive_max is None else dive_max,
                                 "dtheta_max": theta_max, "dpsi_max": psi_max,
                                 "filter_omega": 1.0, "filter_zeta": 1.0})


def random_state() -> np.ndarray:
    x = np.zeros(12)
    x[:3] = RNG.uniform(-20, 20, 3)
    x[3:6] = RNG.uniform(-0.3, 0.3, 3)
    x[6] = RNG.uniform(1.0, 2.0)
    x[7:12] = RNG.uniform(-0.15, 0.15, 5)
    return x


def test_water_model_in_still_water_is_the_printed_laws_model(p_mbari):
    """With no current and the whole sway and heave through the water (cross = 1), A_r, B_r
    of the corrected model are those of the printed law's derived model (10)."""
    corrected, printed = attitude.model_layer(RING_WING), inner_loop.model_layer(RING_WING)
    for _ in range(5):
        x = random_state()
        a = BK.call(corrected, x=x, current=np.zeros(3), p=p_mbari, gains=[1.0])
        b = BK.call(printed, x=x, delta=np.zeros(2), x_rd=np.zeros(2), p=p_mbari, gains=[0.0])
        np.testing.assert_allclose(a["A_r"], b["A_r"], rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(a["B_r"], b["B_r_derived"], rtol=1e-12, atol=1e-14)


def test_water_model_is_the_plant_in_that_current(p_mbari):
    """cross = 1: A_r + B_r delta is the plant's [q, r]' in a steady current c, to first
    order in delta (the ring-wing thrust is exact in sin/cos)."""
    model, plant = attitude.model_layer(RING_WING), plant_layer(RING_WING)
    for _ in range(5):
        x, c = random_state(), RNG.uniform(-0.5, 0.5, 3)
        delta = RNG.uniform(-1, 1, 2) * 1e-4
        m = BK.call(model, x=x, current=c, p=p_mbari, gains=[1.0])
        x_dot = BK.call(plant, x=x, delta=delta, p=p_mbari,
                        flow=np.concatenate([c, np.zeros(3)]))["x_dot"]
        predicted = m["A_r"] + m["B_r"].reshape(2, 2) @ delta
        np.testing.assert_allclose(predicted, x_dot[10:12], rtol=0, atol=1e-10)


@pytest.mark.parametrize("structure", STRUCTURES)
def test_model_along_the_body_axis_ignores_sway_and_heave_through_water(structure):
    """cross = 0: the heave w enters A_r through the rigid-body (inertial) terms only; the
    hydrodynamic moments see the flight along the body axis through the water."""
    A_r, _ = attitude.water_relative_model(structure)
    A_r0 = A_r.subs(attitude.CROSS, 0)
    inertial = (MINV[4:6, :] * -rigid_body_coriolis()).diff(w)
    assert sp.simplify(sp.expand(A_r0.diff(w) - inertial)) == sp.zeros(2, 1)


def test_attitude_constraint_is_per_axis(p_mbari):
    """A = H B_r and B = x_id'' - H' x_r - H A_r - c_1 e' - c_2 e, e = x_i - x_id, with H of
    (9) and H' typed by hand (tests/test_inner_loop.py)."""
    from test_inner_loop import hand_H, hand_H_dot

    layer = attitude.constraint_layer()
    syms = [s for s in (*sp.Matrix(inner_loop.STATE_COL),)]
    H_f = sp.lambdify(syms, hand_H())
    Hd_f = sp.lambdify(syms, hand_H_dot())
    for _ in range(5):
        x, ref = random_state(), RNG.uniform(-0.3, 0.3, 6)
        A_r, B_r = RNG.uniform(-0.2, 0.2, 2), RNG.uniform(-1, 1, 4)
        c = RNG.uniform(0.5, 3, 2)
        out = BK.call(layer, x=x, ref=ref, A_r=A_r, B_r=B_r, gains=c)
        H, Hd = np.array(H_f(*x), float), np.array(Hd_f(*x), float)
        e = x[4:6] - ref[0:2]
        e_dot = H @ x[10:12] - ref[2:4]
        B = ref[4:6] - Hd @ x[10:12] - H @ A_r - c[0] * e_dot - c[1] * e
        np.testing.assert_allclose(out["A"], (H @ B_r.reshape(2, 2)).ravel(), rtol=1e-12)
        np.testing.assert_allclose(out["e_dot"], e_dot, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(out["B"], B, rtol=1e-12, atol=1e-14)


def test_guidance_along_the_course():
    """course = 1: N = [U c_theta s_psi + c_E, -U s_theta + c_D] and
    M = [[-P s_theta s_psi, P c_theta c_psi], [-P c_theta, 0]], U = u - (T_1^T v_w)_u with
    v_w the water at the vehicle and c the steady current, P = max(U, u_min) the planned
    surge; the demand limited to |[P, v_r, w_r]| sin(limit) about c, `limited` 1 on a
    clipped axis; psi_t = asin((y_d' - c_E) / |[P, v_r, w_r]|);
    B_o' = x_od'' - c_3 e_o' - a [c_theta s_psi, -s_theta] u' on an axis within its bound
    (the rate of N at fixed attitude for the change of speed u'), 0 on a clipped one."""
    layer = guidance.guidance_layer()
    loop = loop_settings(np.radians(30), np.radians(45))
    theta_max, psi_max = (loop[LOOP_LAYOUT.index(n)] for n in ("theta_max", "psi_max"))
    for big, slow in ((False, False), (True, False), (False, True), (True, True)):
        x, c, water = random_state(), RNG.uniform(-0.3, 0.3, 3), RNG.uniform(-0.6, 0.6, 3)
        ref = np.concatenate([x[1:3] + (RNG.uniform(-50, 50, 2) if big else
                                        RNG.uniform(-0.5, 0.5, 2)), RNG.uniform(-0.2, 0.2, 4)])
        c3, a, u_dot = 0.2, RNG.uniform(0.5, 1.5), RNG.uniform(-0.1, 0.1)
        th, ps = x[4], x[5]
        T1 = np.array(sp.lambdify([sp.Symbol("phi", real=True), sp.Symbol("theta", real=True),
                                   sp.Symbol("psi", real=True)],
                                  guidance.T1())(x[3], th, ps), float)
        nu_r = x[6:9] - T1.T @ water
        U = nu_r[0]
        # the floor above the surge through the water (slow) or below it
        u_min = U + (0.4 if slow else -0.4)
        out = BK.call(layer, x=x, u_dot=[u_dot], turn=[0.0],
                      ref=ref, current=c, water=water, loop=loop,
                      gains=[c3, 1.0, a, u_min, 0.5, 1.0])
        P = max(U, u_min)
        N = np.array([U * np.cos(th) * np.sin(ps) + c[1], -U * np.sin(th) + c[2]])
        M = np.array([[-P * np.sin(th) * np.sin(ps), P * np.cos(th) * np.cos(ps)],
                      [-P * np.cos(th), 0.0]])
        speed = np.linalg.norm([P, nu_r[1], nu_r[2]])
        demand = ref[2:4] - c3 * (x[1:3] - ref[0:2])
        lim = speed * np.sin([psi_max, theta_max])
        limited = c[1:3] + np.clip(demand - c[1:3], -lim, lim)
        np.testing.assert_allclose(out["A"], M.ravel(), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(out["B"], limited - N, rtol=1e-12, atol=1e-14)
        assert np.any(np.abs(demand - c[1:3]) > lim) == big
        np.testing.assert_array_equal(out["limited"], np.abs(demand - c[1:3]) > lim)
        e_dot = N - ref[2:4]
        np.testing.assert_allclose(out["e_dot"], e_dot, rtol=1e-12, atol=1e-14)
        N_rate = np.array([np.cos(th) * np.sin(ps), -np.sin(th)]) * u_dot
        rate = np.where(np.abs(demand - c[1:3]) <= lim, ref[4:6] - c3 * e_dot - a * N_rate, 0.0)
        np.testing.assert_allclose(out["B_rate"], rate, rtol=1e-12, atol=1e-14)
        psi_t = np.arcsin(np.clip((ref[2] - c[1]) / speed, -np.sin(psi_max), np.sin(psi_max)))
        np.testing.assert_allclose(out["psi_track"], [psi_t], rtol=1e-12)


def test_heading_widening_towards_the_path_fades_out_near_the_level():
    """heading_widening (loop.psi_widen_deg): the limit about psi_t widened towards the
    path's heading by min(|psi_t|, widen_max) on that side only, wholly at |e_y| >= 2 near,
    not at all at |e_y| <= near, linearly between (near = U sin(psi_max) / c_3), whatever
    the sign of e_y; from the guidance layer, with near from the run's speed and c_3."""
    e_y, psi_t, near, w = sp.symbols("e_y psi_t near w", real=True)
    f = sp.lambdify([e_y, psi_t, near, w], guidance.heading_widening(e_y, psi_t, near, w))
    cap = np.radians(8.0)
    for e, fade in ((0.0, 0.0), (7.0, 0.0), (-10.5, 0.5), (10.5, 0.5), (14.0, 1.0),
                    (-25.0, 1.0)):
        # a current helping east (psi_t < 0): the upper side widens, by |psi_t| or the cap
        np.testing.assert_allclose(np.ravel(f(e, -0.1, 7.0, cap)), [0.0, 0.1 * fade],
                                   rtol=1e-14, atol=0)
        np.testing.assert_allclose(np.ravel(f(e, -0.3, 7.0, cap)), [0.0, cap * fade],
                                   rtol=1e-14, atol=0)
        np.testing.assert_allclose(np.ravel(f(e, 0.3, 7.0, cap)), [cap * fade, 0.0],
                                   rtol=1e-14, atol=0)
        np.testing.assert_allclose(np.ravel(f(e, 0.3, 7.0, 0.0)), [0.0, 0.0], atol=0)
    layer = guidance.guidance_layer()
    loop = by_name(LOOP_LAYOUT, {"theta_max": np.radians(30.0), "dive_max": np.radians(30.0),
                                 "psi_max": np.radians(45.0), "psi_widen": cap})
    x = np.zeros(12)
    x[6] = 1.5  # 1.5 m/s through the water, level, heading north; a 0.2 m/s current east
    c3, current = 0.15, np.array([0.0, 0.2, 0.0])
    near = 1.5 * np.sin(np.radians(45.0)) / c3
    for e in (0.5 * near, 1.5 * near, 3.0 * near):
        ref = np.array([-e, 0.0, 0.0, 0.0, 0.0, 0.0])  # the level e metres east
        out = BK.call(layer, x=x, u_dot=[0.0], turn=[0.0],
                      ref=ref, current=current, water=np.zeros(3),
                      loop=loop, gains=[c3, 1.0, 1.0, 0.5, 0.5, 1.0])
        psi_t = np.arcsin(-0.2 / 1.5)
        fade = min(1.0, max(0.0, (e - near) / near))
        np.testing.assert_allclose(out["psi_widen"], [0.0, min(-psi_t, cap) * fade],
                                   rtol=1e-12, atol=1e-15)
        # near, and the dive fade's lead 2 zeta c_3 / omega (no gate: the whole lead)
        np.testing.assert_allclose(out["near"], [near, 2 * 1.0 * c3 / 0.5], rtol=1e-12)
    # the gate (loop.psi_widen_rate_deg_s) scales the cap: none before the vehicle has
    # shown the rate, half at 0.95 of it, whole at it
    gated = loop.copy()
    gated[LOOP_LAYOUT.index("psi_widen_rate")] = 0.1
    ref = np.array([-3.0 * near, 0.0, 0.0, 0.0, 0.0, 0.0])
    for shown, share in ((0.0, 0.0), (0.09, 0.0), (0.095, 0.5), (0.1, 1.0), (0.3, 1.0)):
        out = BK.call(layer, x=x, u_dot=[0.0], turn=[shown], ref=ref, current=current,
                      water=np.zeros(3), loop=gated, gains=[c3, 1.0, 1.0, 0.5, 0.5, 1.0])
        np.testing.assert_allclose(out["psi_widen"], [0.0, min(-psi_t, cap * share)],
                                   rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(out["near"], [near, 2 * 1.0 * c3 / 0.5 * share],
                                   rtol=1e-9, atol=1e-15)


def test_dive_fade_comes_off_nearer_the_level_by_the_lead():
    """dive_fade_layer: the fade 1 at |e_y| >= (2 - lead) near, 0 at |e_y| <= (1 - lead)
    near, linear between, whatever the sign of e_y; its rate sign(e_y) e_y' / near inside
    the window, 0 outside (the depth axis not read)."""
    layer = guidance.dive_fade_layer()
    near = 7.0
    for lead in (0.0, 0.59):
        lo, hi = (1 - lead) * near, (2 - lead) * near
        for e in (0.0, 0.99 * lo, 1.01 * lo, 0.5 * (lo + hi), 0.99 * hi, 1.01 * hi, 30.0):
            for sign in (1.0, -1.0):
                out = BK.call(layer, e=[sign * e, 3.0], e_dot=[-0.8 * sign, 0.4],
                              near=[near, lead])
                fade = min(1.0, max(0.0, (e - lo) / near))
                rate = -0.8 / near if lo < e < hi else 0.0
                np.testing.assert_allclose(out["east_fade"], [fade, rate], rtol=1e-12,
                                           atol=1e-15)


def test_widening_gate_opens_once_the_turn_rate_is_shown():
    """widening_gate: 0 up to 0.9 r_need, linear to 1 at r_need, 1 above; 1 whatever the
    rate shown when r_need = 0 (no gate). turn_rate_layer: r_shown moves towards |r| by
    T / (T + 1 s) of the gap on a sample whose yaw command is at the gimbal's limit (either
    sign), and is held on any other."""
    shown, need = sp.symbols("shown need", real=True)
    gate = sp.lambdify([shown, need], guidance.widening_gate(shown, need))
    for s_, n_, g in ((0.0, 0.1, 0.0), (0.09, 0.1, 0.0), (0.095, 0.1, 0.5), (0.1, 0.1, 1.0),
                      (0.5, 0.1, 1.0), (0.0, 0.0, 1.0), (0.2, 0.0, 1.0)):
        assert float(gate(s_, n_)) == pytest.approx(g, abs=1e-12)
    layer = guidance.turn_rate_layer()
    loop = by_name(LOOP_LAYOUT, {"T_c": 0.1, "delta_max": np.radians(15.0)})
    x = np.zeros(12)
    x[11] = -0.11  # turning left at 6.3 deg/s
    k = 0.1 / 1.1
    for u_psi, moved in ((np.radians(15.0), True), (-np.radians(16.0), True),
                         (np.radians(14.9), False), (0.0, False)):
        out = BK.call(layer, x=x, turn=[0.04], u_psi=[u_psi], loop=loop)
        expected = 0.04 + k * (0.11 - 0.04) if moved else 0.04
        np.testing.assert_allclose(out["r_next"], [expected], rtol=1e-14)


@pytest.mark.parametrize("dive_max", [np.radians(12.0), np.radians(50.0)])
def test_guidance_descends_no_faster_than_the_steepest_dive(dive_max):
    """The depth demand through the water is limited to [-U sin(theta_max),
    U sin(min(theta_max, dive_max))] (z down: descending is positive), the east one
    symmetrically; `limited` and the rate of B_o follow the bound that binds."""
    layer = guidance.guidance_layer()
    theta_max, psi_max = np.radians(30.0), np.radians(45.0)
    loop = loop_settings(theta_max, psi_max, dive_max)
    x, c, water = random_state(), np.zeros(3), np.zeros(3)
    speed = np.linalg.norm(x[6:9])
    down = speed * np.sin(min(theta_max, dive_max))
    c3 = 0.1
    # demanded depth rates: a slow descent, one that theta_max alone would allow, a steep
    # descent, a climb steeper than the dive limit but within theta_max, a steep climb
    for rate in (0.5 * down, 0.9 * speed * np.sin(theta_max), 2.0 * speed,
                 -0.9 * speed * np.sin(theta_max), -2.0 * speed):
        ref = np.concatenate([[x[1], x[2] + rate / c3], np.zeros(4)])
        out = BK.call(layer, x=x, u_dot=[0.0], turn=[0.0],
                      ref=ref, current=c, water=water, loop=loop,
                      gains=[c3, 1.0, 1.0, 0.0, 0.5, 1.0])
        N_z = -x[6] * np.sin(x[4])  # course = 1, still water: -u sin(theta)
        expected = float(np.clip(rate, -speed * np.sin(theta_max), down))
        np.testing.assert_allclose(out["B"][1], expected - N_z, rtol=1e-12)
        assert out["limited"][1] == (expected != rate)
        assert (out["B_rate"][1] == 0.0) == (expected != rate)


def test_guidance_command_dives_no_steeper_than_the_dive_limit():
    """theta_cmd within [-min(theta_max, dive_max), theta_max]: nose down to the dive limit,
    nose up to theta_max; a command at the dive limit counts as limited."""
    layer = guidance.command_layer()
    theta_max, dive_max = np.radians(30.0), np.radians(18.0)
    loop = by_name(LOOP_LAYOUT, {"theta_max": theta_max, "dive_max": dive_max,
                                 "psi_max": 0.8, "dtheta_max": 1.0, "dpsi_max": 1.0})
    x = np.zeros(12)
    for u_theta, cmd, limited in ((-0.9, -dive_max, 1.0), (-0.4, -dive_max, 1.0),
                                  (0.9, theta_max, 1.0), (0.4, 0.4, 0.0), (-0.25, -0.25, 0.0)):
        out = BK.call(layer, x=x, u_o=[u_theta, 0.0], B_rate=np.zeros(2),
                      dsgi=np.zeros(4), filter=np.zeros(4), psi_track=[0.0],
                      psi_widen=np.zeros(2), east_fade=[1.0, 0.0], loop=loop,
                      gains=[1.0, 0.5, 1.0])
        np.testing.assert_allclose(out["cmd"][0], cmd, rtol=1e-14)
        assert out["limited"][0] == limited


@pytest.mark.parametrize("widen", [(0.0, 0.0), (0.05, 0.1)])
@pytest.mark.parametrize("case", ["free", "step", "limited", "low"])
def test_guidance_command_is_limited_about_the_track_and_filtered(case, widen):
    """The increments clipped to dtheta_max, dpsi_max; theta_cmd within +-theta_max and
    psi_cmd within [psi_t - psi_max - w_lo, psi_t + psi_max + w_hi]; the filter's acceleration
    w^2 (cmd - angles) + 2 zeta w (ff rate_ff - rates), with rate_ff = A* B_o' on an axis whose
    command is not limited and 0 on one that is; ref_i = [angles, rates, accel]."""
    layer = guidance.command_layer()
    th_max, ps_max, dth_max, dps_max = np.radians([20.0, 30.0, 5.0, 8.0])
    loop = by_name(LOOP_LAYOUT, {"T_c": 0.1, "delta_max": 0.26, "gimbal_rate": 0.35,
                                 "servo_tau": 0.1, "theta_max": th_max, "dive_max": th_max,
                                 "psi_max": ps_max, "dtheta_max": dth_max,
                                 "dpsi_max": dps_max, "filter_omega": 0.7,
                                 "filter_zeta": 0.9})
    x = random_state()
    x[4], x[5] = {"limited": (0.33, 1.2), "low": (0.33, -0.6)}.get(case, (0.05, 0.4))
    psi_t = 0.3
    u_o = {"free": np.array([0.02, -0.05]), "step": np.array([0.2, -0.3]),
           "limited": np.array([0.4, 0.6]), "low": np.array([0.4, -0.6])}[case]
    dsgi, d_dot = RNG.uniform(-1, 1, 4), RNG.uniform(-0.2, 0.2, 2)
    flt = RNG.uniform(-0.2, 0.2, 4)  # theta_f, psi_f, theta_f_dot, psi_f_dot
    ff, w_f, zeta = 1.0, 0.6, 0.8
    out = BK.call(layer, x=x, u_o=u_o, B_rate=d_dot, dsgi=dsgi, filter=flt,
                  psi_track=[psi_t], psi_widen=widen, east_fade=[1.0, 0.0], loop=loop,
                  gains=[ff, w_f, zeta])
    d = np.array([np.clip(u_o[0], -dth_max, dth_max), np.clip(u_o[1], -dps_max, dps_max)])
    free = np.array([x[4] + d[0], x[5] + d[1] - psi_t])
    low, high = np.array([-th_max, -ps_max - widen[0]]), np.array([th_max, ps_max + widen[1]])
    cmd = np.clip(free, low, high) + np.array([0.0, psi_t])
    rate_ff = np.where((free >= low) & (free <= high), dsgi.reshape(2, 2) @ d_dot, 0.0)
    F = dict(zip(("theta_f", "psi_f", "theta_f_dot", "psi_f_dot"), flt, strict=True))
    angles = np.array([F["theta_f"], F["psi_f"]])
    rates = np.array([F["theta_f_dot"], F["psi_f_dot"]])
    accel = w_f**2 * (cmd - angles) + 2 * zeta * w_f * (ff * rate_ff - rates)
    np.testing.assert_allclose(out["u_o_limited"], d, rtol=1e-14)
    np.testing.assert_allclose(out["cmd"], cmd, rtol=1e-14)
    np.testing.assert_allclose(out["rate_ff"], rate_ff, rtol=1e-14, atol=1e-16)
    np.testing.assert_allclose(out["accel"], accel, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(out["ref_i"], np.concatenate([angles, rates, accel]),
                               rtol=1e-12, atol=1e-15)
    inside = (free >= low) & (free <= high)
    assert np.all(inside) == (case not in ("limited", "low"))
    clipped = (np.abs(u_o) > [dth_max, dps_max]) | ~inside
    np.testing.assert_array_equal(out["limited"], clipped)
    assert clipped.tolist() == ([False, False] if case == "free" else [True, True])


@pytest.mark.parametrize("psi_t", [0.0, -0.12])
def test_guidance_command_heading_limit_widens_in_a_dive(psi_t):
    """loop.psi_dive = 1: the heading limit about the track at the filter's pitch theta_f is
    psi_max + f (asin(sin(psi_max) / cos(theta_f)) - psi_max), f = east_fade, the dive's
    heading capped at 80 deg; the crab's widening w applies where it is the wider
    (max(psi_dive, psi_max + w)), not on top; psi_dive = 0 keeps psi_max in any dive."""
    layer = guidance.command_layer()
    ps_max = np.radians(45.0)
    base = {"theta_max": np.radians(30.0), "dive_max": np.radians(30.0), "psi_max": ps_max,
            "dtheta_max": 1.0, "dpsi_max": 3.0}
    x = np.zeros(12)
    x[6] = 1.5

    def upper(theta_f: float, fade: float, on: float, widen: float = 0.0,
              psi_max: float = ps_max) -> float:
        loop = by_name(LOOP_LAYOUT, {**base, "psi_max": psi_max, "psi_dive": on})
        sides = []
        for sign in (1.0, -1.0):  # the limit above the track and the one below it
            out = BK.call(layer, x=x, u_o=[0.0, 3.0 * sign], B_rate=np.zeros(2),
                          dsgi=np.zeros(4), filter=[theta_f, 0.0, 0.0, 0.0],
                          psi_track=[psi_t], psi_widen=[widen, widen], east_fade=[fade, 0.0],
                          loop=loop, gains=[1.0, 0.5, 1.0])
            assert out["limited"][1] == 1.0
            sides.append(sign * (float(out["cmd"][1]) - psi_t))
        assert sides[0] == pytest.approx(sides[1], rel=1e-14)
        return sides[0]

    dive = np.radians(-30.0)
    at_dive = np.arcsin(np.sin(ps_max) / np.cos(dive))
    assert np.degrees(at_dive) == pytest.approx(54.7356, abs=1e-4)
    np.testing.assert_allclose(upper(dive, 1.0, 1.0), at_dive, rtol=1e-14)
    np.testing.assert_allclose(upper(-dive, 1.0, 1.0), at_dive, rtol=1e-14)  # a climb too
    np.testing.assert_allclose(upper(dive, 0.25, 1.0), ps_max + 0.25 * (at_dive - ps_max),
                               rtol=1e-14)
    np.testing.assert_allclose(upper(0.0, 1.0, 1.0), ps_max, rtol=1e-14)  # level flight
    np.testing.assert_allclose(upper(dive, 1.0, 0.0), ps_max, rtol=1e-14)  # switched off
    np.testing.assert_allclose(upper(dive, 0.0, 1.0), ps_max, rtol=1e-14)  # near the level
    # the wider of the crab's and the dive's widenings
    np.testing.assert_allclose(upper(dive, 1.0, 1.0, widen=0.05), at_dive, rtol=1e-14)
    np.testing.assert_allclose(upper(dive, 1.0, 1.0, widen=0.2), ps_max + 0.2, rtol=1e-14)
    np.testing.assert_allclose(upper(dive, 1.0, 0.0, widen=0.05), ps_max + 0.05, rtol=1e-14)
    # the cap short of the singularity of (36), and never below psi_max
    np.testing.assert_allclose(upper(dive, 1.0, 1.0, psi_max=np.radians(70.0)),
                               np.radians(80.0), rtol=1e-14)
    np.testing.assert_allclose(upper(dive, 1.0, 1.0, psi_max=np.radians(85.0)),
                               np.radians(85.0), rtol=1e-14)


def test_guidance_command_feeds_the_dive_limits_rate_forward():
    """On a heading command at the dive's limit the filter's feed-forward is the limit's
    rate, on' (W - psi_max) + on dW/dtheta_f theta_f' with on = the fade, W =
    asin(sin(psi_max) / cos(theta_f)) and dW/dtheta = W's ratio tan(theta) / sqrt(1 -
    ratio^2) (the opposite sign on the lower side); 0 where the crab's widening is the
    wider limit or with loop.psi_dive = 0."""
    layer = guidance.command_layer()
    ps_max, theta_f, theta_f_dot = np.radians(45.0), np.radians(-28.0), 0.03
    fade, fade_rate = 0.6, -0.08
    x = np.zeros(12)
    x[6] = 1.5
    ratio = np.sin(ps_max) / np.cos(theta_f)
    W = np.arcsin(ratio)
    want = fade_rate * (W - ps_max) + fade * ratio * np.tan(theta_f) / np.sqrt(1 - ratio**2) \
        * theta_f_dot
    w_f, zeta = 0.5, 1.0
    for on, widen, expected in ((1.0, 0.0, want), (1.0, 0.2, 0.0), (0.0, 0.0, 0.0)):
        loop = by_name(LOOP_LAYOUT, {"theta_max": np.radians(30.0), "dive_max": np.radians(30.0),
                                     "psi_max": ps_max, "dtheta_max": 1.0, "dpsi_max": 3.0,
                                     "psi_dive": on})
        for sign in (1.0, -1.0):
            flt = [theta_f, 0.1, theta_f_dot, 0.02]
            out = BK.call(layer, x=x, u_o=[0.0, 3.0 * sign], B_rate=np.zeros(2),
                          dsgi=np.ones(4), filter=flt, psi_track=[0.0],
                          psi_widen=[widen, widen], east_fade=[fade, fade_rate], loop=loop,
                          gains=[1.0, w_f, zeta])
            assert out["limited"][1] == 1.0
            np.testing.assert_allclose(out["rate_ff"][1], sign * expected, rtol=1e-12, atol=1e-15)
            accel = w_f**2 * (out["cmd"][1] - flt[1]) + 2 * zeta * w_f * (sign * expected - flt[3])
            np.testing.assert_allclose(out["accel"][1], accel, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("floor", [-0.4, 0.4])
def test_guidance_measured_rate_holds_the_velocity_through_water(floor):
    """course = 0: N is the measured [y, z]' and M the Jacobian of [T_1 nu_r]_(y,z) in
    theta, psi with nu_r = nu - T_1^T c held (central differences), its surge no slower
    than u_min (here u_r + floor); the rate of N at fixed attitude for the change of speed
    u' is [T_1 [u', 0, 0]]_(y,z), as along the course."""
    layer = guidance.guidance_layer()
    loop = loop_settings(0.5, 0.8)
    angles = [sp.Symbol(n, real=True) for n in ("phi", "theta", "psi")]
    T1_f = sp.lambdify(angles, guidance.T1())
    x, c = random_state(), RNG.uniform(-0.3, 0.3, 3)
    ref = np.concatenate([x[1:3], np.zeros(4)])
    u_dot = RNG.uniform(-0.1, 0.1)
    nu_r = x[6:9] - np.array(T1_f(*x[3:6]), float).T @ c
    out = BK.call(layer, x=x, u_dot=[u_dot], turn=[0.0],
                  ref=ref, current=np.zeros(3), water=c, loop=loop,
                  gains=[0.2, 0.0, 1.0, nu_r[0] + floor, 0.5, 1.0])
    nu_r[0] = max(nu_r[0], nu_r[0] + floor)
    h = 1e-6
    M = np.zeros((2, 2))
    for j, k in enumerate((4, 5)):
        up, dn = x[3:6].copy(), x[3:6].copy()
        up[k - 3] += h
        dn[k - 3] -= h
        M[:, j] = ((np.array(T1_f(*up), float) @ nu_r)[1:3]
                   - (np.array(T1_f(*dn), float) @ nu_r)[1:3]) / (2 * h)
    np.testing.assert_allclose(out["A"], M.ravel(), rtol=1e-7, atol=1e-9)
    measured = (np.array(T1_f(*x[3:6]), float) @ x[6:9])[1:3]
    np.testing.assert_allclose(out["e_dot"], measured, rtol=1e-12)
    N_rate = (np.array(T1_f(*x[3:6]), float) @ [u_dot, 0.0, 0.0])[1:3]
    np.testing.assert_allclose(out["B_rate"], -0.2 * measured - N_rate, rtol=1e-12)


def test_straight_flight_is_through_the_water_without_rotation_or_gimbal():
    """The feed-forward's model state: x, y, z, the attitude and u as they are; sway and
    heave those of the water at the vehicle (v_r = w_r = 0); p = q = r = 0; gimbal 0."""
    layer = guidance.straight_flight_layer()
    angles = [sp.Symbol(n, real=True) for n in ("phi", "theta", "psi")]
    T1_f = sp.lambdify(angles, guidance.T1())
    for _ in range(3):
        x, water = random_state(), RNG.uniform(-0.5, 0.5, 3)
        out = BK.call(layer, x=x, water=water)
        body = np.array(T1_f(*x[3:6]), float).T @ water
        want = np.concatenate([x[:7], body[1:3], np.zeros(3)])
        np.testing.assert_allclose(out["x_straight"], want, rtol=1e-12, atol=1e-15)
        nu_r = out["x_straight"][6:9] - body
        np.testing.assert_allclose(nu_r[1:], 0.0, atol=1e-14)
        np.testing.assert_array_equal(out["delta"], [0.0, 0.0])


def test_matrix_dsgi_is_the_inverse_and_bounded():
    """A* = A^T (A A^T + nu I)^-1: A^-1 at nu = 0 (delta = 1), bounded as A -> 0, and
    nu' = -nu + gamma / (|e|^2 + floor) (55)."""
    layer = inverse.matrix_inverse_layer("test_inverse")
    A = np.array([[0.7, -0.1], [0.05, -0.74]])
    out = BK.call(layer, A=A.ravel(), nu=[0.0], e=[0.1, -0.2], gains=[1e-3, 1e-4])
    np.testing.assert_allclose(out["dsgi"].reshape(2, 2), np.linalg.inv(A), rtol=1e-12)
    np.testing.assert_allclose(out["delta"], [1.0], rtol=1e-12)
    np.testing.assert_allclose(out["nu_dot"], [1e-3 / (0.05 + 1e-4)], rtol=1e-12)
    for scale in (1e-2, 1e-4, 1e-6):
        small = BK.call(layer, A=(scale * A).ravel(), nu=[1e-4], e=[0, 0], gains=[0, 1])
        assert np.max(np.abs(small["dsgi"])) < 100.0  # |A*| <= 1 / (2 sqrt(nu)) = 50


@pytest.mark.parametrize("order", [1, 2])
def test_vector_sliding_term(order):
    """Per axis: s = e' + c_a e + c_b I (order 2) or e + c_a I (order 1); inside the layer
    v = lambda s, outside v = C sign(s), C = eta + C_hat; u = A* (B - v); the integral runs
    inside the layer only; outside it the gain grows at k times the violation of the
    reaching condition d|s|/dt <= -eta, capped at C_max; it leaks."""
    layer = sliding.vector_sliding_layer(f"test_sliding_{order}", order=order)
    c_a, c_b, eta, lam, k, leak, C_max, T = 0.7, 0.2, 0.05, 0.5, 0.4, 0.01, 0.3, 0.1
    gains = [c_a, c_b, eta, lam, k, leak, C_max, 1.0, 1.0]
    if order == 1:
        gains.remove(c_b)
    dsgi, B = RNG.uniform(-1, 1, (2, 2)), RNG.uniform(-1, 1, 2)
    e, e_dot, integral = np.array([0.01, -3.0]), np.array([0.02, 0.5]), np.array([0.01, 0.0])
    C_hat, s_prev = np.array([0.05, 0.1]), np.array([0.0, -1.0])
    out = BK.call(layer, e=e, e_dot=e_dot, I=integral, dsgi=dsgi.ravel(), B=B, C_hat=C_hat,
                  s_prev=s_prev, T=[T], gains=gains)
    s = (e_dot + c_a * e + c_b * integral) if order == 2 else e + c_a * integral
    C = eta + C_hat
    inside = np.abs(s) <= C / lam
    assert inside.tolist() == [True, False]
    v = np.where(inside, lam * s, C * np.sign(s))
    np.testing.assert_allclose(out["s"], s, rtol=1e-12)
    np.testing.assert_allclose(out["u"], dsgi @ (B - v), rtol=1e-12)
    np.testing.assert_allclose(out["I_dot"], np.where(inside, e, 0.0), rtol=1e-12)
    violation = np.maximum((np.abs(s) - np.abs(s_prev)) / T + eta, 0)
    growth = np.where(inside, 0.0, k * np.minimum(violation, C_max))
    assert growth[1] > 0
    np.testing.assert_allclose(out["growth"], growth, rtol=1e-12)
    np.testing.assert_allclose(out["leakage"], leak * C_hat, rtol=1e-12)
    held = BK.call(layer, e=e, e_dot=e_dot, I=integral, dsgi=dsgi.ravel(), B=B, C_hat=C_hat,
                   s_prev=s_prev, T=[T], gains=[*gains[:-1], 0.0])
    assert np.all(held["growth"] == 0) and np.all(held["leakage"] == 0)


def test_projection_applies_growth_only_when_free():
    """C_hat+ = clip(C_hat + T (free growth - leakage), 0, C_max): free = 0 holds the
    growth and keeps the leakage."""
    project = sliding.projection_layer("test_projection_free")
    C_hat, growth, leakage, T = np.array([0.1, 0.25]), np.array([0.3, 1.0]), np.array(
        [0.01, 0.02]), 0.1
    for free in (0.0, 1.0):
        out = BK.call(project, C_hat=C_hat, growth=growth, leakage=leakage, free=[free], T=[T],
                      C_max=[0.3])["C_hat_next"]
        np.testing.assert_allclose(out, np.clip(C_hat + T * (free * growth - leakage), 0, 0.3),
                                   rtol=1e-14)
    assert out[1] == 0.3  # projected


@pytest.mark.parametrize(("limited", "u_i", "free_i", "free_o"), [
    ([0, 0, 0, 0], [0.1, -0.2], 1, 1),
    ([1, 0, 0, 0], [0.1, -0.2], 1, 0),
    ([0, 0, 0, 1], [0.1, -0.2], 1, 0),
    ([0, 0, 0, 0], [0.1, -0.27], 0, 0),
    ([0, 0, 0, 0], [0.3, 0.0], 0, 0),
])
def test_adaptation_freezes_while_a_command_is_limited(limited, u_i, free_i, free_o):
    """Inner gains grow only while no gimbal command exceeds delta_max; outer gains only
    while, besides, no demand or attitude command is clipped; freeze = 0 lets both grow."""
    layer = sliding.freeze_layer()
    long_ago = dict(since=[100.0, 100.0], T=[0.1], delta_max=[0.26])
    out = BK.call(layer, limited_o=limited, u_i=u_i, gains=[1.0, 1.0, 1, 1, 1.0, 0.15],
                  **long_ago)
    assert (out["free_i"][0], out["free_o"][0]) == (free_i, free_o)
    off = BK.call(layer, limited_o=limited, u_i=u_i, gains=[0.0, 0.0, 1, 1, 1.0, 0.15],
                  **long_ago)
    assert (off["free_i"][0], off["free_o"][0]) == (1, 1)
    # the time since the last frozen sample: back to 0 on a frozen one, else T more
    np.testing.assert_allclose(out["since_next"].ravel(),
                               [100.1 * free_i, 100.1 * free_o], rtol=1e-14)


@pytest.mark.parametrize(("since", "n", "c2", "c3", "free_i", "free_o"), [
    ([0.0, 0.0], [0, 0], 1.0, 0.15, 1, 1),           # no hold: free at once
    ([0.0, 0.0], [1, 1], 1.0, 0.15, 0, 0),           # a run's start holds both
    ([0.39, 6.5], [1, 1], 4.0, 0.15, 0, 0),          # 0.49 < 1/sqrt(4); 6.6 < 1/0.15
    ([0.4, 6.57], [1, 1], 4.0, 0.15, 1, 1),          # 0.5 >= 0.5; 6.67 >= 6.667
    ([0.9, 13.2], [2, 2], 4.0, 0.15, 1, 0),          # n = 2: 1 >= 1; 13.3 < 13.33
])
def test_the_freeze_holds_a_loop_for_n_of_its_time_constants(since, n, c2, c3, free_i,
                                                             free_o):
    """With no command limited: free once since + T >= n / sqrt(c2) (inner), n / c3 (outer)."""
    out = BK.call(sliding.freeze_layer(), limited_o=[0, 0, 0, 0], u_i=[0.1, -0.2],
                  delta_max=[0.26], since=since, T=[0.1], gains=[1.0, 1.0, *n, c2, c3])
    assert (out["free_i"][0], out["free_o"][0]) == (free_i, free_o)
    off = BK.call(sliding.freeze_layer(), limited_o=[0, 0, 0, 0], u_i=[0.1, -0.2],
                  delta_max=[0.26], since=since, T=[0.1], gains=[0.0, 0.0, *n, c2, c3])
    assert (off["free_i"][0], off["free_o"][0]) == (1, 1)  # no freeze: no hold either
    np.testing.assert_allclose(out["since_next"].ravel(), [s + 0.1 for s in since], rtol=1e-14)


def _wave(amplitude: float, period: float = 8.0) -> np.ndarray:
    """The env port: no current, a wave of this amplitude and period."""
    return by_name(ENV_LAYOUT, {"wave_amplitude": amplitude, "wave_period": period})


def _model_water(t: float, c: np.ndarray, w_s: np.ndarray, measured: float, start: float,
                 sea: float = 0.0, *, w_m: np.ndarray | None = None,
                 rate: np.ndarray | None = None, depth: float = 0.0,
                 amplitude: float = 1.0) -> dict[str, np.ndarray]:
    x = np.zeros(len(STATE_LAYOUT))
    x[STATE_LAYOUT.index("z")] = depth
    return BK.call(current_observer.model_water_layer(), t=[t], x=x, estimate=c,
                   measured=np.zeros(3) if w_m is None else w_m, steady=w_s,
                   observed_rate=np.zeros(3) if rate is None else rate,
                   loop=loop_settings(np.radians(30), np.radians(45)), env=_wave(amplitude),
                   g=[9.81], gains=[measured, 0.1, start, sea, 0.5])


def test_model_water_observed_or_measured():
    """measured = 0: the water is the observer's current, which moves at the observer's
    rate; measured = 1: the water is the measurement and the current the low-pass at L_m
    of the measurement with the wave notched out (`steady`), not of the measurement; after
    the running mean's time (t >= 1/L_m - T_c) its start changes nothing."""
    c, w_m, rate = RNG.uniform(-0.3, 0.3, 3), RNG.uniform(-1, 1, 3), RNG.uniform(-1, 1, 3)
    w_s = RNG.uniform(-0.3, 0.3, 3)
    for t, start in ((0.0, 0.0), (9.9, 1.0), (50.0, 1.0)):
        obs, meas = (_model_water(t, c, w_s, measured, start, w_m=w_m, rate=rate)
                     for measured in (0.0, 1.0))
        np.testing.assert_allclose(obs["water"], c, rtol=1e-15)
        np.testing.assert_allclose(obs["current_dot"], rate, rtol=1e-15)
        np.testing.assert_allclose(meas["water"], w_m, rtol=1e-15)
        np.testing.assert_allclose(meas["current_dot"], 0.1 * (w_s - c), rtol=1e-12)


def test_water_track_start_is_the_running_mean_then_the_low_pass():
    """obs_start = 1 (water_track_rate): under forward Euler at T_c = 0.1 s the estimate
    after n samples from c = 0 is the mean of the n measurements (the first sets it to the
    first), until t = 1/L_m - T_c; from there the low-pass at L_m. The observer's rate
    (measured = 0) never sees the start."""
    samples = RNG.uniform(-0.5, 0.5, (150, 3))
    c, T = np.zeros(3), 0.1
    for n, w_s in enumerate(samples):
        rate = _model_water(n * T, c, w_s, 1.0, 1.0)["current_dot"].ravel()
        expected = (samples[:n + 1].mean(axis=0) if n < 100 else
                    c + T * 0.1 * (w_s - c))
        c = c + T * rate
        np.testing.assert_allclose(c, expected, rtol=1e-9, atol=1e-15)
        if n == 0:
            np.testing.assert_allclose(c, samples[0], rtol=1e-12)
    observed = _model_water(0.0, np.zeros(3), samples[0], 0.0, 1.0, rate=np.ones(3))
    np.testing.assert_allclose(observed["current_dot"], np.ones(3), rtol=1e-15)


@pytest.mark.parametrize("depth, amplitude", [(0.0, 1.0), (30.0, 1.0), (0.0, 0.0),
                                              (-0.5, 1.0)])
def test_the_sea_state_counts_the_prior_as_seconds_of_measurement(depth, amplitude):
    """obs_sea = 1 (sea_prior_time): at the first sample the rate is 1 / (T_c + tau),
    tau = pi |v|^2 / (2 w prior^2) with |v| = a w exp(-k z) typed by hand here: 4.93 s at
    the surface of a 1 m, 8 s wave with prior 0.5 m/s, 0.113 s at 30 m, 0 in still water,
    the surface's above it (z < 0: the flow layer's water there); off (obs_sea = 0) it is
    1 / T_c whatever the sea."""
    omega = 2 * np.pi / 8.0
    speed2 = (amplitude * omega * np.exp(-omega**2 / 9.81 * max(depth, 0.0))) ** 2
    tau = np.pi * speed2 / (2 * omega * 0.5**2)
    w_s = np.array([0.2, -0.1, 0.05])
    for sea, want in ((1.0, 1 / (0.1 + tau)), (0.0, 1 / 0.1)):
        out = _model_water(0.0, np.zeros(3), w_s, 1.0, 1.0, sea, depth=depth,
                           amplitude=amplitude)
        np.testing.assert_allclose(out["current_dot"].ravel(), want * w_s, rtol=1e-12)
    if depth == 0.0 and amplitude == 1.0:
        assert tau == pytest.approx(4.935, abs=1e-3)


def test_discrete_adaptive_law_finds_the_disturbance_and_stays_bounded():
    """The sampled surface s_{n+1} = s_n + T (d - v_n) (A A* = I) under the discrete law
    (vector_sliding_layer + projection_layer, T = 0.1 s): against d = 0.2 > eta the gain
    rises to d + eta less the leakage's share, s is held in the layer (|s| <= C / lambda),
    the gain never exceeds C_max; with the disturbance gone it leaks back towards 0."""
    layer = sliding.vector_sliding_layer("test_adapt", order=1)
    project = sliding.projection_layer("test_projection")
    eta, lam, k, leak, C_max, T = 0.05, 0.5, 0.5, 0.02, 0.3, 0.1
    gains = [0.0, eta, lam, k, leak, C_max, 1.0, 1.0]
    s, s_prev, C_hat = np.array([0.0, 0.0]), np.zeros(2), np.zeros(2)
    history = []
    for n in range(4000):
        d = np.array([0.2, -0.2]) if n < 2000 else np.zeros(2)
        out = BK.call(layer, e=s, e_dot=np.zeros(2), I=np.zeros(2), dsgi=np.eye(2).ravel(),
                      B=np.zeros(2), C_hat=C_hat, s_prev=s_prev, T=[T], gains=gains)
        v = -out["u"]  # u = A* (B - v) with A* = I, B = 0
        C_hat = BK.call(project, C_hat=C_hat, growth=out["growth"], leakage=out["leakage"],
                        free=[1.0], T=[T], C_max=[C_max])["C_hat_next"]
        s_prev, s = out["s"], s + T * (d - v)
        history.append((C_hat.copy(), s.copy()))
    C_end = history[1999][0]
    assert np.all(C_end + eta >= 0.98 * 0.2) and np.all(C_end <= C_max)
    # held: s stays at the layer's edge d / lambda, it does not drift away
    assert max(np.max(np.abs(h[1])) for h in history[1000:2000]) <= 1.02 * 0.2 / lam
    assert max(np.max(h[0]) for h in history) <= C_max
    assert np.all(history[-1][0] < 0.5 * C_end)


def test_observer_layer():
    """nu_hat' = a + L_v (nu - nu_hat), c' = on L_c T_1 (nu - nu_hat)."""
    layer = current_observer.observer_layer()
    angles = [sp.Symbol(n, real=True) for n in ("phi", "theta", "psi")]
    T1_f = sp.lambdify(angles, guidance.T1())
    x, nu_hat, a = random_state(), RNG.uniform(1, 2, 3), RNG.uniform(-1, 1, 3)
    out = BK.call(layer, x=x, nu_hat=nu_hat, a=a, gains=[1.5, 0.2, 1.0])
    eps = x[6:9] - nu_hat
    np.testing.assert_allclose(out["nu_hat_dot"], a + 1.5 * eps, rtol=1e-12)
    np.testing.assert_allclose(out["current_dot"], 0.2 * np.array(T1_f(*x[3:6]), float) @ eps,
                               rtol=1e-12)
    off = BK.call(layer, x=x, nu_hat=nu_hat, a=a, gains=[1.5, 0.2, 0.0])
    assert np.all(off["current_dot"] == 0)
