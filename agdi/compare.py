"""`agdi compare`: several control laws on the same scenarios, in one table.

Each case (a scenario file with its `--set` overrides, or a row of a variant-set file) runs
under each law (`controller.law`), once or over `--runs N` seeded variants drawn as by
`agdi run --runs` (seed S + i draws the Table I variations, the wave's phase and the
current's direction). Written to DIR: compare.json (every row and every run's key
metrics), compare.md (the table) and figures/<case>.png (each law's error and deflection
over time, first run). Same inputs, same bytes.

A variant-set file is TOML with a list of rows:
    [[row]]
    name = "helix, 0.5 m/s cross current"
    scenario = "helix.toml"          # relative to the variant-set file
    set = ["environment.current_E=0.5"]
    runs = 1                          # optional (default 1)
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agdi import batch, figures, metrics, results, runner, scenario, trajectory
from agdi import kernels as kn
from agdi.config import check_table, read_toml
from agdi.errors import UserError


@dataclass(frozen=True)
class Case:
    """A scenario with its overrides, run `runs` times under each law."""

    name: str
    path: Path
    overrides: tuple[str, ...]
    runs: int


def _runs(value: int, where: str) -> int:
    if value < 1:
        raise UserError(f"{where} is {value}; allowed: an integer >= 1")
    return value


def variant_cases(path: Path, overrides: list[str], runs: int | None) -> list[Case]:
    """The rows of a variant-set file; `overrides` and `runs` (if given) apply to all."""
    doc = read_toml(path, "variant-set")
    if set(doc) != {"row"} or not isinstance(doc["row"], list):
        raise UserError(f"variant-set file {str(path)!r} must hold [[row]] tables only")
    out = []
    for i, raw in enumerate(doc["row"]):
        if not isinstance(raw, dict):
            raise UserError(f"row[{i}] is {raw!r}; allowed: a table")
        row = check_table(raw, {"name": str, "scenario": str, "set": list, "runs": int},
                          f"row[{i}]")
        for key in ("name", "scenario"):
            if key not in row:
                raise UserError(f"row[{i}].{key} is missing; it is required")
        extra = row.get("set", [])
        if not all(isinstance(s, str) for s in extra):
            raise UserError(f"row[{i}].set is {extra!r}; allowed: a list of KEY=VALUE strings")
        n = runs if runs is not None else _runs(row.get("runs", 1), f"row[{i}].runs")
        out.append(Case(row["name"], path.parent / row["scenario"], (*extra, *overrides), n))
    return out


def scenario_cases(paths: list[str], overrides: list[str], runs: int | None) -> list[Case]:
    """One case per scenario file, with the same overrides."""
    out = []
    for p in paths:
        name = scenario.load(p, overrides).name
        label = name + (" (" + ", ".join(overrides) + ")" if overrides else "")
        out.append(Case(label, Path(p), tuple(overrides), runs or 1))
    return out


def _case_scenario(case: Case, law: str) -> scenario.Scenario:
    """A case's scenario under a law; an open-loop kind is refused (it runs no law)."""
    base = scenario.load(case.path, [*case.overrides, f"controller.law={law}"])
    if base.open_loop:
        raise UserError(f"{case.name}: reference.kind is {base.data['reference']['kind']!r}; "
                        "allowed: a closed-loop kind (an open-loop manoeuvre runs no law)")
    return base


def _law_runs(case: Case, base: scenario.Scenario, seed: int | None
              ) -> tuple[list[dict[str, Any]], dict[str, np.ndarray]]:
    """The summaries of a case's runs under a law (`base`, its scenario under that law), and
    the first run's series. One run is the scenario as it is; --runs N are the seeded
    variants of `agdi run --runs` (batch.variant)."""
    first = seed if seed is not None else base.data["seed"]
    summaries, series, k = [], {}, None
    for i in range(case.runs):
        if case.runs == 1:
            _, arrays, summary = runner.closed_loop_run(base)
            sc = base
        else:  # the kernels of the first variant serve the others
            v = batch.variant(base, first + i, k)
            arrays, summary, sc, k = v.arrays, v.summary, v.scenario, v.kernels
        summaries.append(summary)
        if i == 0:
            series = {"t": arrays["t"], "error": metrics.tracking_errors(arrays)[:, 2],
                      "delta": trajectory.columns(arrays, "delta", "delta_theta", "delta_psi"),
                      "transient": np.array(sc.data["time"]["transient"])}
    return summaries, series


def _worst_per_step(summaries: list[dict[str, Any]], key: str, axis: str
                    ) -> list[float | None] | None:
    """Per step, the largest of a per-step metric over the runs (None if a run has none):
    the longest settling time (None if a run never settles), the largest level residual."""
    if key not in summaries[0]:
        return None
    per_run = [[entry[axis] for entry in s[key]] for s in summaries]
    return [None if any(v is None for v in step) else max(step) for step in zip(*per_run,
                                                                                  strict=True)]


def _max_overshoot(summaries: list[dict[str, Any]], axis: str) -> float | None:
    if "overshoot" not in summaries[0]:
        return None
    values = [e[axis] for s in summaries for e in s["overshoot"] if e[axis] is not None]
    return max(values) if values else None


def _magnitude(channels: dict[str, float]) -> float:
    return float(np.hypot(channels["theta"], channels["psi"]))


