"""The linearised plant: AD Jacobians of the generated plant against the compiled C, the
depth-plane and yaw-plane entries against Prestero's coefficients typed by hand, the
stability of both vehicles, and `agdi linearise`."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

from agdi import kernels as kn
from agdi import linearise as lz
from agdi import vehicle
from agdi.cli import main


def setup(name: str) -> tuple[kn.Kernels, dict[str, float], lz.Linearisation]:
    k = kn.load_kernels(vehicle.read_vehicle_file(name)["structure"], mode="vm")
    veh = vehicle.load_vehicle(name, k.contract.plant_parameters)
    p = kn.parameter_vector(k, veh.params)
    return k, veh.params, lz.linearise(k, p, lz.cruise_speed(veh.params))


REMUS = setup("remus")
MBARI = setup("mbari")


@pytest.mark.parametrize("name", ["remus", "mbari"])
def test_jacobians_are_those_of_the_compiled_plant(name):
    """Central differences of the compiled C plant give the same A and B (a small step:
    the cross-flow drag v|v| is not differentiable at 0 and differences to O(h) there)."""
    lin = (REMUS if name == "remus" else MBARI)[2]
    k = kn.load_kernels(vehicle.read_vehicle_file(name)["structure"])
    veh = vehicle.load_vehicle(name, k.contract.plant_parameters)
    p = kn.parameter_vector(k, veh.params)
    f = k.functions["plant"]

    def x_dot(x: np.ndarray, d: np.ndarray) -> np.ndarray:
        return np.asarray(f(x, d, p, np.zeros(6))).ravel()

    h = 1e-8
    a = np.column_stack([(x_dot(lin.x0 + e, np.zeros(2)) - x_dot(lin.x0 - e, np.zeros(2)))
                         / (2 * h) for e in np.eye(12) * h])
    b = np.column_stack([(x_dot(lin.x0, e) - x_dot(lin.x0, -e)) / (2 * h)
                         for e in np.eye(2) * h])
    np.testing.assert_allclose(lin.A, a, atol=2e-6)
    np.testing.assert_allclose(lin.B, b, atol=2e-6)


def test_remus_depth_plane_by_hand():
    """q-row of Prestero's depth plane from his coefficients: (I_yy - M_qdot) with the heave
    coupling, the metacentric restoring -z_g W, the stern plane M_uuds u^2 (delta_s)."""
    _, par, lin = REMUS
    u = lin.speed
    m, zg, W, B = par["m"], par["z_g"], par["m"] * par["g"], par["B"]
    # surge, heave, pitch mass matrix (Prestero's, as in his remus.m) and the forces
    mass = np.array([[m + 0.93, 0, m * zg], [0, m + 35.5, 1.93], [m * zg, 1.93, 3.45 + 4.88]])
    inv = np.linalg.inv(mass)
    d_theta = inv @ [-(W - B), 0.0, -zg * W]                # X, Z, M per theta
    d_q = inv @ [0.0, (-5.22 + m) * u, -2.00 * u]           # (Z_uq + m) u, M_uq u
    d_ds = inv @ [0.0, -9.64 * u**2, -6.15 * u**2]          # Z_uuds, M_uuds (delta_s)
    dp = lz.depth_plane(lin)
    assert dp["A"][0][2] == pytest.approx(d_theta[2], rel=2e-3)
    assert dp["A"][0][0] == pytest.approx(d_q[2], rel=4e-3)  # M_uq = -1.994 derived
    assert dp["B"][0] == pytest.approx(d_ds[2], rel=2e-3)
    assert dp["A"][1][2] == pytest.approx(-u) and dp["A"][2][0] == 1.0


def test_remus_yaw_plane_by_hand():
    """[v, r] block from Prestero's lumped terms: Y_uv = -38.24 (Sec. 4.7), Y_ur - m,
    N_uv = -24.0, N_ur = -2.00, with the sway-roll-yaw mass matrix (m z_g couples roll)."""
    _, par, lin = REMUS
    u, m, zg = lin.speed, par["m"], par["z_g"]
    mass = np.array([[m + 35.5, -m * zg, -1.93], [-m * zg, 0.177 + 0.0705, 0],
                     [-1.93, 0, 3.45 + 4.88]])
    forces = np.array([[-38.24 * u, (5.22 - m) * u], [0.0, m * zg * u], [-24.0 * u, -2.00 * u]])
    want = (np.linalg.inv(mass) @ forces)[[0, 2]]
    got = lin.A[np.ix_(lin.ix("v", "r"), lin.ix("v", "r"))]
    np.testing.assert_allclose(got, want, rtol=5e-3)


def test_remus_is_unstable_in_yaw_and_pitch_heave_mbari_is_stable():
    """Measured, not assumed (docs/validation.md): REMUS has a real unstable sway-yaw root
    and an unstable oscillatory heave-pitch pair; every MBARI root has a negative real part
    but the integrators."""
    by_mode = {}
    for e in lz.modes(REMUS[2]):
        by_mode.setdefault(e["mode"], []).append(complex(e["real"], e["imag"]))
    assert max(z.real for z in by_mode["sway-yaw"]) > 0.5
    unstable = [z for z in by_mode["heave-pitch"] if z.real > 0]
    assert len(unstable) == 2 and all(abs(z.imag) > 0.1 for z in unstable)
    assert all(e["real"] < 0 for e in lz.modes(MBARI[2]) if e["mode"] != "integrator")


def test_w0_reduction_hides_the_pitch_heave_instability():
    """Prestero's [q, z, theta] form (w = 0) is stable; keeping w it is not."""
    dp = lz.depth_plane(REMUS[2])
    assert all(re < 0 for re, _ in dp["G_w0"]["poles"])
    assert any(re > 0 for re, _ in dp["G_full"]["poles"])


