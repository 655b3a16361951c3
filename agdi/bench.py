"""`agdi bench`: the closed loop's cost per step on four paths, in one process.

- lambdify: the same derived layers lambdified by SymPy and composed in a Python loop,
  what a SymPy user without CasADi would write (derive/layers.py NumpyBackend);
- casadi_vm: the serialised CasADi functions on the virtual machine, driven like the runtime;
- compiled: the runtime's own path (agdi/driver.py on the compiled chunk kernel);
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
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from agdi import driver, scenario, trajectory
from agdi import kernels as kn
from agdi.contract import Contract
from agdi.results import write_json

HELIX = Path(__file__).resolve().parent.parent / "scenarios" / "helix.toml"

# A C driver calling the generated step N times: its argument list is written from the
# step kernel's signature in the contract (c_driver), the rest is fixed.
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
static double* read_array(FILE* f, long long n) {
  double* a = malloc((n > 0 ? n : 1) * 8);
  if (fread(a, 8, n, f) != (size_t)n) exit(2);
  return a;
}
/* inputs file: n_steps, every, repeats, then each held input and the state, then the
   per-step reference table (n_steps rows), in the order READS gives */
int main(int argc, char** argv) {
  FILE* f = fopen(argv[1], "rb");
  long long head[3];
  if (!f || fread(head, sizeof head, 1, f) != 1) return 2;
  long long n = head[0], every = head[1], repeats = head[2];
READS
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  PREFIXstep_work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const casadi_real** arg = malloc(sizeof(casadi_real*) * (sz_arg > NARG ? sz_arg : NARG));
  casadi_real** res = malloc(sizeof(casadi_real*) * (sz_res > 1 ? sz_res : 1));
  casadi_int* iw = malloc(sizeof(casadi_int) * (sz_iw + 1));
  casadi_real* w = malloc(sizeof(casadi_real) * (sz_w + 1));
  double *za = malloc(NZ * 8), *zb = malloc(NZ * 8), t, flag;
  int mem = PREFIXstep_checkout();
  for (long long rep = 0; rep < repeats; rep++) {
    for (long long i = 0; i < NZ; i++) za[i] = z0[i];
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long long k = 0; k < n; k++) {
      double* zin = (k % 2) ? zb : za;
      double* zout = (k % 2) ? za : zb;
      t = k * dt[0];
      flag = (k % every == 0) ? 1.0 : 0.0;
ARGS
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
# Inputs of the step the driver computes per step; the others are read from the file.
PER_STEP_C = {"z": "zin", "t": "&t", "sample": "&flag"}


def c_driver(con: Contract, inputs: driver.Inputs, steps: int, repeats: int
             ) -> tuple[str, bytes]:
    """The C driver's source and its input file, from the step kernel's signature."""
    step = con.kernels["step"]
    held = {"z0": inputs.z0, "dt": np.array([inputs.dt]), "gains": inputs.gains,
            "loop": inputs.loop, "env": inputs.env, "p_plant": inputs.p_plant,
            "p_ctrl": inputs.p_ctrl}
    nref = step.input("ref").shape[0]
    reads = [f"  double* {name} = read_array(f, {arr.size});" for name, arr in held.items()]
    reads.append(f"  double* ref = read_array(f, n * {nref});")
    args = []
    for i, port in enumerate(step.inputs):
        where = PER_STEP_C.get(port.name, f"ref + k * {nref}" if port.name == "ref"
                               else port.name)
        args.append(f"      arg[{i}] = {where};")
    source = (C_DRIVER.replace("READS", "\n".join(reads)).replace("ARGS", "\n".join(args))
              .replace("NARG", str(len(step.inputs))).replace("NZ", str(inputs.z0.size))
              .replace("PREFIX", con.prefix))
    head = np.array([steps, inputs.steps_per_sample, repeats], dtype=np.int64)
    body = np.concatenate([*held.values(), inputs.reference[:steps].reshape(-1)])
    return source, head.tobytes() + body.astype(np.float64).tobytes()


def _median_us(fn: Any, steps: int, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) / steps * 1e6)
    return statistics.median(times)


def truncated(inputs: driver.Inputs, steps: int) -> driver.Inputs:
    """The inputs of a run cut to its first `steps` steps."""
    return driver.Inputs(**{**inputs.__dict__, "reference": inputs.reference[:steps + 1]})


def lambdify_us(structure: str, law: str, inputs: driver.Inputs, steps: int, repeats: int
                ) -> float:
    """The layers lambdified by SymPy, composed and stepped in Python (the same loop)."""
    from derive import closed_loop
    from derive.layers import NumpyBackend

    bk = NumpyBackend()

    def loop() -> None:
        z = inputs.z0.copy()
        for k in range(steps):
            if k % inputs.steps_per_sample == 0:
                z = closed_loop.sample(bk, structure, law, z, inputs.reference[k], inputs.gains,
                                       inputs.loop, inputs.p_ctrl, k * inputs.dt, inputs.env)
            z = closed_loop.advance(bk, structure, z, k * inputs.dt, inputs.dt, inputs.loop,
                                    inputs.env, inputs.p_plant)

    closed_loop.advance(bk, structure, inputs.z0, 0.0, inputs.dt, inputs.loop, inputs.env,
                        inputs.p_plant)  # lambdify every layer before timing
    closed_loop.sample(bk, structure, law, inputs.z0, inputs.reference[0], inputs.gains,
                       inputs.loop, inputs.p_ctrl, 0.0, inputs.env)
    return _median_us(loop, steps, repeats)


def law_of(con: Contract, inputs: driver.Inputs) -> str:
    """The name of the law a run's loop settings select."""
    return con.laws[round(inputs.loop[con.layout("loop").index("law")])]


