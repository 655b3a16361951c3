"""The `agdi` command line: generate, vehicle, linearise, run, compare, campaign, bench."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path
from types import FrameType

from agdi.errors import SimulationStoppedError, UserError


class Terminated(KeyboardInterrupt):
    """SIGTERM, handled as SIGINT: what is finished is kept, nothing half-written."""


def _terminate(signum: int, frame: FrameType | None) -> None:
    raise Terminated


def _generate(args: argparse.Namespace) -> int:
    from derive import generate  # SymPy is needed here only
    from derive.symbols import STRUCTURES

    if args.structure and args.structure not in STRUCTURES:
        raise UserError(f"--structure {args.structure!r}; allowed: {', '.join(STRUCTURES)}")
    return generate.main(check=args.check, structure=args.structure)


def _vehicle(args: argparse.Namespace) -> int:
    import math

    import numpy as np

    from agdi import kernels, linearise, openloop, scenario, trim, vehicle

    raw = vehicle.read_vehicle_file(args.name)
    k = kernels.load_kernels(raw["structure"])
    veh = vehicle.vehicle_from_table(raw, k.contract.plant_parameters)
    print(f"vehicle {veh.name} (structure {veh.structure}), kernels: {k.mode}"
          + (f", coefficient set {veh.coefficient_set}" if veh.coefficient_set else ""))
    for name in k.contract.plant_parameters:
        print(f"  {name:8s} {veh.params[name]: .6g}")
    if veh.estimated:  # a vehicle whose coefficients are estimated from its hull
        print(f"  hull volume {veh.estimated['volume']:.4f} m^3, CB "
              f"{veh.estimated['origin_s']:.4f} m from the nose")
    print(f"  open-loop cruise speed, deflections centred: {openloop.cruise_speed(k, veh):.4f} "
          "m/s")
    theta_max = scenario.defaults()["loop"]["theta_max_deg"]
    p = kernels.parameter_vector(k, veh.params)
    dive = trim.vehicle_dive(k, p, veh, math.radians(theta_max))
    if dive is None:
        print(f"  steady dive: descends faster the steeper it dives, up to the {theta_max:g} deg "
              "pitch limit (no dive limit)")
    else:
        level = np.array([linearise.cruise_speed(veh.params), 0.0, 0.0])
        flight = trim.steady_flight(k, p, -dive, level)
        print(f"  steepest steady dive (the corrected guidance's dive limit): "
              f"{math.degrees(dive):.1f} deg at {flight[0]:.3f} m/s, descending "
              f"{trim.descent_rate(-dive, flight):.3f} m/s, planes "
              f"{math.degrees(flight[2]):.1f} deg")
    return 0


def _linearise(args: argparse.Namespace) -> int:
    from agdi import config, kernels, linearise, results, vehicle

    raw = vehicle.read_vehicle_file(args.name)
    k = kernels.load_kernels(raw["structure"], mode="vm")  # a CasADi graph to differentiate
    names = k.contract.plant_parameters
    overrides = {}
    for text in args.set or []:
        keys, value = config.parse_override(text)
        where = f"--set {text!r}"
        if len(keys) != 1 or keys[0] not in names:
            raise UserError(f"{where}: {'.'.join(keys)!r} is not a plant parameter; allowed: "
                            f"{', '.join(names)}")
        overrides[keys[0]] = config.check_value(where, value, float)
    raw = vehicle.with_options(raw, args.coefficient_set, overrides)
    veh = vehicle.vehicle_from_table(raw, names)
    speed = args.speed if args.speed is not None else linearise.cruise_speed(veh.params)
    if not speed > 0:
        raise UserError(f"--speed {speed!r}; allowed: > 0 [m/s]")
    lin = linearise.linearise(k, kernels.parameter_vector(k, veh.params), speed)
    doc = {**linearise.report(veh.name, lin), "coefficient_set": veh.coefficient_set,
           "overrides": overrides}
    print(linearise.format_report(doc, thesis=veh.name == "remus"))
    if args.json:
        results.write_json(Path(args.json), doc)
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
    print(f"{summary['scenario']} ({summary['law']}): {summary['steps']} steps, "
          f"{summary['sim_time_s']:.0f} s "
          f"simulated in {summary['wall_time_s']:.3f} s ({summary['us_per_step']:.2f} us/step, "
          f"{summary['kernels']})")
    if "manoeuvre" in summary:
        _print_manoeuvre(summary["manoeuvre"])
        return 0
    rms, peak = summary["rms_error_m"], summary["max_error_m"]
    print(f"  after {summary['transient_s']:g} s: RMS error y {rms['y']:.3f} m, z {rms['z']:.3f} m,"
          f" 3-D {rms['3d']:.3f} m; max 3-D {peak['3d']:.3f} m")
    defl = summary["max_abs_deflection_deg"]
    print(f"  max deflection {defl['theta']:.2f} / {defl['psi']:.2f} deg, "
          f"saturated {100 * summary['saturated_fraction']:.1f}% of steps, RMS deflection "
          f"rate {np.hypot(*summary['rms_deflection_rate_deg_s'].values()):.2f} deg/s")
    for entry in summary.get("settling_time_s", []):
        print(f"  step {entry['step']}: settles in y {entry['y']} s, z {entry['z']} s")
    return 0


def _fmt(value: float | None, unit: str, digits: int = 2) -> str:
    return "n/a" if value is None else f"{value:.{digits}f} {unit}"


def _print_manoeuvre(m: dict) -> None:
    """An open_loop run's segments; a turning circle's or zig-zag's metrics."""
    for i, seg in enumerate(m["segments"] if m["kind"] == "open_loop" else []):
        row = m["schedule"][i]
        print(f"  from {seg['t_start_s']:g} s (delta_theta {row[1]:g}, delta_psi {row[2]:g} "
              f"deg): mean r {seg['mean_yaw_rate_deg_s']:.2f} deg/s, heading change "
              f"{seg['net_heading_change_deg']:.1f} deg, roll {seg['mean_roll_deg']:.2f} deg, "
              "pitch "
              f"{seg['pitch_change_deg']['min']:.1f}..{seg['pitch_change_deg']['max']:.1f} "
              f"deg, depth {seg['depth_change_m']['min']:.2f}..{seg['depth_change_m']['max']:.2f}"
              f" m, mean speed {seg['mean_speed_m_s']:.3f} m/s, turn radius "
              f"{_fmt(seg['turn_radius_m'], 'm')}")
    after = m.get("after_first_change") if m["kind"] == "open_loop" else None
    if after:
        pitch, depth = after["first_pitch_peak"], after["first_depth_peak"]
        print(f"  after {after['t_start_s']:g} s: first pitch peak "
              f"{pitch['pitch_change_deg']:+.2f} deg at +{pitch['after_s']:.2f} s (depth change "
              f"{pitch['depth_change_m']:+.3f} m there); first depth peak "
              f"{depth['depth_change_m']:+.3f} m at +{depth['after_s']:.2f} s")
    tc = m.get("turning_circle")
    if tc:
        loss = tc["speed_loss"]
        print(f"  turning circle ({tc['direction']}): advance {_fmt(tc['advance_m'], 'm')}, "
              f"transfer {_fmt(tc['transfer_m'], 'm')}, tactical diameter "
              f"{_fmt(tc['tactical_diameter_m'], 'm')}, steady diameter "
              f"{_fmt(tc['steady_turning_diameter_m'], 'm')}, speed loss "
              f"{_fmt(None if loss is None else 100 * loss, '%', 1)}, drift angle "
              f"{_fmt(tc['drift_angle_deg'], 'deg')}")
    zz = m.get("zigzag")
    if zz:
        print(f"  zig-zag {zz['rudder_deg']:g}/{zz['check_deg']:g} ({zz['direction']} first): "
              f"overshoots {_fmt(zz['first_overshoot_deg'], 'deg')}, "
              f"{_fmt(zz['second_overshoot_deg'], 'deg')}; initial turning time "
              f"{_fmt(zz['initial_turning_time_s'], 's')}; executes at "
              f"{', '.join(f'{e:g}' for e in zz['execute_times_s'])} s")


