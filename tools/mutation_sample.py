"""A seeded random sample of mutmut's mutants, and the score of a sample once it has run.

The whole set (about 16 000 mutants of agdi/ and derive/) takes many hours on two cores:
a mutant that survives runs every test that reaches its function, and a derive/ mutant
re-derives its layers. A uniform sample gives the score with a known uncertainty.

    python tools/mutation_sample.py pick N SEED > sample.txt   # after mutmut generated
    mutmut run $(cat sample.txt)
    python tools/mutation_sample.py survivors sample.txt derive > derive.txt
    tools/mutant_regenerated.sh $(cat derive.txt) > regenerated.txt
    python tools/mutation_sample.py score sample.txt [regenerated.txt]

A derive/ mutant that mutmut lets through is then regenerated and run
(tools/mutant_regenerated.sh); the score counts it caught when that run fails.
`make mutation-sample` does these steps (N = 400, SEED = 20261214).
"""

from __future__ import annotations

import json
import math
import random
import sys
from collections import Counter
from pathlib import Path

from mutmut.stats import status_by_exit_code

MUTANTS = Path("mutants")
# Statuses that count as caught: a failing test, a timeout or crash, or the tests not even
# collected (pytest's exit 2, which mutmut labels "interrupted by user", and 4).
CAUGHT = {"killed", "timeout", "segfault", "suspicious", "check was interrupted by user",
          "killed after regeneration"}


def exit_codes() -> dict[str, int | None]:
    """Every mutant's recorded exit code, from mutmut's .meta files."""
    codes: dict[str, int | None] = {}
    for meta in sorted(MUTANTS.rglob("*.meta")):
        codes.update(json.loads(meta.read_text())["exit_code_by_key"])
    return codes


def pick(n: int, seed: int) -> list[str]:
    """n mutant names drawn uniformly without replacement, reproducibly."""
    return random.Random(seed).sample(sorted(exit_codes()), n)


def statuses(names: list[str], regenerated: dict[str, str]) -> dict[str, str]:
    """mutmut's status of each mutant; a survivor whose regenerated run (a line of
    tools/mutant_regenerated.sh) failed is "killed after regeneration", one that could not
    be applied keeps its status."""
    codes = exit_codes()
    out = {n: status_by_exit_code[codes[n]] for n in names}
    for n, line in regenerated.items():
        if n in out and out[n] in ("survived", "no tests") and "not applied" not in line:
            _, generated, tests = [*line.split(" | "), "", ""][:3]
            failed = (not generated.startswith(("generate: ok", "generate: wrote"))
                      or "FAILED" in tests or "ERROR" in tests or " failed" in tests)
            out[n] = ("killed after regeneration" if failed else
                      "equivalent (generated/ unchanged)" if "generated/ unchanged" in generated
                      else "survived regeneration")
    return out


def score(names: list[str], regenerated: dict[str, str]) -> str:
    """Counts by status and package, and the caught fraction of the checked mutants (the
    equivalent ones left out) with a 95% Wilson interval."""
    status = statuses(names, regenerated)
    counts = Counter((n.split(".")[0], s) for n, s in status.items())
    lines = [f"{pkg:7s} {s:12s} {c}" for (pkg, s), c in sorted(counts.items())]
    checked = [s for s in status.values()
               if s in CAUGHT or s in ("survived", "survived regeneration")]
    k, m = sum(s in CAUGHT for s in checked), len(checked)
    if m:
        z = 1.96
        centre = (k + z * z / 2) / (m + z * z)
        half = z * math.sqrt(k * (m - k) / m + z * z / 4) / (m + z * z)
        slow = sum(s == "timeout" for s in checked)
        lines.append(f"score {k}/{m} = {k / m:.1%} (95% {centre - half:.1%} to "
                     f"{centre + half:.1%}); with the {slow} timeouts counted as survivors "
                     f"{(k - slow) / m:.1%}; not counted: {len(names) - m} equivalent, "
                     "without tests or not checked")
    lines += [f"{s}: {n}" for n, s in sorted(status.items())
              if s in ("survived", "survived regeneration", "no tests")]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    if argv[:1] == ["pick"] and len(argv) == 3:
        print("\n".join(pick(int(argv[1]), int(argv[2]))))
        return 0
    if argv[:1] == ["score"] and len(argv) in (2, 3):
        lines = Path(argv[2]).read_text().splitlines() if len(argv) == 3 else []
        regenerated = {line.split(" | ")[0]: line for line in lines if " | " in line}
        print(score(Path(argv[1]).read_text().split(), regenerated))
        return 0
    if argv[:1] == ["survivors"] and len(argv) == 3:
        status = statuses(Path(argv[1]).read_text().split(), {})
        print("\n".join(n for n, s in status.items()
                        if s in ("survived", "no tests") and n.split(".")[0] == argv[2]))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
