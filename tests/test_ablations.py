"""tools/ablations.py: the summary table's counts, from compare.json files."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import ablations  # noqa: E402

METRICS = {"rms_m": 1.0, "settling_y_s": [30.0], "settling_z_s": [40.0], "stopped": 0,
           "saturated": 0.01}


def test_the_sets_are_the_variant_files_and_make_runs_them_in_order():
    stems = [stem for _, stem in ablations.SETS]
    assert sorted(stems) == sorted(p.stem for p in (ROOT / "scenarios").glob("comparison*.toml"))
    made = re.search(r"^SETS := (.*?)\ncomparison:", (ROOT / "Makefile").read_text(),
                     re.S | re.M).group(1).replace("\\", " ").split()
    assert made == stems[:len(made)]


def _write(path: Path, rows: list[tuple[str, str, str, dict]]) -> None:
    path.mkdir(parents=True)
    (path / "compare.json").write_text(json.dumps({"rows": [
        {"case": c, "scenario": s, "law": law, "metrics": dict(METRICS, **m)}
        for c, s, law, m in rows]}))


def test_table_counts_each_law_and_ablation_against_the_full_runs_pid(tmp_path):
    """Set A: an MBARI case every law passes but agdi_printed (RMS 2x), and a REMUS case
    gdi misses (settling 50 > 1.05 x 40 s); the ablation 'freeze off' misses the MBARI
    case; set B: a REMUS case every law passes. The other sets have
    no results: "-". The last cell totals the sets with results."""
    full = []
    for law, m in (("agdi", {}), ("gdi", {}), ("agdi_printed", {"rms_m": 2.0}), ("pid", {})):
        full.append(("a", "scenarios/staircase.toml", law, m))
    for law, m in (("agdi", {}), ("gdi", {"settling_z_s": [50.0]}), ("agdi_printed", {}),
                   ("pid", {})):
        full.append(("b", "scenarios/remus-staircase.toml", law, m))
    _write(tmp_path / "comparison", full)
    _write(tmp_path / "comparison-fresh", [("c", "scenarios/remus-staircase.toml", law, {})
                                           for law in ("agdi", "gdi", "agdi_printed", "pid")])
    _write(tmp_path / "ablations" / "freeze0" / "comparison",
           [("a", "scenarios/staircase.toml", "agdi", {"settling_y_s": [40.0]}),
            ("b", "scenarios/remus-staircase.toml", "agdi", {})])
    rows = {line.split(" | ")[0][2:]: line.split(" | ")[1:] for line in ablations.table(tmp_path)}
    assert rows["shipped agdi"][0] == "2/2 (MBARI 1/1, REMUS 1/1)"
    assert rows["gdi"][0] == "1/2 (MBARI 1/1, REMUS 0/1)"
    assert rows["agdi_printed"][0] == "1/2 (MBARI 0/1, REMUS 1/1)"
    assert rows["freeze off"][0] == "1/2 (MBARI 0/1, REMUS 1/1)"
    assert rows["obs_water=0"][0] == "-"
    assert rows["gdi"][1] == "1/1 (REMUS 1/1)"
    assert all(c.strip(" |") == "-" for c in rows["shipped agdi"][2:-1])
    # the last cell: the total over the sets with results, "-" for none
    assert rows["gdi"][-1].strip(" |") == "2/3 (MBARI 1/1, REMUS 1/2)"
    assert rows["shipped agdi"][-1].strip(" |") == "3/3 (MBARI 1/1, REMUS 2/2)"
    assert rows["obs_water=0"][-1].strip(" |") == "-"


def test_doc_tables_replaces_each_sets_table_and_checks_it(tmp_path, capsys):
    """tools/doc_tables.py: each "### Set X" section's table becomes its set's compare.md
    table (the text around it kept, a set without results left and named); --check
    writes nothing and exits 1 while a table differs, 0 once none does."""
    import doc_tables

    doc = tmp_path / "comparison.md"
    doc.write_text("# T\n\n### Set A (first)\n\nsome text\n\n| old | a |\n|---|---|\n\n"
                   "### Set B\n\n| old | b |\n\n## After\n| other | table |\n")
    results = tmp_path / "results"
    (results / "comparison").mkdir(parents=True)
    (results / "comparison" / "compare.md").write_text("# heading\n| new | a |\n|---|---|\n"
                                                       "| row | 1 |\n")
    args = ["--doc", str(doc), "--results", str(results)]
    assert doc_tables.main([*args, "--check"]) == 1
    assert "set(s) A: the table differs" in capsys.readouterr().out
    assert "| old | a |" in doc.read_text()
    assert doc_tables.main(args) == 0
    assert "no results for set(s) B" in capsys.readouterr().out
    assert doc.read_text() == ("# T\n\n### Set A (first)\n\nsome text\n\n| new | a |\n|---|---|\n"
                               "| row | 1 |\n\n### Set B\n\n| old | b |\n\n## After\n"
                               "| other | table |\n")
    assert doc_tables.main([*args, "--check"]) == 0


def test_doc_tables_replaces_a_campaigns_table(tmp_path):
    """A "### Campaign NAME" section's table becomes RESULTS/NAME/compare.md's."""
    import doc_tables

    doc = tmp_path / "comparison.md"
    doc.write_text("### Campaign laws-x (40 seeds)\n\ntext\n| old |\n\n### Set A\n| a |\n")
    (tmp_path / "laws-x").mkdir()
    (tmp_path / "laws-x" / "compare.md").write_text("| new |\n|---|\n")
    assert doc_tables.main(["--doc", str(doc), "--results", str(tmp_path)]) == 0
    assert doc.read_text() == ("### Campaign laws-x (40 seeds)\n\ntext\n| new |\n|---|\n\n"
                               "### Set A\n| a |\n")


def test_doc_tables_gives_a_set_without_a_table_its_own_and_leaves_the_next_sections(tmp_path):
    """A "### Set X" section with no table gets its set's table where its text ends; the
    next heading's table is not taken for it."""
    import doc_tables

    doc = tmp_path / "comparison.md"
    doc.write_text("### Set A\n\ntext\n## After\n| other | table |\n")
    (tmp_path / "comparison").mkdir()
    (tmp_path / "comparison" / "compare.md").write_text("| new | a |\n")
    assert doc_tables.main(["--doc", str(doc), "--results", str(tmp_path)]) == 0
    assert doc.read_text() == "### Set A\n\ntext\n| new | a |\n## After\n| other | table |\n"


def test_doc_tables_reads_a_two_letter_set(tmp_path):
    """"### Set AA" is set AA's section (comparison-aa), not set A's."""
    import doc_tables

    doc = tmp_path / "comparison.md"
    doc.write_text("### Set AA (the 27th)\n\n| old |\n\n### Set A\n\n| a |\n")
    for stem, table in (("comparison-aa", "| aa |\n"), ("comparison", "| a |\n")):
        (tmp_path / stem).mkdir()
        (tmp_path / stem / "compare.md").write_text(table)
    assert doc_tables.main(["--doc", str(doc), "--results", str(tmp_path)]) == 0
    assert doc.read_text() == "### Set AA (the 27th)\n\n| aa |\n\n### Set A\n\n| a |\n"
