"""agdi/instructions.py: callgrind's count read, the per-step difference, the counted run,
and a clear error without valgrind (the counts themselves are the bench command's)."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from agdi import cli, instructions


def test_the_count_is_read_from_callgrinds_summary_line():
    stderr = "==41== Events    : Ir\n==41== Collected : 342031210\n==41==\n==41== I   refs: 3"
    assert instructions.collected(stderr) == 342031210
    with pytest.raises(RuntimeError, match="no instruction count"):
        instructions.collected("==41== Events    : Ir\n")


def test_per_step_is_the_difference_over_the_extra_steps():
    small, large = instructions.SMALL, instructions.LARGE
    start_up, step = 1_200_000_000, 16_000
    counts = (start_up + small * step, start_up + large * step + 7)
    assert instructions.per_step(counts) == pytest.approx(step + 7 / (large - small))


def test_the_counted_run_steps_the_bench_helix():
    instructions.runtime_steps(256, "pid")


def test_without_valgrind_the_option_is_one_line_and_exit_2(monkeypatch, capsys):
    monkeypatch.setattr(instructions.shutil, "which", lambda name: None)
    assert cli.main(["bench", "--instructions"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "valgrind" in err and "--instructions" in err


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind not installed")
def test_callgrind_counts_a_small_program():
    assert instructions.counted(["true"]) > 1000


def test_a_bad_law_is_one_line_and_exit_2_before_anything_is_counted(monkeypatch, capsys):
    monkeypatch.setattr(instructions.shutil, "which", lambda name: "/usr/bin/valgrind")
    monkeypatch.setattr(instructions, "counted", lambda command: pytest.fail("counted"))
    assert cli.main(["bench", "--instructions", "--law", "notalaw"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "notalaw" in err


def test_the_two_paths_counts_make_the_figures(monkeypatch):
    """With callgrind stood in for by counts linear in the steps each command runs (the
    runtime's from its argument, the C loop's from its data file's head), the figures are
    the slopes and their ratio, the C driver built and fed the steps asked for."""
    which = shutil.which  # the C compiler is still looked up
    monkeypatch.setattr(instructions.shutil, "which",
                        lambda name: "/usr/bin/valgrind" if name == "valgrind" else which(name))
    seen = []

    ran = []
    monkeypatch.setattr(instructions, "runtime_steps", lambda steps, law: ran.append((steps, law)))

    def fake(command: list[str]) -> int:
        if command[0] == sys.executable:
            steps = int(command[-2])
            seen.append(("runtime", steps, command[-1]))
            monkeypatch.setattr(sys, "argv", ["-c", *command[3:]])
            exec(command[2], {})  # the counted program, with runtime_steps recording
            return 1_200_000_000 + 16_000 * steps
        steps = int(np.frombuffer(Path(command[1]).read_bytes()[:8], dtype=np.int64)[0])
        seen.append(("c_loop", steps, Path(command[0]).name))
        return 30_000_000 + 13_000 * steps

    monkeypatch.setattr(instructions, "counted", fake)
    doc = instructions.instructions_per_step("pid")
    small, large = instructions.SMALL, instructions.LARGE
    assert seen == [("runtime", small, "pid"), ("runtime", large, "pid"),
                    ("c_loop", small, "driver"), ("c_loop", large, "driver")]
    assert ran == [(small, "pid"), (large, "pid")]
    assert doc["law"] == "pid" and doc["steps"] == [small, large]
    assert doc["compiled"] == 16_000 and doc["c_loop"] == 13_000
    assert doc["compiled_over_c_loop"] == pytest.approx(16 / 13)
    assert "compiled / c_loop      1.23" in instructions.report(doc)
