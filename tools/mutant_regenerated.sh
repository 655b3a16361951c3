#!/usr/bin/env bash
# A derive/ mutant as a developer would meet it: the mutant applied to a fresh copy of the
# committed tree, generated/ regenerated from it (`agdi generate`), then the runtime's test
# files run against the compiled result. mutmut itself never regenerates, so a derive/
# mutant that only the compiled kernels would show survives it (docs/testing.md).
#
#   tools/mutant_regenerated.sh MUTANT...     # from the checkout, after a mutmut run
#   MUTANTS_FROM=DIR tools/mutant_regenerated.sh ...   # mutmut ran in another checkout DIR
#   ONLY_GENERATE=1 tools/mutant_regenerated.sh ...    # regenerate and compare, no tests
#
# One line per mutant: its name, the regeneration (failed, or ok with generated/ changed or
# unchanged but for the sources' hash: then the mutant is equivalent), the first failure.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd); PY=$ROOT/.venv/bin/python; FROM=${MUTANTS_FROM:-$ROOT}
TESTS="tests/test_contract.py tests/test_loop_layers.py tests/test_closed_loop.py
       tests/test_laws.py tests/test_corrected.py tests/test_pid.py tests/test_batch.py
       tests/test_scenario.py tests/test_openloop.py tests/test_remus.py"
for M in "$@"; do
  W=$(mktemp -d); git -C "$ROOT" archive HEAD | tar -x -C "$W"
  (cd "$FROM" && "$ROOT/.venv/bin/mutmut" show "$M" 2>/dev/null) > "$W/mutant.diff"
  if ! "$PY" - "$W" <<'PY'
import sys
w = sys.argv[1]
text = open(f"{w}/mutant.diff").read().splitlines()
path = next(line[4:] for line in text if line.startswith("--- "))
body = text[next(i for i, line in enumerate(text) if line.startswith("@@")) + 1:]
source = open(f"{w}/{path}").read()
for pad in ("", "    ", "        "):  # mutmut shows a method one class level dedented
    old = "\n".join(pad + line[1:] for line in body if line[:1] in (" ", "-"))
    new = "\n".join(pad + line[1:] for line in body if line[:1] in (" ", "+"))
    if source.count(old) == 1:
        open(f"{w}/{path}", "w").write(source.replace(old, new))
        break
else:
    sys.exit(f"{path}: the mutant's hunk is not found once")
PY
  then echo "$M | not applied"; rm -rf "$W"; continue; fi
  if gen=$(cd "$W" && PYTHONPATH="$W" "$PY" -c "from derive import generate; generate.main()" \
           2>&1); then
    # the same code but for the hash of the derivation sources: an equivalent mutant
    if diff -r -q -I sha256 "$W/generated" "$ROOT/generated" > /dev/null; then
      gen="generate: ok, generated/ unchanged"; else gen="generate: ok, generated/ changed"; fi
  else gen="generate: FAILED $(tail -n1 <<< "$gen")"; fi
  out="tests not run"
  [ -z "${ONLY_GENERATE:-}" ] && out=$(cd "$W" && PYTHONPATH="$W" AGDI_CACHE="$W/.cache" \
      timeout 1200 "$PY" -m pytest -x -p no:cacheprovider $TESTS 2>&1 \
      | grep -E "^(FAILED|ERROR)| passed| failed" | head -n1)
  echo "$M | ${gen:0:110} | ${out:0:160}"
  rm -rf "$W"
done
