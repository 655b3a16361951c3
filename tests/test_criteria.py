"""tools/criteria.py: the "done when" of the controller issue, checked row by row."""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import criteria  # noqa: E402

BASE = {"rms_m": 1.0, "settling_y_s": [30.0, None], "settling_z_s": [40.0, None],
        "stopped": 0, "saturated": 0.01}


def test_each_check_fails_on_its_own():
    """Within 5% passes; over it fails, per check; never against never passes, never
    against a time fails; saturation counts on MBARI cases only."""
    assert criteria.failures(dict(BASE, rms_m=1.05), BASE, True, 0.05, 0.05) == []
    assert criteria.failures(dict(BASE, rms_m=1.06), BASE, True, 0.05, 0.05) == [
        "RMS 1.060 > 1.05 x 1.000 m"]
    assert criteria.failures(dict(BASE, settling_y_s=[31.5, None]), BASE, True, 0.05,
                             0.05) == []
    assert criteria.failures(dict(BASE, settling_y_s=[31.6, None]), BASE, True, 0.05,
                             0.05) == ["settling y step 1 32 > 30 s"]
    assert criteria.failures(dict(BASE, settling_z_s=[None, None]), BASE, True, 0.05,
                             0.05) == ["settling z step 1 inf > 40 s"]
    assert criteria.failures(dict(BASE, stopped=1), BASE, True, 0.05, 0.05) == ["1 stopped"]
    assert criteria.failures(dict(BASE, saturated=0.051), BASE, True, 0.05, 0.05) == [
        "saturated 5.1% > 5%"]
    assert criteria.failures(dict(BASE, saturated=0.051), BASE, False, 0.05, 0.05) == []
    helix = dict(BASE, settling_y_s=None, settling_z_s=None)
    assert criteria.failures(helix, helix, True, 0.05, 0.05) == []


