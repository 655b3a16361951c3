"""tools/variant_table.py: docs/controller.md's table of the corrected law's choices,
re-measured cell by cell."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import variant_table  # noqa: E402


def test_cells_of_a_staircase_and_a_helix():
    stairs = {"saturated_fraction": 0.0271, "settling_time_s": [
        {"step": 1, "y": 36.6, "z": None}, {"step": 2, "y": 37.2, "z": 81.7}]}
    assert variant_table.cell(stairs) == "y 37/37 s, z never/82 s, sat 2.7%"
    helix = {"saturated_fraction": 0.00067, "rms_error_m": {"3d": 0.19712},
             "max_error_m": {"3d": 0.3712}}
    assert variant_table.cell(helix) == "0.197 m (max 0.37), sat 0.1%"
    assert variant_table.cell(helix, stopped=True) == "0.197 m (max 0.37), sat 0.1% (stopped)"


def test_a_stale_row_is_found_and_measured_again(tmp_path, capsys):
    """--check exits 1 on a row whose cells are not the law's and writes nothing; without
    it the row is measured (its label and sets kept, the text around it too); then
    --check exits 0."""
    doc = tmp_path / "controller.md"
    text = ("# C\n\n## Printed AGDI: variants, measured\n\n| variant | --set | a | b |\n"
            "|---|---|---|---|\n| sliding off | `controller.sliding_on_i=0` | x | x |\n\n"
            f"{variant_table.HEADING}\n\nintro\n\n| variant | --set | a | b | c | d | e |\n"
            "|---|---|---|---|---|---|---|\n"
            "| defaults | `(defaults)` | x | x | x | x | x |\n"
            "| no wave filter | `loop.wave_filter=0` | x | x | x | x | x |\n\nafter\n")
    doc.write_text(text)
    args = ["--doc", str(doc)]
    assert variant_table.main([*args, "--check"]) == 1
    assert ("row(s) differ: defaults; no wave filter; sliding off"
            in capsys.readouterr().out)
    assert doc.read_text() == text
    assert variant_table.main(args) == 0
    printed = doc.read_text().split("\n")[6]
    assert printed.startswith("| sliding off | `controller.sliding_on_i=0` | y 44/44/44 s, ")
    defaults, row = doc.read_text().split("\n")[14:16]
    assert "| 0.197 m (max 0.37), sat 0.0% |" in defaults  # the shipped helix
    assert row.startswith("| no wave filter | `loop.wave_filter=0` | y 34/34/34 s, z 83/83/83 s")
    assert "| 0.212 m (max 0.39), sat 0.0% |" in row  # the helix without its wave filter
    assert doc.read_text().endswith("\n\nafter\n")
    assert variant_table.main([*args, "--check"]) == 0


def test_a_doc_without_the_table_is_one_line(tmp_path, capsys):
    doc = tmp_path / "other.md"
    doc.write_text("# nothing here\n")
    assert variant_table.main(["--doc", str(doc)]) == 2
    assert variant_table.main(["--doc", str(tmp_path / "missing.md")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and all(e.startswith("variant_table: ") for e in err)
    assert "no '| variant |' table under" in err[0]
