"""PNG figures of one closed-loop run: the four-panel overview of Figs. 2-3 and the errors.

Figures are built on `matplotlib.figure.Figure` with the Agg canvas, never through pyplot, so
nothing registers in pyplot's global figure list, no GUI backend is touched and the module works
headless. The PNGs carry no date and no software version, so the same data gives the same bytes.
"""

from __future__ import annotations

import contextlib
import os
import pathlib
import tempfile
from collections.abc import Mapping

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from agdi.trajectory import column, columns

MAX_POINTS = 5000   # per plotted line: long runs (~150k samples) stay fast to render
ERROR_FLOOR = 1e-4  # m, lower bound of the log-scale error so a perfect sample is not log(0)
DPI = 120
THETA, PSI = "C0", "C1"  # one colour per channel; line style tells actual / desired / command

# Required series and their column counts (None: one-dimensional).
_COLUMNS: dict[str, int | None] = {
    "t": None, "state": 12, "delta": 2, "delta_cmd": 2,
    "reference": 3, "attitude_cmd": 2, "attitude_ref": 2,
}


def write_figures(out_dir: pathlib.Path, data: Mapping[str, np.ndarray], *, title: str,
                  max_deflection_deg: float, transient_s: float) -> list[pathlib.Path]:
    """Write `overview.png` and `errors.png` of one run into `out_dir`; return their paths.

    `data` holds N samples of "t" (N,), "state" (N, 12) in NED (z down) and radians, "delta" and
    "delta_cmd" (N, 2) in rad, "reference" (N, 3) as x, y_d, z_d in m, and "attitude_cmd" and
    "attitude_ref" (N, 2) as theta, psi in rad. `max_deflection_deg` draws the gimbal limit;
    `transient_s` marks where the metrics window starts on the error plot.
    """
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    d = _decimated(data)
    figures = [
        ("overview.png", _overview(d, title, max_deflection_deg)),
        ("errors.png", _errors(d, title, transient_s)),
    ]
    return [_save_atomically(fig, out_dir / name) for name, fig in figures]


