"""docs/controller.md's tables of the corrected and the printed law's variants, measured again.

    .venv/bin/python tools/variant_table.py [--check] [--doc FILE]

Each row of the table under a heading of TABLES ("## Corrected AGDI: what each of its
choices does", "## Printed AGDI: variants, measured") names a variant and its `--set`s
(`(defaults)` for none); every cell is one `agdi run` of the column's scenario with the
table's law and them: for a staircase the settling time of each step in y and z and the
saturated fraction, for the helix the RMS and max 3-D error and the saturated fraction
("(stopped)" after a run that stopped). The rows' labels and sets are read from the doc
and their cells rewritten (atomically); with --check nothing is written and the exit
status is 1 when a cell differs from the measurement (the doc is not at the shipped law),
else 0.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from agdi import results, runner, scenario  # noqa: E402

HEADING = "## Corrected AGDI: what each of its choices does"
Column = tuple[str, tuple[str, ...]]  # (scenario file, its overrides)
# Each table: its heading, and the (scenario, overrides) of its columns after "variant" and
# "--set", every one run under the table's law.
TABLES: dict[str, tuple[Column, ...]] = {
    HEADING: (("staircase.toml", ()), ("helix.toml", ()), ("remus-staircase.toml", ()),
              ("remus-staircase.toml", ("environment.wave_amplitude=1.0",)),
              ("staircase.toml", ("environment.current_E=0.5",))),
    "## Printed AGDI: variants, measured": (
        ("staircase.toml", ("controller.law=agdi_printed",)),
        ("helix.toml", ("controller.law=agdi_printed",))),
}


def _steps(entries: list[dict[str, Any]], axis: str) -> str:
    return "/".join("never" if e[axis] is None else f"{e[axis]:.0f}" for e in entries)


def cell(summary: dict[str, Any], stopped: bool = False) -> str:
    """One cell: 'y 37/37/37 s, z 82/82/82 s, sat 2.7%' or '0.197 m (max 0.37), sat 0.1%',
    with ' (stopped)' after a run that stopped."""
    sat = f"sat {100 * summary['saturated_fraction']:.1f}%" + (" (stopped)" if stopped else "")
    if "settling_time_s" in summary:
        st = summary["settling_time_s"]
        return f"y {_steps(st, 'y')} s, z {_steps(st, 'z')} s, {sat}"
    return (f"{summary['rms_error_m']['3d']:.3f} m (max {summary['max_error_m']['3d']:.2f}), "
            f"{sat}")


def measure(sets: list[str], columns: tuple[Column, ...]) -> list[str]:
    """The row's cells: each column's scenario run with `sets`."""
    out = []
    for name, extra in columns:
        sc = scenario.load(ROOT / "scenarios" / name, [*extra, *sets])
        run, _, summary = runner.closed_loop_run(sc)
        out.append(cell(summary, run.stopped))
    return out


def refreshed(doc: str) -> tuple[str, list[str]]:
    """The doc with every table of TABLES measured again, and the labels of the rows
    changed; ValueError when the doc lacks one of the tables."""
    lines = doc.split("\n")
    changed = []
    for heading, columns in TABLES.items():
        heads = [i for i in range(len(lines)) if lines[i] == heading]
        tables = [i for i in range(heads[0] if heads else len(lines), len(lines))
                  if lines[i].startswith("| variant |")]
        if not tables:
            raise ValueError(f"no '| variant |' table under {heading!r}")
        i = tables[0] + 2
        while i < len(lines) and lines[i].startswith("|"):
            label, sets = (c.strip() for c in lines[i].strip("|").split("|")[:2])
            args = [] if sets == "`(defaults)`" else sets.strip("`").split()
            row = f"| {label} | {sets} | " + " | ".join(measure(args, columns)) + " |"
            if row != lines[i]:
                changed.append(label)
            lines[i] = row
            i += 1
    return "\n".join(lines), changed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if a cell differs from its measurement")
    parser.add_argument("--doc", type=Path, default=ROOT / "docs" / "controller.md")
    args = parser.parse_args(argv)
    try:
        text, changed = refreshed(args.doc.read_text())
    except (OSError, ValueError) as exc:
        print(f"variant_table: {args.doc}: {exc}", file=sys.stderr)
        return 2
    if args.check:
        print(f"row(s) differ: {'; '.join(changed)}" if changed else "every row matches")
        return 1 if changed else 0
    if changed:
        results.write_bytes(args.doc, text.encode())
    print(f"rows re-measured and changed: {'; '.join(changed) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
