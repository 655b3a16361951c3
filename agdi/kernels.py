"""Loading the generated kernels: compiled C from a cache keyed by the source hash.

The C source of generated/<vehicle>/ is compiled once with the system C compiler into
the cache (AGDI_CACHE, else XDG_CACHE_HOME/agdi, else ~/.cache/agdi) and loaded with
casadi.external. Where no C compiler is found the serialised functions run on the CasADi
virtual machine instead: the same numbers, slower. Nothing here imports SymPy.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca

from agdi.errors import UserError

GENERATED = Path(__file__).resolve().parent.parent / "generated"
CFLAGS = ("-O2", "-fPIC", "-shared")  # no -ffast-math: results must match the VM bit for bit
OPENMP = "-fopenmp"  # for the batch kernel's parallel map; dropped if the compiler lacks it


@dataclass(frozen=True)
class Kernels:
    """The kernels of one vehicle: functions by short name, and how they run."""

    vehicle: str
    manifest: dict[str, Any]
    functions: dict[str, ca.Function]
    mode: str  # "compiled" or "vm"
    compile_s: float  # seconds spent compiling in this call (0 when cached)


def cache_dir() -> Path:
    """Where compiled kernels are kept."""
    if os.environ.get("AGDI_CACHE"):
        return Path(os.environ["AGDI_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "agdi"


def find_compiler() -> str | None:
    """The C compiler: $CC, else cc, gcc or clang on the PATH."""
    for name in filter(None, (os.environ.get("CC"), "cc", "gcc", "clang")):
        found = shutil.which(name)
        if found:
            return found
    return None


def read_manifest(vehicle: str) -> dict[str, Any]:
    """generated/<vehicle>/manifest.json."""
    path = GENERATED / vehicle / "manifest.json"
    if not path.exists():
        known = sorted(p.name for p in GENERATED.iterdir() if (p / "manifest.json").exists())
        raise UserError(f"vehicle {vehicle!r} has no generated kernels; allowed: "
                        f"{', '.join(known)} (or run `agdi generate`)")
    return json.loads(path.read_text())


def compile_library(source: Path, compiler: str, cache: Path | None = None
                    ) -> tuple[Path, float]:
    """The shared library of a C source, compiled into the cache unless already there."""
    digest = hashlib.sha256(source.read_bytes() + " ".join(CFLAGS).encode()).hexdigest()[:16]
    target = (cache or cache_dir()) / digest / (source.stem + ".so")
    if target.exists():
        return target, 0.0
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".so")
    os.close(fd)
    start = time.perf_counter()
    for flags in ((*CFLAGS, OPENMP), CFLAGS):
        proc = subprocess.run([compiler, *flags, str(source), "-o", tmp, "-lm"],
                              capture_output=True, text=True)
        if proc.returncode == 0:
            break
    else:
        os.unlink(tmp)
        raise RuntimeError(f"compiling {source.name} failed:\n{proc.stderr}")
    os.replace(tmp, target)  # atomic: a concurrent run sees the whole library or none
    return target, time.perf_counter() - start


_LOADED: dict[str, dict[str, ca.Function]] = {}


def _external(library: str, names: tuple[str, ...]) -> dict[str, ca.Function]:
    """The functions of a compiled library, loaded once per process and never unloaded.

    The library links libgomp (the batch kernel's OpenMP loop). Unloading it while the
    OpenMP worker threads live crashes the process later (CasADi issue #2447, seen here as
    intermittent segfaults), so the loaded functions are kept for the process's lifetime.
    """
    if library not in _LOADED:
        _LOADED[library] = {n: ca.external(n, library) for n in names}
    return _LOADED[library]


def load_kernels(vehicle: str, mode: str = "compiled") -> Kernels:
    """Load the kernels of a vehicle, compiled (default) or on the CasADi VM ("vm")."""
    manifest = read_manifest(vehicle)
    folder = GENERATED / vehicle
    names = list(manifest["functions"])
    compile_s = 0.0
    compiler = find_compiler() if mode == "compiled" else None
    if mode == "compiled" and compiler is None:
        print("agdi: no C compiler found (set CC or install gcc); running the kernels on the "
              "CasADi virtual machine, slower", file=sys.stderr)
    if compiler is not None:
        library, compile_s = compile_library(folder / manifest["c_file"], compiler)
        functions = _external(str(library), tuple(names))
        mode = "compiled"
    else:
        functions = {}
        for line in (folder / manifest["vm_file"]).read_text().splitlines():
            if line and not line.startswith("#"):
                name, blob = line.split(" ", 1)
                if not name.endswith("_batch"):  # the VM runs batches one run at a time
                    functions[name] = ca.Function.deserialize(blob)
        mode = "vm"
    prefix = f"agdi_{vehicle}_"
    short = {n[len(prefix):]: f for n, f in functions.items()}
    return Kernels(vehicle, manifest, short, mode, compile_s)


def parameter_vector(kernels: Kernels, params: dict[str, float]) -> Any:
    """The kernels' p: plant parameters in manifest order, then M^-1 from `mass_inverse`."""
    import numpy as np

    plant = np.array([params[n] for n in kernels.manifest["plant_parameters"]], dtype=float)
    m_inv = np.asarray(kernels.functions["mass_inverse"](plant), dtype=float).ravel()
    return np.concatenate([plant, m_inv])
