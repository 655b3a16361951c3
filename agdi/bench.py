"""`agdi bench`: the closed loop's cost per step on four paths, in one process.

- lambdify: the same derived layers lambdified by SymPy and composed in a Python loop,
  what a SymPy user without CasADi would write (derive/layers.py NumpyBackend);
- casadi_vm: the serialised CasADi functions on the virtual machine, driven like the runtime;
- compiled: the runtime's own path (agdi/simulate.py on the compiled chunk kernel);
- c_loop: a small C driver, compiled here, calling the generated step N times: the limit.
Every figure is the median of repeated runs on the same scenario (scenarios/helix.toml).
Timings belong here, never in an asserted test.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from agdi import kernels as kn
from agdi import scenario, simulate
from agdi.results import write_json

HELIX = Path(__file__).resolve().parent.parent / "scenarios" / "helix.toml"

C_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
typedef double casadi_real;
typedef long long int casadi_int;
int PREFIXstep(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
               int mem);
int PREFIXstep_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw,
                    casadi_int* sz_w);
int PREFIXstep_checkout(void);
/* inputs file: n_steps, every, nz, nref, then z0, dt, gains, loop, env, p_plant, p_ctrl
   (sizes given as a header), then the reference table n_steps x nref */
int main(int argc, char** argv) {
  FILE* f = fopen(argv[1], "rb");
  long long head[9];
  if (fread(head, sizeof head, 1, f) != 1) return 2;
  long long n = head[0], every = head[1], nz = head[2], nref = head[3];
  long long ng = head[4], nl = head[5], ne = head[6], np_ = head[7], repeats = head[8];
  double *z0 = malloc(nz * 8), dt, *g = malloc(ng * 8), *l = malloc(nl * 8);
  double *e = malloc(ne * 8), *pp = malloc(np_ * 8), *pc = malloc(np_ * 8);
  double *ref = malloc(n * nref * 8);
  if (fread(z0, 8, nz, f) != (size_t)nz || fread(&dt, 8, 1, f) != 1 ||
      fread(g, 8, ng, f) != (size_t)ng || fread(l, 8, nl, f) != (size_t)nl ||
      fread(e, 8, ne, f) != (size_t)ne || fread(pp, 8, np_, f) != (size_t)np_ ||
      fread(pc, 8, np_, f) != (size_t)np_ || fread(ref, 8, n * nref, f) != (size_t)(n * nref))
    return 2;
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  PREFIXstep_work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const casadi_real** arg = malloc(sizeof(casadi_real*) * (sz_arg > 10 ? sz_arg : 10));
  casadi_real** res = malloc(sizeof(casadi_real*) * (sz_res > 1 ? sz_res : 1));
  casadi_int* iw = malloc(sizeof(casadi_int) * (sz_iw + 1));
  casadi_real* w = malloc(sizeof(casadi_real) * (sz_w + 1));
  double *za = malloc(nz * 8), *zb = malloc(nz * 8), t, flag;
  int mem = PREFIXstep_checkout();
  for (long long rep = 0; rep < repeats; rep++) {
    for (long long i = 0; i < nz; i++) za[i] = z0[i];
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long long k = 0; k < n; k++) {
      double* zin = (k % 2) ? zb : za;
      double* zout = (k % 2) ? za : zb;
      t = k * dt;
      flag = (k % every == 0) ? 1.0 : 0.0;
      arg[0] = zin; arg[1] = &t; arg[2] = &flag; arg[3] = &dt; arg[4] = ref + k * nref;
      arg[5] = g; arg[6] = l; arg[7] = e; arg[8] = pp; arg[9] = pc;
      res[0] = zout;
      PREFIXstep(arg, res, iw, w, mem);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double ns = (t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec);
    printf("%.6f %.17g\n", ns / n / 1e3, (n % 2) ? zb[0] : za[0]);
  }
  return 0;
}
"""


def _median_us(fn: Any, steps: int, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) / steps * 1e6)
    return statistics.median(times)


def _truncated(inputs: simulate.Inputs, steps: int) -> simulate.Inputs:
    return simulate.Inputs(**{**inputs.__dict__, "reference": inputs.reference[:steps + 1]})