def test_command_counts_cases_and_exits_1_on_a_miss(tmp_path, capsys):
    def row(case, scenario, law, **metrics):
        return {"case": case, "scenario": scenario, "law": law, "metrics": dict(BASE, **metrics)}

    rows = [row("a", "scenarios/helix.toml", "agdi"), row("a", "scenarios/helix.toml", "pid"),
            row("b", "scenarios/remus-staircase.toml", "agdi", saturated=0.5),
            row("b", "scenarios/remus-staircase.toml", "pid")]
    path = tmp_path / "compare.json"
    path.write_text(json.dumps({"laws": ["agdi", "pid"], "rows": rows}))
    assert criteria.main([str(path)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "2 of 2 cases pass (MBARI 1/1, REMUS 1/1)"
    rows[0]["metrics"]["rms_m"] = 2.0
    path.write_text(json.dumps({"laws": ["agdi", "pid"], "rows": rows}))
    assert criteria.main([str(path)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("FAIL  a: RMS 2.000")
    assert out[-1] == "1 of 2 cases pass (MBARI 0/1, REMUS 1/1)"
    assert criteria.main([str(tmp_path / "missing.json")]) == 2
    assert "missing.json: not a readable compare.json" in capsys.readouterr().err


def test_margins_are_geometric_means_and_leave_out_unsettled_cases():
    helix = dict(BASE, settling_y_s=None, settling_z_s=None)
    stairs = {"rms_m": 2.0, "settling_y_s": [30.0], "settling_z_s": [50.0]}
    quick = dict(stairs, rms_m=1.0, settling_y_s=[20.0], settling_z_s=[20.0])
    never = dict(stairs, settling_z_s=[None])
    text = criteria.margins([(dict(helix, rms_m=4.0), helix), (quick, stairs), (never, stairs),
                             (stairs, never)])
    assert text == ("geometric mean of RMS / the baseline's over 4 cases: 1.189; of summed "
                    "settling time / the baseline's over 1 staircase cases: 0.500 (2 with a "
                    "step left unsettled not counted)")
    assert criteria.margins([(helix, helix)]) == (
        "geometric mean of RMS / the baseline's over 1 cases: 1.000")


def test_tally_leaves_out_a_vehicle_without_cases():
    """Counts per vehicle only for the vehicles a set has: a set of MBARI cases alone is
    'passed/cases (MBARI passed/cases)', with no 'REMUS 0/0'."""
    ok = criteria.Verdict("a", True, [], BASE, BASE)
    bad = criteria.Verdict("b", True, ["RMS"], BASE, BASE)
    assert criteria.tally([ok, bad]) == "1/2 (MBARI 1/2)"
    assert criteria.count_line([ok, bad]) == "1 of 2 cases pass (MBARI 1/2)"
    remus = criteria.Verdict("c", False, [], BASE, BASE)
    assert criteria.tally([remus, bad]) == "1/2 (MBARI 0/1, REMUS 1/1)"


def test_paired_runs_count_the_seeds_the_law_wins():
    """A lower RMS on the same seed wins, a tie does not; the baseline's stopped run loses to
    a finished one, the law's stopped run loses whatever the baseline's; a seed only one law
    ran is not a pair."""
    def run(seed, rms, stopped=None):
        return {"seed": seed, "rms_m": rms, "saturated": 0.0, "stopped": stopped}

    law = [run(1, 1.0), run(2, 2.0), run(3, 5.0), run(4, 1.0, "diverged"), run(5, 0.1)]
    base = [run(1, 1.5), run(2, 2.0), run(3, 9.0, "diverged"), run(4, 3.0), run(6, 1.0)]
    assert criteria.paired_runs(law, base) == (2, 4)
    assert criteria.paired_runs([], base) == (0, 0)


def test_cases_of_several_seeds_print_their_paired_runs(tmp_path, capsys):
    def row(case, law, runs):
        return {"case": case, "scenario": "scenarios/helix.toml", "law": law,
                "metrics": BASE, "per_run": [{"seed": s, "rms_m": r, "saturated": 0.0,
                                              "stopped": None} for s, r in runs]}

    rows = [row("a", "agdi", [(1, 1.0), (2, 3.0)]), row("a", "pid", [(1, 2.0), (2, 2.0)]),
            row("b", "agdi", [(1, 1.0)]), row("b", "pid", [(1, 2.0)])]
    path = tmp_path / "compare.json"
    path.write_text(json.dumps({"laws": ["agdi", "pid"], "rows": rows}))
    assert criteria.main([str(path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "pass  a [wins 1 of 2 seeds]"
    assert out[1] == "pass  b"
    assert out[2] == ("per seed, over the 1 cases of several seeds: the law's run wins (a "
                      "lower RMS, or the baseline's stopped) on 1 of 2 paired runs")
    assert out[-1] == "2 of 2 cases pass (MBARI 2/2)"


def test_unsettled_line_compares_the_residuals_of_levels_neither_law_settles():
    """Only steps where both settle never count: step 2 of y (0.2 against 0.4 m, lower)
    and of z (0.3 against 0.2 m, higher); step 1 (both settled) does not, nor a case
    without residuals (rows of before the metric) or a helix."""
    law = dict(BASE, residual_y_m=[0.01, 0.2], residual_z_m=[0.02, 0.3])
    base = dict(BASE, residual_y_m=[0.01, 0.4], residual_z_m=[0.01, 0.2])
    helix = dict(BASE, settling_y_s=None, settling_z_s=None)
    # a level only the law leaves unsettled is a miss, not a tie: not counted
    alone = dict(law, settling_z_s=[None, None])
    verdicts = [criteria.Verdict("a", False, [], law, base),
                criteria.Verdict("b", False, [], BASE, BASE),
                criteria.Verdict("c", True, [], helix, helix),
                criteria.Verdict("d", False, ["settling z step 1"], alone, base)]
    assert criteria.unsettled_line(verdicts[:3]) == (
        "of the 2 levels neither law settles: the law's level residual is lower on 1, its "
        "ratio to the baseline's 0.866 (geometric mean)")
    assert criteria.unsettled_line(verdicts[3:]).startswith("of the 2 levels")  # not z step 1
    assert criteria.unsettled_line(verdicts[1:3]) is None


def test_compare_row_takes_each_axis_worst_residual_and_settling_over_the_runs():
    """compare.row_metrics over two runs: per step and axis the larger residual and the
    longer settling time (a run that never settles makes the step never)."""
    from agdi import compare

    def summary(res_y, res_z, settle_z):
        channels = {"theta": 0.0, "psi": 0.0}
        return {"stopped": None, "rms_error_m": {"3d": 1.0}, "p95_error_m": {"3d": 1.0},
                "max_error_m": {"3d": 1.0}, "saturated_fraction": 0.0,
                "rate_limited_fraction": 0.0, "rms_deflection_deg": channels,
                "rms_deflection_rate_deg_s": channels,
                "overshoot": [{"step": 1, "y": 0.0, "z": 0.0}],
                "settling_time_s": [{"step": 1, "y": 30.0, "z": settle_z}],
                "level_residual_m": [{"step": 1, "y": res_y, "z": res_z}]}

    m = compare.row_metrics([summary(0.1, 0.4, 50.0), summary(0.3, 0.2, 60.0)])
    assert m["residual_y_m"] == [0.3] and m["residual_z_m"] == [0.4]
    assert m["settling_z_s"] == [60.0]
    assert compare.row_metrics([summary(0.1, 0.4, 50.0),
                                summary(0.3, 0.2, None)])["settling_z_s"] == [None]


def test_several_files_are_judged_together_each_case_named_with_its_folder(tmp_path, capsys):
    """Two sets holding a case of the same name: two cases, counted together; a baseline
    file beside several is refused with one line and exit 2."""
    for name, rms in (("a", 1.0), ("b", 2.0)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "compare.json").write_text(json.dumps({"rows": [
            {"case": "same", "scenario": "scenarios/staircase.toml", "law": law,
             "metrics": dict(BASE, rms_m=value)}
            for law, value in (("agdi", rms), ("pid", 1.5))]}))
    files = [str(tmp_path / n / "compare.json") for n in "ab"]
    assert criteria.main(files) == 1
    out = capsys.readouterr().out
    assert "pass  a: same" in out and "FAIL  b: same" in out
    assert out.splitlines()[-1].startswith("1 of 2 cases pass")
    assert criteria.main([*files, "--baseline-json", files[0]]) == 2
    assert "not of 2" in capsys.readouterr().err