def row_metrics(summaries: list[dict[str, Any]]) -> dict[str, Any]:
    """The table's metrics of one case under one law, over its runs: mean RMS and p95 of
    the 3-D error, the largest max; the worst settling time and level residual per step
    (agdi/metrics.py level_residuals) and the largest overshoot; mean
    saturated fraction and gimbal activity; the stopped runs."""
    def mean(get: Any) -> float:
        return float(np.mean([get(s) for s in summaries]))

    ok = [s for s in summaries if s["rms_error_m"]]
    return {
        "runs": len(summaries),
        "stopped": sum(1 for s in summaries if s["stopped"]),
        "rms_m": float(np.mean([s["rms_error_m"]["3d"] for s in ok])) if ok else None,
        "p95_m": float(np.mean([s["p95_error_m"]["3d"] for s in ok])) if ok else None,
        "max_m": float(np.max([s["max_error_m"]["3d"] for s in ok])) if ok else None,
        "settling_y_s": _worst_per_step(summaries, "settling_time_s", "y"),
        "settling_z_s": _worst_per_step(summaries, "settling_time_s", "z"),
        "residual_y_m": _worst_per_step(summaries, "level_residual_m", "y"),
        "residual_z_m": _worst_per_step(summaries, "level_residual_m", "z"),
        "overshoot_y": _max_overshoot(summaries, "y"),
        "overshoot_z": _max_overshoot(summaries, "z"),
        "saturated": mean(lambda s: s["saturated_fraction"]),
        "rms_deflection_deg": mean(lambda s: _magnitude(s["rms_deflection_deg"])),
        "rms_rate_deg_s": mean(lambda s: _magnitude(s["rms_deflection_rate_deg_s"])),
        "rate_limited": mean(lambda s: s["rate_limited_fraction"]),
    }


def _steps(values: list[float | None] | None) -> str:
    if values is None:
        return "-"
    return "/".join("never" if v is None else f"{v:.0f}" for v in values)


def _num(value: float | None, fmt: str) -> str:
    return "-" if value is None else format(value, fmt)


def markdown(rows: list[dict[str, Any]]) -> str:
    """The comparison table: one line per case and law."""
    head = ("| case | law | RMS [m] | p95 [m] | max [m] | settling y [s] | settling z [s] "
            "| overshoot y/z [%] | saturated [%] | RMS defl. [deg] | RMS rate [deg/s] "
            "| at rate limit [%] | stopped |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        m = r["metrics"]
        over = ("-" if m["overshoot_y"] is None else
                f"{100 * m['overshoot_y']:.1f}/{100 * m['overshoot_z']:.1f}")
        stopped = f"{m['stopped']}/{m['runs']}"
        lines.append(
            f"| {r['case']} | {r['law']} | {_num(m['rms_m'], '.3f')} | {_num(m['p95_m'], '.3f')} "
            f"| {_num(m['max_m'], '.2f')} | {_steps(m['settling_y_s'])} "
            f"| {_steps(m['settling_z_s'])} | {over} | {100 * m['saturated']:.1f} "
            f"| {m['rms_deflection_deg']:.2f} | {m['rms_rate_deg_s']:.2f} "
            f"| {100 * m['rate_limited']:.1f} | {stopped} |")
    return "\n".join(lines) + "\n"


def _slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "case"


def compare(cases: list[Case], laws: list[str], out: Path, seed: int | None = None,
            with_figures: bool = True, progress: Any = None) -> list[dict[str, Any]]:
    """Run every case under every law; write compare.json, compare.md and the figures into
    a staged results folder (the old one stays whole until the new one is complete)."""
    # every bad case or law is refused before the first run
    bases = {(i, law): _case_scenario(case, law) for i, case in enumerate(cases)
             for law in laws}
    rows: list[dict[str, Any]] = []
    with results.staged(out) as stage:
        for i, case in enumerate(cases):
            series: dict[str, dict[str, np.ndarray]] = {}
            for law in laws:
                summaries, first = _law_runs(case, bases[i, law], seed)
                rows.append({
                    "case": case.name, "scenario": str(case.path), "set": list(case.overrides),
                    "law": law, "metrics": row_metrics(summaries),
                    "per_run": [{"seed": s["seed"],
                                 "rms_m": (s["rms_error_m"] or {}).get("3d"),
                                 "saturated": s["saturated_fraction"], "stopped": s["stopped"]}
                                for s in summaries],
                })
                series[law] = first
                if progress is not None:
                    progress(rows[-1])
            if with_figures:
                transient = float(next(iter(series.values()))["transient"])
                figures.write_comparison_figure(
                    stage / "figures" / f"{_slug(case.name)}.png", series, title=case.name,
                    transient_s=transient)
        results.write_json(stage / "compare.json", {"laws": laws, "rows": rows})
        results.write_bytes(stage / "compare.md", markdown(rows).encode())
    return rows


def available_laws(case: Case) -> list[str]:
    """The laws a case can run: those of its vehicle's kernels but the open-loop one."""
    sc = scenario.load(case.path, list(case.overrides))
    return [law for law in kn.read_contract(sc.vehicle["structure"]).laws if law != "open_loop"]


def check_laws(text: str | None, available: list[str]) -> list[str]:
    """--laws a,b,c against the laws the kernels know (default: all of them)."""
    if text is None:
        return list(available)
    laws = [w.strip() for w in text.split(",") if w.strip()]
    bad = [w for w in laws if w not in available]
    if not laws or bad:
        raise UserError(f"--laws {text!r}; allowed: a comma-separated list of "
                        f"{', '.join(available)}")
    return laws
