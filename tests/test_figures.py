"""The run figures: valid PNGs, byte-identical on rewrite, fast on long runs, no temp files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agdi import figures

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
NAMES = ["overview.png", "errors.png"]


def synthetic_run(n: int, duration: float = 100.0) -> dict[str, np.ndarray]:
    """A helix-like climb-and-turn path tracked with small decaying errors and some noise."""
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, duration, n)
    w = 2 * np.pi / 60.0  # one turn of the helix a minute
    u = 1.5
    x = u * t
    y_d = 10.0 * np.sin(w * t)
    z_d = 20.0 + 5.0 * (1.0 - np.cos(w * t))
    decay = np.exp(-t / 8.0)
    y = y_d + 2.0 * decay + 1e-3 * rng.standard_normal(n)
    z = z_d - 1.0 * decay + 1e-3 * rng.standard_normal(n)
    psi_d = np.arctan2(10.0 * w * np.cos(w * t), u)
    theta_d = -np.arctan2(5.0 * w * np.sin(w * t), u)  # nose down (theta < 0) to go deeper
    theta = theta_d + 0.05 * decay
    psi = psi_d - 0.08 * decay
    state = np.zeros((n, 12))
    state[:, 0], state[:, 1], state[:, 2] = x, y, z
    state[:, 3] = 0.01 * np.sin(0.5 * t)
    state[:, 4], state[:, 5] = theta, psi
    state[:, 6] = u
    state[:, 9] = 0.005 * np.cos(0.5 * t)
    state[:, 10] = np.gradient(theta, t)
    state[:, 11] = np.gradient(psi, t)
    delta_cmd = np.column_stack([-0.2 * np.sin(w * t) - 0.3 * decay, 0.15 * np.cos(w * t)])
    delta = np.clip(delta_cmd, -np.radians(15.0), np.radians(15.0))
    return {
        "t": t,
        "state": state,
        "delta": delta,
        "delta_cmd": delta_cmd,
        "reference": np.column_stack([x, y_d, z_d]),
        "attitude_cmd": np.column_stack([theta_d + 0.1 * decay, psi_d - 0.15 * decay]),
        "attitude_ref": np.column_stack([theta_d, psi_d]),
        "state_names": np.array(["x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p",
                                 "q", "r"]),
        "reference_names": np.array(["x", "y_d", "z_d"]),
    }


def write(out_dir: Path, data: dict[str, np.ndarray]) -> list[Path]:
    return figures.write_figures(out_dir, data, title="synthetic helix", max_deflection_deg=15.0,
                                 transient_s=20.0)


def test_valid_pngs_and_byte_identical(tmp_path):
    """Both files are sizeable PNGs in the documented order; the same data gives the same bytes."""
    data = synthetic_run(2000)
    first = write(tmp_path / "a", data)
    second = write(tmp_path / "b", data)
    assert [p.name for p in first] == NAMES
    for p, q in zip(first, second, strict=True):
        content = p.read_bytes()
        assert content.startswith(PNG_MAGIC)
        assert len(content) > 10_000
        assert content == q.read_bytes(), p.name


def test_overwrite_in_place_is_identical(tmp_path):
    """Rewriting into the same directory replaces the files with the same bytes."""
    data = synthetic_run(2000)
    before = [p.read_bytes() for p in write(tmp_path, data)]
    after = [p.read_bytes() for p in write(tmp_path, data)]
    assert before == after


def test_long_run_is_decimated(tmp_path):
    """150,000 samples are plotted as at most MAX_POINTS + 1 per line, first and last kept,
    and still make valid figures."""
    data = synthetic_run(150_000, duration=1500.0)
    kept = figures._decimated(data)
    assert len(kept["t"]) <= figures.MAX_POINTS + 1
    assert kept["t"][0] == data["t"][0] and kept["t"][-1] == data["t"][-1]
    paths = write(tmp_path, data)
    assert all(p.read_bytes().startswith(PNG_MAGIC) for p in paths)


def test_no_temporary_files_left(tmp_path):
    """After writing, the directory holds exactly the two figures."""
    write(tmp_path, synthetic_run(2000))
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(NAMES)


def test_bad_shape_is_named(tmp_path):
    """A series of the wrong shape is refused by name, before any file is written."""
    data = synthetic_run(100)
    data["delta"] = data["delta"][:, :1]
    with pytest.raises(ValueError, match="'delta'"):
        write(tmp_path, data)
    assert list(tmp_path.iterdir()) == []


def test_comparison_figure_draws_the_first_law_on_top(tmp_path, monkeypatch):
    """The first law's lines (the default law) lie over the others in both panels."""
    saved = {}
    monkeypatch.setattr(figures, "_save_atomically",
                        lambda fig, path: saved.setdefault("fig", fig) and path)
    t = np.linspace(0.0, 10.0, 50)
    run = {"t": t, "error": np.full(t.size, 0.1), "delta": np.zeros((t.size, 2))}
    figures.write_comparison_figure(tmp_path / "c.png", {"agdi": run, "pid": run, "gdi": run},
                                    title="c", transient_s=1.0)
    for ax in saved["fig"].axes[:2]:
        order = {line.get_label(): line.get_zorder() for line in ax.get_lines()
                 if line.get_label() in ("agdi", "pid", "gdi")}
        assert order["agdi"] > order["pid"] > order["gdi"]