def _decimated(data: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Check the shapes and keep at most MAX_POINTS samples per series, first and last included."""
    missing = sorted(set(_COLUMNS) - set(data))
    if missing:
        raise ValueError(f"figure data lacks {', '.join(missing)}")
    n = len(data["t"])
    if n == 0:
        raise ValueError("figure data has no samples")
    for key, cols in _COLUMNS.items():
        shape = np.shape(data[key])
        expected = (n,) if cols is None else (n, cols)
        if shape != expected:
            raise ValueError(f"figure data {key!r} has shape {shape}, expected {expected}")
    stride = -(-n // MAX_POINTS)
    idx = np.arange(0, n, stride)
    if idx[-1] != n - 1:
        idx = np.append(idx, n - 1)
    out = {key: np.asarray(data[key], dtype=float)[idx] for key in _COLUMNS}
    return out | {f"{key}_names": data[f"{key}_names"] for key in _COLUMNS
                  if f"{key}_names" in data}


def _overview(d: dict[str, np.ndarray], title: str, max_deflection_deg: float) -> Figure:
    """Panels (a) 3-D path, (b) attitude, (c) gimbal deflections, (d) body rates."""
    t = d["t"]
    fig = Figure(figsize=(13, 9.5), layout="constrained")
    fig.suptitle(title)

    ax = fig.add_subplot(2, 2, 1, projection="3d")
    ax.plot(*columns(d, "state", "x", "y", "z").T, color="C0", label="actual")
    ax.plot(*columns(d, "reference", "x", "y_d", "z_d").T, color="k", linestyle="--",
            linewidth=1.0, label="reference")
    ax.invert_zaxis()  # NED: z is depth, so deeper must be drawn lower
    ax.set_xlabel("x (north) [m]", labelpad=8)
    ax.set_ylabel("y (east) [m]", labelpad=8)
    ax.set_zlabel("z (depth) [m]", labelpad=8)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))  # the default crowds the short 3-D axes
    ax.set_title("(a) path")
    ax.legend(loc="upper left")

    ax = fig.add_subplot(2, 2, 2)
    att, ref_att, cmd = (np.degrees(a) for a in (columns(d, "state", "theta", "psi"),
                                                 d["attitude_ref"], d["attitude_cmd"]))
    for i, (name, colour) in enumerate(((r"\theta", THETA), (r"\psi", PSI))):
        ax.plot(t, att[:, i], color=colour, label=f"${name}$")
        ax.plot(t, ref_att[:, i], color=colour, linestyle="--", label=f"${name}_d$")
        ax.plot(t, cmd[:, i], color=colour, linestyle=":", linewidth=0.8,
                label=f"${name}_{{cmd}}$ (unfiltered)")
    _label(ax, "(b) attitude", "angle [deg]")
    _legend_outside(ax)

    ax = fig.add_subplot(2, 2, 3)
    act, com = np.degrees(d["delta"]), np.degrees(d["delta_cmd"])
    for i, (name, colour) in enumerate(((r"\delta_\theta", THETA), (r"\delta_\psi", PSI))):
        ax.plot(t, act[:, i], color=colour, label=f"${name}$")
        ax.plot(t, com[:, i], color=colour, linewidth=0.6, alpha=0.7,
                label=f"${name}$ commanded")
    for sign in (1.0, -1.0):
        ax.axhline(sign * max_deflection_deg, color="0.4", linestyle="--", linewidth=1.0,
                   label=f"limit $\\pm${max_deflection_deg:g} deg" if sign > 0 else None)
    _label(ax, "(c) gimbal deflections", "deflection [deg]")
    _legend_outside(ax)

    ax = fig.add_subplot(2, 2, 4)
    rates = np.degrees(columns(d, "state", "p", "q", "r"))
    for i, name in enumerate("pqr"):
        ax.plot(t, rates[:, i], label=f"${name}$")
    _label(ax, "(d) body rates", "rate [deg/s]")
    _legend_outside(ax)
    return fig


def _errors(d: dict[str, np.ndarray], title: str, transient_s: float) -> Figure:
    """Cross-track errors e_y, e_z (linear) and their norm (log scale, floored)."""
    t = d["t"]
    e_y = column(d, "state", "y") - column(d, "reference", "y_d")
    e_z = column(d, "state", "z") - column(d, "reference", "z_d")
    fig = Figure(figsize=(11, 7.5), layout="constrained")
    fig.suptitle(title)
    top, bottom = fig.subplots(2, 1, sharex=True)

    top.plot(t, e_y, label="$e_y = y - y_d$")
    top.plot(t, e_z, label="$e_z = z - z_d$")
    top.axhline(0.0, color="0.6", linewidth=0.6)
    _label(top, "tracking errors", "error [m]", xlabel=None)  # shared t axis: labelled below

    bottom.semilogy(t, np.maximum(np.hypot(e_y, e_z), ERROR_FLOOR), color="C2",
                    label=r"$\sqrt{e_y^2 + e_z^2}$")
    bottom.set_ylim(bottom=ERROR_FLOOR)
    _label(bottom, "cross-track error", "error [m] (log)")
    bottom.grid(True, which="minor", alpha=0.15)

    for ax in (top, bottom):
        ax.axvline(transient_s, color="k", linestyle="--", linewidth=1.0,
                   label="metrics window starts")
        _legend_outside(ax)
    return fig


def _label(ax: Axes, title: str, ylabel: str, xlabel: str | None = "t [s]") -> None:
    """Title, axis labels and grid shared by the time-series panels."""
    ax.set_title(title)
    if xlabel is not None:
        ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def _legend_outside(ax: Axes) -> None:
    """Legend right of the axes: real runs fill every corner, so inside it would hide data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")


def _save_atomically(fig: Figure, path: pathlib.Path) -> pathlib.Path:
    """Render `fig` to a temporary PNG beside `path`, then rename it over `path`.

    The rename is atomic within one directory, so a reader sees the old figure or the new one,
    never a partial file. The figure is cleared afterwards to break its artist cycles at once.
    """
    FigureCanvasAgg(fig)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".png")
    try:
        with os.fdopen(fd, "wb") as f:
            # No "Software" (matplotlib version) and no date: identical data, identical bytes.
            fig.savefig(f, format="png", dpi=DPI, metadata={"Software": None})
        os.chmod(tmp, 0o644)  # mkstemp makes 0600; figures are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    finally:
        fig.clear()
    return path


