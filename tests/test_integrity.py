"""Integrity of what runs: generated files against the manifest, the cached library against
its seal, a failing compiler, damaged serialised kernels."""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import same_code_env

from agdi import kernels as kn
from agdi.cli import main
from agdi.errors import UserError
from derive.symbols import RING_WING

ROOT = Path(__file__).resolve().parent.parent
STAIRCASE = str(ROOT / "scenarios" / "staircase.toml")
SHORT = ["--set", "time.duration=5", "--no-figures"]


@pytest.fixture
def generated(tmp_path, monkeypatch) -> Path:
    """A private copy of generated/ that the runtime uses, and an empty cache."""
    root = tmp_path / "generated"
    shutil.copytree(kn.generated_root(), root)
    monkeypatch.setattr(kn, "generated_root", lambda: root)
    monkeypatch.setenv("AGDI_CACHE", str(tmp_path / "cache"))
    kn._LOADED.clear()
    return root


def library(tmp_path: Path) -> Path:
    (found,) = (tmp_path / "cache").glob("*/*.so")
    return found


def test_hand_edited_c_is_refused_with_the_fix(generated, tmp_path, capsys):
    """A generated C file that is not the manifest's is not compiled: exit 2, the command."""
    c_file = generated / RING_WING / f"agdi_{RING_WING}_kernels.c"
    c_file.write_text(c_file.read_text().replace("casadi_real a0", "casadi_real a0_edit", 1))
    assert main(["run", STAIRCASE, "--out", str(tmp_path / "r"), *SHORT]) == 2
    err = capsys.readouterr().err
    assert "does not match its manifest" in err and "agdi generate" in err
    assert err.count("\n") == 1 and not (tmp_path / "r").exists()


