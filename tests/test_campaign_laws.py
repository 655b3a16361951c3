"""A campaign over controller.law is a comparison: its compare.json is agdi compare's for the
same seeds, metric for metric, and tools/criteria.py judges it. Short runs (60 s simulated)."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest

from agdi import batch, compare, scenario
from agdi.campaign import block, laws, spec, table
from agdi.cli import main

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"
sys.path.insert(0, str(ROOT / "tools"))

import criteria  # noqa: E402

SHORT = ["time.duration=60.0", "time.transient=10.0", "perturbation.table1_variation=0.2",
         "environment.current_E=0.3"]


@pytest.mark.parametrize("name", ["helix.toml", "staircase.toml"])
def test_flat_row_rebuilds_the_summary_row_metrics_reads(name):
    """flat_metrics then laws.summary gives row_metrics what the summary gives it (a
    staircase's settled and unsettled steps included)."""
    # a 65 s level, run for 60 s: the east step settles with more than the dwell (6.5 s)
    # to spare, the depth step does not settle
    level = ["reference.step_period=65.0"] if name == "staircase.toml" else []
    sc = scenario.load(SCENARIOS / name, SHORT + level)
    v = batch.variant(sc, 11)
    row = {**block.flat_metrics(v.summary), "stopped": v.run.stopped}
    rebuilt = laws.summary(row, 1 if name == "staircase.toml" else None)
    assert compare.row_metrics([rebuilt]) == compare.row_metrics([v.summary])
    if name == "staircase.toml":  # 60 s: east settles, depth does not
        assert rebuilt["settling_time_s"][0]["y"] is not None
        assert rebuilt["settling_time_s"][0]["z"] is None


@pytest.fixture(scope="module")
def law_campaign(tmp_path_factory) -> Path:
    """The helix and the staircase under agdi and the PID, 2 seeds, 1 worker."""
    folder = tmp_path_factory.mktemp("laws")
    spec = folder / "laws.toml"
    spec.write_text(f"""name = "laws"
scenarios = ["{SCENARIOS / 'helix.toml'}", "{SCENARIOS / 'staircase.toml'}"]
seeds = 2
seed = 21
[grid]
"controller.law" = ["agdi", "pid"]
"time.duration" = [60.0]
"time.transient" = [10.0]
"perturbation.table1_variation" = [0.2]
"environment.current_E" = [0.3]
""")
    assert main(["campaign", str(spec), "--workers", "1", "--out", str(folder / "out")]) == 0
    return folder / "out"


def test_campaign_compare_json_is_agdi_compares_for_the_same_seeds(law_campaign, tmp_path):
    """Case by case and law by law, the campaign's rows hold the metrics `agdi compare
    --runs 2 --seed 21` gives, in compare's order (each case under each law)."""
    doc = json.loads((law_campaign / "compare.json").read_text())
    assert doc["laws"] == ["agdi", "pid"]
    assert [(r["case"], r["law"]) for r in doc["rows"]] == [
        ("helix, duration=60, transient=10, table1_variation=0.2, current_E=0.3 "
         "(2 seeds from 21)", "agdi"),
        ("helix, duration=60, transient=10, table1_variation=0.2, current_E=0.3 "
         "(2 seeds from 21)", "pid"),
        ("staircase, duration=60, transient=10, table1_variation=0.2, current_E=0.3 "
         "(2 seeds from 21)", "agdi"),
        ("staircase, duration=60, transient=10, table1_variation=0.2, current_E=0.3 "
         "(2 seeds from 21)", "pid")]
    for r in doc["rows"]:  # as the campaign file names it, relative to the file
        assert not Path(r["scenario"]).is_absolute()
        assert (law_campaign.parent / r["scenario"]).resolve() == (
            SCENARIOS / f"{r['case'].split(',')[0]}.toml").resolve()
        assert r["set"] == ["time.duration=60.0", "time.transient=10.0",
                            "perturbation.table1_variation=0.2", "environment.current_E=0.3"]
    for name, rows in (("helix.toml", doc["rows"][:2]), ("staircase.toml", doc["rows"][2:])):
        sets = [f"--set={s}" for s in SHORT]
        out = tmp_path / name
        assert main(["compare", str(SCENARIOS / name), "--runs", "2", "--seed", "21",
                     "--laws", "agdi,pid", "--no-figures", "--out", str(out), *sets]) == 0
        theirs = json.loads((out / "compare.json").read_text())["rows"]
        assert [r["metrics"] for r in rows] == [r["metrics"] for r in theirs]
        assert [r["per_run"] for r in rows] == [r["per_run"] for r in theirs]
    text = (law_campaign / "compare.md").read_text()
    assert text == compare.markdown(doc["rows"])


def test_a_channel_of_nulls_is_empty():
    """A run stopped before its transient has no RMS: read back from the table its columns
    are null, and its summary's channel is empty (left out of the means, as in compare)."""
    sc = scenario.load(SCENARIOS / "helix.toml", SHORT)
    v = batch.variant(sc, 11)
    row = {**block.flat_metrics(v.summary), "stopped": "diverged"}
    row.update({k: None for k in row if k.startswith("rms_error_m_")})
    assert laws.summary(row, None)["rms_error_m"] == {}
    assert laws.summary(row, None)["p95_error_m"] == v.summary["p95_error_m"]


def test_a_failed_run_counts_as_stopped_and_is_left_out_of_the_means(law_campaign, tmp_path):
    """A run that failed in its worker (a row with a cause and no metrics) is one more
    stopped run of its case; the means are those of the runs that have metrics."""
    c = spec.read(law_campaign.parent / "laws.toml")
    shutil.copy(law_campaign / "runs.parquet", tmp_path / "runs.parquet")
    runs = table.RunTable(tmp_path / "runs.parquet", c)
    before = laws.rows(runs)
    runs.add([{"scenario": "helix", "seed": 23, **c.points[0].grid, "stopped": "failed: boom",
               "wall_time_s": None}])
    after = laws.rows(runs)
    assert after[0]["case"] == before[0]["case"].replace("2 seeds", "3 seeds")
    assert after[0]["metrics"] == {**before[0]["metrics"], "runs": 3, "stopped": 1}
    assert after[0]["per_run"][-1] == {"seed": 23, "rms_m": None, "saturated": None,
                                       "stopped": "failed: boom"}
    assert after[1:] == before[1:]
    # read back from the table (a resumed campaign), the failed row has every column, null
    runs.write()
    again = laws.rows(table.RunTable(tmp_path / "runs.parquet", c))
    assert again[0]["metrics"] == after[0]["metrics"]


def test_criteria_judges_a_campaign_like_a_comparison(law_campaign, capsys):
    """One verdict per case (the grid point less the law), in order, and the count."""
    code = criteria.main([str(law_campaign / "compare.json")])
    out = capsys.readouterr().out.splitlines()
    verdicts = [line for line in out if line.startswith(("pass  ", "FAIL  "))]
    assert [line[6:].split(":")[0].split(",")[0] for line in verdicts] == ["helix", "staircase"]
    passed = sum(line.startswith("pass") for line in verdicts)
    assert out[-1] == f"{passed} of 2 cases pass (MBARI {passed}/2)"
    assert code == (0 if passed == 2 else 1)


def test_no_law_in_the_grid_no_comparison(tmp_path):
    spec = tmp_path / "one.toml"
    spec.write_text(f"""name = "one"
scenarios = ["{SCENARIOS / 'helix.toml'}"]
seeds = 1
[grid]
"time.duration" = [20.0]
"time.transient" = [5.0]
""")
    assert main(["campaign", str(spec), "--workers", "1", "--out", str(tmp_path / "out")]) == 0
    assert not (tmp_path / "out" / "compare.json").exists()
    assert not (tmp_path / "out" / "compare.md").exists()