def _runs(args: argparse.Namespace) -> int:
    from agdi import batch

    if args.runs < 1:
        raise UserError(f"--runs {args.runs}; allowed: an integer >= 1")
    out = Path(args.out) if args.out else None
    try:
        doc = batch.run_batch(args.scenario, out, args.set or [], args.runs, args.seed)
    except KeyboardInterrupt as exc:
        print("agdi: interrupted; the finished runs and their aggregate are kept",
              file=sys.stderr)
        return 143 if isinstance(exc, Terminated) else 130
    print(f"{doc['scenario']}: {doc['runs']} runs in {doc['wall_time_s']:.2f} s "
          f"({doc['kernels']})")
    if "rms_error_m.3d" in doc["metrics"]:
        rms = doc["metrics"]["rms_error_m.3d"]
        print(f"  RMS 3-D error of the finished runs: mean {rms['mean']:.3f} m, p95 "
              f"{rms['p95']:.3f} m, max {rms['max']:.3f} m")
    print(f"  stopped runs (seeds): {doc['stopped_runs'] or 'none'}")
    if len(doc["stopped_runs"]) == doc["runs"]:
        print("agdi: every run stopped early (see run_*/summary.json)", file=sys.stderr)
        return 1
    return 0


def _campaign(args: argparse.Namespace) -> int:
    from agdi.campaign import command

    return command.run(args.spec, out=args.out, scheduler=args.scheduler, workers=args.workers,
                       block=args.block, keep_trajectories=args.keep_trajectories)