@pytest.mark.parametrize("damage", ["truncate", "empty", "garbage"])
def test_damaged_cached_library_is_rebuilt(tmp_path, damage):
    """A truncated, empty or overwritten cached library is rebuilt (one line), never loaded.
    (In fresh processes: a library mapped into this one must not be truncated under it.)"""
    env = same_code_env(AGDI_CACHE=str(tmp_path / "cache"))

    def run(out: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "agdi", "run", STAIRCASE, "--out",
                               str(tmp_path / out), *SHORT], env=env, capture_output=True,
                              text=True)

    assert run("a").returncode == 0
    lib = library(tmp_path)
    data = lib.read_bytes()
    lib.write_bytes({"truncate": data[:len(data) // 3], "empty": b"",
                     "garbage": bytes(range(256)) * 1000}[damage])
    second = run("b")
    assert second.returncode == 0, second.stderr
    assert "damaged; rebuilding it" in second.stderr and second.stderr.count("\n") == 1
    assert lib.read_bytes() == data  # the same compiler and flags: the same library


def test_failing_compiler_falls_back_to_the_vm(generated, tmp_path, monkeypatch, capsys):
    """A C compiler that fails: one line naming it, then the VM runs the scenario."""
    fake = tmp_path / "fakecc"
    fake.write_text("#!/bin/sh\necho 'fakecc: out of licences' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CC", str(fake))
    assert main(["run", STAIRCASE, "--out", str(tmp_path / "r"), *SHORT]) == 0
    out, err = capsys.readouterr()
    assert "fakecc failed" in err and "out of licences" in err and "virtual machine" in err
    assert "b'" not in err  # the compiler's words as text
    assert err.count("\n") == 1 and "vm" in out


@pytest.mark.parametrize("damage", ["", "# banner only\n", "agdi_x_step not-a-function\n"])
def test_damaged_vm_file_is_one_line(generated, monkeypatch, damage):
    """Without a compiler, a damaged .casadi file is a one-line error naming it (its hash
    no longer matches the manifest)."""
    vm = generated / RING_WING / f"agdi_{RING_WING}_kernels.casadi"
    vm.write_text(damage)
    monkeypatch.setattr(kn, "find_compiler", lambda: None)
    with pytest.raises(UserError, match="casadi") as err:
        kn.load_kernels(RING_WING)
    assert "\n" not in str(err.value) and "agdi generate" in str(err.value)


def _reseal(generated: Path, file: Path) -> None:
    """Write the file's new hash into the manifest, as a hand edit of both would."""
    manifest = generated / RING_WING / "manifest.json"
    doc = json.loads(manifest.read_text())
    for entry in doc["files"].values():
        if entry["name"] == file.name:
            entry["sha256"] = hashlib.sha256(file.read_bytes()).hexdigest()
    manifest.write_text(json.dumps(doc))


@pytest.mark.parametrize("edit, message", [
    (lambda text: text.replace("\nagdi_", "\nagdi_ ", 1), "cannot be read by CasADi ("),
    (lambda text: "\n".join(ln for ln in text.splitlines()
                            if not ln.startswith(f"agdi_{RING_WING}_plant ")),
     "lacks plant; run `agdi generate`"),
])
def test_unreadable_vm_file_behind_a_matching_manifest(generated, monkeypatch, edit, message):
    """A .casadi file edited together with its manifest hash: a blob CasADi cannot read, or
    a kernel missing, is one line naming the file and the fix."""
    vm = generated / RING_WING / f"agdi_{RING_WING}_kernels.casadi"
    vm.write_text(edit(vm.read_text()))
    _reseal(generated, vm)
    monkeypatch.setattr(kn, "find_compiler", lambda: None)
    with pytest.raises(UserError) as err:
        kn.load_kernels(RING_WING)
    text = str(err.value)
    assert text.startswith(f"generated file {str(vm)!r} ") and message in text
    assert "\n" not in text


def test_unknown_structure_is_one_line():
    """A structure without kernels: the allowed ones are named."""
    with pytest.raises(UserError, match="allowed: fixed_thrust_fins, thrust_vector_ring_wing"):
        kn.read_contract("paddle_wheel")


def test_compiled_library_is_sealed_and_reused(tmp_path, capsys):
    """compile_library writes the library and, beside it, its sha256; a second call reuses it
    (no compile time); a library that no longer matches its seal is compiled again, the same
    bytes, with one line."""
    con = kn.read_contract(RING_WING)
    compiler = kn.find_compiler()
    lib, seconds = kn.compile_library(con.path("c"), compiler, cache=tmp_path)
    assert seconds > 0 and lib.parent.parent == tmp_path and lib.suffix == ".so"
    seal = lib.with_suffix(".sha256")
    assert seal.read_text() == hashlib.sha256(lib.read_bytes()).hexdigest() + "\n"
    again, seconds = kn.compile_library(con.path("c"), compiler, cache=tmp_path)
    assert again == lib and seconds == 0.0
    data = lib.read_bytes()
    lib.write_bytes(data[:1000])  # not loaded by this process: safe to damage in place
    capsys.readouterr()
    rebuilt, seconds = kn.compile_library(con.path("c"), compiler, cache=tmp_path)
    assert rebuilt == lib and seconds > 0 and lib.read_bytes() == data
    err = capsys.readouterr().err
    assert err == f"agdi: the cached library {lib} is damaged; rebuilding it\n"
    assert sorted(p.name for p in lib.parent.iterdir()) == sorted([lib.name, seal.name])


def test_cache_folder(monkeypatch, tmp_path):
    """AGDI_CACHE, else XDG_CACHE_HOME/agdi, else ~/.cache/agdi."""
    monkeypatch.setenv("AGDI_CACHE", str(tmp_path / "a"))
    assert kn.cache_dir() == tmp_path / "a"
    monkeypatch.delenv("AGDI_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "x"))
    assert kn.cache_dir() == tmp_path / "x" / "agdi"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert kn.cache_dir() == tmp_path / "home" / ".cache" / "agdi"