def test_transfer_function_of_a_known_system():
    """x1' = -a1 x1 - a0 x2 + k u, x2' = x1: x2/u = k / (s^2 + a1 s + a0)."""
    num, den = lz.transfer_function(np.array([[-1.09, -0.52], [1.0, 0.0]]),
                                   np.array([-3.18, 0.0]), 1)
    np.testing.assert_allclose(num, [-3.18])
    np.testing.assert_allclose(den, [1.0, 1.09, 0.52])


def test_the_thesis_a_b_and_g_disagree():
    """The thesis's A, B give -4.16 / (s^2 + 0.82 s + 0.69), not its printed G(s)."""
    th = lz.depth_plane(REMUS[2])["thesis"]["G_of_A_B"]
    np.testing.assert_allclose(th["num"], [-4.16])
    np.testing.assert_allclose(th["den"], [1.0, 0.82, 0.69])


def test_cruise_speed_is_thrust_against_drag():
    assert REMUS[2].speed == pytest.approx(math.sqrt(3.86 / 1.62))


def test_cli_prints_and_writes_json(tmp_path, capsys):
    out = tmp_path / "lin.json"
    assert main(["linearise", "remus", "--json", str(out), "--set", "B=299.0"]) == 0
    text = capsys.readouterr().out
    assert "UNSTABLE" in text and "thesis G(s)" in text
    doc = json.loads(out.read_text())
    assert doc["overrides"] == {"B": 299.0} and len(doc["eigenvalues"]) == 12
    assert main(["linearise", "remus", "--set", "X=1"]) == 2
    assert "'X' is not a plant parameter" in capsys.readouterr().err
    assert main(["linearise", "remus", "--speed", "-1"]) == 2
    assert "--speed -1.0; allowed: > 0" in capsys.readouterr().err


# `agdi linearise remus` with its numbers replaced by # and runs of spaces by one: every
# line, label and flag of the report (the numbers are checked above and below); (P) is
# the polynomials' note.
REMUS_REPORT = """\
remus: plant linearised at straight, level flight, u = # m/s (all other states zero, fins centred)
eigenvalues of the 12-state linearisation [1/s]:
 surge #
 sway-yaw # UNSTABLE
 sway-yaw #
 heave-pitch # - #i UNSTABLE
 heave-pitch # + #i UNSTABLE
 heave-pitch #
 roll # - #i
 roll # + #i
 integrator #
 integrator #
 integrator #
 integrator #
sway-yaw plane alone: #, #
heave-pitch plane alone: #, # - #i, # + #i
depth plane [q, z, theta], w = 0, input delta_s = -delta_theta [rad]:
 A[0] = [ #, #, #] B[0] = # thesis A[0] = [ #, #, #] B[0] = #
 A[1] = [ #, #, #] B[1] = # thesis A[1] = [ #, #, #] B[1] = #
 A[2] = [ #, #, #] B[2] = # thesis A[2] = [ #, #, #] B[2] = #
 theta/delta_s (w = 0): [#] / [# # #] (P); poles # - #i, # + #i
 theta/delta_s ([w, q, theta]): [# #] / [# # # #] (P); poles #, # - #i, # + #i
 thesis G(s): [#] / [# # #] (P); poles # - #i, # + #i
 thesis A, B give: [#] / [# # #] (P); poles # - #i, # + #i
""".replace("(P)", "(powers of s, highest first)")


def test_cli_report_lines_and_json_keys(tmp_path, capsys):
    """The printed report has every line and flag; the JSON every key, with the options
    it was made with; the unadjusted set is another plant."""
    out = tmp_path / "lin.json"
    assert main(["linearise", "remus", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    skeleton = re.sub(r" +", " ", re.sub(r"[-+]?\d+\.\d+", "#", text))
    assert skeleton == REMUS_REPORT
    doc = json.loads(out.read_text())
    assert sorted(doc) == ["A", "B", "coefficient_set", "depth_plane", "eigenvalues",
                           "overrides", "plane_eigenvalues", "speed_m_s", "state", "vehicle"]
    assert sorted(doc["depth_plane"]) == ["A", "B", "G_full", "G_w0", "thesis"]
    assert doc["vehicle"] == "remus" and doc["coefficient_set"] == "adjusted"
    assert doc["state"] == ["x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"]
    np.testing.assert_allclose(doc["A"], REMUS[2].A)
    np.testing.assert_allclose(doc["depth_plane"]["G_full"]["zeros"], [[-3.145 / 1.692, 0.0]],
                               atol=2e-3)
    assert main(["linearise", "remus", "--coefficient-set", "unadjusted", "--json",
                 str(out)]) == 0
    other = json.loads(out.read_text())
    assert other["coefficient_set"] == "unadjusted" and other["A"] != doc["A"]

