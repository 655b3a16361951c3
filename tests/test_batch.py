"""Batched runs: `agdi run --runs N`, the batch kernel against single runs, Ctrl-C."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from agdi import batch, scenario, simulate
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
HELIX = ROOT / "scenarios" / "helix.toml"
SHORT = ["--set", "time.duration=60", "--set", "time.transient=10"]


def test_batch_kernel_equals_single_runs():
    """Two runs stepped side by side by the batch kernel give exactly their single runs."""
    sc = scenario.load(HELIX, ["time.duration=60", "time.transient=10"])
    k, _, _ = scenario.build(sc)
    group = [scenario.build(scenario.with_seed(sc, s), k, draw_disturbances=True)[1]
             for s in (3, 4)]
    together = batch._advance_group(k, group, None)
    for run, inputs in zip(together, group, strict=True):
        alone = simulate.run(k, inputs)
        assert np.array_equal(run.z, alone.z)
    assert not np.array_equal(together[0].z, together[1].z)  # the seeds differ


def test_runs_write_summaries_aggregate_and_spread(tmp_path, capsys):
    """--runs 3: three run summaries, an aggregate with mean, p95 and max, the spread figure."""
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "3", "--seed", "10", "--out", str(out),
                 *SHORT]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["aggregate.json", "run_000", "run_001",
                                                     "run_002", "spread.png"]
    doc = json.loads((out / "aggregate.json").read_text())
    assert doc["runs"] == 3 and doc["first_seed"] == 10 and doc["speedup_over_serial"] > 0
    rms = doc["metrics"]["rms_error_m.3d"]
    seeds = [json.loads((out / f"run_{i:03d}" / "summary.json").read_text())["seed"]
             for i in range(3)]
    assert seeds == [10, 11, 12]
    values = [json.loads((out / f"run_{i:03d}" / "summary.json").read_text())
              ["rms_error_m"]["3d"] for i in range(3)]
    assert rms["mean"] == np.mean(values) and rms["max"] == max(values)
    assert "3 runs" in capsys.readouterr().out


def test_ctrl_c_keeps_finished_runs(tmp_path, monkeypatch, capsys):
    """Interrupted in the second group, the first group's runs and their aggregate stay."""
    real = batch._advance_group
    calls = {"n": 0}

    def interrupt_second(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(batch, "_advance_group", interrupt_second)
    out = tmp_path / "b"
    assert main(["run", str(HELIX), "--runs", "4", "--out", str(out), *SHORT]) == 130
    assert "interrupted" in capsys.readouterr().err
    doc = json.loads((out / "aggregate.json").read_text())
    assert doc["interrupted"] and doc["runs"] == 2 and doc["runs_asked"] == 4
    assert (out / "run_000" / "summary.json").exists() and not (out / "run_002").exists()


def test_bad_runs_count(capsys):
    """--runs 0 is a user error: one line, exit 2."""
    assert main(["run", str(HELIX), "--runs", "0"]) == 2
    assert "--runs 0; allowed: an integer >= 1" in capsys.readouterr().err
