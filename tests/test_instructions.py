"""agdi/instructions.py: callgrind's count read, the per-step difference, the counted run,
and a clear error without valgrind (the counts themselves are the bench command's)."""

from __future__ import annotations

import shutil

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
