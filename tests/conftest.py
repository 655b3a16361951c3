"""Shared test helpers."""

from __future__ import annotations

import os
from pathlib import Path

import agdi


def same_code_env(**extra: str) -> dict[str, str]:
    """The environment for a subprocess that must run the very agdi this test imported (the
    checkout, or a mutation tool's copy of it): its folder first on PYTHONPATH."""
    root = str(Path(agdi.__file__).resolve().parent.parent)
    path = os.pathsep.join(filter(None, (root, os.environ.get("PYTHONPATH"))))
    return {**os.environ, "PYTHONPATH": path, **extra}
