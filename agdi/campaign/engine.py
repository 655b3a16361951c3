"""The Dask engine: blocks of runs on a cluster, their rows back as each block finishes.

By default a LocalCluster of single-threaded worker processes, one per core: the runs are
serial C, so one process per core and no threads inside (OMP_NUM_THREADS=1) is what keeps a
busy machine from collapsing; the operating system shares the cores between the workers and
anything else, and no worker spins waiting for another. Blocks are a few runs each, about
TARGET_BLOCK_S of work and at least BLOCKS_PER_WORKER blocks per worker, so the Dask cost per
task (milliseconds) is small and a slow or lost worker holds back at most one block. Only a
window of blocks is in flight at a time.

A worker that dies is replaced by its nanny and the scheduler reruns its blocks; a block that
fails (a worker killed on it again and again, an exception) is split into single runs, and a
single run that fails is a row whose `stopped` says why.
"""

from __future__ import annotations

import contextlib
import importlib.util
import logging
import os
import signal
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agdi import runner
from agdi.campaign.block import run_block
from agdi.campaign.spec import Campaign, Point
from agdi.errors import UserError

TARGET_BLOCK_S = 1.0     # seconds of work per block (Dask's cost per task: about 1-5 ms)
BLOCKS_PER_WORKER = 4    # at least this many blocks per worker, for balance
IN_FLIGHT_PER_WORKER = 3  # blocks submitted ahead per worker thread
CONNECT_TIMEOUT = "10s"   # to reach an existing scheduler

Rows = list[dict[str, Any]]


@dataclass(frozen=True)
class Block:
    """A few consecutive seeds of one grid point."""

    point: int  # index into Campaign.points
    seeds: tuple[int, ...]


def cores() -> int:
    """The cores this process may run on."""
    return len(os.sched_getaffinity(0))


def block_runs(campaign: Campaign, point: Point, runs: int, workers: int) -> int:
    """Runs per block of a point: about TARGET_BLOCK_S at the measured cost of a compiled
    step, and at least BLOCKS_PER_WORKER blocks per worker over the `runs` to do."""
    steps = point.scenario.data["time"]["duration"] / point.scenario.data["time"]["dt"]
    run_s = steps * runner.US_PER_STEP["compiled"] * 1e-6
    by_time = max(1, round(TARGET_BLOCK_S / run_s))
    by_balance = max(1, runs // (BLOCKS_PER_WORKER * workers))
    return min(by_time, by_balance, len(campaign.seeds))


def blocks(todo: list[tuple[int, int]], size: dict[int, int]) -> list[Block]:
    """The runs to do, (point index, seed) in plan order, cut into blocks of at most
    size[point] consecutive runs of one point."""
    out: list[Block] = []
    for point, seed in todo:
        last = out[-1] if out else None
        if last is not None and last.point == point and len(last.seeds) < size[point]:
            out[-1] = Block(point, (*last.seeds, seed))
        else:
            out.append(Block(point, (seed,)))
    return out


def trajectory_dir(out: Path, point: Point) -> Path:
    """DIR/trajectories/<scenario>/<key=value,...>/ of a grid point."""
    folder = out / "trajectories" / point.scenario.name
    values = ",".join(f"{k}={v}" for k, v in point.grid.items() if v is not None)
    return folder / values if values else folder


@contextlib.contextmanager
def connect(scheduler: str | None, workers: int | None) -> Iterator[Any]:
    """A Dask client: on the cluster at `scheduler`, else on a new LocalCluster of `workers`
    single-threaded processes (default: one per core), closed on exit."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError, ValueError) as exc:
            raise UserError(f"--scheduler {scheduler!r}: cannot connect ({exc}); allowed: the "
                            "address of a running Dask scheduler, e.g. tcp://host:8786") from None
        with client:
            yield client
        return
    # ":0": any free port (another cluster on this machine may hold Dask's default 8787).
    # The preload is this module's dask_setup, run in each worker process as it starts.
    with dask.config.set({"distributed.nanny.pre-spawn-environ": worker_environ()}), \
            LocalCluster(n_workers=workers or cores(), threads_per_worker=1, processes=True,
                         dashboard_address=":0", silence_logs=logging.ERROR,
                         preload=[__name__]) as cluster, Client(cluster) as client:
        yield client


def worker_environ() -> dict[str, Any]:
    """The environment a local worker process starts with: Dask's, with OMP_NUM_THREADS=1,
    less MALLOC_TRIM_THRESHOLD_. Dask sets that to 64 KiB, which also fixes glibc's mmap
    threshold, so the multi-megabyte logs of every run come as fresh pages: measured on the
    helix, 10600 page faults and 30 ms of system time per run against 590 and 10 ms
    without it (getrusage over 10 runs in one process)."""
    import dask

    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ"))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    return {**environ, "OMP_NUM_THREADS": 1}


def dask_setup(worker: Any) -> None:
    """In a local worker process: Ctrl-C is the campaign's, not the worker's. The terminal
    sends SIGINT to every process of the group; the client keeps the finished rows and
    closes the cluster, so the workers ignore it (no traceback from each of them)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def dashboard(client: Any) -> str:
    """The dashboard's address, or a line saying there is none: the scheduler serves its
    pages only where bokeh is installed (agdi does not need it)."""
    served = "dashboard" in client.scheduler_info().get("services", {})
    if served and client.run_on_scheduler(lambda: importlib.util.find_spec("bokeh") is not None):
        return f"dashboard: {client.dashboard_link}"
    return "dashboard: none (the scheduler serves none, or has no bokeh installed)"


def execute(client: Any, campaign: Campaign, todo: list[Block], out: Path,
            keep_trajectories: bool, on_rows: Callable[[Rows], None]) -> None:
    """Run the blocks on the client's cluster; `on_rows` gets each block's rows (with the
    grid values) as it finishes. Cancels what is still in flight when interrupted."""
    from distributed import as_completed

    threads = sum(client.nthreads().values()) or 1
    queue = list(reversed(todo))
    pending: dict[Any, Block] = {}

    def submit(block: Block) -> Any:
        point = campaign.points[block.point]
        where = trajectory_dir(out, point) if keep_trajectories else None
        future = client.submit(run_block, point.scenario, block.seeds, where, pure=False)
        pending[future] = block
        return future

    flow = as_completed([submit(queue.pop()) for _ in range(min(len(queue),
                                                              IN_FLIGHT_PER_WORKER * threads))])
    try:
        for future in flow:
            block = pending.pop(future)
            point = campaign.points[block.point]
            if future.status == "finished":
                on_rows([{**row, **point.grid} for row in future.result()])
            elif future.status != "error":  # cancelled: the scheduler is gone
                raise RuntimeError(f"a block was {future.status} (lost the Dask scheduler?)")
            elif len(block.seeds) > 1:  # find the run that fails: each alone
                queue.extend(Block(block.point, (s,)) for s in reversed(block.seeds))
            else:
                cause = f"failed: {type(future.exception()).__name__}: {future.exception()}"
                on_rows([{"scenario": point.scenario.name, "seed": block.seeds[0],
                          **point.grid, "stopped": cause, "wall_time_s": None}])
            if queue:
                flow.add(submit(queue.pop()))
    finally:
        for future in pending:
            future.cancel()
