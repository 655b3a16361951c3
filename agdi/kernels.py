"""Loading the generated kernels of a model structure: compiled C from a verified cache.

generated/<structure>/ holds the C source, a serialised copy for the CasADi virtual machine
and the manifest (agdi/contract.py) with the sha256 of both. Before anything runs:
- the C source must match its manifest (a hand edit is refused with the command that
  fixes it), then it is compiled once with the system C compiler into the cache
  (AGDI_CACHE, else XDG_CACHE_HOME/agdi, else ~/.cache/agdi), and the library is checked
  against the hash recorded beside it at every load: a damaged or truncated library is
  rebuilt, never loaded;
- without a C compiler, or when compiling fails, the serialised functions (checked against
  the manifest too) run on the CasADi VM instead, with one line saying so: the same numbers,
  slower. Nothing here imports SymPy.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import casadi as ca
import numpy as np

from agdi import contract as ct
from agdi.errors import UserError

CFLAGS = ("-O2", "-fPIC", "-shared")  # no -ffast-math: results must match the VM bit for bit


@dataclass(frozen=True)
class Kernels:
    """The kernels of one model structure: functions by short name, and how they run."""

    contract: ct.Contract
    functions: dict[str, ca.Function]
    mode: str  # "compiled" or "vm"
    compile_s: float  # seconds spent compiling in this call (0 when cached)

    @property
    def structure(self) -> str:
        return self.contract.structure


def generated_root() -> Path:
    """generated/: beside the package in a checkout, inside it when installed (pyproject
    maps generated/ to the package data agdi/generated)."""
    checkout = Path(__file__).resolve().parent.parent / "generated"
    if checkout.is_dir():
        return checkout
    return Path(str(resources.files("agdi") / "generated"))


def known_structures() -> list[str]:
    """The model structures that have generated kernels."""
    root = generated_root()
    return sorted(p.name for p in root.iterdir() if (p / "manifest.json").exists())


def read_contract(structure: str) -> ct.Contract:
    """The contract of a structure's kernels; an unknown structure is a one-line error."""
    if structure not in known_structures():
        raise UserError(f"model structure {structure!r} has no generated kernels; allowed: "
                        f"{', '.join(known_structures())}")
    return ct.read(generated_root() / structure)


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


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


class CompileError(Exception):
    """The C compiler failed on the generated source."""


def compile_library(source: Path, compiler: str, cache: Path | None = None
                    ) -> tuple[Path, float]:
    """The shared library of a C source, compiled into the cache unless a verified copy is
    there. Beside the library, `<name>.sha256` records its hash; a library that does not
    match it (truncated, overwritten) is rebuilt, not loaded."""
    digest = hashlib.sha256(source.read_bytes() + " ".join(CFLAGS).encode()
                            + ca.__version__.encode()).hexdigest()[:16]
    target = (cache or cache_dir()) / digest / (source.stem + ".so")
    seal = target.with_suffix(".sha256")
    if target.exists():
        try:
            if seal.read_text().strip() == _sha256(target):
                return target, 0.0
        except OSError:
            pass
        print(f"agdi: the cached library {target} is damaged; rebuilding it", file=sys.stderr)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".so")
    os.close(fd)
    start = time.perf_counter()
    try:
        proc = subprocess.run([compiler, *CFLAGS, str(source), "-o", tmp, "-lm"],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            first = (proc.stderr.strip().splitlines() or ["no message"])[0]
            raise CompileError(f"{Path(compiler).name} failed on {source.name}: {first[:160]}")
        _write_seal(seal, _sha256(Path(tmp)))
        os.replace(tmp, target)  # atomic: a concurrent run sees the whole library or none
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return target, time.perf_counter() - start


def _write_seal(seal: Path, digest: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=seal.parent, suffix=".sha256")
    with os.fdopen(fd, "w") as f:
        f.write(digest + "\n")
    os.replace(tmp, seal)


_LOADED: dict[str, dict[str, ca.Function]] = {}


def _external(library: Path, contract: ct.Contract) -> dict[str, ca.Function]:
    """The functions of a compiled library by short name, loaded once per process: a
    campaign worker steps many runs on the same library."""
    key = str(library)
    if key not in _LOADED:
        _LOADED[key] = {n: ca.external(contract.prefix + n, key) for n in contract.kernels}
    return _LOADED[key]


def _deserialized(contract: ct.Contract) -> dict[str, ca.Function]:
    """The functions of the serialised file, for the CasADi VM."""
    path = contract.path("vm")
    contract.verify("vm")
    functions = {}
    try:
        for line in path.read_text(encoding="utf-8").splitlines():
            if line and not line.startswith("#"):
                name, blob = line.split(" ", 1)
                functions[name[len(contract.prefix):]] = ca.Function.deserialize(blob)
    except (RuntimeError, ValueError) as exc:
        raise UserError(f"generated file {str(path)!r} cannot be read by CasADi "
                        f"({str(exc).splitlines()[0][:80]}); run `agdi generate`") from None
    missing = sorted(set(contract.kernels) - set(functions))
    if missing:
        raise UserError(f"generated file {str(path)!r} lacks {', '.join(missing)}; "
                        "run `agdi generate`")
    return functions


def load_kernels(structure: str, mode: str = "compiled") -> Kernels:
    """Load the kernels of a model structure, compiled (default) or on the CasADi VM."""
    contract = read_contract(structure)
    compiler = find_compiler() if mode == "compiled" else None
    if mode == "compiled" and compiler is None:
        print("agdi: no C compiler found (set CC or install gcc); running the kernels on the "
              "CasADi virtual machine, slower", file=sys.stderr)
    if compiler is not None:
        contract.verify("c")
        try:
            library, compile_s = compile_library(contract.path("c"), compiler)
            return Kernels(contract, _external(library, contract), "compiled", compile_s)
        except CompileError as exc:
            print(f"agdi: {exc}; running the kernels on the CasADi virtual machine, slower",
                  file=sys.stderr)
    return Kernels(contract, _deserialized(contract), "vm", 0.0)


def parameter_vector(kernels: Kernels, params: dict[str, float]) -> np.ndarray:
    """The kernels' p: plant parameters in contract order, then M^-1 from `mass_inverse`."""
    plant = kernels.contract.layout("p").block_names_of("plant")
    values = np.array([params[n] for n in plant], dtype=float)
    m_inv = np.asarray(kernels.functions["mass_inverse"](values), dtype=float).ravel()
    return np.concatenate([values, m_inv])
