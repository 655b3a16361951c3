"""Seeded variants: `agdi run --runs N`, the same stop as single runs, Ctrl-C, exit status."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from agdi import batch, driver, scenario
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
HELIX = ROOT / "scenarios" / "helix.toml"
SHORT = ["--set", "time.duration=60", "--set", "time.transient=10"]


def test_variant_equals_its_single_run(tmp_path):
    """Run i of --runs is the single run of seed S + i with the same draws: same states."""
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "2", "--seed", "3", "--out", str(out), "--no-figures",
                 *SHORT]) == 0
    sc = scenario.load(HELIX, ["time.duration=60", "time.transient=10"])
    k, _, _ = scenario.build(sc)
    finals = []
    for i, seed in enumerate((3, 4)):
        _, inputs, _ = scenario.build(scenario.with_seed(sc, seed), k, draw_disturbances=True)
        alone = driver.run(k, inputs)
        summary = json.loads((out / f"run_{i:03d}" / "summary.json").read_text())
        assert summary["seed"] == seed
        assert summary["rms_error_m"]["3d"] == float(np.sqrt(np.mean(
            np.hypot(*(alone.z[alone.t >= 10][:, k.contract.layout("z").indices("y", "z")]
                       - alone.reference[alone.t >= 10][:, :2]).T) ** 2)))
        finals.append(alone.z[-1])
    assert not np.array_equal(finals[0], finals[1])  # the seeds differ


def test_variants_stop_where_a_single_run_stops(tmp_path):
    """A diverging variant stops at the same step, for the same cause, as the same run alone;
    when every run stops, --runs exits 1."""
    bad = ["--set", "controller.pos_c3=-2", "--set", "limits.error=100"]
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "1", "--seed", "5", "--out", str(out),
                 "--no-figures", *bad]) == 1
    sc = scenario.load(HELIX, ["controller.pos_c3=-2", "limits.error=100"])
    k, inputs, _ = scenario.build(scenario.with_seed(sc, 5), draw_disturbances=True)
    alone = driver.run(k, inputs)
    summary = json.loads((out / "run_000" / "summary.json").read_text())
    assert alone.stopped and summary["stopped"] == alone.stopped
    assert summary["sim_time_s"] == float(alone.t[-1])
    doc = json.loads((out / "aggregate.json").read_text())
    assert doc["stopped_runs"] == [5] and doc["metrics"] == {}


def test_runs_write_summaries_aggregate_and_spread(tmp_path, capsys):
    """--runs 3: three run summaries, an aggregate with mean, p95 and max, the spread figure."""
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "3", "--seed", "10", "--out", str(out),
                 *SHORT]) == 0
    assert sorted(p.name for p in out.iterdir()) == [".agdi-results", "aggregate.json",
                                                     "run_000", "run_001", "run_002",
                                                     "spread.png"]
    doc = json.loads((out / "aggregate.json").read_text())
    assert doc["runs"] == 3 and doc["first_seed"] == 10
    rms = doc["metrics"]["rms_error_m.3d"]
    seeds = [json.loads((out / f"run_{i:03d}" / "summary.json").read_text())["seed"]
             for i in range(3)]
    assert seeds == [10, 11, 12]
    values = [json.loads((out / f"run_{i:03d}" / "summary.json").read_text())
              ["rms_error_m"]["3d"] for i in range(3)]
    assert rms["mean"] == np.mean(values) and rms["max"] == max(values)
    assert "3 runs" in capsys.readouterr().out


def test_ctrl_c_keeps_finished_runs(tmp_path, monkeypatch, capsys):
    """Interrupted in the third run, the first two runs and their aggregate stay."""
    real = driver.run
    calls = {"n": 0}

    def interrupt_third(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(batch.driver, "run", interrupt_third)
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "4", "--out", str(out), *SHORT]) == 130
    assert "interrupted" in capsys.readouterr().err
    doc = json.loads((out / "aggregate.json").read_text())
    assert doc["interrupted"] and doc["runs"] == 2 and doc["runs_asked"] == 4
    assert (out / "run_001" / "summary.json").exists() and not (out / "run_002").exists()


def test_bad_runs_count(capsys):
    """--runs 0 is a user error: one line, exit 2."""
    assert main(["run", str(HELIX), "--runs", "0"]) == 2
    assert "--runs 0; allowed: an integer >= 1" in capsys.readouterr().err


def test_memory_per_run_is_bounded(tmp_path, monkeypatch):
    """Each finished run leaves only its summary and a decimated error trace (at most
    TRACE_POINTS + 1 points) behind: the spread figure gets no full-length logs."""
    seen = {}

    def capture(out_dir, t, errors, rms, **kwargs):
        seen["shape"], seen["t"] = errors.shape, t

    monkeypatch.setattr(batch.figures, "write_spread_figure", capture)
    monkeypatch.setattr(batch, "TRACE_POINTS", 50)
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "2", "--out", str(out), *SHORT]) == 0
    runs, points = seen["shape"]
    assert runs == 2 and points <= 51
    assert seen["t"][1] - seen["t"][0] == 600 // 50 * 0.1


def test_aggregate_statistics_of_the_finished_runs():
    """mean, p95 and max of each metric over the runs that were not stopped, with the keys
    of the first finished run."""
    def summary(rms: float, stopped: str | None = None) -> dict:
        return {"stopped": stopped, "rms_error_m": {"3d": rms, "y": rms / 2},
                "max_error_m": {"3d": 2 * rms}, "max_abs_deflection_deg": {"theta": rms},
                "saturated_fraction": rms / 10, "along_track_m": 100 * rms}

    runs = [summary(9.0, "stopped at t = 1 s"), *(summary(float(v)) for v in range(1, 21))]
    doc = batch.aggregate(runs)
    values = np.arange(1.0, 21.0)
    assert doc["rms_error_m.3d"] == {"mean": 10.5, "p95": float(np.percentile(values, 95)),
                                     "max": 20.0}
    assert doc["rms_error_m.y"]["max"] == 10.0 and doc["max_error_m.3d"]["mean"] == 21.0
    assert doc["saturated_fraction"]["max"] == 2.0
    assert doc["along_track_m"]["mean"] == pytest.approx(1050.0)
    assert set(doc) == {"rms_error_m.3d", "rms_error_m.y", "max_error_m.3d",
                        "max_abs_deflection_deg.theta", "saturated_fraction", "along_track_m"}
    assert batch.aggregate([summary(1.0, "stopped")]) == {}
    gimbal = {"p95_error_m": {"3d": 1.0}, "rms_deflection_deg": {"psi": 2.0},
              "rms_deflection_rate_deg_s": {"theta": 3.0}, "rate_limited_fraction": 0.5}
    doc = batch.aggregate([{**summary(1.0), **gimbal}, {**summary(3.0), **gimbal}])
    assert doc["p95_error_m.3d"]["mean"] == 1.0 and doc["rate_limited_fraction"]["max"] == 0.5
    assert {"rms_deflection_deg.psi", "rms_deflection_rate_deg_s.theta"} < set(doc)
