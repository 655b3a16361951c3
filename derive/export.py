"""Export of the derived kernels through CasADi SX to C, with a banner and a manifest.

One C file per vehicle structure holds every kernel, each with a unique prefixed name
(`agdi_<vehicle>_<kernel>`: a bare `step` would collide with a libc symbol). The same
functions are serialised for the CasADi virtual machine, the fallback where no C
compiler is found. Output is deterministic: same derivation, same bytes.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from derive import closed_loop, controller, environment, inner_loop, outer_loop
from derive.layers import CasadiBackend
from derive.ports import Layout, block
from derive.symbols import FLOW, PARAMETER_LAYOUT, STATE_LAYOUT, STRUCTURES

DERIVE_DIR = Path(__file__).resolve().parent
# Steps per call of the chunk kernel: the runtime calls it once per CHUNK_STEPS steps, so
# the Python-side cost of a call (about a microsecond) is spread over that many steps.
CHUNK_STEPS = 256

# Every vector port of every kernel, by layout name (written to the manifest).
LAYOUTS: dict[str, Layout] = {lay.name: lay for lay in (
    closed_loop.Z_LAYOUT, STATE_LAYOUT, closed_loop.Z_LAYOUT.sub("actuator"),
    closed_loop.LOOP_LAYOUT, environment.ENV_LAYOUT, closed_loop.REF_LAYOUT,
    Layout("ref_o", (block("outer", (str(s) for s in outer_loop.REF_O),
                           ("m", "m", "m/s", "m/s", "m/s^2", "m/s^2")),)),
    Layout("ref_i", (block("inner", (str(s) for s in inner_loop.REF_I),
                           ("rad", "rad", "rad/s", "rad/s", "rad/s^2", "rad/s^2")),)),
    Layout("flow", (block("flow", (str(s) for s in FLOW), ("m/s",) * 3 + ("m/s^2",) * 3),)),
    controller.INNER_LAYOUT, controller.OUTER_LAYOUT, closed_loop.GAIN_LAYOUT,
    controller.GAIN_LAYOUT, PARAMETER_LAYOUT, PARAMETER_LAYOUT.sub("plant"),
)}
# The layout of each kernel port (ports not listed are scalars: t, dt, sample flags).
PORT_LAYOUTS: dict[str, dict[str, str]] = {
    "mass_inverse": {"p_plant": "p[plant]"},
    "plant": {"x": "x", "delta": "z[actuator]", "p": "p", "flow": "flow", "x_dot": "x"},
    "water": {"x": "x", "env": "env", "p": "p"},
    "inner": {"x": "x", "delta": "z[actuator]", "ref": "ref_i", "cs": "cs_i",
              "gains": "gains[printed]", "p": "p", "cs_dot": "cs_i"},
    "outer": {"x": "x", "delta": "z[actuator]", "ref": "ref_o", "cs": "cs_o",
              "gains": "gains[printed]", "p": "p", "cs_dot": "cs_o"},
    "sample": {"z": "z", "ref": "ref", "gains": "gains", "loop": "loop", "p": "p",
               "z_sampled": "z"},
    "advance": {"z": "z", "loop": "loop", "env": "env", "p": "p", "z_next": "z"},
    "step": {"z": "z", "ref": "ref", "gains": "gains", "loop": "loop", "env": "env",
             "p_plant": "p", "p_ctrl": "p", "z_next": "z"},
    "chunk": {"z": "z", "ref": "ref", "gains": "gains", "loop": "loop", "env": "env",
              "p_plant": "p", "p_ctrl": "p", "z_steps": "z"},
}


@dataclass(frozen=True)
class KernelSet:
    """The kernels of one model structure, ready to write."""

    structure: str
    functions: tuple[ca.Function, ...]

    @property
    def prefix(self) -> str:
        return prefix(self.structure)


def prefix(structure: str) -> str:
    """The C name prefix of a structure's kernels (unique: a bare `step` collides with libc)."""
    return f"agdi_{structure}_"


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


