"""Campaigns on Dask: the same table for any number of workers and block size, a killed
worker replaced and its block rerun, Ctrl-C keeps the finished rows and the rerun resumes,
a failing run is a row, an existing cluster by address. Short runs (60 s simulated)."""

from __future__ import annotations

import importlib.util
import os
import signal
import zipfile
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from agdi.campaign import block, command, engine, spec, table
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"


def campaign_text(duration: float = 60.0, seeds: int = 2) -> str:
    return f"""name = "short"
scenarios = ["{SCENARIOS / 'helix.toml'}", "{SCENARIOS / 'staircase.toml'}"]
seeds = {seeds}
seed = 7
[grid]
"time.duration" = [{duration}]
"time.transient" = [10.0]
"perturbation.table1_variation" = [0.0, 0.2]
"environment.current_E" = [0.0, 0.3]
"""


def metrics_of(path: Path) -> list[dict]:
    """The table's rows without the wall times (the only column that may differ)."""
    rows = pq.read_table(path).to_pylist()
    return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in rows]


@pytest.fixture(scope="module")
def spec_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("campaign") / "short.toml"
    path.write_text(campaign_text())
    return path


@pytest.fixture(scope="module")
def reference(spec_file, tmp_path_factory) -> list[dict]:
    """One worker, one run per block."""
    out = tmp_path_factory.mktemp("one")
    assert main(["campaign", str(spec_file), "--workers", "1", "--block", "1", "--out",
                 str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["aggregate.parquet", "heatmap.png",
                                                     "rms.png", "runs.parquet"]
    return metrics_of(out / "runs.parquet")


def test_default_block_size_is_the_engines(spec_file, reference, tmp_path, capsys,
                                           monkeypatch):
    """Without --block each point's block size is engine.block_runs of that point, the runs
    to do and the cluster's threads (here 2: the seeds cap it), and the table is the same."""
    calls = []

    def spy(campaign, point, runs, workers):
        calls.append((point.grid, runs, workers))
        return real(campaign, point, runs, workers)

    real = engine.block_runs
    monkeypatch.setattr(engine, "block_runs", spy)
    assert main(["campaign", str(spec_file), "--workers", "1", "--out", str(tmp_path)]) == 0
    assert "1 workers, 2 runs per block; " in capsys.readouterr().err
    campaign = spec.read(spec_file)
    assert calls == [(p.grid, 16, 1) for p in campaign.points]
    assert metrics_of(tmp_path / "runs.parquet") == reference


def test_reference_table_shape(reference):
    """16 rows in plan order with the issue's columns; seeds differ, stop causes null."""
    assert len(reference) == 16
    first = reference[0]
    assert list(first)[:6] == ["scenario", "seed", "time.duration", "time.transient",
                               "perturbation.table1_variation", "environment.current_E"]
    assert list(first)[-1] == "stopped" and first["stopped"] is None
    assert [r["seed"] for r in reference[:4]] == [7, 8, 7, 8]
    assert [r["environment.current_E"] for r in reference[:4]] == [0.0, 0.0, 0.3, 0.3]
    assert [r["scenario"] for r in reference] == ["helix"] * 8 + ["staircase"] * 8
    assert len({r["rms_error_m_3d"] for r in reference[4:8]}) == 4  # perturbed: all differ


def test_two_workers_and_other_blocks_give_the_same_table(spec_file, reference, tmp_path,
                                                          capsys):
    """2 workers, 3 runs per block: the same metrics, byte for byte; trajectories compressed."""
    assert main(["campaign", str(spec_file), "--workers", "2", "--block", "3", "--out",
                 str(tmp_path), "--keep-trajectories"]) == 0
    err = capsys.readouterr().err
    assert "2 workers, 3 runs per block; dashboard: " in err
    assert ("dashboard: http" in err) == (importlib.util.find_spec("bokeh") is not None)
    assert metrics_of(tmp_path / "runs.parquet") == reference
    files = sorted((tmp_path / "trajectories").rglob("*.npz"))
    assert len(files) == 16
    assert files[0].relative_to(tmp_path).as_posix() == (
        "trajectories/helix/time.duration=60.0,time.transient=10.0,"
        "perturbation.table1_variation=0.0,environment.current_E=0.0/seed_7.npz")
    with zipfile.ZipFile(files[0]) as z:
        assert {i.compress_type for i in z.infolist()} == {zipfile.ZIP_DEFLATED}
        assert "state.npy" in z.namelist()


def test_killed_worker_is_replaced_and_its_block_rerun(tmp_path):
    """SIGKILL a worker process that holds a block: the nanny starts a new one, the block
    runs again, and the table equals the uninterrupted one."""
    path = tmp_path / "c.toml"
    path.write_text(campaign_text(duration=300.0, seeds=3))
    c = spec.read(path)
    todo = [(i, s) for i in range(len(c.points)) for s in c.seeds]
    size = dict.fromkeys(range(len(c.points)), 2)
    killed: dict[str, int] = {}
    with engine.connect(None, 2) as client:
        plain = table.RunTable(tmp_path / "plain.parquet", c)
        engine.execute(client, c, engine.blocks(todo, size), tmp_path, False, plain.add)
        plain.write()
        pids = client.run(os.getpid)
        environ = client.run(lambda: [os.environ.get(k) for k in ("OMP_NUM_THREADS",
                                                                  "MALLOC_TRIM_THRESHOLD_")])
        assert list(environ.values()) == [["1", None]] * 2
        hit = table.RunTable(tmp_path / "runs.parquet", c)

        def take(rows: list[dict]) -> None:
            hit.add(rows)
            busy = [a for a, keys in client.processing().items() if keys]
            if not killed and busy:
                killed.update(pid=pids[busy[0]], held=len(client.processing()[busy[0]]))
                os.kill(pids[busy[0]], signal.SIGKILL)

        engine.execute(client, c, engine.blocks(todo, size), tmp_path, False, take)
        hit.write()
        client.wait_for_workers(2, timeout=60)
        after = client.run(os.getpid)
    # Each condition apart, with what was seen: this test failed twice in a full run under
    # load (2026-12-14 and -15) and passed alone each time; the message says which part.
    assert killed, "no worker was busy when a block's rows arrived: nothing was killed"
    assert killed["held"] >= 1, killed
    assert killed["pid"] not in after.values() and len(after) == 2, (killed, after)
    assert len(hit.rows) == c.runs == 24, len(hit.rows)
    assert metrics_of(tmp_path / "runs.parquet") == metrics_of(tmp_path / "plain.parquet")


def test_ctrl_c_keeps_finished_rows_and_the_rerun_resumes(spec_file, reference, tmp_path,
                                                          monkeypatch, capsys):
    """Interrupted at the second finished block: its rows and the first's are in the table;
    the same command then runs only the rest; a third finds nothing to do."""
    real = command._progress

    class Interrupting:
        def __init__(self, total: int, initial: int) -> None:
            self.bar, self.calls = real(total, initial), 0

        def update(self, n: int) -> None:
            self.calls += 1
            if self.calls == 2:
                raise KeyboardInterrupt
            self.bar.update(n)

        def close(self) -> None:
            self.bar.close()

    monkeypatch.setattr(command, "_progress", Interrupting)
    args = ["campaign", str(spec_file), "--workers", "1", "--block", "2", "--out",
            str(tmp_path)]
    assert main(args) == 130
    assert "interrupted; 4 finished runs are in" in capsys.readouterr().err
    kept = metrics_of(tmp_path / "runs.parquet")  # helix rows only: no staircase columns
    assert kept == [{k: r[k] for k in kept[0]} for r in reference[:4]]
    monkeypatch.setattr(command, "_progress", real)
    assert main(args) == 0
    assert "16 runs in the table (12 run now" in capsys.readouterr().out
    assert metrics_of(tmp_path / "runs.parquet") == reference
    monkeypatch.setattr(engine, "connect", None)  # nothing left: no cluster
    assert main(args) == 0
    assert "(0 run now in" in capsys.readouterr().out


def test_failing_run_is_a_row_and_an_existing_cluster_by_address(spec_file, reference,
                                                                 tmp_path, monkeypatch):
    """On a cluster given by address (here in-process threads, so the patch reaches the
    workers): a block that raises is split, and the failing run alone becomes a row."""
    from distributed import LocalCluster

    def flaky(sc, seeds, trajectories=None):
        if 8 in seeds and sc.name == "helix":
            raise RuntimeError("boom")
        return block.run_block(sc, seeds, trajectories)

    monkeypatch.setattr(engine, "run_block", flaky)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                      dashboard_address=":0") as cluster:
        assert main(["campaign", str(spec_file), "--scheduler", cluster.scheduler_address,
                     "--block", "4", "--out", str(tmp_path)]) == 0
    rows = metrics_of(tmp_path / "runs.parquet")
    failed = [r for r in rows if r["stopped"]]
    assert [(r["scenario"], r["seed"]) for r in failed] == [("helix", 8)] * 4
    assert failed[0]["stopped"] == "failed: RuntimeError: boom"
    assert failed[0]["rms_error_m_3d"] is None
    good = [r for r in rows if not r["stopped"]]
    assert good == [r for r in reference if (r["scenario"], r["seed"]) != ("helix", 8)]


def test_rows_carry_the_comparison_metrics_and_no_labels():
    """A campaign row flattens every numeric metric of summary.json, the comparison metrics
    of issue 9 included (p95 error, gimbal activity, overshoot per step); the law and the
    coefficient set are labels of the settings, not columns."""
    summary = {"scenario": "s", "seed": 1, "law": "pid", "coefficient_set": None,
               "rms_error_m": {"3d": 0.2}, "p95_error_m": {"3d": 0.3},
               "rms_deflection_deg": {"theta": 1.0, "psi": 2.0},
               "rms_deflection_rate_deg_s": {"theta": 0.5, "psi": 0.25},
               "rate_limited_fraction": 0.01, "saturated_fraction": 0.02,
               "overshoot": [{"step": 1, "y": 0.1, "z": None}],
               "settling_time_s": [{"step": 1, "t_step_s": 0.0, "y": 30.0, "z": None}]}
    assert block.flat_metrics(summary) == {
        "rms_error_m_3d": 0.2, "p95_error_m_3d": 0.3, "rms_deflection_deg_theta": 1.0,
        "rms_deflection_deg_psi": 2.0, "rms_deflection_rate_deg_s_theta": 0.5,
        "rms_deflection_rate_deg_s_psi": 0.25, "rate_limited_fraction": 0.01,
        "saturated_fraction": 0.02, "overshoot_1_y": 0.1, "overshoot_1_z": None,
        "settling_time_s_1_y": 30.0, "settling_time_s_1_z": None}
