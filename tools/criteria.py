"""Check a comparison against the "done when" of the controller issue, row by row.

    .venv/bin/python tools/criteria.py results/comparison/compare.json [MORE.json ...] [--law agdi]
        [--baseline pid] [--baseline-json OTHER/compare.json] [--tolerance 0.05]
        [--saturation 0.05]

For every case of `agdi compare`'s compare.json: the law's RMS error at most
(1 + tolerance) times the baseline's, each step's settling time (y and z) at most
(1 + tolerance) times the baseline's (a step that never settles counts as infinite, so
"never" against "never" passes and "never" against a time fails), no stopped run, and on
an MBARI case (a scenario file not named remus-*) at most `saturation` of the steps
saturated. Prints one line per case, the failing checks named (and for a case of several
seeds, on how many the law's run beats the baseline's run of the same seed: `paired_runs`),
the paired runs' total, on the levels neither law settles how their level residuals
compare (`unsettled_line`: what a "never" against "never" pass hides), a line of margins
(the geometric means of `margins`, finer than
the count), then the count, in all and per vehicle (docs/comparison.md's summary table);
exit 1 when any case fails. The criteria are the issue's, not a statistic: a tie within
the tolerance passes.

`--baseline-json` takes the baseline's rows from another compare.json of the same cases (a
variant of the law run with `--laws agdi --set ...` against the full comparison). A
campaign whose grid varies controller.law writes a compare.json of the same form (a case
per grid point, over its seeds), judged the same way.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, NamedTuple


def _settling(values: list[Any] | None) -> list[float]:
    """Settling times per step (none for a helix), a step that never settles as inf."""
    return [math.inf if v is None else float(v) for v in values or []]


def _rows(path: Path) -> list[dict[str, Any]]:
    """The rows of an `agdi compare` compare.json; ValueError naming the file otherwise."""
    try:
        rows = json.loads(path.read_text())["rows"]
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError) as exc:
        raise ValueError(f"{path}: not a readable compare.json of agdi compare "
                         f"({type(exc).__name__})") from None
    return rows


def failures(law: dict[str, Any], base: dict[str, Any], mbari: bool, tolerance: float,
             saturation: float) -> list[str]:
    """The checks a case fails (empty when it passes)."""
    out = []
    if law["rms_m"] > (1 + tolerance) * base["rms_m"]:
        out.append(f"RMS {law['rms_m']:.3f} > {1 + tolerance:g} x {base['rms_m']:.3f} m")
    for axis in ("y", "z"):
        mine, theirs = (_settling(m[f"settling_{axis}_s"]) for m in (law, base))
        for k, (a, b) in enumerate(zip(mine, theirs, strict=True)):
            if a > (1 + tolerance) * b:
                out.append(f"settling {axis} step {k + 1} {a:.0f} > {b:.0f} s")
    if law["stopped"]:
        out.append(f"{law['stopped']} stopped")
    if mbari and law["saturated"] > saturation:
        out.append(f"saturated {100 * law['saturated']:.1f}% > {100 * saturation:g}%")
    return out


def _gmean(ratios: list[float]) -> float:
    """The geometric mean of positive ratios."""
    return math.exp(sum(map(math.log, ratios)) / len(ratios))


def margins(pairs: list[tuple[dict[str, Any], dict[str, Any]]]) -> str:
    """A summary beside the count, (law, baseline) metrics per case: the geometric mean over
    the cases of the law's RMS over the baseline's, and over the staircase cases of its
    summed settling time over the baseline's (a case where either law leaves a step
    unsettled is left out of the second, and counted)."""
    rms = [law["rms_m"] / base["rms_m"] for law, base in pairs]
    settled, unsettled = [], 0
    for law, base in pairs:
        times = [_settling(m["settling_y_s"]) + _settling(m["settling_z_s"])
                 for m in (law, base)]
        if not times[0]:
            continue
        if math.inf in times[0] + times[1]:
            unsettled += 1
        else:
            settled.append(sum(times[0]) / sum(times[1]))
    text = f"geometric mean of RMS / the baseline's over {len(rms)} cases: {_gmean(rms):.3f}"
    if settled:
        text += (f"; of summed settling time / the baseline's over {len(settled)} staircase "
                 f"cases: {_gmean(settled):.3f}")
    return text + (f" ({unsettled} with a step left unsettled not counted)" if unsettled else "")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("compare_json", type=Path, nargs="+",
                        help="one or more compare.json, judged together (each case then "
                             "named with its folder)")
    parser.add_argument("--law", default="agdi")
    parser.add_argument("--baseline", default="pid")
    parser.add_argument("--baseline-json", type=Path)
    parser.add_argument("--tolerance", type=float, default=0.05)
    parser.add_argument("--saturation", type=float, default=0.05)
    args = parser.parse_args(argv)
    try:
        if len(args.compare_json) > 1 and args.baseline_json:
            raise ValueError("--baseline-json takes the baseline of one compare.json, not "
                             f"of {len(args.compare_json)}")
        rows = _rows(args.compare_json[0]) if len(args.compare_json) == 1 else [
            # the same case name may be in two sets: each case named with its folder
            {**r, "case": f"{path.parent.name}: {r['case']}"}
            for path in args.compare_json for r in _rows(path)]
        if args.baseline_json:
            rows += [r for r in _rows(args.baseline_json) if r["law"] == args.baseline]
    except ValueError as exc:
        print(f"criteria: {exc}", file=sys.stderr)
        return 2
    try:
        verdicts = judge(rows, args.law, args.baseline, args.tolerance, args.saturation)
    except ValueError as exc:
        print(f"criteria: {exc}", file=sys.stderr)
        return 2
    for v in verdicts:
        wins, pairs = v.seeds
        print(f"{'FAIL' if v.failed else 'pass'}  {v.case}"
              + (f": {'; '.join(v.failed)}" if v.failed else "")
              + (f" [wins {wins} of {pairs} seeds]" if pairs > 1 else ""))
    for line in (paired_line(verdicts), unsettled_line(verdicts)):
        if line is not None:
            print(line)
    print(margins([(v.law, v.base) for v in verdicts]))
    print(count_line(verdicts))
    return 0 if all(not v.failed for v in verdicts) else 1


class Verdict(NamedTuple):
    """One case judged: its name, its vehicle, the checks it fails, both laws' metrics, and
    (wins, pairs) of paired_runs."""

    case: str
    mbari: bool
    failed: list[str]
    law: dict[str, Any]
    base: dict[str, Any]
    seeds: tuple[int, int] = (0, 0)


def paired_runs(law: list[dict[str, Any]], base: list[dict[str, Any]]) -> tuple[int, int]:
    """Over the seeds both laws ran (compare.json's per_run): on how many the law's run
    wins, and how many. A run wins when it finished and either its RMS is under the
    baseline's run of the same seed or that run stopped; a stopped run loses."""
    theirs = {r["seed"]: r for r in base}
    pairs = [(r, theirs[r["seed"]]) for r in law if r["seed"] in theirs]
    wins = sum(1 for mine, other in pairs if not mine["stopped"] and (
        other["stopped"] or mine["rms_m"] < other["rms_m"]))
    return wins, len(pairs)


def paired_line(verdicts: list[Verdict]) -> str | None:
    """'per seed, over the cases of several seeds: ...' (None when no case has several)."""
    several = [v.seeds for v in verdicts if v.seeds[1] > 1]
    if not several:
        return None
    wins, pairs = (sum(x) for x in zip(*several, strict=True))
    return (f"per seed, over the {len(several)} cases of several seeds: the law's run wins "
            f"(a lower RMS, or the baseline's stopped) on {wins} of {pairs} paired runs")


def unsettled_line(verdicts: list[Verdict]) -> str | None:
    """'of the levels neither law settles: ...': on the steps and axes where both laws'
    settling is never (a pass, "never" against "never"), on how many the law's level
    residual (the largest error over the level's last tenth, agdi/metrics.py
    level_residuals) is lower than the baseline's, and the geometric mean of their ratio;
    None when there is no such level with residuals in the rows."""
    ratios = []
    for v in verdicts:
        for axis in ("y", "z"):
            settled = [v.law.get(f"settling_{axis}_s"), v.base.get(f"settling_{axis}_s")]
            residual = [v.law.get(f"residual_{axis}_m"), v.base.get(f"residual_{axis}_m")]
            if None in settled or None in residual:
                continue
            for mine, theirs, a, b in zip(*settled, *residual, strict=True):
                if mine is None and theirs is None and a is not None and b:
                    ratios.append(a / b)
    if not ratios:
        return None
    lower = sum(1 for r in ratios if r < 1)
    return (f"of the {len(ratios)} levels neither law settles: the law's level residual is "
            f"lower on {lower}, its ratio to the baseline's {_gmean(ratios):.3f} "
            f"(geometric mean)")


def judge(rows: list[dict[str, Any]], law: str, baseline: str, tolerance: float,
          saturation: float) -> list[Verdict]:
    """The verdict on each case of compare.json rows, in their order; ValueError naming a
    case that lacks either law. An MBARI case is one whose scenario file is not REMUS's
    (remus-*)."""
    by_case: dict[str, dict[str, Any]] = {}
    for row in rows:
        by_case.setdefault(row["case"], {"scenario": row["scenario"]})[row["law"]] = row
    out = []
    for case, laws in by_case.items():
        if law not in laws or baseline not in laws:
            raise ValueError(f"{case}: needs both {law} and {baseline}")
        mbari = not Path(laws["scenario"]).name.startswith("remus")
        mine, theirs = laws[law]["metrics"], laws[baseline]["metrics"]
        seeds = paired_runs(laws[law].get("per_run", []), laws[baseline].get("per_run", []))
        out.append(Verdict(case, mbari, failures(mine, theirs, mbari, tolerance, saturation),
                           mine, theirs, seeds))
    return out


def tally(verdicts: list[Verdict]) -> str:
    """'N/M (MBARI a/b, REMUS c/d)' of the verdicts, a vehicle left out when it has no case."""
    per_vehicle = []
    for name, mbari in (("MBARI", True), ("REMUS", False)):
        mine = [v for v in verdicts if v.mbari == mbari]
        if mine:
            per_vehicle.append(f"{name} {sum(not v.failed for v in mine)}/{len(mine)}")
    return f"{sum(not v.failed for v in verdicts)}/{len(verdicts)} ({', '.join(per_vehicle)})"


def count_line(verdicts: list[Verdict]) -> str:
    """'N of M cases pass (MBARI a/b, REMUS c/d)'."""
    counts, vehicles = tally(verdicts).split(" ", 1)
    return counts.replace("/", " of ") + " cases pass " + vehicles


if __name__ == "__main__":
    sys.exit(main())