def build_kernels(structure: str) -> KernelSet:
    """Compose the layers into the runtime kernels of one model structure."""
    if structure not in STRUCTURES:
        raise ValueError(f"model structure {structure!r}; allowed: {', '.join(STRUCTURES)}")
    bk = CasadiBackend()
    L = controller.layers(structure)
    pre = prefix(structure)
    sym = {name: ca.SX.sym(name, len(LAYOUTS[name])) for name in
           ("x", "z[actuator]", "p", "gains[printed]", "flow", "p[plant]", "ref_i", "ref_o",
            "cs_i", "cs_o")}
    x, delta, p, gains, p_plant = (sym[n] for n in ("x", "z[actuator]", "p", "gains[printed]",
                                                     "p[plant]"))
    mass = ca.reshape(bk.call(L["mass_matrix"], p=p_plant)["M"], 6, 6).T  # row-major
    functions: list[ca.Function] = [
        _function(pre + "mass_inverse", {"p_plant": p_plant},
                  {"Minv": ca.reshape(ca.inv(mass).T, 36, 1)}),
        _function(pre + "plant", {"x": x, "delta": delta, "p": p, "flow": sym["flow"]},
                  {"x_dot": bk.call(L["plant"], x=x, delta=delta, p=p,
                                    flow=sym["flow"])["x_dot"]}),
        water_kernel(bk, pre, x, p),
    ]
    loops: list[tuple[str, Callable[..., dict[str, ca.SX]]]] = [
        ("inner", controller.inner_control), ("outer", controller.outer_control)]
    for name, law in loops:
        ref, cs = sym[PORT_LAYOUTS[name]["ref"]], sym[PORT_LAYOUTS[name]["cs"]]
        out = law(bk, L, x, delta, ref, cs, gains, p)
        functions.append(_function(
            pre + name, {"x": x, "delta": delta, "ref": ref, "cs": cs, "gains": gains, "p": p},
            {k: out[k] for k in ("u", "cs_dot", "s", "xi", "A", "B", "delta_scale")}))
    functions.extend(step_kernels(bk, structure, pre))
    return KernelSet(structure, tuple(functions))


def water_kernel(bk: CasadiBackend, pre: str, x: ca.SX, p: ca.SX) -> ca.Function:
    """nu_c, the water's velocity at the vehicle in body axes at time t
    (environment.water_body_layer): the runtime's start at cruise through the water."""
    t, env = ca.SX.sym("t"), ca.SX.sym("env", len(LAYOUTS["env"]))
    g = p[PARAMETER_LAYOUT.index("g")]
    layer = environment.water_body_layer()
    return _function(pre + "water", {"x": x, "t": t, "env": env, "p": p},
                     {"nu_c": bk.call(layer, t=t, x=x, env=env, g=g)["nu_c"]})


def step_kernels(bk: CasadiBackend, structure: str, pre: str) -> list[ca.Function]:
    """The controller samples, the RK4 advance, and the closed-loop step that joins them.

    step: at a sample (sample = 1) the law selected by the loop entry `law`, then RK4 over
    dt. The laws are the branches of one switch of the MX graph (index 0 holds z), so the
    generated C runs only the selected law, and nothing between samples. One SX sample
    function per structurally different law (closed_loop.LAW_FUNCTIONS): laws that differ
    only by gains (gdi) take the same function at their own index.
    """
    sx = {n: ca.SX.sym(n, len(LAYOUTS[n])) for n in ("z", "ref", "gains", "loop", "env", "p")}
    sx |= {"t": ca.SX.sym("t"), "dt": ca.SX.sym("dt")}
    sample_in = {k: sx[k] for k in ("z", "ref", "gains", "loop", "p", "t", "env")}
    samples: dict[str, ca.Function] = {}
    for law in closed_loop.LAWS:
        kind = closed_loop.LAW_FUNCTIONS[law]
        if kind not in samples:
            samples[kind] = _function(
                pre + f"sample_{kind}", sample_in,
                {"z_sampled": closed_loop.sample(bk, structure, law, sx["z"], sx["ref"],
                                                 sx["gains"], sx["loop"], sx["p"], sx["t"],
                                                 sx["env"])})
    hold = ca.Function(pre + "hold", list(sample_in.values()), [sx["z"]], list(sample_in),
                       ["z_sampled"])
    switch = ca.Function.conditional(
        pre + "sample",
        [hold, *(samples[closed_loop.LAW_FUNCTIONS[law]] for law in closed_loop.LAWS)], hold)
    advance = _function(pre + "advance",
                        {k: sx[k] for k in ("z", "t", "dt", "loop", "env", "p")},
                        {"z_next": closed_loop.advance(bk, structure, sx["z"], sx["t"],
                                                       sx["dt"], sx["loop"], sx["env"],
                                                       sx["p"])})
    mx = {k: ca.MX.sym(k, v.shape[0]) for k, v in sx.items()}
    flag, p_ctrl = ca.MX.sym("sample"), ca.MX.sym("p_ctrl", len(LAYOUTS["p"]))
    law = mx["loop"][closed_loop.LOOP_LAYOUT.index("law")]
    z_held = switch(flag * (law + 1), mx["z"], mx["ref"], mx["gains"], mx["loop"], p_ctrl,
                    mx["t"], mx["env"])
    z_next = advance(z_held, mx["t"], mx["dt"], mx["loop"], mx["env"], mx["p"])
    inputs = {"z": mx["z"], "t": mx["t"], "sample": flag, "dt": mx["dt"], "ref": mx["ref"],
              "gains": mx["gains"], "loop": mx["loop"], "env": mx["env"], "p_plant": mx["p"],
              "p_ctrl": p_ctrl}
    step = ca.Function(pre + "step", list(inputs.values()), [z_next], list(inputs), ["z_next"])
    return [*samples.values(), advance, step, chunk_kernel(pre, step)]