def write_spread_figure(out_dir: pathlib.Path, t: np.ndarray, errors: np.ndarray,
                        rms: np.ndarray, *, title: str, transient_s: float) -> pathlib.Path:
    """`spread.png` of a batch: the cross-track error over time across the runs (median and
    the band from the smallest to the largest) and the spread of the runs' RMS errors.

    `errors` is (runs, N) on the common time base `t` (N,), NaN after a run stopped; `rms`
    the runs' RMS 3-D errors, NaN for a stopped run (left out of the histogram).
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    step = max(1, t.size // MAX_POINTS)
    with np.errstate(invalid="ignore"):
        ts, es = t[::step], np.fmax(errors[:, ::step], ERROR_FLOOR)
    fig = Figure(figsize=(11, 7.5), dpi=DPI, layout="constrained")
    top, bottom = fig.subplots(2, 1, height_ratios=[2, 1])
    top.fill_between(ts, np.nanmin(es, axis=0), np.nanmax(es, axis=0), color="C2", alpha=0.3,
                     label=f"min - max of {errors.shape[0]} runs")
    top.plot(ts, np.nanmedian(es, axis=0), color="C2", label="median")
    top.axvline(transient_s, color="k", ls="--", lw=1, label="metrics window starts")
    top.set_yscale("log")
    _label(top, "cross-track error across runs", "error [m] (log)")
    _legend_outside(top)
    finished = rms[np.isfinite(rms)]
    bottom.hist(finished, bins=min(20, max(5, finished.size)), color="C2", edgecolor="k")
    _label(bottom, "RMS 3-D error after the transient, per run", "runs", "RMS error [m]")
    fig.suptitle(title)
    return _save_atomically(fig, out_dir / "spread.png")


def write_comparison_figure(path: pathlib.Path, series: Mapping[str, Mapping[str, np.ndarray]],
                            *, title: str, transient_s: float) -> pathlib.Path:
    """One scenario under several laws: the cross-track error (log) and the gimbal
    deflection magnitude sqrt(delta_theta^2 + delta_psi^2) over time, one line per law.

    `series` maps each law to its run's "t", "error" (3-D cross-track error [m]) and
    "delta" (N x 2 [rad]).
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = Figure(figsize=(11, 7.5), dpi=DPI, layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    for k, (law, s) in enumerate(series.items()):
        step = max(1, s["t"].size // MAX_POINTS)
        t = s["t"][::step]
        front = 2 + len(series) - k  # the first law (the default) drawn over the others
        top.semilogy(t, np.maximum(s["error"][::step], ERROR_FLOOR), color=f"C{k}", lw=0.8,
                     label=law, zorder=front)
        bottom.plot(t, np.degrees(np.hypot(s["delta"][::step, 0], s["delta"][::step, 1])),
                    color=f"C{k}", lw=0.6, label=law, zorder=front)
    top.set_ylim(bottom=ERROR_FLOOR)
    top.axvline(transient_s, color="k", ls="--", lw=1, label="metrics window starts")
    _label(top, "cross-track error", "error [m] (log)", xlabel=None)
    _label(bottom, "gimbal deflection magnitude", "deflection [deg]")
    for ax in (top, bottom):
        _legend_outside(ax)
    fig.suptitle(title)
    return _save_atomically(fig, path)