def lambdify_us(structure: str, law: str, inputs: simulate.Inputs, steps: int,
                repeats: int) -> float:
    """The layers lambdified by SymPy, composed and stepped in Python (the same loop)."""
    from derive import closed_loop
    from derive.layers import NumpyBackend

    bk = NumpyBackend()

    def loop() -> None:
        z = inputs.z0.copy()
        for k in range(steps):
            if k % inputs.steps_per_sample == 0:
                z = closed_loop.sample(bk, structure, law, z, inputs.reference[k],
                                       inputs.gains, inputs.loop, inputs.p_ctrl)
            z = closed_loop.advance(bk, structure, z, k * inputs.dt, inputs.dt, inputs.loop,
                                    inputs.env, inputs.p_plant)

    closed_loop.advance(bk, structure, inputs.z0, 0.0, inputs.dt, inputs.loop, inputs.env,
                        inputs.p_plant)  # lambdify every layer before timing
    closed_loop.sample(bk, structure, law, inputs.z0, inputs.reference[0], inputs.gains,
                       inputs.loop, inputs.p_ctrl)
    return _median_us(loop, steps, repeats)


def runtime_us(k: kn.Kernels, inputs: simulate.Inputs, steps: int, repeats: int) -> float:
    """agdi/simulate.py's path on the given kernels (compiled or VM)."""
    short = _truncated(inputs, steps)
    return _median_us(lambda: simulate.run(k, short), steps, repeats)


def c_loop_us(k: kn.Kernels, inputs: simulate.Inputs, steps: int, repeats: int) -> float:
    """A C driver calling the generated step `steps` times; the median of `repeats`."""
    compiler = kn.find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler: the c_loop figure needs one")
    prefix = f"agdi_{k.vehicle}_"
    source = kn.GENERATED / k.vehicle / k.manifest["c_file"]
    with tempfile.TemporaryDirectory() as tmp:
        driver = Path(tmp) / "driver.c"
        driver.write_text(C_DRIVER.replace("PREFIX", prefix))
        exe = Path(tmp) / "driver"
        subprocess.run([compiler, *kn.CFLAGS[:1], str(driver), str(source), "-o", str(exe),
                        "-lm"], check=True, capture_output=True)
        data = Path(tmp) / "inputs.bin"
        head = np.array([steps, inputs.steps_per_sample, inputs.z0.size,
                         inputs.reference.shape[1], inputs.gains.size, inputs.loop.size,
                         inputs.env.size, inputs.p_plant.size, repeats], dtype=np.int64)
        body = np.concatenate([inputs.z0, [inputs.dt], inputs.gains, inputs.loop, inputs.env,
                               inputs.p_plant, inputs.p_ctrl,
                               inputs.reference[:steps].reshape(-1)]).astype(np.float64)
        data.write_bytes(head.tobytes() + body.tobytes())
        out = subprocess.run([str(exe), str(data)], check=True, capture_output=True, text=True)
    return statistics.median(float(line.split()[0]) for line in out.stdout.splitlines())


def generate_s() -> float:
    """Derivation and generation from scratch, in a fresh process, into a temporary tree."""
    with tempfile.TemporaryDirectory() as tmp:
        code = ("import sys; from pathlib import Path; from derive import generate; "
                f"sys.exit(generate.main(root=Path({tmp!r})))")
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
        return time.perf_counter() - start


def compile_s(vehicle: str) -> float:
    """The C compile of the kernels into an empty cache."""
    compiler = kn.find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler")
    manifest = kn.read_manifest(vehicle)
    with tempfile.TemporaryDirectory() as tmp:
        _, seconds = kn.compile_library(kn.GENERATED / vehicle / manifest["c_file"], compiler,
                                        cache=Path(tmp))
        return seconds


