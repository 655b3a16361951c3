"""The per-set tables of docs/comparison.md, from the sets' compare.md files.

    .venv/bin/python tools/doc_tables.py [--check] [--results results] [--doc FILE]

After `make comparison`, each section headed "### Set X ..." gets its table (the lines
starting with "|" that follow the heading's text) replaced by RESULTS/<set>/compare.md's,
the set's letter mapped to its variant file as in tools/ablations.py; after `make
law-campaigns`, each headed "### Campaign NAME ..." gets RESULTS/NAME/compare.md's (the
laws' comparison a campaign over controller.law writes). A set without results is left
as it is and named. With --check nothing is written; the exit status is
1 if any table differs from its set's results (the doc is not at the measured law), else
0.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

from ablations import SETS  # noqa: E402

HEADING = re.compile(r"^### (?:Set ([A-Z]{1,2})\b|Campaign ([a-z0-9-]+))")


def table_lines(compare_md: str) -> list[str]:
    """The markdown table of a compare.md (its lines that start with "|")."""
    return [line for line in compare_md.splitlines() if line.startswith("|")]


def refreshed(doc: str, results: Path) -> tuple[str, list[str], list[str]]:
    """(the doc with every set's table replaced by its results', the letters whose table
    changed, the letters without results)."""
    stems = dict(SETS)
    lines, out = doc.split("\n"), []
    changed, missing = [], []
    i = 0
    while i < len(lines):
        out.append(lines[i])
        m = HEADING.match(lines[i])
        i += 1
        if not m:
            continue
        while i < len(lines) and not lines[i].startswith("|") and not lines[i].startswith("#"):
            out.append(lines[i])
            i += 1
        start = i
        while i < len(lines) and lines[i].startswith("|"):
            i += 1
        letter = m.group(1) or m.group(2)
        path = results / (stems.get(letter, "?") if m.group(1) else letter) / "compare.md"
        if not path.exists():
            missing.append(letter)
            out.extend(lines[start:i])
            continue
        new = table_lines(path.read_text())
        if new != lines[start:i]:
            changed.append(letter)
        out.extend(new)
    return "\n".join(out), changed, missing


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if a table differs from its results")
    parser.add_argument("--results", type=Path, default=ROOT / "results")
    parser.add_argument("--doc", type=Path, default=ROOT / "docs" / "comparison.md")
    args = parser.parse_args(argv)
    text, changed, missing = refreshed(args.doc.read_text(), args.results)
    if missing:
        print(f"no results for set(s) {', '.join(missing)}: their tables left as they are")
    if args.check:
        if changed:
            print(f"set(s) {', '.join(changed)}: the table differs from its results")
            return 1
        print("every set's table matches its results")
        return 0
    if changed:
        tmp = args.doc.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(args.doc)
    print(f"replaced the table of set(s) {', '.join(changed) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
