"""The benchmark's measuring paths run (their timings are the bench command's, not asserted)."""

from __future__ import annotations

from pathlib import Path

import pytest

from agdi import bench, scenario

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("law", ["agdi", "pid"])
def test_lambdified_loop_steps_every_law(law):
    """The SymPy-lambdified loop of `agdi bench` (the sample with its time and water, then
    RK4) runs its steps and returns a positive time per step."""
    sc = scenario.load(ROOT / "scenarios" / "helix.toml", [f"controller.law={law}"])
    kernels, inputs, _ = scenario.build(sc)
    assert bench.lambdify_us(kernels.structure, law, inputs, steps=2, repeats=1) > 0
