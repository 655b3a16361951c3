"""`agdi generate`: write generated/ from the derivation, or check that it is up to date."""

from __future__ import annotations

import difflib
import os
import sys
import tempfile
from pathlib import Path

from derive import export

# Vehicles whose kernels are generated, with their model structure.
VEHICLES: dict[str, str] = {"mbari": "thrust_vector_ring_wing", "remus": "fixed_thrust_fins"}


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


def stale_diff(root: Path, vehicles: list[str]) -> str:
    """Unified diff between generated/ and a fresh derivation; empty when up to date."""
    out = []
    for vehicle in vehicles:
        for name, text in export.render(vehicle, VEHICLES[vehicle]).items():
            path = root / vehicle / name
            old = path.read_text() if path.exists() else ""
            if old != text:
                rel = f"generated/{vehicle}/{name}"
                diff = difflib.unified_diff(old.splitlines(True), text.splitlines(True),
                                            f"{rel} (committed)", f"{rel} (derived)", n=1)
                out.append("".join(list(diff)[:200]))
    return "".join(out)


def main(check: bool = False, vehicle: str | None = None, root: Path | None = None) -> int:
    """Regenerate (exit 0) or, with check, exit 0 when current and 1 with the diff when stale."""
    root = root or generated_root()
    vehicles = [vehicle] if vehicle else sorted(VEHICLES)
    if check:
        diff = stale_diff(root, vehicles)
        if diff:
            sys.stdout.write(diff)
            print("generated/ is stale against derive/: run `agdi generate` (or `make generate`)"
                  " and commit the result", file=sys.stderr)
            return 1
        print(f"generated/ is up to date ({', '.join(vehicles)})")
        return 0
    for v in vehicles:
        for name, text in export.render(v, VEHICLES[v]).items():
            _write_atomic(root / v / name, text)
        print(f"wrote generated/{v}/")
    return 0
