"""`agdi generate`: write generated/ from the derivation, or check that it is up to date."""

from __future__ import annotations

import difflib
import os
import sys
import tempfile
from pathlib import Path

from derive import export
from derive.symbols import STRUCTURES


def generated_root() -> Path:
    """The committed generated/ tree beside derive/."""
    return export.DERIVE_DIR.parent / "generated"


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".")
    with os.fdopen(fd, "w", newline="\n") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def stale_diff(root: Path, structures: list[str]) -> str:
    """Unified diff between generated/ and a fresh derivation; empty when up to date."""
    out = []
    for structure in structures:
        for name, text in export.render(structure).items():
            path = root / structure / name
            old = path.read_text() if path.exists() else ""
            if old != text:
                rel = f"generated/{structure}/{name}"
                diff = difflib.unified_diff(old.splitlines(True), text.splitlines(True),
                                            f"{rel} (committed)", f"{rel} (derived)", n=1)
                out.append("".join(list(diff)[:200]))
    return "".join(out)


def main(check: bool = False, structure: str | None = None, root: Path | None = None) -> int:
    """Regenerate (exit 0) or, with check, exit 0 when current and 1 with the diff when stale."""
    root = root or generated_root()
    structures = [structure] if structure else sorted(STRUCTURES)
    if check:
        diff = stale_diff(root, structures)
        if diff:
            sys.stdout.write(diff)
            print("generated/ is stale against derive/: run `agdi generate` (or `make generate`)"
                  " and commit the result", file=sys.stderr)
            return 1
        print(f"generated/ is up to date ({', '.join(structures)})")
        return 0
    for s in structures:
        for name, text in export.render(s).items():
            _write_atomic(root / s / name, text)
        print(f"wrote generated/{s}/")
    return 0
