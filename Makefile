# agdi: every target installs what it needs into .venv (from PyPI) by itself.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: run test generate check lint bench comparison law-campaigns ablations mutation mutation-sample clean

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "agdi needs Python >= 3.11 (found " + sys.version.split()[0] + "); set PYTHON=python3.11 or newer")'
	@command -v cc >/dev/null 2>&1 || command -v gcc >/dev/null 2>&1 || echo "note: no C compiler found; kernels will run on the slower CasADi VM (apt-get install gcc)"
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

run: $(STAMP)             ## the main job
	$(BIN)/agdi run scenarios/helix.toml --out results/helix

test: $(STAMP)            ## the test suite
	$(BIN)/python -m pytest

generate: $(STAMP)        ## regenerate generated/ from derive/
	$(BIN)/agdi generate

check: $(STAMP)           ## fail when generated/ is stale
	$(BIN)/agdi generate --check

bench: $(STAMP)           ## time the closed loop (agdi bench)
	$(BIN)/agdi bench --json results/bench.json

# The held-out comparison of docs/comparison.md (sets A to AB, every law; about 16 minutes on
# 2 cores): each set's tables into results/<set>/, then its "done when" count and margins;
# last, over all the sets together, the count, the margins and the levels neither law settles.
SETS := comparison comparison-fresh comparison-final comparison-d comparison-e comparison-f \
        comparison-g comparison-h comparison-i comparison-j comparison-k comparison-l comparison-m \
        comparison-n comparison-o comparison-p comparison-q comparison-r comparison-s \
        comparison-t comparison-u comparison-v comparison-w comparison-x comparison-y comparison-z \
        comparison-aa comparison-ab
comparison: $(STAMP)      ## every held-out set, every law, and its "done when" count
	@for s in $(SETS); do \
	  $(BIN)/agdi compare --variants scenarios/$$s.toml --out results/$$s > /dev/null || exit 1; \
	  printf '%-18s ' $$s; $(BIN)/python tools/criteria.py results/$$s/compare.json | tail -n 2 | tac | paste -sd " " -; \
	done
	@printf '%-18s ' "all sets"; $(BIN)/python tools/criteria.py $(SETS:%=results/%/compare.json) | tail -n 3 | tac | paste -sd " " -

# The laws over thousands of seeded runs (docs/comparison.md; about 7 minutes on 2 cores):
# agdi, gdi and the PID, the same seeds under each, on both vehicles (and a held-out MBARI
# staircase campaign); then each campaign's
# "done when" count (one case per grid point). From scratch: a table of an earlier law is
# another study, which agdi campaign would refuse to resume.
LAW_CAMPAIGNS := laws-mbari laws-remus laws-mbari-held-out
law-campaigns: $(STAMP)   ## the law campaigns (both vehicles, MBARI's held-out one) and their "done when" counts
	@for c in $(LAW_CAMPAIGNS); do \
	  rm -rf results/$$c; \
	  $(BIN)/agdi campaign scenarios/campaigns/$$c.toml --out results/$$c > /dev/null || exit 1; \
	  printf '%-12s ' $$c; $(BIN)/python tools/criteria.py results/$$c/compare.json | tail -n 2 | tac | paste -sd " " -; \
	done

# docs/comparison.md's summary table: every set's count per law and per ablation of the
# default law (about 5 minutes an ablation; after make comparison)
ablations: $(STAMP)       ## the summary table's ablations run, then the table
	$(BIN)/python tools/ablations.py --run

# Mutation testing, about an hour or more on 2 cores: the runtime's mutants against the whole
# suite; the derivation's layers against the tests of hand-written formulas only (the tests
# that compare the committed generated code with the derivation would kill every mutant of
# derive/ without saying anything about the formula).
mutation: $(STAMP)        ## every mutant of agdi/ and derive/ (hours; see docs/testing.md)
	$(BIN)/mutmut run "agdi.*"
	$(BIN)/mutmut run "derive.*" || true
	$(BIN)/mutmut results

MUTANTS_N ?= 400
MUTANTS_SEED ?= 20261214
mutation-sample: $(STAMP) ## a seeded sample of MUTANTS_N mutants and its score
	@# mutmut writes the mutants, then stops: no mutant is named so (it has no generate-only command)
	-@$(BIN)/mutmut run "generate.only.none" > /dev/null 2>&1
	$(BIN)/python tools/mutation_sample.py pick $(MUTANTS_N) $(MUTANTS_SEED) > mutants/sample.txt
	$(BIN)/mutmut run $$(cat mutants/sample.txt) || true
	$(BIN)/python tools/mutation_sample.py survivors mutants/sample.txt derive > mutants/derive.txt
	tools/mutant_regenerated.sh $$(cat mutants/derive.txt) > mutants/regenerated.txt
	$(BIN)/python tools/mutation_sample.py score mutants/sample.txt mutants/regenerated.txt

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) results .pytest_cache .ruff_cache
