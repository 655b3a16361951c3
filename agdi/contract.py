"""The manifest of a generated kernel set, read as a typed contract (no CasADi here).

generated/<structure>/manifest.json is written by derive/export.py. This module reads it
and exposes what the runtime relies on: the model structure, the layout of every vector
port (named blocks of named entries with units and sources, derive/ports.py), the laws by
code, each kernel's ports, and the sha256 of each generated file. A manifest that cannot
be read, or that lacks what the runtime needs, is a one-line error naming the file.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agdi.errors import UserError
from derive.ports import Layout


@dataclass(frozen=True)
class Port:
    """One input or output of a kernel: its shape, its layout (vector ports) and whether the
    chunk kernel takes one column of it per step."""

    name: str
    shape: tuple[int, int]
    layout: str | None
    per_step: bool


@dataclass(frozen=True)
class Signature:
    """A kernel's ports in call order."""

    name: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]

    def input(self, name: str) -> Port:
        for port in self.inputs:
            if port.name == name:
                return port
        raise KeyError(f"kernel {self.name} has no input {name!r}")


@dataclass(frozen=True)
class Contract:
    """What one generated folder promises."""

    folder: Path
    structure: str
    prefix: str
    derivation_sha256: str
    casadi_version: str
    files: dict[str, tuple[str, str]]  # kind ("c", "vm") -> (file name, sha256)
    laws: tuple[str, ...]
    chunk_steps: int
    layouts: dict[str, Layout]
    kernels: dict[str, Signature]

    def layout(self, name: str) -> Layout:
        """A port layout by name (z, x, loop, env, ref, gains, p, ...)."""
        return self.layouts[name]

    def port_layout(self, kernel: str, port: str) -> Layout:
        """The layout of one kernel port."""
        name = self.kernels[kernel].input(port).layout
        if name is None:
            raise KeyError(f"{kernel}.{port} is a scalar port")
        return self.layouts[name]

    def path(self, kind: str) -> Path:
        """The generated file of a kind ("c" or "vm")."""
        return self.folder / self.files[kind][0]

    def verify(self, kind: str) -> None:
        """Refuse a generated file whose bytes are not those the manifest records."""
        path = self.path(kind)
        try:
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError as exc:
            raise UserError(f"generated file {str(path)!r} cannot be read ({exc.strerror}); "
                            "run `agdi generate` to rebuild generated/") from None
        if digest != self.files[kind][1]:
            raise UserError(f"generated file {str(path)!r} does not match its manifest (edited "
                            "by hand or damaged); run `agdi generate` to rebuild it")

    @property
    def plant_parameters(self) -> tuple[str, ...]:
        """The names of the plant parameters the vehicle file must give, in order."""
        return self.layouts["p"].block_names_of("plant")

    @property
    def gains(self) -> tuple[str, ...]:
        return self.layouts["gains"].names


def _port(name: str, doc: dict[str, Any]) -> Port:
    rows, cols = doc["shape"]
    return Port(name, (int(rows), int(cols)), doc.get("layout"), bool(doc.get("per_step")))


def read(folder: Path) -> Contract:
    """The contract of generated/<structure>/ from its manifest.json."""
    path = folder / "manifest.json"
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        layouts = {name: Layout.from_json(name, lay) for name, lay in doc["layouts"].items()}
        kernels = {
            name: Signature(name, tuple(_port(p, d) for p, d in spec["inputs"].items()),
                            tuple(_port(p, d) for p, d in spec["outputs"].items()))
            for name, spec in doc["functions"].items()
        }
        contract = Contract(
            folder=folder, structure=str(doc["structure"]), prefix=str(doc["prefix"]),
            derivation_sha256=str(doc["derivation_sha256"]),
            casadi_version=str(doc["casadi_version"]),
            files={k: (str(v["name"]), str(v["sha256"])) for k, v in doc["files"].items()},
            laws=tuple(doc["laws"]), chunk_steps=int(doc["chunk_steps"]), layouts=layouts,
            kernels=kernels)
        for needed in ("z", "x", "loop", "env", "ref", "gains", "p"):
            contract.layout(needed)
        for kernel in ("step", "chunk", "plant", "mass_inverse", "water"):
            contract.kernels[kernel]
        for kind in ("c", "vm"):
            contract.files[kind]
    except FileNotFoundError:
        raise UserError(f"manifest {str(path)!r} does not exist; run `agdi generate`") from None
    except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise UserError(f"manifest {str(path)!r} is damaged ({type(exc).__name__}: "
                        f"{str(exc)[:80]}); run `agdi generate` to rebuild it") from None
    if folder.name != contract.structure:
        raise UserError(f"manifest {str(path)!r} is for structure {contract.structure!r}, not "
                        f"{folder.name!r}; run `agdi generate` to rebuild generated/")
    return contract
