"""Results folders: complete and consistent or untouched; strict JSON; SIGTERM like SIGINT."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import same_code_env

from agdi import figures, results
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
STAIRCASE = ROOT / "scenarios" / "staircase.toml"
SHORT = ["--set", "time.duration=20"]


def listing(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def test_a_new_run_replaces_the_whole_folder(tmp_path):
    """--no-figures after a run with figures: the old figures are gone, not kept beside a
    new summary."""
    out = tmp_path / "r"
    assert main(["run", str(STAIRCASE), "--out", str(out), *SHORT]) == 0
    assert (out / "overview.png").exists()
    assert main(["run", str(STAIRCASE), "--out", str(out), "--no-figures", *SHORT]) == 0
    assert sorted(listing(out)) == [results.MARKER, "summary.json", "trajectory.npz"]
    assert [p.name for p in tmp_path.iterdir()] == ["r"]  # no staging folder left


def test_interrupt_while_writing_leaves_the_old_folder(tmp_path, monkeypatch, capsys):
    """Ctrl-C while the figures are written: the previous results stay as they were, no
    partial files or staging folders remain, exit 130."""
    out = tmp_path / "r"
    assert main(["run", str(STAIRCASE), "--out", str(out), *SHORT]) == 0
    before = listing(out)

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(figures, "write_figures", interrupted)
    assert main(["run", str(STAIRCASE), "--out", str(out), "--set", "time.duration=30"]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert listing(out) == before
    assert [p.name for p in tmp_path.iterdir()] == ["r"]


def test_out_must_be_a_results_folder(tmp_path, capsys):
    """--out pointing at a folder of other files is refused: nothing is moved or deleted."""
    other = tmp_path / "mine"
    other.mkdir()
    (other / "thesis.tex").write_text("precious")
    assert main(["run", str(STAIRCASE), "--out", str(other), *SHORT]) == 2
    err = capsys.readouterr().err
    assert "is not an agdi results folder" in err and err.count("\n") == 1
    assert listing(other) == {"thesis.tex": b"precious"}


def test_strict_json_has_no_nan(tmp_path):
    """NaN and infinities become null; the file parses as strict JSON."""
    path = tmp_path / "a.json"
    results.write_json(path, {"a": math.nan, "b": [1.0, -math.inf], "c": {"d": np.float64(2)},
                              "e": np.int64(3)})
    text = path.read_text()
    assert json.loads(text, parse_constant=lambda c: pytest.fail(c)) == {
        "a": None, "b": [1.0, None], "c": {"d": 2.0}, "e": 3}


def test_stopped_run_summary_is_strict_json(tmp_path):
    """A run that stops on a non-finite state writes a summary that is strict JSON."""
    out = tmp_path / "r"
    code = main(["run", str(STAIRCASE), "--out", str(out), "--no-figures",
                 "--set", "controller.pos_c3=-2", "--set", "limits.error=100"])
    assert code == 1
    doc = json.loads((out / "summary.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    # stopped in the first level, before its last tenth: no residual for any level
    assert [e["z"] for e in doc["level_residual_m"]] == [None, None, None]


def test_sigterm_is_handled_like_ctrl_c(tmp_path):
    """SIGTERM during a long run: one line, exit 143, no results folder half-written."""
    out = tmp_path / "r"
    proc = subprocess.Popen([sys.executable, "-m", "agdi", "run", str(STAIRCASE), "--out",
                             str(out), "--set", "time.duration=100000", "--set", "time.dt=0.1",
                             "--set", "reference.step_period=50000"],
                            stderr=subprocess.PIPE, text=True, env=same_code_env())
    deadline = time.monotonic() + 60
    while not any(tmp_path.iterdir()) and time.monotonic() < deadline:
        time.sleep(0.05)  # the staging folder appears when the run starts stepping
    time.sleep(0.3)
    os.kill(proc.pid, signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert "interrupted" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_json_layout_is_fixed(tmp_path):
    """Sorted keys, two-space indent, a final newline, mode 644: the same content gives the
    same bytes."""
    path = tmp_path / "d" / "a.json"
    results.write_json(path, {"b": 1, "a": [1.5, None]})
    assert path.read_text() == '{\n  "a": [\n    1.5,\n    null\n  ],\n  "b": 1\n}\n'
    assert path.stat().st_mode & 0o777 == 0o644
    assert [p.name for p in path.parent.iterdir()] == ["a.json"]


def test_a_failed_write_leaves_nothing(tmp_path, monkeypatch):
    """A write that fails half-way leaves neither the file nor its temporary."""
    def broken(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(results.os, "replace", broken)
    with pytest.raises(OSError):
        results.write_bytes(tmp_path / "x.bin", b"data")
    assert list(tmp_path.iterdir()) == []
