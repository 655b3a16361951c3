"""The tuning procedure applied to every control law (docs/comparison.md, "Tuning").

    .venv/bin/python tools/tune.py LAW VEHICLE [--sweeps 4] [--warm] [--set KEY=VALUE]...
        [--out FILE]

On the shipped nominal scenarios only (never the comparison sets), a staircase and a helix
per vehicle: for the MBARI vehicle scenarios/staircase.toml and scenarios/helix.toml with
its perturbations off; for REMUS scenarios/remus-staircase.toml and scenarios/remus-helix.toml
(until the held-out set C had been run REMUS was tuned on its staircase alone:
docs/comparison.md). The cost of a set of gains is

    J = sum over the staircases of (mean settling time in y + in z) / 100 s
        (a step that never settles counts as its whole period)
      + sum over the helices of max(RMS 3-D error after the transient, 0.05 m) / 0.1 m
      + 20 * sum over the scenarios of max(0, saturated fraction - 0.05)
      + sum over the scenarios of RMS deflection rate / (5 deg/s), on a staircase over the
        second half of each level only (the hold)

(an error under 5 cm earns nothing more: below it, the gimbal's activity and the settling
decide; the deflection rate is there against chatter, so on a staircase it is taken while
the level is held, not while a step is answered: over the whole run it counted the slew a
step asks for and kept REMUS's outer loop slow on small steps, docs/comparison.md
"Tuning") and a coordinate search lowers it: starting from the designed gains of
tools/tune_start.toml (the law's defaults where that file has none), or with --warm from
the gains in use (a re-tuning after a change to the law: a gain the change adds starts at
its designed default; docs/comparison.md "Tuning"), each sweep tries, for
each of the law's gains in TUNED in turn, the gain times 0.5, 0.7, 1.4 and 2 (the others
held) and keeps the best if it lowers J by more than THRESHOLD (1%); every gain stays within a
factor 2 of its designed value, with --warm too (the design sets each law's structure, the
time-scale separation of its loops; a nominal-only cost cannot see robustness, so the
search only refines it); `--sweeps` sweeps (4 by default), the same budget per gain for
every law; then the gains of RULES are set by their rule. `--set` overrides a field of every
scenario the cost runs (a variant of the law, e.g. controller.pos_shape=1: the search then
tunes the law with it).
Prints each accepted step and writes the tuned gains as a TOML table (to --out, default
stdout). Deterministic.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from agdi import metrics, results, runner, scenario  # noqa: E402
from agdi.errors import UserError  # noqa: E402

# The gains each law tunes: those that set its loops' bandwidths, damping and robust terms.
TUNED: dict[str, tuple[str, ...]] = {
    "agdi": ("att_c1", "att_c2", "att_lambda", "att_eta", "pos_c3", "pos_lambda", "pos_eta",
             "pos_k", "pos_filter_omega", "obs_L_m"),
    "gdi": ("att_c1", "att_c2", "pos_c3", "pos_filter_omega", "obs_L_m"),
    "pid": ("pid_kp_z", "pid_ki_z", "pid_kp_theta", "pid_ki_theta", "pid_kd_theta",
            "pid_los_delta", "pid_los_sigma", "pid_los_band", "pid_kp_psi", "pid_ki_psi",
            "pid_kd_psi"),
    "agdi_printed": ("c_1", "c_2", "c_3", "gamma_i", "gamma_o", "eta_i", "eta_o"),
}
# Gains set by a rule from the searched ones once the search is done (a design rule the
# nominal cost cannot see, docs/comparison.md "Tuning"): the outer surface's rate inside
# its boundary layer is the outer constraint's, pos_lambda = pos_c3. Inside the layer
# s = e + c3 int(e) with s' = -lambda s gives e'' + (lambda + c3) e' + lambda c3 e = 0,
# poles -lambda and -c3: with lambda < c3 the slowest pole is the sliding term's, not the
# designed rate; with lambda = c3 the loop is critically damped at c3. (Tied to pos_c3
# during the search instead, the search moves the command filter to 0.35 rad/s: tried.)
RULES: dict[str, dict[str, str]] = {"agdi": {"pos_lambda": "pos_c3"}}
FACTORS = (0.5, 0.7, 1.4, 2.0)
# A step is kept only if it lowers J by more than this fraction. At 0.5% (until the
# acceleration feed-forward, docs/comparison.md "Tuning") the steps kept between 0.5% and
# 1% were, two re-tunings running, the ones the held-out rows rejected: MBARI's command
# filter 0.5 -> 0.35 rad/s (a 0.5% step), then MBARI's pos_eta 0.05 -> 0.1 (0.86%, 9 held-out
# rows lost); a nominal-only cost that close is no evidence for a gain.
THRESHOLD = 0.01
BOUND = 2.0  # every gain stays within [designed / BOUND, designed * BOUND]
NOMINAL = ["environment.current_N=0", "environment.current_E=0", "environment.current_D=0",
           "environment.wave_amplitude=0", "perturbation.table1_variation=0"]
SCENARIOS = {
    "mbari": [("staircase.toml", []), ("helix.toml", NOMINAL)],
    "remus": [("remus-staircase.toml", []), ("remus-helix.toml", NOMINAL)],
}


def with_rules(law: str, gains: dict[str, float]) -> dict[str, float]:
    """The gains with those of RULES set by their rule."""
    return {**gains, **{name: gains[rule] for name, rule in RULES.get(law, {}).items()}}


def hold_rate(arrays: dict[str, np.ndarray], period: float) -> float:
    """The RMS deflection rate [deg/s, both channels' in quadrature] over the second half
    of each of a staircase's levels (the cost's gimbal term, module docstring)."""
    rate = metrics.deflection_rates(arrays)
    hold = (arrays["t"][:-1] % period) >= period / 2
    return float(np.hypot(*np.degrees(np.sqrt(np.mean(rate[hold] ** 2, axis=0)))))


def evaluate(law: str, vehicle: str, gains: dict[str, float], extra: Sequence[str] = ()
             ) -> tuple[float, dict[str, Any]]:
    """J of a set of gains (every scenario with the `extra` overrides), and the figures it
    is made of."""
    sets = [f"controller.law={law}", *extra,
            *(f"controller.{k}={v!r}" for k, v in gains.items())]
    cost, parts = 0.0, {}
    for name, extra in SCENARIOS[vehicle]:
        sc = scenario.load(ROOT / "scenarios" / name, [*extra, *sets])
        run, arrays, s = runner.closed_loop_run(sc)
        if run.stopped:
            return float("inf"), {name: "stopped"}
        period = sc.data["reference"].get("step_period")
        if "settling_time_s" in s:
            for axis in ("y", "z"):
                times = [period if e[axis] is None else e[axis] for e in s["settling_time_s"]]
                cost += float(np.mean(times)) / 100.0
                parts[f"{name} settling {axis}"] = float(np.mean(times))
            rate = hold_rate(arrays, period)
        else:
            cost += max(s["rms_error_m"]["3d"], 0.05) / 0.1
            parts[f"{name} rms"] = s["rms_error_m"]["3d"]
            rate = float(np.hypot(*s["rms_deflection_rate_deg_s"].values()))
        cost += 20.0 * max(0.0, s["saturated_fraction"] - 0.05)
        cost += rate / 5.0
        parts[f"{name} saturated"] = s["saturated_fraction"]
        parts[f"{name} rate"] = rate
    return cost, parts


def tune(law: str, vehicle: str, start: dict[str, float], sweeps: int,
         designed: dict[str, float] | None = None, extra: Sequence[str] = ()
         ) -> dict[str, float]:
    """The coordinate search of the module docstring, from `start`, every gain within a
    factor BOUND of its `designed` value (by default the start), the scenarios with the
    `extra` overrides."""
    gains = dict(start)
    bounds = {k: (v / BOUND, v * BOUND) for k, v in (designed or start).items()}
    best, parts = evaluate(law, vehicle, gains, extra)
    print(f"start J = {best:.4f} {parts}", flush=True)
    for sweep in range(sweeps):
        for name in TUNED[law]:
            lo, hi = bounds[name]
            trials = [(evaluate(law, vehicle, {**gains, name: gains[name] * f}, extra)[0], f)
                      for f in FACTORS if lo * (1 - 1e-9) <= gains[name] * f <= hi * (1 + 1e-9)]
            if not trials:
                continue
            cost, factor = min(trials)
            if cost < best * (1.0 - THRESHOLD):
                gains[name] *= factor
                best = cost
                print(f"sweep {sweep + 1}: {name} x {factor} -> {gains[name]:.6g}, "
                      f"J = {best:.4f}", flush=True)
    gains = with_rules(law, gains)
    for name, rule in RULES.get(law, {}).items():
        print(f"rule: {name} = {rule} -> {gains[name]:.6g}", flush=True)
    cost, parts = evaluate(law, vehicle, gains, extra)
    print(f"final J = {cost:.4f} {parts}", flush=True)
    return gains


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("law", choices=sorted(TUNED))
    parser.add_argument("vehicle", choices=sorted(SCENARIOS))
    parser.add_argument("--sweeps", type=int, default=4)
    parser.add_argument("--out", help="write the tuned gains here (TOML table)")
    parser.add_argument("--warm", action="store_true",
                        help="start from the gains in use (the re-tuning after a change to "
                             "the law), the bounds still about the designed gains")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a field of every scenario of the cost")
    args = parser.parse_args(argv)
    try:  # every scenario of the cost takes the overrides, or the tool stops here
        sc, *_ = [scenario.load(ROOT / "scenarios" / name,
                                [*extra, f"controller.law={args.law}", *args.set])
                  for name, extra in SCENARIOS[args.vehicle]]
    except UserError as exc:
        print(f"tune: {exc}", file=sys.stderr)
        return 2
    designed = tomllib.loads((ROOT / "tools" / "tune_start.toml").read_text())
    shared = designed.get("mbari", {}).get(args.law, {})
    design = {g: float(designed.get(args.vehicle, {}).get(args.law, shared).get(
        g, shared.get(g, sc.data["controller"][g]))) for g in TUNED[args.law]}
    start = {g: float(sc.data["controller"][g]) for g in TUNED[args.law]} if args.warm else design
    gains = tune(args.law, args.vehicle, start, args.sweeps, design, args.set)
    text = f"[controller.{args.law}]\n" + "".join(f"{k} = {v:.6g}\n" for k, v in gains.items())
    if args.out:
        results.write_bytes(Path(args.out), text.encode())
    else:
        print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
