"""The documents cite tests that exist, and refer to no file a clone does not have."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOCS = [ROOT / "README.md", ROOT / "scenarios" / "README.md",
        *sorted((ROOT / "docs").glob("*.md"))]


def defined_tests() -> set[str]:
    names = set()
    for path in (ROOT / "tests").glob("test_*.py"):
        names |= set(re.findall(r"^def (test_\w+)", path.read_text(), flags=re.M))
    return names


def test_every_cited_test_exists():
    """Each `test_...` named in a document is a test function, each tests/test_*.py a file."""
    functions = defined_tests()
    missing = []
    for doc in DOCS:
        text = doc.read_text()
        for name in set(re.findall(r"\b(test_\w+)\b", text)):
            if name.endswith(".py") or (ROOT / "tests" / f"{name}.py").exists():
                continue
            if name not in functions:
                missing.append(f"{doc.relative_to(ROOT)}: {name}")
        for file in set(re.findall(r"tests/(test_\w+\.py)", text)):
            if not (ROOT / "tests" / file).exists():
                missing.append(f"{doc.relative_to(ROOT)}: tests/{file}")
    assert not missing, "\n".join(sorted(missing))


def test_no_reference_outside_the_repository():
    """No document points at ../shared or other paths outside a clone."""
    for doc in [*DOCS, *sorted((ROOT / "agdi" / "data").glob("*.toml"))]:
        assert "../shared" not in doc.read_text(), doc.name


def test_skipped_comparisons_exist():
    """The tests conftest skips for derive/ mutants are test functions of the suite."""
    from conftest import COMPARE_WITH_GENERATED

    assert defined_tests() >= COMPARE_WITH_GENERATED
