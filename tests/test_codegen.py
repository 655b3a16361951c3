"""Generated kernels: compiled C against SymPy numerics, VM against C, staleness check."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest
from conftest import same_code_env

from agdi import kernels as kn
from agdi import vehicle
from derive import closed_loop, controller, generate
from derive.layers import NumpyBackend
from derive.symbols import RING_WING, STRUCTURES

RNG_SEED = 42


@pytest.fixture(scope="module")
def compiled() -> kn.Kernels:
    return kn.load_kernels(RING_WING)


@pytest.fixture(scope="module")
def p(compiled: kn.Kernels) -> np.ndarray:
    veh = vehicle.load_vehicle("mbari", compiled.contract.plant_parameters)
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
    L = controller.layers(compiled.structure)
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
    n_plant = len(compiled.contract.plant_parameters)
    layer = controller.layers(compiled.structure)["mass_matrix"]
    M = NumpyBackend().call(layer, p=p[:n_plant])["M"]
    assert_close(M.reshape(6, 6) @ p[n_plant:].reshape(6, 6), np.eye(6), rtol=1e-12)


def test_vm_fallback_gives_the_same_numbers(compiled, p):
    """The serialised functions on the CasADi VM agree with the compiled C."""
    vm = kn.load_kernels(RING_WING, mode="vm")
    assert vm.mode == "vm" and compiled.mode == "compiled"
    a = random_inputs(np.random.default_rng(1))
    args = dict(x=a["x"], delta=a["delta"], ref=a["ref"], cs=a["cs_i"], gains=a["gains"], p=p)
    for key, value in compiled.functions["inner"](**args).items():
        assert_close(vm.functions["inner"](**args)[key], value, rtol=1e-13)


def test_no_compiler_falls_back_to_the_vm(monkeypatch, capsys):
    """Without a C compiler the loader says so in one line and runs the VM."""
    monkeypatch.setattr(kn, "find_compiler", lambda: None)
    k = kn.load_kernels(RING_WING)
    err = capsys.readouterr().err.strip().splitlines()
    assert k.mode == "vm" and len(err) == 1 and "no C compiler" in err[0]


def test_manifest_describes_the_kernels(compiled):
    """The contract's ports and shapes are those of the loaded functions; every vector port
    has a layout of its size; the C names carry the structure's prefix."""
    con = compiled.contract
    assert con.prefix == f"agdi_{RING_WING}_" and con.structure == RING_WING
    for name, sig in con.kernels.items():
        f = compiled.functions[name]
        assert f.name() == con.prefix + name
        assert [f.name_in(i) for i in range(f.n_in())] == [p.name for p in sig.inputs]
        assert [tuple(f.size_in(i)) for i in range(f.n_in())] == [p.shape for p in sig.inputs]
        assert [f.name_out(i) for i in range(f.n_out())] == [p.name for p in sig.outputs]
        for port in (*sig.inputs, *sig.outputs):
            if port.layout is not None:
                assert len(con.layout(port.layout)) == port.shape[0], (name, port.name)
    assert con.gains == closed_loop.GAIN_LAYOUT.names
    assert con.laws == closed_loop.LAWS
    # one sample function per structurally different law: gdi takes agdi's at its own code
    assert sorted(n for n in con.kernels if n.startswith("sample_")) == [
        "sample_agdi", "sample_agdi_printed", "sample_open_loop", "sample_pid"]


def test_generated_files_carry_the_banner():
    """Every generated file starts by saying it is generated, from what and by which command."""
    for path in (generate.generated_root() / RING_WING).iterdir():
        head = path.read_text()[:600]
        assert "GENERATED" in head.upper() and "agdi generate" in head, path.name


def test_generate_check_passes_and_fails_on_a_hand_edit(tmp_path, capsys):
    """`agdi generate --check` is 0 on the committed tree, 1 with the diff after a hand edit."""
    assert generate.main(check=True) == 0
    root = tmp_path / "generated"
    shutil.copytree(generate.generated_root(), root)
    c_file = root / RING_WING / f"agdi_{RING_WING}_kernels.c"
    c_file.write_text(c_file.read_text().replace("casadi_real a0", "casadi_real a0_edit", 1))
    capsys.readouterr()
    assert generate.main(check=True, root=root) == 1
    captured = capsys.readouterr()
    assert "a0_edit" in captured.out and "agdi generate" in captured.err


def test_runtime_never_imports_sympy():
    """Loading the kernels and running the plant does not import SymPy."""
    code = ("import sys; from agdi import kernels, vehicle, openloop; "
            f"k = kernels.load_kernels({RING_WING!r}); "
            "v = vehicle.load_vehicle('mbari', k.contract.plant_parameters); "
            "openloop.simulate(k, v, [0]*6 + [1.5] + [0]*5, [0, 0], 0.1, 1.0); "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env=same_code_env())
    assert out.stdout.strip() == "False"


def test_outer_constraint_keeps_its_digits_far_from_the_origin(compiled, p):
    """B_o depends on the position only through e_o = x_o - x_od: 100 km along east and 10 km
    deep with the same errors, the compiled B_o agrees with the one near the origin to the
    digits the inputs carry there (an ulp of 1e5 is 1.5e-11 m; measured 1.1e-9 relative on
    this sample). With (y - y_d)^2 expanded before export it was 2.7e-4 relative; the
    errors are now formed first (derive/outer_loop.py)."""
    a = random_inputs(np.random.default_rng(3))
    gains = a["gains"].copy()
    gains[list(controller.GAIN_NAMES).index("printed_outer")] = 0.0
    near = a["x"].copy()
    near[1:3] = [0.3, -0.2]
    far = near.copy()
    far[1:3] += [1e5, 1e4]
    ref_near = np.concatenate([[1.1, 0.4], a["ref_o"][2:]])
    ref_far = ref_near.copy()
    ref_far[:2] += [1e5, 1e4]
    args = dict(delta=a["delta"], cs=a["cs_o"], gains=gains, p=p)
    b_near = float(compiled.functions["outer"](x=near, ref=ref_near, **args)["B"])
    b_far = float(compiled.functions["outer"](x=far, ref=ref_far, **args)["B"])
    assert abs(b_far - b_near) <= 1e-8 * abs(b_near)


def test_generated_files_ship_in_the_package():
    """Every generated file is package data (pyproject maps generated/ to agdi/generated and
    lists each structure's folder), so a non-editable install has the kernels."""
    import fnmatch
    import tomllib

    doc = tomllib.loads((generate.generated_root().parent / "pyproject.toml").read_text())
    setup = doc["tool"]["setuptools"]
    assert setup["package-dir"]["agdi.generated"] == "generated"
    root = generate.generated_root()
    folders = sorted(p for p in root.iterdir() if p.is_dir() and p.name != "__pycache__")
    assert [f.name for f in folders] == sorted(STRUCTURES)
    for folder in folders:
        package = f"agdi.generated.{folder.name}"
        assert package in setup["packages"], package
        globs = setup["package-data"][package]
        files = [p.name for p in folder.iterdir() if p.is_file()]
        assert files and all(any(fnmatch.fnmatch(f, g) for g in globs) for f in files), files
