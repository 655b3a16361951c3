"""Named layouts of the kernels' vector ports: the contract between derive/ and agdi/.

Every vector a kernel reads or writes (the closed-loop state z, the loop settings, the water,
the per-step reference, the gains, the parameters) is a sequence of named blocks of named
entries, each with its SI unit. An input the user supplies also names where the runtime
takes it from (`source`: a scenario key such as "loop.theta_max_deg", or a vehicle
quantity such as "vehicle.max_deflection") and that source's unit, so the runtime converts
and packs it by name. derive/ takes every index from these layouts, the manifest writes
them, and agdi/contract.py reads them back with the same types: no index or unit is typed
twice. Plain Python (no SymPy, no CasADi): the runtime imports this module.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property
from typing import Any


@dataclass(frozen=True)
class Entry:
    """One scalar of a port: its name, SI unit and, for user inputs, where it comes from."""

    name: str
    unit: str
    source: str = ""
    source_unit: str = ""

    @classmethod
    def from_json(cls, doc: dict[str, str]) -> Entry:
        return cls(doc["name"], doc["unit"], doc.get("source", ""), doc.get("source_unit", ""))

    def to_json(self) -> dict[str, str]:
        doc = {"name": self.name, "unit": self.unit}
        if self.source:
            doc |= {"source": self.source, "source_unit": self.source_unit}
        return doc


@dataclass(frozen=True)
class Block:
    """A named run of consecutive entries (e.g. the plant state inside z)."""

    name: str
    entries: tuple[Entry, ...]


def block(name: str, names: Iterable[str], unit: str | Iterable[str]) -> Block:
    """A block of entries without sources; `unit` is one unit for all or one per entry."""
    names = tuple(names)
    units = (unit,) * len(names) if isinstance(unit, str) else tuple(unit)
    if len(units) != len(names):
        raise ValueError(f"block {name}: {len(names)} names, {len(units)} units")
    return Block(name, tuple(Entry(n, u) for n, u in zip(names, units, strict=True)))


def gain_block(name: str, names: Iterable[str], flags: Iterable[str]) -> Block:
    """A block of controller gains, each from the scenario's [controller] table by name.

    Their units are those of the equation each one enters (agdi/data/controller.toml says
    which); a switch (one of `flags`) has the unit "flag" and takes 0 or 1.
    """
    flags = set(flags)
    names = tuple(names)
    if not flags <= set(names):
        raise ValueError(f"gain block {name}: flags {sorted(flags - set(names))} are no gains")
    return Block(name, tuple(
        Entry(g, "flag" if g in flags else "", f"controller.{g}", "flag" if g in flags else "")
        for g in names))


@dataclass(frozen=True)
class Layout:
    """The blocks of one port, in order; indices by name."""

    name: str
    blocks: tuple[Block, ...]

    def __post_init__(self) -> None:
        names = self.names
        if len(set(names)) != len(names):
            raise ValueError(f"layout {self.name}: repeated entry names")
        if len({b.name for b in self.blocks}) != len(self.blocks):
            raise ValueError(f"layout {self.name}: repeated block names")

    # Derived once per layout (the runtime looks entries up on its hot path, once a chunk).
    @cached_property
    def entries(self) -> tuple[Entry, ...]:
        return tuple(e for b in self.blocks for e in b.entries)

    @cached_property
    def names(self) -> tuple[str, ...]:
        return tuple(e.name for e in self.entries)

    @cached_property
    def _positions(self) -> dict[str, int]:
        return {n: i for i, n in enumerate(self.names)}

    @cached_property
    def _ranges(self) -> dict[str, range]:
        ranges, start = {}, 0
        for b in self.blocks:
            ranges[b.name] = range(start, start + len(b.entries))
            start += len(b.entries)
        return ranges

    def __len__(self) -> int:
        return len(self.entries)

    def index(self, name: str) -> int:
        """Position of an entry."""
        try:
            return self._positions[name]
        except KeyError:
            raise ValueError(f"layout {self.name} has no entry {name!r}") from None

    def indices(self, *names: str) -> list[int]:
        """Positions of entries or of whole blocks, in the order given."""
        out: list[int] = []
        for name in names:
            found = self._ranges.get(name)
            out.extend(found if found is not None else [self.index(name)])
        return out

    @cached_property
    def block_names(self) -> tuple[str, ...]:
        return tuple(b.name for b in self.blocks)

    def block_range(self, name: str) -> range:
        """The positions of one block."""
        try:
            return self._ranges[name]
        except KeyError:
            raise KeyError(f"layout {self.name} has no block {name!r}") from None

    def block_names_of(self, name: str) -> tuple[str, ...]:
        """The entry names of one block."""
        return tuple(self.names[i] for i in self.block_range(name))

    def sub(self, *block_names: str) -> Layout:
        """The layout of some of the blocks, in the order given (e.g. the moving part of z)."""
        found = {b.name: b for b in self.blocks}
        return Layout(f"{self.name}[{','.join(block_names)}]",
                      tuple(found[n] for n in block_names))

    @classmethod
    def from_json(cls, name: str, doc: list[dict[str, Any]]) -> Layout:
        return cls(name, tuple(Block(b["block"], tuple(Entry.from_json(e) for e in b["entries"]))
                               for b in doc))

    def to_json(self) -> list[dict[str, object]]:
        return [{"block": b.name, "entries": [e.to_json() for e in b.entries]}
                for b in self.blocks]