# Inputs of the chunk kernel with one column per step; the others are held over the chunk.
PER_STEP = ("t", "sample", "ref")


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
    sym = {n: ca.MX.sym(n, step.size_in(i)[0], CHUNK_STEPS if n in PER_STEP else 1)
           for i, n in enumerate(names)}
    z = sym["z"]
    states = []
    for k in range(CHUNK_STEPS):
        z = step(*[z if n == "z" else sym[n][:, k] if n in PER_STEP else sym[n]
                   for n in names])
        states.append(z)
    return ca.Function(pre + "chunk", [sym[n] for n in names], [ca.horzcat(*states)], names,
                       ["z_steps"])


def banner(kernels: KernelSet, source_hash: str, comment: str) -> str:
    """The generated-file banner: what, from what, by which command; op counts."""
    lines = [
        "GENERATED FILE - DO NOT EDIT.",
        f"Kernels of model structure '{kernels.structure}',",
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
    return "/*\n" + banner(kernels, source_hash, " *") + " */\n" + cg.dump()


def serialized(kernels: KernelSet, source_hash: str) -> str:
    """The kernels serialised for the CasADi virtual machine, one per line after the banner."""
    return banner(kernels, source_hash, "#") + "".join(
        f"{f.name()} {f.serialize()}\n" for f in kernels.functions)


def _port(f: ca.Function, kernel: str, name: str, shape: tuple[int, int]) -> dict[str, object]:
    doc: dict[str, object] = {"shape": list(shape)}
    layout = PORT_LAYOUTS.get(kernel, {}).get(name)
    if layout is not None:
        doc["layout"] = layout
    if kernel == "chunk" and name in PER_STEP:
        doc["per_step"] = True
    return doc


def manifest(kernels: KernelSet, source_hash: str, files: dict[str, str]) -> str:
    """JSON manifest: the typed contract of the kernels (agdi/contract.py reads it).

    The model structure, the layout of every vector port (blocks of named entries with
    units and, for user inputs, their source), the laws by code, each kernel's ports with
    shapes and layouts, and the sha256 of each generated file.
    """
    def short(f: ca.Function) -> str:
        return f.name()[len(kernels.prefix):]

    doc = {
        "generated": "by `agdi generate` from derive/*.py; do not edit",
        "structure": kernels.structure,
        "prefix": kernels.prefix,
        "derivation_sha256": source_hash,
        "casadi_version": ca.__version__,
        "files": {kind: {"name": name, "sha256": hashlib.sha256(text.encode()).hexdigest()}
                  for kind, (name, text) in files.items()},
        "laws": list(closed_loop.LAWS),
        "chunk_steps": CHUNK_STEPS,
        "layouts": {name: lay.to_json() for name, lay in LAYOUTS.items()},
        "functions": {
            short(f): {
                "inputs": {f.name_in(i): _port(f, short(f), f.name_in(i), f.size_in(i))
                           for i in range(f.n_in())},
                "outputs": {f.name_out(i): _port(f, short(f), f.name_out(i), f.size_out(i))
                            for i in range(f.n_out())},
                "instructions": f.n_instructions(),
            }
            for f in kernels.functions
        },
    }
    return json.dumps(doc, indent=2, sort_keys=False) + "\n"


def render(structure: str) -> dict[str, str]:
    """File name -> content of the generated tree of one model structure."""
    kernels = build_kernels(structure)
    source_hash = derivation_hash()
    files = {"c": (kernels.prefix + "kernels.c", c_source(kernels, source_hash)),
             "vm": (kernels.prefix + "kernels.casadi", serialized(kernels, source_hash))}
    return {**dict(files.values()), "manifest.json": manifest(kernels, source_hash, files)}
