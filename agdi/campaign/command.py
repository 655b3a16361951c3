"""`agdi campaign SPEC.toml`: check the campaign, skip the runs already in the table, run the
rest on Dask with a progress bar, write the table as blocks finish, then the aggregate, the
figures and, when the grid varies the law, the laws' comparison (campaign/laws.py)."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from agdi.campaign import engine, figures, laws, spec, table
from agdi.errors import UserError

# While blocks finish, the table is rewritten at most every FLUSH_S seconds, and at most
# every FLUSH_SHARE times its last write's duration (a large table: about 23 ms for 1000
# rows, measured), so the rewrites stay a small share of the client's time; and at the end.
FLUSH_S = 1.0
FLUSH_SHARE = 20.0


def _todo(campaign: spec.Campaign, done: set[table.Key]) -> list[tuple[int, int]]:
    keys = list(campaign.grid)
    return [(i, s) for i, p in enumerate(campaign.points) for s in campaign.seeds
            if table.run_key({"scenario": p.scenario.name, "seed": s, **p.grid}, keys)
            not in done]


def _progress(total: int, initial: int) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", smoothing=0.05, mininterval=0.5,
                dynamic_ncols=True)


def _report(campaign: spec.Campaign, agg: list[dict[str, Any]]) -> None:
    varied = [k for k, v in campaign.grid.items() if len(v) > 1]
    print(f"  {'scenario':12s} {'point':40s} {'runs':>5s} {'stopped':>7s} "
          f"{'RMS mean':>9s} {'p95':>7s} {'max':>7s}  [m]")
    for row in agg:
        at = ", ".join(f"{k.split('.')[-1]}={row[k]:g}" if isinstance(row[k], float)
                       else f"{k.split('.')[-1]}={row[k]}" for k in varied
                       if row[k] is not None)
        cells = [row.get(f"{figures.METRIC}_{s}") for s in ("mean", "p95", "max")]
        shown = " ".join("      -" if c is None else f"{c:7.3f}" for c in cells)
        print(f"  {row['scenario']:12s} {at:40s} {row['runs']:5d} "
              f"{100 * (row['stopped_fraction'] or 0):6.0f}%   {shown}")


def run(path: str, out: str | None = None, scheduler: str | None = None,
        workers: int | None = None, block: int | None = None,
        keep_trajectories: bool = False) -> int:
    """The command: exit status 0, or 130 when interrupted (the finished rows kept)."""
    for name, value in (("--workers", workers), ("--block", block)):
        if value is not None and value < 1:
            raise UserError(f"{name} {value}; allowed: an integer >= 1")
    if scheduler is not None and workers is not None:
        raise UserError("--workers with --scheduler; allowed: one of them (an existing "
                        "cluster has its own workers)")
    campaign = spec.read(path)
    folder = Path(out) if out else Path("results") / campaign.name
    folder.mkdir(parents=True, exist_ok=True)
    runs = table.RunTable(folder / "runs.parquet", campaign)
    todo = _todo(campaign, runs.done())
    resumed = campaign.runs - len(todo)
    start = time.perf_counter()
    if todo:
        with engine.connect(scheduler, workers) as client:
            threads = sum(client.nthreads().values())
            size = {i: block or engine.block_runs(campaign, p, len(todo), threads)
                    for i, p in enumerate(campaign.points)}
            low, high = min(size.values()), max(size.values())
            print(f"{campaign.name}: {len(todo)} runs to do ({resumed} already in "
                  f"{runs.path}), {threads} workers, "
                  f"{low if low == high else f'{low}-{high}'} runs per block; "
                  f"{engine.dashboard(client)}", file=sys.stderr)
            bar = _progress(campaign.runs, resumed)
            flushed, cost = time.perf_counter(), 0.0

            def take(rows: list[dict[str, Any]]) -> None:
                nonlocal flushed, cost
                runs.add(rows)
                bar.update(len(rows))
                if time.perf_counter() - flushed >= max(FLUSH_S, FLUSH_SHARE * cost):
                    begin = time.perf_counter()
                    runs.write()
                    flushed = time.perf_counter()
                    cost = flushed - begin

            try:
                engine.execute(client, campaign, engine.blocks(todo, size), folder,
                               keep_trajectories, take)
            except KeyboardInterrupt:
                runs.write()
                bar.close()
                print(f"agdi: interrupted; {len(runs.rows)} finished runs are in {runs.path}: "
                      "the same command resumes", file=sys.stderr)
                return 130
            runs.write()
            bar.close()
    wall = time.perf_counter() - start
    agg = table.write_aggregate(folder / "aggregate.parquet", runs)
    rows = runs.ordered()
    written = [figures.write_boxes(folder / "rms.png", runs),
               figures.write_heatmap(folder / "heatmap.png", runs), *laws.write(folder, runs)]
    stopped = sum(r["stopped"] is not None for r in rows)
    rate = f", {len(todo) / wall:.2f} runs/s" if todo else ""
    print(f"{campaign.name}: {len(rows)} runs in the table ({len(todo)} run now in "
          f"{wall:.1f} s{rate}; {resumed} resumed), {stopped} stopped")
    _report(campaign, agg)
    print(f"  {runs.path}, {folder / 'aggregate.parquet'}, "
          + ", ".join(str(p) for p in written if p is not None))
    if campaign.heatmap is None:
        print("  no heat map: the grid has fewer than two factors with several values")
    return 0
