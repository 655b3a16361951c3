"""`agdi bench --instructions`: instructions per closed-loop step, counted by valgrind's
callgrind, for the runtime's path (agdi/driver.py on the compiled kernels) and for the C loop
(agdi/bench.py's driver calling the generated step).

Each path is counted on two runs of the bench's helix, SMALL and LARGE steps, and the
difference divided by LARGE - SMALL steps: start-up, imports, loading and compiling cancel.
Unlike the timings of `agdi bench`, the counts do not drift with the machine's load (on a
shared machine the C loop's time alone spread from 1.0 to 2.0 us per step within minutes,
docs/performance.md), so their ratio is the figure for the goal "compiled within 1.5x of
c_loop" that does not depend on the neighbours. It counts instructions, not cycles: cache
misses and the CPU's frequency are not in it.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from agdi import bench, driver, scenario
from agdi.errors import UserError

SMALL, LARGE = 2560, 65536  # steps, multiples of the driver's 256-step chunk; the start-up
# varies by about 5e6 instructions between runs: about 80 per step over the 63000 extra
# steps
CALLGRIND = ("valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null")


def collected(stderr: str) -> int:
    """The instruction count of callgrind's summary line (`==pid== Collected : N`)."""
    found = re.search(r"Collected\s*:\s*(\d+)", stderr)
    if found is None:
        raise RuntimeError("callgrind printed no instruction count:\n" + stderr[-2000:])
    return int(found.group(1))


def counted(command: list[str]) -> int:
    """Instructions executed by `command` under callgrind (Python's hash seed fixed, so
    that its dictionaries, and the count, repeat)."""
    out = subprocess.run([*CALLGRIND, *command], capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONHASHSEED": "0"})
    return collected(out.stderr)


def runtime_steps(steps: int, law: str | None = None) -> None:
    """The runtime's path on the bench's helix for `steps` steps (what is counted)."""
    k, inputs, _ = scenario.build(bench.helix_scenario(law))
    driver.run(k, bench.truncated(inputs, steps))


def per_step(counts: tuple[int, int]) -> float:
    """Instructions per step from the counts of the SMALL- and LARGE-step runs."""
    return (counts[1] - counts[0]) / (LARGE - SMALL)


def instructions_per_step(law: str | None = None) -> dict[str, Any]:
    """Both paths' instructions per step and their ratio (module docstring)."""
    if shutil.which(CALLGRIND[0]) is None:
        raise UserError("agdi bench --instructions needs valgrind on the PATH "
                        "(apt-get install valgrind); the timings of agdi bench do not")
    sc = bench.helix_scenario(law)  # checks the law before anything is counted
    k, inputs, _ = scenario.build(sc)
    code = "import sys; from agdi import instructions; instructions.runtime_steps(" \
        "int(sys.argv[1]), sys.argv[2] or None)"
    runtime = tuple(counted([sys.executable, "-c", code, str(n), law or ""])
                    for n in (SMALL, LARGE))
    with tempfile.TemporaryDirectory() as tmp:
        exe = bench.compile_c_driver(k.contract, bench.c_driver(k.contract, inputs, 1, 1)[0],
                                     Path(tmp))
        loop = []
        for n in (SMALL, LARGE):
            data = Path(tmp) / f"in{n}"
            data.write_bytes(bench.c_driver(k.contract, inputs, n, 1)[1])
            loop.append(counted([str(exe), str(data)]))
    compiled, c_loop = per_step(runtime), per_step((loop[0], loop[1]))
    return {"law": sc.data["controller"]["law"], "steps": [SMALL, LARGE],
            "compiled": compiled, "c_loop": c_loop, "compiled_over_c_loop": compiled / c_loop}


def report(doc: dict[str, Any]) -> str:
    """The counts as three lines."""
    return (f"instructions per closed-loop step, {bench.HELIX.name}, law {doc['law']} "
            f"(callgrind, {doc['steps'][1]} - {doc['steps'][0]} steps)\n"
            f"compiled {doc['compiled']:.0f}, c_loop {doc['c_loop']:.0f}\n"
            f"compiled / c_loop      {doc['compiled_over_c_loop']:.2f}  (goal <= 1.5)")
