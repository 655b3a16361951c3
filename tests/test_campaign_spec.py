"""Campaign files, rows and the table, without a cluster: bad files are one-line errors before
any run, a diverging run is a row, the table is never partial."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from agdi import scenario
from agdi.campaign import block, engine, spec, table
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
HELIX = ROOT / "scenarios" / "helix.toml"
STAIRCASE = ROOT / "scenarios" / "staircase.toml"
GOOD = f"""name = "t"
scenarios = ["{HELIX}", "{STAIRCASE}"]
seeds = 2
seed = 5
[grid]
"time.duration" = [30.0]
"time.transient" = [5.0]
"perturbation.table1_variation" = [0.0, 0.2]
"""


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "c.toml"
    path.write_text(text)
    return path


def test_shipped_campaign_plan():
    """robustness.toml: 2 scenarios x 4 variations x 3 currents x 20 seeds, from seed 1000."""
    c = spec.read(ROOT / "scenarios" / "campaigns" / "robustness.toml")
    assert c.runs == 480 and list(c.seeds) == list(range(1000, 1020))
    assert c.heatmap == ("perturbation.table1_variation", "environment.current_E")
    assert {p.scenario.name for p in c.points} == {"helix", "staircase"}
    point = c.points[5]  # helix, variation 0.1, current 0.5: applied to the checked scenario
    assert point.grid == {"perturbation.table1_variation": 0.1, "environment.current_E": 0.5}
    assert point.scenario.data["environment"]["current_E"] == 0.5
    assert point.scenario.data["perturbation"]["table1_variation"] == 0.1
    big = spec.read(ROOT / "scenarios" / "campaigns" / "helix-1000.toml")
    assert big.runs == 1000 and big.heatmap is None
    remus = spec.read(ROOT / "scenarios" / "campaigns" / "remus-robustness.toml")
    assert remus.runs == 360 and {p.scenario.name for p in remus.points} == {
        "remus-staircase", "remus-helix"}


def test_shipped_law_campaigns_plan():
    """laws-mbari.toml: 3 laws x 2 scenarios x 3 variations x 3 currents x 2 waves x 40
    seeds; laws-remus.toml: 3 laws x 2 scenarios x 3 currents x 3 waves x 40 seeds; each
    point runs its law with the vehicle's gains for it."""
    mbari = spec.read(ROOT / "scenarios" / "campaigns" / "laws-mbari.toml")
    assert mbari.runs == 4320 and list(mbari.seeds) == list(range(30000, 30040))
    assert mbari.heatmap == ("controller.law", "perturbation.table1_variation")
    remus = spec.read(ROOT / "scenarios" / "campaigns" / "laws-remus.toml")
    assert remus.runs == 2160 and list(remus.seeds) == list(range(40000, 40040))
    for c in (mbari, remus):
        assert {p.grid["controller.law"] for p in c.points} == {"agdi", "gdi", "pid"}
        assert all(p.scenario.data["controller"]["law"] == p.grid["controller.law"]
                   for p in c.points)
    pid = next(p for p in remus.points if p.grid["controller.law"] == "pid")
    assert pid.scenario.data["controller"]["pid_los_delta"] == 5.0  # REMUS's tuned PID


def test_a_key_only_some_scenarios_have(tmp_path):
    """reference.amplitude: the helix runs at each value, the staircase once, its value null."""
    text = GOOD.replace('"time.transient" = [5.0]',
                        '"time.transient" = [5.0]\n"reference.amplitude" = [5.0, 10.0]')
    c = spec.read(write(tmp_path, text))
    helix = [p for p in c.points if p.scenario.name == "helix"]
    stair = [p for p in c.points if p.scenario.name == "staircase"]
    assert len(helix) == 4 and len(stair) == 2
    assert {p.grid["reference.amplitude"] for p in helix} == {5.0, 10.0}
    assert {p.grid["reference.amplitude"] for p in stair} == {None}