def runtime_us(k: kn.Kernels, inputs: driver.Inputs, steps: int, repeats: int) -> float:
    """agdi/driver.py's path on the given kernels (compiled or VM)."""
    short = truncated(inputs, steps)
    return _median_us(lambda: driver.run(k, short), steps, repeats)


def compile_c_driver(con: Contract, source: str, folder: Path) -> Path:
    """The C driver's executable, built in `folder` with the generated kernels' source."""
    compiler = kn.find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler: the c_loop figure needs one")
    main_c, exe = folder / "driver.c", folder / "driver"
    main_c.write_text(source)
    subprocess.run([compiler, *kn.CFLAGS[:1], str(main_c), str(con.path("c")), "-o", str(exe),
                    "-lm"], check=True, capture_output=True)
    return exe


def c_loop_us(k: kn.Kernels, inputs: driver.Inputs, steps: int, repeats: int) -> float:
    """A C driver calling the generated step `steps` times; the median of `repeats`."""
    source, data = c_driver(k.contract, inputs, steps, repeats)
    with tempfile.TemporaryDirectory() as tmp:
        exe, data_file = compile_c_driver(k.contract, source, Path(tmp)), Path(tmp) / "in"
        data_file.write_bytes(data)
        out = subprocess.run([str(exe), str(data_file)], check=True, capture_output=True,
                             text=True)
    return statistics.median(float(line.split()[0]) for line in out.stdout.splitlines())


def generate_s() -> float:
    """Derivation and generation from scratch, in a fresh process, into a temporary tree."""
    with tempfile.TemporaryDirectory() as tmp:
        code = ("import sys; from pathlib import Path; from derive import generate; "
                f"sys.exit(generate.main(root=Path({tmp!r})))")
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
        return time.perf_counter() - start


def compile_s(con: Contract) -> float:
    """The C compile of the kernels into an empty cache."""
    compiler = kn.find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler")
    with tempfile.TemporaryDirectory() as tmp:
        _, seconds = kn.compile_library(con.path("c"), compiler, cache=Path(tmp))
        return seconds


def helix_scenario(law: str | None = None) -> scenario.Scenario:
    """The bench's scenario, under `law` (default: the scenario's, the default law)."""
    return scenario.load(HELIX, [f"controller.law={law}"] if law else [])


def bench(quick: bool, law: str | None = None) -> dict[str, Any]:
    """All figures of the bench as a JSON-ready dict (the helix under `law`, default the
    default law)."""
    sc = helix_scenario(law)
    compiled, inputs, _ = scenario.build(sc)
    vm = kn.load_kernels(compiled.structure, mode="vm")
    repeats = 3 if quick else 5
    steps = {"lambdify": 100 if quick else 1000, "casadi_vm": 2000 if quick else 20000,
             "compiled": 20000 if quick else 60000, "c_loop": 20000 if quick else 60000}
    us = {
        "lambdify": lambdify_us(compiled.structure, law_of(compiled.contract, inputs), inputs,
                                steps["lambdify"], repeats),
        "casadi_vm": runtime_us(vm, inputs, steps["casadi_vm"], repeats),
        "compiled": runtime_us(compiled, inputs, steps["compiled"], repeats),
        "c_loop": c_loop_us(compiled, inputs, steps["c_loop"], repeats),
    }
    helix = [driver.run(compiled, inputs) for _ in range(repeats)]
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
        "compile_s": compile_s(compiled.contract),
        "campaign": campaign_throughput(runs=8 if quick else 24, repeats=2 if quick else 3),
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
        *campaign_report(doc["campaign"]),
    ]
    return "\n".join(lines)


def main(quick: bool, json_path: str | None, law: str | None = None,
         instructions: bool = False) -> int:
    """Run the bench (or, with `instructions`, count instructions per step:
    agdi/instructions.py), print the table, write the JSON if asked."""
    if instructions:
        from agdi import instructions as ins

        doc = ins.instructions_per_step(law)
        print(ins.report(doc))
    else:
        doc = bench(quick, law)
        print(report(doc))
    if json_path:
        write_json(Path(json_path), doc)
    return 0


def _load_average() -> str:
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