def bench(quick: bool, law: str | None = None) -> dict[str, Any]:
    """All figures of the bench as a JSON-ready dict (the helix under `law`, default the
    default law)."""
    sc = scenario.load(HELIX, [f"controller.law={law}"] if law else [])
    compiled, inputs, _ = scenario.build(sc)
    vm = kn.load_kernels(compiled.vehicle, mode="vm")
    repeats = 3 if quick else 5
    steps = {"lambdify": 100 if quick else 1000, "casadi_vm": 2000 if quick else 20000,
             "compiled": 20000 if quick else 60000, "c_loop": 20000 if quick else 60000}
    us = {
        "lambdify": lambdify_us(compiled.manifest["structure"], sc.data["controller"]["law"],
                                inputs, steps["lambdify"], repeats),
        "casadi_vm": runtime_us(vm, inputs, steps["casadi_vm"], repeats),
        "compiled": runtime_us(compiled, inputs, steps["compiled"], repeats),
        "c_loop": c_loop_us(compiled, inputs, steps["c_loop"], repeats),
    }
    helix = [simulate.run(compiled, inputs) for _ in range(repeats)]
    return {
        "scenario": str(HELIX.name), "law": sc.data["controller"]["law"], "quick": quick,
        "repeats": repeats, "steps": steps,
        "us_per_step": us,
        "ratio": {"compiled_over_c_loop": us["compiled"] / us["c_loop"],
                  "lambdify_over_compiled": us["lambdify"] / us["compiled"]},
        "helix_wall_s": statistics.median(r.wall_s for r in helix),
        "helix_sim_s": float(helix[0].t[-1]),
        "helix_steps": len(helix[0].t) - 1,
        "generate_s": generate_s(),
        "compile_s": compile_s(compiled.vehicle),
        "batch": batch_speedups(runs=4, repeats=repeats),
    }


def report(doc: dict[str, Any]) -> str:
    """The bench as a table."""
    us, ratio = doc["us_per_step"], doc["ratio"]
    lines = [f"closed-loop step, {doc['scenario']}, law {doc['law']} (median of "
             f"{doc['repeats']} runs)",
             f"{'path':12s} {'us/step':>10s} {'steps':>8s}"]
    lines += [f"{k:12s} {v:10.3f} {doc['steps'][k]:8d}" for k, v in us.items()]
    lines += [
        f"compiled / c_loop      {ratio['compiled_over_c_loop']:.2f}  (goal <= 1.5)",
        f"lambdify / compiled    {ratio['lambdify_over_compiled']:.0f}  (goal >= 200)",
        f"helix: {doc['helix_sim_s']:.0f} s simulated ({doc['helix_steps']} steps) in "
        f"{doc['helix_wall_s']:.3f} s wall  (goal < 0.5 s)",
        f"generation from scratch {doc['generate_s']:.1f} s  (goal < 30 s); "
        f"C compile {doc['compile_s']:.1f} s",
        f"{doc['batch']['runs']} helix runs, serial {doc['batch']['serial_s']:.2f} s: "
        f"OpenMP batch kernel {doc['batch']['openmp_speedup']:.2f}x, worker processes "
        f"{doc['batch']['processes_speedup']:.2f}x",
    ]
    return "\n".join(lines)


def main(quick: bool, json_path: str | None, law: str | None = None) -> int:
    """Run the bench, print the table, write the JSON if asked."""
    doc = bench(quick, law)
    print(report(doc))
    if json_path:
        write_json(Path(json_path), doc)
    return 0



def _one_run(args: tuple[str, int]) -> float:
    """A worker process's run: load, build and step one seeded variant (seconds inside)."""
    path, seed = args
    sc = scenario.with_seed(scenario.load(path), seed)
    k, inputs, _ = scenario.build(sc, draw_disturbances=True)
    return simulate.run(k, inputs).wall_s


def batch_speedups(runs: int, repeats: int) -> dict[str, float]:
    """Speedup over serial runs of the same seeded variants: the OpenMP batch kernel (what
    `agdi run --runs` uses) and a pool of worker processes, whole wall times, medians."""
    import multiprocessing

    from agdi import batch

    sc = scenario.load(HELIX)
    k, _, _ = scenario.build(sc)
    group = [scenario.build(scenario.with_seed(sc, i), k, draw_disturbances=True)[1]
             for i in range(runs)]
    width = k.manifest["batch_runs"]

    def serial() -> None:
        for inputs in group:
            simulate.run(k, inputs)

    def openmp() -> None:
        for g in range(0, runs, width):
            batch._advance_group(k, group[g:g + width], None)

    ctx = multiprocessing.get_context("spawn")

    def processes() -> None:
        with ctx.Pool(width) as pool:
            pool.map(_one_run, [(str(HELIX), i) for i in range(runs)])

    base = _median_us(serial, 1, repeats)
    return {"runs": runs, "serial_s": base / 1e6,
            "openmp_speedup": base / _median_us(openmp, 1, repeats),
            "processes_speedup": base / _median_us(processes, 1, repeats)}
