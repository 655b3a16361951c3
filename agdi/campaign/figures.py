"""The campaign's figures: RMS error per grid point (box plots) and a heat map of its mean over
two factors, one panel per scenario. Runs that stopped are left out and counted on the plot.
Built like agdi/figures.py (Agg canvas, no pyplot, no date in the PNG).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from agdi.campaign.table import RunTable, by_point
from agdi.figures import DPI, _save_atomically

METRIC = "rms_error_m_3d"
LABEL = "RMS cross-track error after the transient [m]"


def _text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _finished(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [r for r in rows if r["stopped"] is None and r.get(METRIC) is not None]


def write_boxes(path: Path, table: RunTable) -> Path:
    """rms.png: for each scenario, the distribution of METRIC over the seeds, per point."""
    campaign = table.campaign
    names = list(dict.fromkeys(p.scenario.name for p in campaign.points))
    varied = [k for k, v in campaign.grid.items() if len(v) > 1]
    fig = Figure(figsize=(max(7.0, 0.55 * len(campaign.points) / len(names) + 3),
                          3.2 * len(names) + 0.6), dpi=DPI, layout="constrained")
    axes = np.atleast_1d(fig.subplots(len(names), 1, squeeze=False)[:, 0])
    groups = by_point(table)
    for ax, name in zip(axes, names, strict=True):
        data, labels, stopped = [], [], []
        for p, mine in groups:
            if p.scenario.name != name:
                continue
            data.append([r[METRIC] for r in _finished(mine)])
            stopped.append(sum(r["stopped"] is not None for r in mine))
            labels.append("\n".join(_text(p.grid[k]) for k in varied if p.grid[k] is not None)
                          or ", ".join(f"{k} = {_text(v)}" for k, v in p.grid.items()
                                       if v is not None))
        ax.boxplot([d if d else [np.nan] for d in data], showfliers=True)
        ax.set_xticks(range(1, len(data) + 1), labels)
        for i, n in enumerate(stopped):
            if n:
                ax.annotate(f"{n} stopped", (i + 1, 1.0), xycoords=("data", "axes fraction"),
                            ha="center", va="top", fontsize=7, color="C3")
        ax.set_title(f"{name}: {len(campaign.seeds)} seeds per point", fontsize=10)
        ax.set_ylabel("RMS error [m]")
        ax.grid(True, axis="y", alpha=0.3)
        ax.set_xlabel(" / ".join(varied) if varied else "")
    fig.suptitle(f"{campaign.name}: {LABEL}")
    return _save_atomically(fig, path)


def write_heatmap(path: Path, table: RunTable) -> Path | None:
    """heatmap.png: mean METRIC over the two heat-map factors (the other factors and the seeds
    pooled), for each scenario that has both; None when there are no two factors."""
    campaign, rows = table.campaign, table.ordered()
    if campaign.heatmap is None:
        return None
    kx, ky = campaign.heatmap
    xs, ys = campaign.grid[kx], campaign.grid[ky]
    names = [n for n in dict.fromkeys(p.scenario.name for p in campaign.points)
             if all(p.grid[kx] is not None and p.grid[ky] is not None
                    for p in campaign.points if p.scenario.name == n)]
    if not names:
        return None
    fig = Figure(figsize=(5.0 * len(names) + 0.8, 4.2), dpi=DPI, layout="constrained")
    axes = fig.subplots(1, len(names), squeeze=False)[0]
    for ax, name in zip(axes, names, strict=True):
        mine = _finished([r for r in rows if r["scenario"] == name])
        grid = np.full((len(ys), len(xs)), np.nan)
        for i, y in enumerate(ys):
            for j, x in enumerate(xs):
                values = [r[METRIC] for r in mine if r[kx] == x and r[ky] == y]
                grid[i, j] = np.mean(values) if values else np.nan
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        bright = image.norm(grid) > 0.6  # dark text on the light end of the colour map
        for (i, j), value in np.ndenumerate(grid):
            ax.text(j, i, "-" if np.isnan(value) else f"{value:.3g}", ha="center",
                    va="center", fontsize=8, color="k" if bright[i, j] else "w")
        ax.set_xticks(range(len(xs)), [_text(v) for v in xs])
        ax.set_yticks(range(len(ys)), [_text(v) for v in ys])
        ax.set_xlabel(kx)
        ax.set_ylabel(ky)
        ax.set_title(name, fontsize=10)
        fig.colorbar(image, ax=ax, label="mean RMS error [m]")
    fig.suptitle(f"{campaign.name}: mean {LABEL}")
    return _save_atomically(fig, path)
