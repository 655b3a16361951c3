"""The comparison metrics of summary.json: gimbal activity and staircase overshoot, by hand."""

from __future__ import annotations

import numpy as np

from agdi import metrics


def test_gimbal_activity_by_hand():
    """delta_theta ramps at 0.2 rad/s for 1 s then holds; delta_psi is 0.1 rad constant.
    RMS deflection, RMS rate from the steps, and the steps at the rate limit (the command
    1 rad ahead while ramping: |cmd - delta| / tau = 10 > 0.35 rad/s)."""
    t = np.arange(21) * 0.1
    theta = np.minimum(t, 1.0) * 0.2
    delta = np.column_stack([theta, np.full_like(t, 0.1)])
    cmd = delta.copy()
    cmd[:10, 0] += 1.0
    out = metrics.gimbal_activity(t, delta, cmd, servo_tau=0.1, rate_limit=0.35)
    assert np.isclose(out["rms_deflection_deg"]["theta"], np.degrees(np.sqrt(np.mean(theta**2))))
    assert np.isclose(out["rms_deflection_deg"]["psi"], np.degrees(0.1))
    assert np.isclose(out["rms_deflection_rate_deg_s"]["theta"], np.degrees(0.2 * np.sqrt(0.5)))
    assert out["rms_deflection_rate_deg_s"]["psi"] == 0.0
    assert np.isclose(out["rate_limited_fraction"], 10 / 20)


def test_overshoot_by_hand():
    """Two steps of +10 m (y) and +20 m (z): y passes the first level by 1 m, z never passes
    it; in the second step y passes by 0.5 m and z by 4 m."""
    t = np.arange(0, 200, 1.0)
    ref = np.column_stack([np.where(t < 100, 10.0, 20.0), np.where(t < 100, 20.0, 40.0)])
    state = np.zeros((t.size, 12))
    state[:, 1] = np.where(t < 100, np.where(t == 50, 11.0, 9.0), np.where(t == 150, 20.5, 19.0))
    state[:, 2] = np.where(t < 100, 19.0, np.where(t == 150, 44.0, 39.0))
    out = metrics.overshoots(t, state, ref, 100.0, 2)
    assert out == [{"step": 1, "y": 0.1, "z": 0.0}, {"step": 2, "y": 0.05, "z": 0.2}]
