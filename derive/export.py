"""Export of the derived kernels through CasADi SX to C, with a banner and a manifest.

One C file per vehicle structure holds every kernel, each with a unique prefixed name
(`agdi_<vehicle>_<kernel>`: a bare `step` would collide with a libc symbol). The same
functions are serialised for the CasADi virtual machine, the fallback where no C
compiler is found. Output is deterministic: same derivation, same bytes.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from derive import closed_loop, controller, environment
from derive.layers import CasadiBackend
from derive.symbols import PLANT_PARAMETERS, STATE, STRUCTURES, parameter_names

DERIVE_DIR = Path(__file__).resolve().parent
N_STATE, N_DELTA, N_REF = len(STATE), 2, 6
# Steps per call of the chunk kernel: the runtime calls it once per CHUNK_STEPS steps, so
# the Python-side cost of a call (about a microsecond) is spread over that many steps.
CHUNK_STEPS = 256
# Runs advanced together by the batch kernel, one OpenMP thread each: the machine's 2 cores.
BATCH_RUNS = 2
# Inputs the runs of a batch share (the same scenario and controller); the others
# (z, the water, the perturbed plant) are per run.
BATCH_SHARED = ("t", "sample", "dt", "ref", "gains", "loop", "p_ctrl")


@dataclass(frozen=True)
class KernelSet:
    """The kernels of one vehicle structure, ready to write."""

    vehicle: str
    structure: str
    functions: tuple[ca.Function, ...]

    @property
    def prefix(self) -> str:
        return f"agdi_{self.vehicle}_"


def derivation_hash() -> str:
    """sha256 over the derivation sources (derive/*.py, sorted by name)."""
    h = hashlib.sha256()
    for path in sorted(DERIVE_DIR.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def _function(name: str, inputs: dict[str, ca.SX], outputs: dict[str, ca.SX]) -> ca.Function:
    """A CasADi function whose outputs went through common-subexpression elimination."""
    outs = [ca.cse(o) for o in outputs.values()]
    return ca.Function(name, list(inputs.values()), outs, list(inputs), list(outputs))


def build_kernels(vehicle: str, structure: str) -> KernelSet:
    """Compose the layers into the runtime kernels of a thrust-vectored ring-wing vehicle."""
    if structure not in STRUCTURES:
        raise ValueError(f"vehicle structure {structure!r}; allowed: {', '.join(STRUCTURES)}")
    bk = CasadiBackend()
    L = controller.layers(structure)
    pre = f"agdi_{vehicle}_"
    n_p, n_plant = len(parameter_names()), len(PLANT_PARAMETERS)
    n_g = len(controller.GAIN_NAMES)
    x, delta, p = ca.SX.sym("x", N_STATE), ca.SX.sym("delta", N_DELTA), ca.SX.sym("p", n_p)
    gains = ca.SX.sym("gains", n_g)
    flow = ca.SX.sym("flow", 6)
    p_plant = ca.SX.sym("p_plant", n_plant)

    mass = ca.reshape(bk.call(L["mass_matrix"], p=p_plant)["M"], 6, 6).T  # row-major
    functions: list[ca.Function] = [
        _function(pre + "mass_inverse", {"p_plant": p_plant},
                  {"Minv": ca.reshape(ca.inv(mass).T, 36, 1)}),
        _function(pre + "plant", {"x": x, "delta": delta, "p": p, "flow": flow},
                  {"x_dot": bk.call(L["plant"], x=x, delta=delta, p=p, flow=flow)["x_dot"]}),
    ]
    loops: list[tuple[str, Callable[..., dict[str, ca.SX]], int]] = [
        ("inner", controller.inner_control, len(controller.INNER_STATES)),
        ("outer", controller.outer_control, len(controller.OUTER_STATES)),
    ]
    for name, law, n_cs in loops:
        ref, cs = ca.SX.sym("ref", N_REF), ca.SX.sym("cs", n_cs)
        out = law(bk, L, x, delta, ref, cs, gains, p)
        functions.append(_function(
            pre + name, {"x": x, "delta": delta, "ref": ref, "cs": cs, "gains": gains, "p": p},
            {k: out[k] for k in ("u", "cs_dot", "s", "xi", "A", "B", "delta_scale")}))
    functions.extend(step_kernels(bk, structure, pre, n_p))
    return KernelSet(vehicle, structure, tuple(functions))


def step_kernels(bk: CasadiBackend, structure: str, pre: str, n_p: int) -> list[ca.Function]:
    """Each law's controller sample, the RK4 advance, and the closed-loop step.

    One SX sample function per structurally different law (closed_loop.LAW_FUNCTIONS);
    `sample` selects among them by the law code (the loop entry `law`) with a CasADi
    conditional. step: at a sample (sample = 1) the selected law, then RK4 over dt. Both
    choices are conditionals of the MX graph, so the generated C runs only the chosen
    law's code at a sample and no controller between samples.
    """
    n_z, n_loop, n_env = len(closed_loop.Z_NAMES), len(closed_loop.LOOP_NAMES), len(
        environment.ENV_NAMES)
    sx = {"z": ca.SX.sym("z", n_z), "ref": ca.SX.sym("ref", N_REF),
          "gains": ca.SX.sym("gains", len(closed_loop.GAIN_NAMES)),
          "loop": ca.SX.sym("loop", n_loop), "env": ca.SX.sym("env", n_env),
          "p": ca.SX.sym("p", n_p), "t": ca.SX.sym("t"), "dt": ca.SX.sym("dt")}
    sample_in = {k: sx[k] for k in ("z", "ref", "gains", "loop", "p")}
    by_function: dict[str, ca.Function] = {}
    for law in closed_loop.LAWS:
        fn = closed_loop.LAW_FUNCTIONS[law]
        if fn not in by_function:
            by_function[fn] = _function(
                pre + "sample_" + fn, sample_in,
                {"z_sampled": closed_loop.sample(bk, structure, law, sx["z"], sx["ref"],
                                                 sx["gains"], sx["loop"], sx["p"])})
    per_law = [by_function[closed_loop.LAW_FUNCTIONS[law]] for law in closed_loop.LAWS]
    chosen = ca.Function.conditional(pre + "sample_law", per_law, per_law[0])
    mx_in = {k: ca.MX.sym(k, v.shape[0]) for k, v in sample_in.items()}
    code = mx_in["loop"][closed_loop.LOOP_NAMES.index("law")]
    sample = ca.Function(pre + "sample", list(mx_in.values()), [chosen(code, *mx_in.values())],
                         list(mx_in), ["z_sampled"])
    advance = _function(pre + "advance",
                        {k: sx[k] for k in ("z", "t", "dt", "loop", "env", "p")},
                        {"z_next": closed_loop.advance(bk, structure, sx["z"], sx["t"],
                                                       sx["dt"], sx["loop"], sx["env"],
                                                       sx["p"])})
    mx = {k: ca.MX.sym(k, v.shape[0]) for k, v in sx.items()}
    flag, p_ctrl = ca.MX.sym("sample"), ca.MX.sym("p_ctrl", n_p)
    sampled = sample(mx["z"], mx["ref"], mx["gains"], mx["loop"], p_ctrl)
    z_held = ca.if_else(flag, sampled, mx["z"], True)
    z_next = advance(z_held, mx["t"], mx["dt"], mx["loop"], mx["env"], mx["p"])
    inputs = {"z": mx["z"], "t": mx["t"], "sample": flag, "dt": mx["dt"], "ref": mx["ref"],
              "gains": mx["gains"], "loop": mx["loop"], "env": mx["env"], "p_plant": mx["p"],
              "p_ctrl": p_ctrl}
    step = ca.Function(pre + "step", list(inputs.values()), [z_next], list(inputs), ["z_next"])
    chunk = chunk_kernel(pre, step)
    return [*by_function.values(), sample, advance, step, chunk, batch_kernel(pre, chunk)]


def chunk_kernel(pre: str, step: ca.Function) -> ca.Function:
    """CHUNK_STEPS closed-loop steps in one call: a chain of step calls.

    Inputs t, sample and ref have one column per step; the output holds the state after
    each step, one column per step: column-major, that is the rows of the runtime's
    (steps x nz) log, written in place. The chain is unrolled rather than a mapaccum:
    every call then reads the constant inputs where they are, and the measured cost per
    step is that of calling step from C (a mapaccum copied the constants per step and
    cost 1.8 times as much).
    """
    names = [step.name_in(i) for i in range(step.n_in())]
    per_step = {"t", "sample", "ref"}
    sym = {n: ca.MX.sym(n, step.size_in(i)[0], CHUNK_STEPS if n in per_step else 1)
           for i, n in enumerate(names)}
    z = sym["z"]
    states = []
    for k in range(CHUNK_STEPS):
        z = step(*[z if n == "z" else sym[n][:, k] if n in per_step else sym[n]
                   for n in names])
        states.append(z)
    return ca.Function(pre + "chunk", [sym[n] for n in names], [ca.horzcat(*states)], names,
                       ["z_steps"])


def batch_kernel(pre: str, chunk: ca.Function) -> ca.Function:
    """BATCH_RUNS runs of one chunk side by side, in parallel with OpenMP.

    Per-run inputs (z, env, p_plant) and the output have one block of columns per run;
    the BATCH_SHARED inputs are given once. Compiled without OpenMP it runs serially.
    """
    names = [chunk.name_in(i) for i in range(chunk.n_in())]
    shared = [i for i, n in enumerate(names) if n in BATCH_SHARED]
    # The pip build of CasADi warns that its own VM would evaluate this map serially; the
    # generated C carries the OpenMP pragma all the same, so the warning is held back.
    with contextlib.redirect_stderr(io.StringIO()):
        mapped = chunk.map(pre + "batch_map", "openmp", BATCH_RUNS, shared, [])
    sym = [ca.MX.sym(n, *mapped.size_in(i)) for i, n in enumerate(names)]
    return ca.Function(pre + "batch", sym, [mapped(*sym)], names, ["z_steps"])


def banner(kernels: KernelSet, source_hash: str, comment: str) -> str:
    """The generated-file banner: what, from what, by which command; op counts."""
    lines = [
        "GENERATED FILE - DO NOT EDIT.",
        f"Kernels of vehicle '{kernels.vehicle}' (structure {kernels.structure}),",
        "derived in derive/*.py (SymPy) and exported through CasADi SX with common",
        "subexpression elimination. Regenerate with `agdi generate` (or `make generate`);",
        "check with `agdi generate --check`.",
        f"derivation sources sha256: {source_hash}",
    ] + [f"{f.name()}: {f.n_instructions()} instructions" for f in kernels.functions]
    return "\n".join(f"{comment} {line}".rstrip() for line in lines) + "\n"


def c_source(kernels: KernelSet, source_hash: str) -> str:
    """The C source of all kernels, banner first."""
    cg = ca.CodeGenerator(kernels.prefix + "kernels.c", {"with_header": False})
    for f in kernels.functions:
        cg.add(f)
    body = cg.dump()
    return "/*\n" + banner(kernels, source_hash, " *") + " */\n" + body


def serialized(kernels: KernelSet) -> str:
    """The kernels serialised for the CasADi virtual machine, one per line after the banner."""
    return banner(kernels, derivation_hash(), "#") + "".join(
        f"{f.name()} {f.serialize()}\n" for f in kernels.functions)


def manifest(kernels: KernelSet, source_hash: str) -> str:
    """JSON manifest: kernels with port names and shapes, parameter, gain and state order."""
    doc = {
        "generated": "by `agdi generate` from derive/*.py; do not edit",
        "vehicle": kernels.vehicle,
        "structure": kernels.structure,
        "derivation_sha256": source_hash,
        "casadi_version": ca.__version__,
        "c_file": kernels.prefix + "kernels.c",
        "vm_file": kernels.prefix + "kernels.casadi",
        "state": [str(s) for s in STATE],
        "parameters": parameter_names(),
        "plant_parameters": [n for n, _ in PLANT_PARAMETERS],
        "gains": list(closed_loop.GAIN_NAMES),
        "laws": list(closed_loop.LAWS),
        "inner_states": list(controller.INNER_STATES),
        "outer_states": list(controller.OUTER_STATES),
        "z": list(closed_loop.Z_NAMES),
        "loop": list(closed_loop.LOOP_NAMES),
        "env": list(environment.ENV_NAMES),
        "chunk_steps": CHUNK_STEPS,
        "batch_runs": BATCH_RUNS,
        "batch_shared": list(BATCH_SHARED),
        "functions": {
            f.name(): {
                "inputs": {f.name_in(i): list(f.size_in(i)) for i in range(f.n_in())},
                "outputs": {f.name_out(i): list(f.size_out(i)) for i in range(f.n_out())},
                "instructions": f.n_instructions(),
            }
            for f in kernels.functions
        },
    }
    return json.dumps(doc, indent=2, sort_keys=False) + "\n"


def render(vehicle: str, structure: str) -> dict[str, str]:
    """File name -> content of the generated tree of one vehicle."""
    kernels = build_kernels(vehicle, structure)
    source_hash = derivation_hash()
    return {
        kernels.prefix + "kernels.c": c_source(kernels, source_hash),
        kernels.prefix + "kernels.casadi": serialized(kernels),
        "manifest.json": manifest(kernels, source_hash),
    }
