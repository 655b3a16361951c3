"""The summary table of docs/comparison.md: each held-out set's "done when" count for every
law, and for the default law with one of its choices switched off (an ablation).

    .venv/bin/python tools/ablations.py [--run] [--results results]

The sets' full runs (`make comparison`) must be in RESULTS/<set>/: they hold every law's
rows and the PID's, the baseline of every count. With --run, each ablation is first run
on each set found there, `agdi` only (`agdi compare --variants SET --laws agdi --set ...`,
into RESULTS/ablations/<name>/<set>/, about 5 minutes an ablation here). Prints one
markdown row per law and ablation, a cell per set, "passed/cases (MBARI a/b, REMUS c/d)"
as tools/criteria.py counts them (an ablation against the PID rows of the full run), and
"-" for a set without results; the last cell is the row's total over the sets with
results.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import criteria  # noqa: E402

# The held-out sets in docs/comparison.md's order: the letter and the variant file's stem.
SETS = (("A", "comparison"), ("B", "comparison-fresh"), ("C", "comparison-final"),
        *((c.upper(), f"comparison-{c}") for c in "defghijklmnopqrstuvwxyz"),
        ("AA", "comparison-aa"), ("AB", "comparison-ab"))
# (label in docs/comparison.md, results folder, the --set that switches the choice off)
ABLATIONS = (
    ("no change of speed in the feed-forward (pos_ff_accel=0)", "ffaccel0",
     ("controller.pos_ff_accel=0",)),
    ("no dive limit (loop.dive_max_deg=30)", "dive30", ("loop.dive_max_deg=30",)),
    ("the heading limit not widened (loop.psi_widen_deg=0)", "widen0", ("loop.psi_widen_deg=0",)),
    ("the heading limit at psi_max in a dive (loop.psi_dive=0)", "psidive0",
     ("loop.psi_dive=0",)),
    ("obs_water=0", "water0", ("controller.obs_water=0",)),
    ("the water track's low-pass from c = 0 (obs_start=0)", "start0",
     ("controller.obs_start=0",)),
    ("the running mean's start without the sea state (obs_sea=0)", "sea0",
     ("controller.obs_sea=0",)),
    ("freeze off", "freeze0", ("controller.att_freeze=0", "controller.pos_freeze=0")),
    ("the freeze without its hold (freeze_hold=0)", "hold0",
     ("controller.att_freeze_hold=0", "controller.pos_freeze_hold=0")),
    ("adaptation held at 0", "adapt0", ("controller.att_adapt=0", "controller.pos_adapt=0")),
    ("no wave filter (loop.wave_filter=0), against the PID with it", "wf0",
     ("loop.wave_filter=0",)),
)


def _rows(path: Path) -> list[dict]:
    return json.loads(path.read_text())["rows"]


def verdicts(rows: list[dict] | None, law: str = "agdi") -> list[criteria.Verdict] | None:
    """A set's verdicts for `law` against the PID (rows holding both), None without rows."""
    return None if rows is None else criteria.judge(rows, law, "pid", 0.05, 0.05)


def cells(per_set: list[list[criteria.Verdict] | None]) -> list[str]:
    """A row's cells: each set's count ("-" without results), then their total."""
    found = [v for v in per_set if v is not None]
    total = criteria.tally([v for vs in found for v in vs]) if found else "-"
    return [("-" if v is None else criteria.tally(v)) for v in per_set] + [total]


def _line(label: str, per_set: list[list[criteria.Verdict] | None]) -> str:
    return f"| {label} | " + " | ".join(cells(per_set)) + " |"


def table(results: Path) -> list[str]:
    """The markdown rows: shipped agdi, gdi, agdi_printed, then each ablation; the last
    cell of each is its total over the sets with results."""
    full = {stem: _rows(results / stem / "compare.json") for _, stem in SETS
            if (results / stem / "compare.json").exists()}
    lines = [_line(label, [verdicts(full.get(stem), law) for _, stem in SETS])
             for label, law in (("shipped agdi", "agdi"), ("gdi", "gdi"),
                                ("agdi_printed", "agdi_printed"))]
    for label, name, _ in ABLATIONS:
        per_set = []
        for _, stem in SETS:
            path = results / "ablations" / name / stem / "compare.json"
            base = [r for r in full.get(stem, []) if r["law"] == "pid"]
            per_set.append(verdicts(_rows(path) + base) if path.exists() and base else None)
        lines.append(_line(label, per_set))
    return lines


def run(results: Path) -> None:
    """Each ablation on each set with full results, agdi only."""
    agdi = Path(sys.executable).parent / "agdi"
    for _, name, sets in ABLATIONS:
        for _, stem in SETS:
            if not (results / stem / "compare.json").exists():
                continue
            overrides = [a for s in sets for a in ("--set", s)]
            subprocess.run([str(agdi), "compare", "--variants", f"scenarios/{stem}.toml",
                            "--laws", "agdi", *overrides,
                            "--out", str(results / "ablations" / name / stem)],
                           cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the ablations first")
    parser.add_argument("--results", type=Path, default=ROOT / "results")
    args = parser.parse_args(argv)
    if args.run:
        run(args.results)
    print("| law or variant | " + " | ".join(f"set {letter}" for letter, _ in SETS)
          + " | total |")
    print("|---|" + "---|" * (len(SETS) + 1))
    print("\n".join(table(args.results)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
