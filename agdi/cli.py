"""The `agdi` command line: generate, vehicle, run, compare, bench."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from agdi.errors import SimulationStoppedError, UserError


def _generate(args: argparse.Namespace) -> int:
    from derive import generate  # SymPy is needed here only

    if args.vehicle and args.vehicle not in generate.VEHICLES:
        raise UserError(f"--vehicle {args.vehicle!r}; allowed: {', '.join(generate.VEHICLES)}")
    return generate.main(check=args.check, vehicle=args.vehicle)


def _vehicle(args: argparse.Namespace) -> int:
    from agdi import kernels, openloop, vehicle

    raw = vehicle.read_vehicle_file(args.name)
    manifest = kernels.read_manifest(raw["name"])
    veh = vehicle.vehicle_from_table(raw, manifest["plant_parameters"])
    k = kernels.load_kernels(veh.name)
    print(f"vehicle {veh.name} (structure {veh.structure}), kernels: {k.mode}")
    for name in manifest["plant_parameters"]:
        print(f"  {name:8s} {veh.params[name]: .6g}")
    if veh.estimated:  # a vehicle whose coefficients are estimated from its hull
        print(f"  hull volume {veh.estimated['volume']:.4f} m^3, CB "
              f"{veh.estimated['origin_s']:.4f} m from the nose")
    p = kernels.parameter_vector(k, veh.params)
    print(f"  open-loop cruise speed, gimbal centred: {openloop.cruise_speed(k, p):.4f} m/s")
    return 0


def _run(args: argparse.Namespace) -> int:
    import numpy as np

    from agdi import runner

    if args.runs is not None:
        return _runs(args)
    if args.seed is not None:
        args.set = [*(args.set or []), f"seed={args.seed}"]
    summary = runner.run_scenario(args.scenario, Path(args.out) if args.out else None,
                                  args.set or [], with_figures=not args.no_figures)
    rms, peak = summary["rms_error_m"], summary["max_error_m"]
    print(f"{summary['scenario']} ({summary['law']}): {summary['steps']} steps, "
          f"{summary['sim_time_s']:.0f} s "
          f"simulated in {summary['wall_time_s']:.3f} s ({summary['us_per_step']:.2f} us/step, "
          f"{summary['kernels']})")
    print(f"  after {summary['transient_s']:g} s: RMS error y {rms['y']:.3f} m, z {rms['z']:.3f} m,"
          f" 3-D {rms['3d']:.3f} m; max 3-D {peak['3d']:.3f} m")
    defl = summary["max_abs_deflection_deg"]
    print(f"  max deflection {defl['theta']:.2f} / {defl['psi']:.2f} deg, "
          f"saturated {100 * summary['saturated_fraction']:.1f}% of steps, RMS deflection "
          f"rate {np.hypot(*summary['rms_deflection_rate_deg_s'].values()):.2f} deg/s")
    for entry in summary.get("settling_time_s", []):
        print(f"  step {entry['step']}: settles in y {entry['y']} s, z {entry['z']} s")
    return 0


def _runs(args: argparse.Namespace) -> int:
    from agdi import batch

    if args.runs < 1:
        raise UserError(f"--runs {args.runs}; allowed: an integer >= 1")
    out = Path(args.out) if args.out else None
    try:
        doc = batch.run_batch(args.scenario, out, args.set or [], args.runs, args.seed)
    except KeyboardInterrupt:
        print("agdi: interrupted; the finished runs and their aggregate are kept",
              file=sys.stderr)
        return 130
    m = doc["metrics"]
    print(f"{doc['scenario']}: {doc['runs']} runs in {doc['wall_time_s']:.2f} s "
          f"({doc['kernels']}, {doc['batch_runs']} at a time); stepping {doc['stepping_s']:.2f} s,"
          f" {doc['speedup_over_serial']:.2f}x the serial path")
    rms = m["rms_error_m.3d"]
    print(f"  RMS 3-D error: mean {rms['mean']:.3f} m, p95 {rms['p95']:.3f} m, "
          f"max {rms['max']:.3f} m; stopped runs: {doc['stopped_runs'] or 'none'}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from agdi import compare, kernels

    if not args.scenario and not args.variants:
        raise UserError("compare needs a SCENARIO file or --variants FILE")
    if args.runs is not None and args.runs < 1:
        raise UserError(f"--runs {args.runs}; allowed: an integer >= 1")
    overrides = args.set or []
    cases = compare.scenario_cases(args.scenario, overrides, args.runs)
    if args.variants:
        cases += compare.variant_cases(Path(args.variants), overrides, args.runs)
    available = kernels.read_manifest(
        compare.scenario.load(cases[0].path, list(cases[0].overrides)).data["vehicle"]
    ).get("laws", []) if cases else []
    laws = compare.check_laws(args.laws, available)
    out = Path(args.out) if args.out else Path("results") / "compare"

    def show(row: dict) -> None:
        m = row["metrics"]
        rms = "-" if m["rms_m"] is None else f"{m['rms_m']:.3f} m"
        print(f"  {row['case']} / {row['law']}: RMS {rms}, saturated "
              f"{100 * m['saturated']:.1f}%, stopped {m['stopped']}/{m['runs']}", flush=True)

    compare.compare(cases, laws, out, seed=args.seed, with_figures=not args.no_figures,
                    progress=show)
    print(f"wrote {out / 'compare.md'}, {out / 'compare.json'}")
    return 0


def _bench(args: argparse.Namespace) -> int:
    from agdi import bench

    return bench.main(quick=args.quick, json_path=args.json, law=args.law)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="agdi", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="regenerate generated/ from derive/ (needs SymPy)")
    gen.add_argument("--check", action="store_true",
                     help="exit 1 with the diff when generated/ is stale, 0 when current")
    gen.add_argument("--vehicle", help="only this vehicle's kernels")
    gen.set_defaults(func=_generate)
    veh = sub.add_parser("vehicle", help="print a vehicle's parameters and open-loop cruise speed")
    veh.add_argument("name", help="a shipped vehicle name (e.g. mbari) or a vehicle file")
    veh.set_defaults(func=_vehicle)
    run = sub.add_parser("run", help="run a scenario file and write its results")
    run.add_argument("scenario", help="scenario TOML file (see scenarios/README.md)")
    run.add_argument("--out", help="results folder (default results/<scenario name>)")
    run.add_argument("--set", action="append", metavar="KEY=VALUE",
                     help="override a scenario field by dotted key, e.g. controller.c_3=0.2")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--runs", type=int, help="run N seeded variants, batched")
    run.add_argument("--seed", type=int, help="the (first) seed; overrides the file's")
    run.set_defaults(func=_run)
    cmp = sub.add_parser("compare", help="run several control laws on the same scenarios")
    cmp.add_argument("scenario", nargs="*", help="scenario TOML files")
    cmp.add_argument("--variants", metavar="FILE",
                     help="a variant-set file of [[row]] tables (name, scenario, set, runs)")
    cmp.add_argument("--laws", help="comma-separated laws (default: every law), e.g. agdi,pid")
    cmp.add_argument("--runs", type=int, help="seeded variants per case (default 1)")
    cmp.add_argument("--seed", type=int, help="the first seed of --runs; overrides the file's")
    cmp.add_argument("--set", action="append", metavar="KEY=VALUE",
                     help="override a field of every case, e.g. environment.current_E=0.5")
    cmp.add_argument("--out", help="results folder (default results/compare)")
    cmp.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    cmp.set_defaults(func=_compare)
    ben = sub.add_parser("bench", help="time the closed loop on four paths (needs SymPy and cc)")
    ben.add_argument("--quick", action="store_true", help="fewer steps and repeats (< 1 min)")
    ben.add_argument("--json", metavar="FILE", help="also write the figures as JSON")
    ben.add_argument("--law", help="the control law of the bench's helix (default: the "
                     "scenario's, agdi)")
    ben.set_defaults(func=_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; user mistakes exit 2 with one line."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except UserError as exc:
        print(f"agdi: error: {exc}", file=sys.stderr)
        return 2
    except SimulationStoppedError as exc:
        print(f"agdi: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:  # an output folder that cannot be written, a full disk
        where = f" {exc.filename!r}" if exc.filename else ""
        print(f"agdi: error: cannot write{where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("agdi: interrupted", file=sys.stderr)
        return 130