def _stages_ms(sc: scenario.Scenario, seeds: range) -> dict[str, float]:
    """Median ms per run of the campaign's per-run work (agdi/campaign/block.py), by stage."""
    from agdi import runner

    k, _, _ = scenario.build(sc)
    spent: dict[str, list[float]] = {"build": [], "stepping": [], "summary": []}
    for seed in seeds:
        run_sc = scenario.with_seed(sc, seed)
        t0 = time.perf_counter()
        _, inputs, facts = scenario.build(run_sc, k, draw_disturbances=True)
        t1 = time.perf_counter()
        run = driver.run(k, inputs)
        t2 = time.perf_counter()
        con = k.contract
        runner.summary_of(run_sc, run, trajectory.arrays(run, con.layout("z"), con.layout("ref")),
                          facts, k.mode)
        t3 = time.perf_counter()
        for key, dt in zip(spent, (t1 - t0, t2 - t1, t3 - t2), strict=True):
            spent[key].append(dt * 1e3)
    return {key: statistics.median(v) for key, v in spent.items()}


def _warm(path: str) -> None:
    """In a worker: load the kernels (one short run), as the first block of a campaign does."""
    from agdi.campaign.block import run_block

    run_block(scenario.load(path, ["time.duration=1", "time.transient=0"]), [0])


def _campaign_rates(runs: int, workers: list[int], repeats: int) -> dict[str, float]:
    """Helix runs per second: serial (run_block in this process) and a campaign on each
    number of workers (clusters up and kernels loaded: the start-up is timed apart). The
    ways take turns `repeats` times and each keeps its best: on a machine shared with other
    work that is the figure least disturbed by it."""
    from contextlib import ExitStack

    from agdi.campaign import block, engine, spec

    with tempfile.TemporaryDirectory() as tmp, ExitStack() as stack:
        path = Path(tmp) / "bench.toml"
        path.write_text(f'name = "bench"\nscenarios = ["{HELIX}"]\nseeds = {runs}\n')
        c = spec.read(path)
        sc = c.points[0].scenario
        block.run_block(sc, [0])  # the kernels loaded, as in a warm worker
        out: dict[str, float] = {}
        clients = {}
        for n in workers:
            start = time.perf_counter()
            clients[n] = stack.enter_context(engine.connect(None, n))
            clients[n].run(_warm, str(HELIX))
            out[f"startup_{n}_s"] = time.perf_counter() - start

        def serial() -> int:
            return len(block.run_block(sc, c.seeds))

        def campaign(n: int) -> int:
            rows: list[dict[str, Any]] = []
            todo = engine.blocks([(0, s) for s in c.seeds],
                                 {0: engine.block_runs(c, c.points[0], runs, n)})
            engine.execute(clients[n], c, todo, Path(tmp), False, rows.extend)
            return len(rows)

        ways = {"serial": serial, **{f"workers_{n}": partial(campaign, n) for n in workers}}
        for _ in range(repeats):
            for name, way in ways.items():
                start = time.perf_counter()
                done = way()
                out[name] = max(out.get(name, 0.0), done / (time.perf_counter() - start))
    return out


def campaign_throughput(runs: int, repeats: int) -> dict[str, Any]:
    """`agdi campaign` throughput on the helix: runs per second serially, on 1 worker and on
    one worker per core, then serially and on one per core with a CPU-bound process running
    beside them; the per-run stages; the load average before each part."""
    from agdi.campaign import engine

    per_core = engine.cores()
    doc: dict[str, Any] = {"runs": runs, "repeats": repeats, "cores": per_core,
                           "load_idle": _load_average(),
                           "stages_ms": _stages_ms(scenario.load(HELIX), range(5))}
    doc["idle"] = _campaign_rates(runs, sorted({1, per_core}), repeats)
    hog = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    try:
        time.sleep(0.5)
        doc["load_busy"] = _load_average()
        doc["busy"] = _campaign_rates(runs, [per_core], repeats)
    finally:
        hog.kill()
        hog.wait()
    return doc


def campaign_report(doc: dict[str, Any]) -> list[str]:
    """The campaign lines of the bench table."""
    n, idle, busy = doc["cores"], doc["idle"], doc["busy"]
    st = doc["stages_ms"]
    return [
        f"campaign, {doc['runs']} helix runs, best of {doc['repeats']} (load average "
        f"{doc['load_idle']}): serial "
        f"{idle['serial']:.2f} runs/s; 1 worker {idle['workers_1']:.2f} runs/s "
        f"({idle['workers_1'] / idle['serial']:.2f}x); {n} workers {idle[f'workers_{n}']:.2f} "
        f"runs/s ({idle[f'workers_{n}'] / idle['serial']:.2f}x serial, goal >= 1.7x idle)",
        f"  beside a CPU-bound process (load average {doc['load_busy']}): serial "
        f"{busy['serial']:.2f} runs/s, {n} workers {busy[f'workers_{n}']:.2f} runs/s "
        f"({busy[f'workers_{n}'] / busy['serial']:.2f}x, goal >= 1)",
        f"  cluster start with the kernels loaded {idle[f'startup_{n}_s']:.1f} s; per run: "
        f"build {st['build']:.1f} ms, stepping {st['stepping']:.1f} ms, summary "
        f"{st['summary']:.1f} ms",
    ]
