"""Writing results: a results folder is complete and consistent, or untouched.

A run writes its files into a hidden sibling of the results folder and swaps it in at the
end, with SIGINT and SIGTERM held for the two renames: an interrupt leaves the old folder
as it was (or, after the swap, the new one whole), never a mix of the two, and no file of
an older run survives beside the new ones. Every file is written whole (temporary file,
then rename). JSON is strict: a non-finite number is written as null.
"""

from __future__ import annotations

import io
import json
import math
import os
import shutil
import signal
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from agdi.errors import UserError

# Written into every results folder: a folder that holds it may be replaced by a new run.
MARKER = ".agdi-results"


def write_bytes(path: Path, data: bytes) -> None:
    """path gets data whole or not at all."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name + ".")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def strict(value: Any) -> Any:
    """value with every non-finite float replaced by None (JSON has no NaN)."""
    if isinstance(value, dict):
        return {k: strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    return value


def write_json(path: Path, doc: dict[str, Any]) -> None:
    """Strict JSON with sorted keys and a final newline (stable bytes for the same content)."""
    text = json.dumps(strict(doc), indent=2, sort_keys=True, allow_nan=False)
    write_bytes(path, (text + "\n").encode())


def write_npz(path: Path, arrays: dict[str, np.ndarray], compressed: bool = False) -> None:
    """A .npz, deflated if `compressed` (NumPy writes it with fixed zip dates: same arrays,
    same bytes)."""
    buf = io.BytesIO()
    (np.savez_compressed if compressed else np.savez)(buf, **arrays)
    write_bytes(path, buf.getvalue())


def _replaceable(out: Path) -> bool:
    return not out.exists() or (out.is_dir() and (not any(out.iterdir())
                                                  or (out / MARKER).exists()))


@contextmanager
def staged(out: Path) -> Iterator[Path]:
    """A folder to write the results of `out` into; swapped in for `out` on success.

    On an exception (an interrupt included) the staged files are removed and `out` is left
    as it was; the caller commits partial results by returning normally. `out` itself must
    be new, empty, or an earlier agdi results folder.
    """
    out = Path(out)
    if not _replaceable(out):
        raise UserError(f"--out {str(out)!r} exists and is not an agdi results folder (no "
                        f"{MARKER} file); allowed: a new or empty folder, or an earlier result")
    out.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.partial-"))
    try:
        (stage / MARKER).write_text("written by agdi; this folder is replaced by the next run\n")
        yield stage
        _swap(stage, out)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)


def _swap(stage: Path, out: Path) -> None:
    """Put stage in the place of out, with SIGINT and SIGTERM held for the renames."""
    held = {signal.SIGINT, signal.SIGTERM}
    old_mask = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        old = None
        if out.exists():
            old = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.old-"))
            os.rmdir(old)
            os.rename(out, old)
        os.chmod(stage, 0o755)
        try:
            os.rename(stage, out)
        except OSError:
            if old is not None:
                os.rename(old, out)
            raise
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old_mask)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
