"""Generated kernels: compiled C against SymPy numerics, VM against C, staleness check."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest

from agdi import kernels as kn
from agdi import vehicle
from derive import closed_loop, controller, generate
from derive.layers import NumpyBackend

RNG_SEED = 42


@pytest.fixture(scope="module")
def compiled() -> kn.Kernels:
    return kn.load_kernels("mbari")


@pytest.fixture(scope="module")
def p(compiled: kn.Kernels) -> np.ndarray:
    veh = vehicle.load_vehicle("mbari", compiled.manifest["plant_parameters"])
    return kn.parameter_vector(compiled, veh.params)


def random_inputs(rng: np.random.Generator) -> dict[str, np.ndarray]:
    """A state near cruise, gimbal angles, references and controller states, and gains."""
    x = np.concatenate([rng.uniform(-50, 50, 3), rng.uniform(-0.4, 0.4, 3),
                        [rng.uniform(1.0, 2.0)], rng.uniform(-0.2, 0.2, 2),
                        rng.uniform(-0.1, 0.1, 3)])
    gains = rng.uniform(0.1, 2.0, len(controller.GAIN_NAMES))
    for flag in ("printed_B_r", "null_projected_i", "printed_outer", "null_projected_o",
                 "null_printed_o"):
        gains[controller.GAIN_NAMES.index(flag)] = rng.integers(0, 2)
    return {
        "x": x, "delta": rng.uniform(-0.2, 0.2, 2), "ref": rng.uniform(-0.5, 0.5, 6),
        "ref_o": np.concatenate([x[1:3] + rng.uniform(-5, 5, 2), rng.uniform(-0.5, 0.5, 4)]),
        "cs_i": np.concatenate([rng.uniform(-0.1, 0.1, 2), rng.uniform(0.1, 1, 3)]),
        "cs_o": rng.uniform(0.1, 1, 3), "gains": gains, "flow": rng.uniform(-0.3, 0.3, 6),
    }


def assert_close(a, b, rtol=1e-12):
    a, b = np.asarray(a, float).ravel(), np.asarray(b, float).ravel()
    scale = max(np.max(np.abs(b)), 1e-300)
    np.testing.assert_allclose(a, b, rtol=rtol, atol=rtol * scale)


def test_compiled_matches_sympy_numerics(compiled, p):
    """Every kernel in C equals the same layers lambdified by SymPy: relative error < 1e-12,
    relative to each output's magnitude over the 20 random samples (a single sample's value
    can be a near-cancellation of much larger terms, as B_o = -(2 e^T D (N - x_od') + c_3 xi))."""
    bk = NumpyBackend()
    rng = np.random.default_rng(RNG_SEED)
    L = controller.layers(compiled.manifest["structure"])
    f = compiled.functions
    got: dict[str, list] = {}
    want: dict[str, list] = {}

    def record(key, c_value, np_value):
        got.setdefault(key, []).append(np.asarray(c_value, float).ravel())
        want.setdefault(key, []).append(np.asarray(np_value, float).ravel())

    for _ in range(20):
        a = random_inputs(rng)
        plant = bk.call(L["plant"], x=a["x"], delta=a["delta"], p=p, flow=a["flow"])["x_dot"]
        record("plant", f["plant"](a["x"], a["delta"], p, a["flow"]), plant)
        inner = controller.inner_control(bk, L, a["x"], a["delta"], a["ref"], a["cs_i"],
                                         a["gains"], p)
        c_inner = f["inner"](x=a["x"], delta=a["delta"], ref=a["ref"], cs=a["cs_i"],
                             gains=a["gains"], p=p)
        outer = controller.outer_control(bk, L, a["x"], a["delta"], a["ref_o"], a["cs_o"],
                                         a["gains"], p)
        c_outer = f["outer"](x=a["x"], delta=a["delta"], ref=a["ref_o"], cs=a["cs_o"],
                             gains=a["gains"], p=p)
        for key in ("u", "cs_dot", "s", "A", "B"):
            record("inner " + key, c_inner[key], inner[key])
            record("outer " + key, c_outer[key], outer[key])
    for key in got:
        c_values, np_values = np.array(got[key]), np.array(want[key])
        scale = np.max(np.abs(np_values), axis=0) + 1e-300
        worst = np.max(np.abs(c_values - np_values) / scale)
        assert worst < 1e-12, f"{key}: relative error {worst:.2e}"


def test_mass_inverse_inverts_the_mass_matrix(compiled, p):
    """agdi_<v>_mass_inverse(p) times the derived mass matrix is the identity."""
    n_plant = len(compiled.manifest["plant_parameters"])
    layer = controller.layers(compiled.manifest["structure"])["mass_matrix"]
    M = NumpyBackend().call(layer, p=p[:n_plant])["M"]
    assert_close(M.reshape(6, 6) @ p[n_plant:].reshape(6, 6), np.eye(6), rtol=1e-12)


def test_vm_fallback_gives_the_same_numbers(compiled, p):
    """The serialised functions on the CasADi VM agree with the compiled C."""
    vm = kn.load_kernels("mbari", mode="vm")
    assert vm.mode == "vm" and compiled.mode == "compiled"
    a = random_inputs(np.random.default_rng(1))
    args = dict(x=a["x"], delta=a["delta"], ref=a["ref"], cs=a["cs_i"], gains=a["gains"], p=p)
    for key, value in compiled.functions["inner"](**args).items():
        assert_close(vm.functions["inner"](**args)[key], value, rtol=1e-13)


def test_no_compiler_falls_back_to_the_vm(monkeypatch, capsys):
    """Without a C compiler the loader says so in one line and runs the VM."""
    monkeypatch.setattr(kn, "find_compiler", lambda: None)
    k = kn.load_kernels("mbari")
    err = capsys.readouterr().err.strip().splitlines()
    assert k.mode == "vm" and len(err) == 1 and "no C compiler" in err[0]


def test_manifest_describes_the_kernels(compiled):
    """The manifest's ports and shapes are those of the loaded functions; names are prefixed."""
    for name, spec in compiled.manifest["functions"].items():
        assert name.startswith("agdi_mbari_")
        f = compiled.functions[name[len("agdi_mbari_"):]]
        assert [f.name_in(i) for i in range(f.n_in())] == list(spec["inputs"])
        assert [list(f.size_in(i)) for i in range(f.n_in())] == list(spec["inputs"].values())
        assert [f.name_out(i) for i in range(f.n_out())] == list(spec["outputs"])
    assert compiled.manifest["gains"] == list(closed_loop.GAIN_NAMES)
    assert compiled.manifest["laws"] == list(closed_loop.LAWS)


def test_generated_files_carry_the_banner():
    """Every generated file starts by saying it is generated, from what and by which command."""
    for path in (generate.generated_root() / "mbari").iterdir():
        head = path.read_text()[:600]
        assert "GENERATED" in head.upper() and "agdi generate" in head, path.name


def test_generate_check_passes_and_fails_on_a_hand_edit(tmp_path, capsys):
    """`agdi generate --check` is 0 on the committed tree, 1 with the diff after a hand edit."""
    assert generate.main(check=True) == 0
    root = tmp_path / "generated"
    shutil.copytree(generate.generated_root(), root)
    c_file = root / "mbari" / "agdi_mbari_kernels.c"
    c_file.write_text(c_file.read_text().replace("casadi_real a0", "casadi_real a0_edit", 1))
    capsys.readouterr()
    assert generate.main(check=True, root=root) == 1
    captured = capsys.readouterr()
    assert "a0_edit" in captured.out and "agdi generate" in captured.err


def test_runtime_never_imports_sympy():
    """Loading the kernels and running the plant does not import SymPy."""
    code = ("import sys; from agdi import kernels, vehicle, openloop; "
            "k = kernels.load_kernels('mbari'); "
            "v = vehicle.load_vehicle('mbari', k.manifest['plant_parameters']); "
            "p = kernels.parameter_vector(k, v.params); "
            "openloop.simulate(k, p, [0]*6 + [1.5] + [0]*5, [0, 0], 0.1, 1.0); "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
