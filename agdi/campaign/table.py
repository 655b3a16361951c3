"""runs.parquet (one row per run) and aggregate.parquet (one row per grid point).

The table is held in memory and rewritten whole, atomically (temporary file, then rename),
so a crash or Ctrl-C leaves the previous complete table, never a partial one. Rows are
ordered by the campaign's plan (scenario, grid point, seed), so the table does not depend on
which block finished first. The file's metadata names the campaign, its grid keys and a
hash of each scenario, so a resumed campaign adds only to a table of the same study.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from agdi.campaign.spec import Campaign, Point
from agdi.errors import UserError
from agdi.results import write_bytes

META = b"agdi.campaign"
TIMING = "wall_time_s"

Key = tuple[Any, ...]


def run_key(row: dict[str, Any], grid_keys: list[str]) -> Key:
    """What identifies a run: scenario, grid values, seed."""
    return (row["scenario"], *(row.get(k) for k in grid_keys), row["seed"])


def plan(campaign: Campaign) -> list[Key]:
    """Every run of the campaign, in table order."""
    keys = list(campaign.grid)
    return [run_key({"scenario": p.scenario.name, "seed": s, **p.grid}, keys)
            for p in campaign.points for s in campaign.seeds]


def _meta(campaign: Campaign) -> dict[str, Any]:
    return {"campaign": campaign.name, "grid": list(campaign.grid),
            "scenarios": campaign.fingerprint}


def _write(path: Path, columns: dict[str, list[Any]], meta: dict[str, Any]) -> None:
    """A parquet file of the columns; a column of nulls only is text for `stopped`, else
    numbers (a metric no run has reached yet)."""
    arrays = {}
    for name, values in columns.items():
        arr = pa.array(values)
        if pa.types.is_null(arr.type):
            arr = arr.cast(pa.string() if name == "stopped" else pa.float64())
        arrays[name] = arr
    table = pa.table(arrays).replace_schema_metadata({META: json.dumps(meta).encode()})
    buf = io.BytesIO()
    pq.write_table(table, buf, compression="zstd")
    write_bytes(path, buf.getvalue())


class RunTable:
    """The rows of DIR/runs.parquet: read back on resume, added to as blocks finish."""

    def __init__(self, path: Path, campaign: Campaign) -> None:
        self.path = path
        self.campaign = campaign
        self.grid_keys = list(campaign.grid)
        self.rows: dict[Key, dict[str, Any]] = {}
        self._order = {key: i for i, key in enumerate(plan(campaign))}
        if path.exists():
            self._resume()

    def _resume(self) -> None:
        try:
            table = pq.read_table(self.path)
        except (pa.ArrowException, OSError) as exc:
            raise UserError(f"{self.path} is not a readable table ({exc}); allowed: a "
                            "runs.parquet of this campaign, or another --out") from None
        stored = json.loads((table.schema.metadata or {}).get(META, b"{}"))
        mine = _meta(self.campaign)
        for field in ("campaign", "grid", "scenarios"):
            if stored.get(field) != mine[field]:
                raise UserError(f"{self.path} holds runs of another study ({field} "
                                f"{stored.get(field)!r}, this campaign's {mine[field]!r}); "
                                "allowed: the same campaign to resume, or another --out")
        for row in table.to_pylist():
            self.rows[run_key(row, self.grid_keys)] = row

    def done(self) -> set[Key]:
        return set(self.rows)

    def add(self, rows: list[dict[str, Any]]) -> None:
        for row in rows:
            self.rows[run_key(row, self.grid_keys)] = row

    def ordered(self) -> list[dict[str, Any]]:
        """The rows in plan order; rows of an earlier plan (other seeds) after them."""
        late = len(self._order)
        return sorted(self.rows.values(), key=lambda r: (
            self._order.get(run_key(r, self.grid_keys), late), repr(run_key(r, self.grid_keys))))

    def columns(self) -> list[str]:
        """scenario, seed, the grid keys, the metrics (sorted), stopped, wall_time_s."""
        fixed = ["scenario", "seed", *self.grid_keys]
        metrics = sorted({c for r in self.rows.values() for c in r} - {*fixed, "stopped", TIMING})
        return [*fixed, *metrics, "stopped", TIMING]

    def metrics(self) -> list[str]:
        return self.columns()[2 + len(self.grid_keys):-2]

    def write(self) -> None:
        rows = self.ordered()
        _write(self.path, {c: [r.get(c) for r in rows] for c in self.columns()},
               _meta(self.campaign))


def _stats(values: list[float]) -> tuple[float | None, float | None, float | None]:
    if not values:
        return None, None, None
    arr = np.asarray(values, dtype=float)
    return float(arr.mean()), float(np.percentile(arr, 95)), float(arr.max())


def by_point(table: RunTable) -> list[tuple[Point, list[dict[str, Any]]]]:
    """Each grid point of the campaign with its rows (seed order)."""
    groups: dict[Key, list[dict[str, Any]]] = {}
    for row in table.ordered():
        groups.setdefault(run_key(row, table.grid_keys)[:-1], []).append(row)
    return [(p, groups.get((p.scenario.name, *p.grid.values()), []))
            for p in table.campaign.points]


def aggregate(table: RunTable) -> list[dict[str, Any]]:
    """Per grid point: runs, the fraction stopped, and mean, p95 and max of every metric over
    the runs that finished (a stopped run's metrics cover only its part of the time)."""
    out = []
    for p, rows in by_point(table):
        finished = [r for r in rows if r["stopped"] is None]
        doc: dict[str, Any] = {"scenario": p.scenario.name, **p.grid, "runs": len(rows),
                               "stopped_fraction": (len(rows) - len(finished)) / len(rows)
                               if rows else None}
        for m in table.metrics():
            values = [r[m] for r in finished
                      if isinstance(r.get(m), (int, float)) and math.isfinite(r[m])]
            doc[f"{m}_mean"], doc[f"{m}_p95"], doc[f"{m}_max"] = _stats(values)
        out.append(doc)
    return out


def write_aggregate(path: Path, table: RunTable) -> list[dict[str, Any]]:
    """aggregate.parquet; returns its rows."""
    rows = aggregate(table)
    _write(path, {c: [r[c] for r in rows] for c in (rows[0] if rows else {})},
           _meta(table.campaign))
    return rows
