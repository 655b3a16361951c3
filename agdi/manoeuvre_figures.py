"""PNG figures of an open-loop manoeuvre: the plan view and the response over time.

Built like agdi/figures.py (Agg canvas, no pyplot, no date or version in the PNG: the same
data gives the same bytes).
"""

from __future__ import annotations

import pathlib
from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from agdi.figures import _decimated, _label, _legend_outside, _save_atomically
from agdi.trajectory import column, columns


def write_figures(out_dir: pathlib.Path, data: Mapping[str, np.ndarray], *, title: str,
                  executes: list[float], turning: dict[str, Any] | None = None
                  ) -> list[pathlib.Path]:
    """Write `planview.png` and `response.png` of one open-loop run into `out_dir`.

    data: the arrays of trajectory.npz, read by column name; executes: the times the
    schedule changes (marked on both figures); turning: the turning-circle metrics, whose
    points are drawn on the plan view.
    """
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    d = _decimated(data)
    n = len(data["t"])
    marks = [k for k in np.searchsorted(data["t"], np.asarray(executes) - 1e-9) if k < n]
    at = columns(data, "state", "x", "y")[marks]
    return [_save_atomically(_plan_view(d, at, title, turning), out_dir / "planview.png"),
            _save_atomically(_response(d, executes, title), out_dir / "response.png")]


def _plan_view(d: dict[str, np.ndarray], at: np.ndarray, title: str,
               turning: dict[str, Any] | None) -> Figure:
    """North up, east to the right, equal scales; the schedule changes marked."""
    north, east = column(d, "state", "x"), column(d, "state", "y")
    fig = Figure(figsize=(8.5, 8), layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(east, north, color="C0", label="path (body origin)")
    ax.plot(east[0], north[0], "o", color="k", label="start")
    if at.size:
        ax.plot(at[:, 1], at[:, 0], "x", color="C3", markersize=9, label="schedule changes")
    if turning is not None:
        text = [f"{k.replace('_m', '').replace('_', ' ')}: {turning[k]:.2f} m"
                for k in ("advance_m", "transfer_m", "tactical_diameter_m",
                          "steady_turning_diameter_m") if turning.get(k) is not None]
        if text:
            ax.text(0.02, 0.98, "\n".join(text), transform=ax.transAxes, va="top",
                    fontsize="small", bbox={"facecolor": "white", "alpha": 0.8})
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("y (east) [m]")
    ax.set_ylabel("x (north) [m]")
    ax.set_title(f"{title}: plan view")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return fig


def _response(d: dict[str, np.ndarray], executes: list[float], title: str) -> Figure:
    """Heading and yaw rate, pitch and roll, depth and speed, fin or gimbal angles."""
    t = d["t"]

    def x(name: str) -> np.ndarray:
        return column(d, "state", name)

    fig = Figure(figsize=(13, 9.5), layout="constrained")
    fig.suptitle(f"{title}: response")
    axes = fig.subplots(2, 2, sharex=True).ravel()
    deg = np.degrees
    speed = np.linalg.norm(columns(d, "state", "u", "v", "w"), axis=1)
    panels = [
        (axes[0], "heading and yaw rate", "deg, deg/s",
         [(deg(np.unwrap(x("psi"))), r"$\psi$ [deg]"), (deg(x("r")), r"$r$ [deg/s]")]),
        (axes[1], "pitch and roll", "deg",
         [(deg(x("theta")), r"$\theta$"), (deg(x("phi")), r"$\phi$")]),
        (axes[2], "depth and speed", "m, m/s", [(x("z"), "z (depth) [m]"), (speed, "U [m/s]")]),
        (axes[3], "deflections", "deg",
         [(deg(column(d, "delta", "delta_theta")), r"$\delta_\theta$"),
          (deg(column(d, "delta", "delta_psi")), r"$\delta_\psi$"),
          (deg(column(d, "delta_cmd", "delta_theta_cmd")), r"$\delta_\theta$ commanded"),
          (deg(column(d, "delta_cmd", "delta_psi_cmd")), r"$\delta_\psi$ commanded")]),
    ]
    for ax, name, unit, lines in panels:
        for i, (values, label) in enumerate(lines):
            ax.plot(t, values, color=f"C{i % 2}", linestyle="-" if i < 2 else ":",
                    label=label)
        for e in executes:
            ax.axvline(e, color="0.5", linestyle="--", linewidth=0.8)
        _label(ax, name, unit, xlabel="t [s]" if ax in axes[2:] else None)
        _legend_outside(ax)
    return fig
