"""Shared test helpers."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

import agdi


def same_code_env(**extra: str) -> dict[str, str]:
    """The environment for a subprocess that must run the very agdi this test imported (the
    checkout, or a mutation tool's copy of it): its folder first on PYTHONPATH."""
    root = str(Path(agdi.__file__).resolve().parent.parent)
    path = os.pathsep.join(filter(None, (root, os.environ.get("PYTHONPATH"))))
    return {**os.environ, "PYTHONPATH": path, **extra}


# Tests that compare the committed generated code with a fresh derivation. A mutant of
# derive/ fails them whatever its formula (the committed C is the unmutated derivation, and
# a developer who changed derive/ would regenerate it), so they are skipped while a mutation
# tool runs a derive/ mutant: there the hand-written formulas have to catch it.
COMPARE_WITH_GENERATED = frozenset({
    "test_compiled_matches_sympy_numerics", "test_mass_inverse_inverts_the_mass_matrix",
    "test_generate_check_passes_and_fails_on_a_hand_edit",
    "test_step_kernel_matches_sympy_numerics", "test_pure_sign_sliding_branch_in_c",
    "test_remus_kernels_match_the_derivation",
})


# A mutation tool's copy of derive/ is rewritten (every function dispatches to its mutants),
# so the hash of the derivation sources is not the committed one: the staleness check says
# nothing there.
SOURCE_HASH_TESTS = frozenset({"test_generate_check_passes_and_fails_on_a_hand_edit"})


@pytest.fixture(autouse=True)
def _skip_generated_comparisons_for_derive_mutants(request: pytest.FixtureRequest) -> None:
    mutant = os.environ.get("MUTANT_UNDER_TEST")
    name = request.node.originalname
    if mutant is not None and name in SOURCE_HASH_TESTS:
        pytest.skip("the derivation sources are a mutation tool's copy")
    if mutant is not None and mutant.startswith("derive.") and name in COMPARE_WITH_GENERATED:
        pytest.skip("compares the committed generated code with the derivation")


# Names a mutation tool (mutmut) gives MUTANT_UNDER_TEST outside a mutant's session.
_TOOL_PHASES = frozenset({"", "stats", "fail"})
# What the runtime keeps per process: the loaded kernels with their contracts, the
# reference tables, a campaign worker's kernels.
_RUNTIME_CACHES = (("agdi.kernels", "_LOADED"), ("agdi.scenario", "_LAST_REFERENCE"),
                   ("agdi.campaign.block", "_KERNELS"))


def _forget_runtime_caches() -> None:
    for module, name in _RUNTIME_CACHES:
        if module in sys.modules:
            getattr(sys.modules[module], name).clear()


def _forget_derived_layers() -> None:
    for name, module in list(sys.modules.items()):
        if name.split(".")[0] == "derive" and module is not None:
            for value in vars(module).values():
                if callable(getattr(value, "cache_clear", None)):
                    value.cache_clear()


@pytest.fixture(autouse=True)
def _derive_afresh_while_a_mutation_tool_maps_the_tests() -> None:
    """While the mutation tool records which tests reach which function, every test derives
    its layers afresh: a layer cached by the first test that derived it would be recorded
    as reached by that test alone, and its mutants checked by it alone."""
    if os.environ.get("MUTANT_UNDER_TEST") == "stats":
        _forget_derived_layers()
        _forget_runtime_caches()


def pytest_sessionstart(session: pytest.Session) -> None:
    """A mutation tool forks each mutant's session from a process that has already run the
    suite, so what that process computed and kept would hide a mutant of the code that
    computed it. A mutant of agdi/ starts with the runtime's caches empty; a mutant of
    derive/ imports agdi, derive and the tests afresh (derive/ computes its layouts at
    import and caches its derived layers)."""
    mutant = os.environ.get("MUTANT_UNDER_TEST", "")
    if mutant in _TOOL_PHASES:
        return
    if mutant.startswith("derive."):
        for name in [m for m in sys.modules
                     if m.split(".")[0] in ("agdi", "derive") or m.startswith("test_")]:
            del sys.modules[name]
        return
    _forget_runtime_caches()
