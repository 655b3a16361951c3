"""The `agdi` command line: generate, vehicle (and later run, bench)."""

from __future__ import annotations

import argparse
import sys

from agdi.errors import UserError


def _generate(args: argparse.Namespace) -> int:
    from derive import generate  # SymPy is needed here only

    if args.vehicle and args.vehicle not in generate.VEHICLES:
        raise UserError(f"--vehicle {args.vehicle!r}; allowed: {', '.join(generate.VEHICLES)}")
    return generate.main(check=args.check, vehicle=args.vehicle)


def _vehicle(args: argparse.Namespace) -> int:
    from agdi import kernels, openloop, vehicle

    manifest = kernels.read_manifest(args.name)
    veh = vehicle.load_vehicle(args.name, manifest["plant_parameters"])
    k = kernels.load_kernels(veh.name)
    print(f"vehicle {veh.name} (structure {veh.structure}), kernels: {k.mode}")
    for name in manifest["plant_parameters"]:
        print(f"  {name:8s} {veh.params[name]: .6g}")
    print(f"  hull volume {veh.estimated['volume']:.4f} m^3, CB {veh.estimated['origin_s']:.4f} m "
          "from the nose")
    p = kernels.parameter_vector(k, veh.params)
    print(f"  open-loop cruise speed, gimbal centred: {openloop.cruise_speed(k, p):.4f} m/s")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="agdi", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="regenerate generated/ from derive/ (needs SymPy)")
    gen.add_argument("--check", action="store_true",
                     help="exit 1 with the diff when generated/ is stale, 0 when current")
    gen.add_argument("--vehicle", help="only this vehicle's kernels")
    gen.set_defaults(func=_generate)
    veh = sub.add_parser("vehicle", help="print a vehicle's parameters and open-loop cruise speed")
    veh.add_argument("name", help="a shipped vehicle name (e.g. mbari)")
    veh.set_defaults(func=_vehicle)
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
    except KeyboardInterrupt:
        print("agdi: interrupted", file=sys.stderr)
        return 130