def _compare(args: argparse.Namespace) -> int:
    from agdi import compare

    if not args.scenario and not args.variants:
        raise UserError("compare needs a SCENARIO file or --variants FILE")
    if args.runs is not None and args.runs < 1:
        raise UserError(f"--runs {args.runs}; allowed: an integer >= 1")
    overrides = args.set or []
    cases = compare.scenario_cases(args.scenario, overrides, args.runs)
    if args.variants:
        cases += compare.variant_cases(Path(args.variants), overrides, args.runs)
    laws = compare.check_laws(args.laws, compare.available_laws(cases[0]) if cases else [])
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

    return bench.main(quick=args.quick, json_path=args.json, law=args.law,
                      instructions=args.instructions)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="agdi", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="regenerate generated/ from derive/ (needs SymPy)")
    gen.add_argument("--check", action="store_true",
                     help="exit 1 with the diff when generated/ is stale, 0 when current")
    gen.add_argument("--structure", help="only this model structure's kernels")
    gen.set_defaults(func=_generate)
    veh = sub.add_parser("vehicle", help="print a vehicle's parameters and open-loop cruise speed")
    veh.add_argument("name", help="a shipped vehicle name (e.g. mbari) or a vehicle file")
    veh.set_defaults(func=_vehicle)
    lin = sub.add_parser("linearise", help="eigenvalues and the depth-plane model of the "
                         "plant linearised at cruise")
    lin.add_argument("name", help="a shipped vehicle name (remus, mbari) or a vehicle file")
    lin.add_argument("--speed", type=float, help="forward speed [m/s] (default: where the "
                     "thrust balances the axial drag)")
    lin.add_argument("--coefficient-set", choices=("adjusted", "unadjusted"),
                     help="for a vehicle file with two sets (remus)")
    lin.add_argument("--set", action="append", metavar="NAME=VALUE",
                     help="override a plant parameter, e.g. B=299.0088")
    lin.add_argument("--json", metavar="FILE", help="also write the numbers as JSON")
    lin.set_defaults(func=_linearise)
    run = sub.add_parser("run", help="run a scenario file and write its results")
    run.add_argument("scenario", help="scenario TOML file (see scenarios/README.md)")
    run.add_argument("--out", help="results folder (default results/<scenario name>)")
    run.add_argument("--set", action="append", metavar="KEY=VALUE",
                     help="override a scenario field by dotted key, e.g. controller.c_3=0.2")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--runs", type=int, help="run N seeded variants")
    run.add_argument("--seed", type=int, help="the (first) seed; overrides the file's")
    run.set_defaults(func=_run)
    cam = sub.add_parser("campaign", help="seeded runs over a grid of scenario keys, on Dask")
    cam.add_argument("spec", help="campaign TOML file (see scenarios/README.md)")
    cam.add_argument("--scheduler", metavar="ADDRESS",
                     help="run on this Dask scheduler (default: a local cluster)")
    cam.add_argument("--workers", type=int, metavar="N",
                     help="worker processes of the local cluster (default: one per core)")
    cam.add_argument("--out", help="results folder (default results/<campaign name>)")
    cam.add_argument("--block", type=int, metavar="RUNS",
                     help="runs per task (default: about 1 s of work)")
    cam.add_argument("--keep-trajectories", action="store_true",
                     help="also write each run's trajectory, compressed")
    cam.set_defaults(func=_campaign)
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
    ben.add_argument("--instructions", action="store_true",
                     help="count instructions per step with valgrind instead of timing "
                     "(the compiled and C-loop paths; about a minute)")
    ben.set_defaults(func=_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; user mistakes exit 2 with one line."""
    parser = build_parser()
    args = parser.parse_args(argv)
    signal.signal(signal.SIGTERM, _terminate)
    try:
        return int(args.func(args))
    except UserError as exc:
        print(f"agdi: error: {exc}", file=sys.stderr)
        return 2
    except SimulationStoppedError as exc:
        print(f"agdi: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:  # `agdi vehicle mbari | head`: the reader has what it wanted
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, as a shell reports a command the pipe closed on
    except OSError as exc:  # an output folder that cannot be written, a full disk
        where = f" {exc.filename!r}" if exc.filename else ""
        print(f"agdi: error: cannot write{where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        print("agdi: interrupted; nothing half-written was kept", file=sys.stderr)
        return 143 if isinstance(exc, Terminated) else 130