@pytest.mark.parametrize("edit, message", [
    (("seed = 5", "seed = 5\ncolour = 1"), "unknown key 'colour'"),
    (("seeds = 2", 'seeds = "two"'), "seeds is 'two'; allowed: an integer"),
    (("seeds = 2", "seeds = 0"), "seeds is 0; allowed: an integer >= 1"),
    (("seeds = 2\n", ""), "'seeds' is missing"),
    (('"time.duration" = [30.0]', '"time.duration" = []'),
     "grid key 'time.duration' is []; allowed: a non-empty list"),
    (('"time.duration" = [30.0]', '"time.duration" = 30.0'),
     "grid key 'time.duration' is 30.0; allowed: a non-empty list"),
    (('"time.duration" = [30.0]', '"time.duration" = ["long"]'),
     "time.duration is 'long'; allowed: a number"),
    (('"time.duration" = [30.0]', '"environment.current_X" = [0.1]'),
     "grid key 'environment.current_X': no scenario has it (helix.toml: "),
    (('"time.duration" = [30.0]', '"seed" = [1, 2]'), "grid key 'seed' is not allowed"),
    (("[0.0, 0.2]", "[0.0, 0.6]"),
     "table1_variation = 0.6: perturbation.table1_variation is 0.6; allowed: in [0, 0.5)"),
    (("[0.0, 0.2]", "[0.0, 0]"), "grid lists the same point twice"),
    ((f'"{STAIRCASE}"', '"nowhere.toml"'), "nowhere.toml' does not exist"),
    (("seed = 5", 'seed = 5\nheatmap = ["time.duration"]'), "heatmap is ['time.duration']"),
    ((f'"{STAIRCASE}"', f'"{ROOT / "scenarios" / "remus-rudder-step.toml"}"'),
     "reference.kind is 'open_loop'; allowed: a closed-loop scenario"),
    ((f'"{STAIRCASE}"', f'"{HELIX}"'), "scenarios: two files are named 'helix'"),
])
def test_bad_campaign_is_one_line_before_any_run(tmp_path, monkeypatch, capsys, edit, message):
    """Exit 2, one line naming the key, no cluster started, no folder written."""
    def no_cluster(*args, **kwargs):
        raise AssertionError("a cluster was started for a bad campaign")

    monkeypatch.setattr(engine, "connect", no_cluster)
    path = write(tmp_path, GOOD.replace(*edit))
    out = tmp_path / "out"
    assert main(["campaign", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert err.startswith("agdi: error: campaign c.toml")
    assert not out.exists()


def test_remus_variation_is_caught_by_the_build_check(tmp_path, monkeypatch, capsys):
    """A value the loader accepts but the build refuses (Table I variation on REMUS)."""
    monkeypatch.setattr(engine, "connect", None)
    remus = ROOT / "scenarios" / "remus-staircase.toml"
    path = write(tmp_path, GOOD.replace(f'"{HELIX}", "{STAIRCASE}"', f'"{remus}"'))
    assert main(["campaign", str(path), "--out", str(tmp_path / "o")]) == 2
    assert "has no [table1] to vary" in capsys.readouterr().err


@pytest.mark.parametrize("args, message", [
    (["--workers", "0"], "--workers 0; allowed: an integer >= 1"),
    (["--block", "0"], "--block 0; allowed: an integer >= 1"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers with --scheduler"),
])
def test_bad_options(tmp_path, capsys, args, message):
    assert main(["campaign", str(write(tmp_path, GOOD)), *args]) == 2
    assert message in capsys.readouterr().err


def test_unreachable_scheduler_is_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(engine, "CONNECT_TIMEOUT", "1s")
    assert main(["campaign", str(write(tmp_path, GOOD)), "--scheduler", "tcp://127.0.0.1:9",
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--scheduler 'tcp://127.0.0.1:9': cannot connect" in err


def test_block_rows_flatten_every_metric_and_keep_a_diverging_run():
    """A run beyond its error bound is a row with its stop cause; staircase settling times
    are columns per step; the metrics differ between seeds."""
    sc = scenario.load(STAIRCASE, ["time.duration=60", "perturbation.table1_variation=0.2"])
    rows = block.run_block(sc, [1, 2])
    assert [r["seed"] for r in rows] == [1, 2] and rows[0]["stopped"] is None
    assert {"rms_error_m_3d", "max_error_m_y", "max_abs_deflection_deg_theta",
            "saturated_fraction", "along_track_m", "settling_time_s_1_y", "steps",
            "sim_time_s"} <= set(rows[0])
    assert "settling_time_s_1_step" not in rows[0] and "us_per_step" not in rows[0]
    assert rows[0]["rms_error_m_3d"] != rows[1]["rms_error_m_3d"]
    tight = scenario.load(STAIRCASE, ["time.duration=60", "limits.error=20.0"])
    (row,) = block.run_block(tight, [1])
    assert row["stopped"].startswith("stopped at t = ") and "tracking error" in row["stopped"]
    assert row["sim_time_s"] < 60 and math.isfinite(row["rms_error_m_3d"])


def test_table_is_never_partial(tmp_path, monkeypatch):
    """A write that fails half way leaves the previous whole table; the aggregate counts
    stopped runs and leaves them out of the statistics."""
    c = spec.read(write(tmp_path, GOOD))
    runs = table.RunTable(tmp_path / "runs.parquet", c)
    grid = c.points[0].grid
    runs.add([{"scenario": "helix", "seed": 5, **grid, "rms_error_m_3d": 1.0, "stopped": None,
               "wall_time_s": 0.1},
              {"scenario": "helix", "seed": 6, **grid, "rms_error_m_3d": 9.0,
               "stopped": "stopped at t = 1 s", "wall_time_s": 0.1}])
    runs.write()

    def broken(tbl, where, **kwargs):
        where.write(b"PAR1 half a table")
        raise OSError("disk full")

    monkeypatch.setattr(table.pq, "write_table", broken)
    runs.add([{"scenario": "helix", "seed": 5, **c.points[1].grid, "rms_error_m_3d": 2.0,
               "stopped": None, "wall_time_s": 0.1}])
    with pytest.raises(OSError):
        runs.write()
    monkeypatch.undo()
    assert pq.read_table(tmp_path / "runs.parquet").num_rows == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.toml", "runs.parquet"]
    first = table.aggregate(table.RunTable(tmp_path / "runs.parquet", c))[0]
    assert first["runs"] == 2 and first["stopped_fraction"] == 0.5
    assert first["rms_error_m_3d_mean"] == 1.0 and first["rms_error_m_3d_max"] == 1.0


def test_resume_refuses_a_table_of_another_study(tmp_path, capsys):
    """A runs.parquet written before its scenario changed is not added to."""
    mine = tmp_path / "stair.toml"
    mine.write_text(STAIRCASE.read_text())
    path = write(tmp_path, GOOD.replace(f'"{HELIX}", "{STAIRCASE}"', '"stair.toml"'))
    table.RunTable(tmp_path / "runs.parquet", spec.read(path)).write()
    mine.write_text(STAIRCASE.read_text().replace("step_y = 25.0", "step_y = 20.0"))
    assert main(["campaign", str(path), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "holds runs of another study (scenarios" in err


def test_blocks_are_about_a_second_and_several_per_worker():
    """The helix (0.2 s a run at 3 us a step) goes 5 runs a block, fewer when the runs are
    few for the workers; blocks never mix grid points and keep the plan's order."""
    c = spec.read(ROOT / "scenarios" / "campaigns" / "robustness.toml")
    helix, stair = c.points[0], c.points[12]
    assert engine.block_runs(c, helix, runs=480, workers=2) == 5
    assert engine.block_runs(c, stair, runs=480, workers=2) == 20  # 9000 steps: capped by seeds
    assert engine.block_runs(c, helix, runs=24, workers=2) == 3
    assert engine.block_runs(c, helix, runs=25, workers=2) == 3   # whole runs
    assert engine.block_runs(c, helix, runs=5, workers=2) == 1
    long = copy.deepcopy(helix)
    long.scenario.data["time"]["duration"] = 1e6  # a run of seconds: one run a block
    assert engine.block_runs(c, long, runs=480, workers=2) == 1
    todo = [(0, 1), (0, 2), (0, 3), (1, 1), (1, 2)]
    assert engine.blocks(todo, {0: 2, 1: 2}) == [
        engine.Block(0, (1, 2)), engine.Block(0, (3,)), engine.Block(1, (1, 2))]


def test_columns_of_nulls_keep_their_types(tmp_path):
    """No run stopped and a metric no run has reached yet: `stopped` is a text column and the
    metric a number column, so later blocks append to the same schema."""
    c = spec.read(write(tmp_path, GOOD))
    runs = table.RunTable(tmp_path / "runs.parquet", c)
    runs.add([{"scenario": "helix", "seed": 5, **c.points[0].grid, "rms_error_m_3d": None,
               "stopped": None, "wall_time_s": 0.1}])
    runs.write()
    schema = pq.read_table(tmp_path / "runs.parquet").schema
    assert str(schema.field("stopped").type) == "string"
    assert str(schema.field("rms_error_m_3d").type) == "double"


def test_report_line_of_a_grid_point(tmp_path, capsys):
    """The printed table: scenario, the varied factors, runs, the stopped percentage and
    the RMS statistics; '-' for a statistic no run gave."""
    from agdi.campaign import command

    c = spec.read(write(tmp_path, GOOD))
    row = {"scenario": "helix", **c.points[1].grid, "runs": 4, "stopped_fraction": 0.25,
           "rms_error_m_3d_mean": 0.2134, "rms_error_m_3d_p95": 0.25, "rms_error_m_3d_max": None}
    command._report(c, [row])
    line = capsys.readouterr().out.splitlines()[1]
    assert line.split() == ["helix", "table1_variation=0.2", "4", "25%", "0.213", "0.250", "-"]
