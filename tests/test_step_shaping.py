"""derive/step_shaping.py: the step shaping against hand-written formulas, and in closed
loop."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agdi import driver, scenario
from derive import closed_loop, step_shaping
from derive.layers import NumpyBackend
from derive.symbols import STATE

ROOT = Path(__file__).resolve().parent.parent
BK = NumpyBackend()
T = 0.1
OMEGA, O_MAX = 0.5, 2.0


def _call(ref: np.ndarray, state: np.ndarray, t: float = 5.0, on: float = 1.0,
          position: tuple[float, float] = (0.0, 0.0)) -> dict[str, np.ndarray]:
    loop = {n: 0.0 for n in closed_loop.LOOP_NAMES} | {"T_c": T}
    x = np.zeros(len(STATE))
    x[[STATE.index(s) for s in STATE if str(s) in ("y", "z")]] = position
    return BK.call(closed_loop.layers()["step_shaping"], t=np.array([t]), x=x, ref=ref,
                   state=state, loop=np.array([loop[n] for n in closed_loop.LOOP_NAMES]),
                   gains=np.array([OMEGA, on, O_MAX]))


def _transition(omega: float, dt: float) -> np.ndarray:
    """exp(F dt) of o''' = -w^3 o - 3 w^2 o' - 3 w o'' by its Taylor series."""
    F = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-omega**3, -3 * omega**2, -3 * omega]])
    term, total = np.eye(3), np.eye(3)
    for k in range(1, 30):
        term = term @ F * dt / k
        total = total + term
    return total


def test_a_step_is_taken_away_by_the_offset_and_its_rates_do_not_jump():
    """At a jump j = r - r_prev - T (r' + r_prev') / 2 the offset becomes o - j (within
    +-o_max), the shaped position r + o; the rate and acceleration are the states' (they do
    not jump); the states move by the exact transition of the triple pole; r and r' become
    the next sample's r_prev."""
    ref = np.array([3.7, 10.4, 0.2, -0.1, 0.01, 0.0])
    prev = np.array([3.0, 10.0, 0.1, -0.3])
    o = np.array([0.3, -0.2, 0.05, 0.04, -0.01, 0.02])  # o_y, o_z, o_y', o_z', o_y'', o_z''
    out = _call(ref, np.concatenate([prev, o]))
    jump = ref[:2] - prev[:2] - T * (ref[2:4] + prev[2:4]) / 2
    now = o[:2] - jump
    np.testing.assert_allclose(out["ref_shaped"], [
        ref[0] + now[0], ref[1] + now[1], ref[2] + o[2], ref[3] + o[3], ref[4] + o[4],
        ref[5] + o[5]], rtol=1e-12)
    moved = [_transition(OMEGA, T) @ np.array([now[k], o[2 + k], o[4 + k]]) for k in range(2)]
    np.testing.assert_allclose(out["state_next"], [
        *ref[:4], moved[0][0], moved[1][0], moved[0][1], moved[1][1], moved[0][2],
        moved[1][2]], rtol=1e-12, atol=1e-15)


def test_a_ramp_is_no_step_and_a_large_step_is_shaped_in_its_last_o_max():
    """A reference moving at its rate (r - r_prev = T (r' + r_prev') / 2) passes as it is;
    a 10 m step leaves the offset at -o_max, the rest of the step a jump."""
    ref = np.array([1.0 + T * 0.3, 5.0 + T * 0.5, 0.3, 0.7, 0.0, 0.0])
    out = _call(ref, np.array([1.0, 5.0, 0.3, 0.3, 0, 0, 0, 0, 0, 0]))
    np.testing.assert_allclose(out["ref_shaped"], ref, rtol=1e-12, atol=1e-15)
    out = _call(np.array([11.0, -5.0, 0, 0, 0, 0]), np.array([1.0, 5.0, 0, 0, 0, 0, 0, 0, 0, 0]))
    np.testing.assert_allclose(out["ref_shaped"][:2], [11.0 - O_MAX, -5.0 + O_MAX])


def test_the_first_sample_shapes_the_error_the_run_starts_with():
    """At t < T_c / 2 r_prev is the vehicle's position (and r_prev' the reference's rate),
    whatever the states say; later the states' r_prev."""
    ref = np.array([0.8, 1.6, 0.0, 0.0, 0.0, 0.0])
    stale = np.array([5.0, 5.0, 0, 0, 0, 0, 0, 0, 0, 0])
    first = _call(ref, stale, t=0.0, position=(0.1, 0.3))
    np.testing.assert_allclose(first["ref_shaped"][:2], [0.1, 0.3], rtol=1e-12)
    later = _call(ref, stale, t=0.1, position=(0.1, 0.3))
    np.testing.assert_allclose(later["ref_shaped"][:2], [0.8 + 2.0, 1.6 + 2.0])


def test_off_the_reference_passes_and_the_offset_stays_zero():
    ref = np.array([3.7, 10.4, 0.2, -0.1, 0.01, 0.0])
    out = _call(ref, np.array([1.0, 2.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0]), on=0.0)
    np.testing.assert_array_equal(out["ref_shaped"], ref)
    np.testing.assert_array_equal(out["state_next"][4:], np.zeros(6))


def test_the_triple_pole_step_is_the_exact_transition():
    """triple_pole_step (symbolic) against exp(F T) by its series, at another omega T."""
    import sympy as sp
    o, v, a = 1.3, -0.2, 0.05
    got = [float(e) for e in step_shaping.triple_pole_step(
        sp.Float(o), sp.Float(v), sp.Float(a), sp.Float(0.8), sp.Float(0.7))]
    np.testing.assert_allclose(got, _transition(0.8, 0.7) @ np.array([o, v, a]), rtol=1e-12)


def _east(shape: float) -> np.ndarray:
    """The REMUS staircase's first 0.8 m east step (with a 1.6 m depth step): y over 40 s."""
    sc = scenario.load(ROOT / "scenarios" / "remus-staircase.toml",
                       ["reference.step_y=0.8", "reference.step_z=1.6", "time.duration=40",
                        f"controller.pos_shape={shape}"])
    k, inputs, _ = scenario.build(sc)
    run = driver.run(k, inputs)
    return run.z[:, k.contract.layout("z").index("y")]


def test_the_shaped_step_does_not_overshoot_and_arrives():
    """REMUS's 0.8 m east step: 8.7% overshoot unshaped (0.869 m measured at today's
    gains; 15%, 0.923 m, at att_c1 = 2 before the freeze's hold), 1% shaped, and the
    shaped step inside its 2% band at 40 s (the shaping's states advance: held, the
    offset would keep the reference at the start)."""
    shaped = _east(1.0)
    assert shaped.max() < 0.8 * 1.03
    assert abs(shaped[-1] - 0.8) < 0.8 * 0.02
    assert _east(0.0).max() > 0.8 * 1.06


@pytest.mark.parametrize("name", ["staircase.toml", "remus-staircase.toml"])
def test_the_shaping_is_off_by_default(name: str):
    """Judged on set Q with the gains the tuning procedure gives the law with it, it met
    the rows the law without it meets, with a larger RMS (docs/comparison.md, "Tried and
    dropped"): an option, not the default."""
    assert scenario.load(ROOT / "scenarios" / name, []).data["controller"]["pos_shape"] == 0.0


@pytest.mark.parametrize("name", ["staircase.toml", "remus-staircase.toml"])
def test_the_shaping_gains_follow_their_design_rule(name: str):
    """omega is the command filter's, and the shaped part's peak rate 2 e^-2 omega o_max
    (the triple pole's, at t = 2 / omega) a quarter of the east demand's bound at cruise,
    1.5 m/s sin(psi_max), within 10% (agdi/data/controller.toml)."""
    sc = scenario.load(ROOT / "scenarios" / name, [])
    ctrl, loop = sc.data["controller"], sc.data["loop"]
    assert ctrl["pos_shape_omega"] == ctrl["pos_filter_omega"]
    peak = 2 * np.exp(-2) * ctrl["pos_shape_omega"] * ctrl["pos_shape_max"]
    bound = 1.5 * np.sin(np.radians(loop["psi_max_deg"]))
    assert peak == pytest.approx(bound / 4, rel=0.1)


def test_the_peak_rate_of_a_shaped_step_is_that_of_the_triple_pole():
    """Stepped sample by sample from o = -o_max, the shaped rate peaks at 2 e^-2 omega o_max
    near t = 2 / omega (the design rule's figure)."""
    state = np.zeros(10)
    ref = np.array([O_MAX, 0.0, 0.0, 0.0, 0.0, 0.0])
    rates = []
    for k in range(400):
        out = _call(ref, state, t=T * k + 1.0)
        rates.append(out["ref_shaped"][2])
        state = out["state_next"]
    assert max(rates) == pytest.approx(2 * np.exp(-2) * OMEGA * O_MAX, rel=1e-3)
    assert T * int(np.argmax(rates)) == pytest.approx(2 / OMEGA, abs=T)


def test_a_smooth_reference_in_a_wave_is_followed_as_without_the_shaping():
    """The perturbed helix, with its wave, over its first 200 s: shaped and unshaped
    trajectories within 1 cm (measured: 2.5e-5 m east, 1.5e-3 m depth). The shaping sits in
    front of the depth wave filter; behind it, it would low-pass the notch's correction,
    which has no rate (measured: 0.17 m apart)."""
    def track(shape: float) -> np.ndarray:
        sc = scenario.load(ROOT / "scenarios" / "helix.toml",
                           ["time.duration=200", "time.transient=0",
                            f"controller.pos_shape={shape}"])
        k, inputs, _ = scenario.build(sc)
        run = driver.run(k, inputs)
        z = k.contract.layout("z")
        return run.z[:, [z.index("y"), z.index("z")]]

    assert np.abs(track(1.0) - track(0.0)).max() < 0.01
