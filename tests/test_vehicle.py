"""The MBARI vehicle file and its open-loop behaviour; bad vehicle input."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import same_code_env

from agdi import kernels as kn
from agdi import openloop, vehicle
from agdi.errors import UserError
from derive.symbols import RING_WING

MBARI = Path(vehicle.vehicle_path("mbari"))


@pytest.fixture(scope="module")
def k() -> kn.Kernels:
    return kn.load_kernels(RING_WING)


@pytest.fixture(scope="module")
def mbari(k) -> vehicle.Vehicle:
    return vehicle.load_vehicle("mbari", k.contract.plant_parameters)


def test_table1_is_in_the_parameters(mbari):
    """Table I values reach the plant unchanged; the limit is 15 deg."""
    prm = mbari.params
    assert (prm["m"], prm["J_x"], prm["J_y"], prm["J_z"], prm["T_p"]) == \
        (1093.1, 36.677, 2154.3, 2154.3, 52.0)
    assert mbari.max_deflection_rad == pytest.approx(np.radians(15.0))


def test_ring_wing_makes_the_hull_statically_stable(mbari):
    """The pitch moment per u*w: Munk (X_udot - Z_wdot) + body lift + ring-wing < 0."""
    prm = mbari.params
    k_w = 0.5 * prm["rho"] * prm["S_w"] * prm["CLa_w"]
    munk = prm["X_udot"] - prm["Z_wdot"]
    assert munk > 0  # the bare hull is unstable
    assert munk + prm["M_uwl"] + k_w * prm["x_w"] < 0


def test_cruise_speed(k, mbari):
    """Gimbal centred, from rest: the vehicle settles to 1.5 +- 0.05 m/s."""
    _, xs = openloop.simulate(k, mbari, np.zeros(12), np.zeros(2), 0.05, 300.0)
    assert xs[-1, 6] == pytest.approx(1.5, abs=0.05)
    assert abs(xs[-1, 6] - xs[-200, 6]) < 1e-4  # steady
    assert np.max(np.abs(xs[:, [7, 11]])) < 1e-9  # no sideways motion at all
    # the CG below the origin pitches the vehicle a little while it accelerates, then not
    assert np.max(np.abs(xs[-200:, [8, 10]])) < 1e-6


def test_disturbed_vehicle_returns_to_straight_flight(k, mbari):
    """Kicked in sway, heave and all rates at cruise, the vehicle comes back to straight,
    level flight on a new heading; roll, lightly damped, decays."""
    x0 = np.zeros(12)
    x0[6:] = [1.5, 0.2, 0.2, 0.2, 0.05, 0.05]
    t, xs = openloop.simulate(k, mbari, x0, np.zeros(2), 0.05, 200.0)
    late = t > 150
    assert np.max(np.abs(xs[late][:, [7, 8, 10, 11]])) < 1e-3
    assert np.ptp(xs[late, 5]) < 1e-3 and np.ptp(xs[late, 4]) < 1e-3  # heading, pitch steady
    assert np.max(np.abs(xs[late, 3])) < np.max(np.abs(xs[t < 50, 3]))


def test_gimbal_signs(k, mbari):
    """A positive delta_theta pitches the nose up; a positive delta_psi turns to port."""
    x0 = np.zeros(12)
    x0[6] = 1.5
    _, up = openloop.simulate(k, mbari, x0, np.array([0.05, 0.0]), 0.05, 5.0)
    _, port = openloop.simulate(k, mbari, x0, np.array([0.0, 0.05]), 0.05, 5.0)
    assert up[-1, 4] > 0.01 and port[-1, 5] < -0.01


def test_coefficient_override_by_value(tmp_path, k):
    """[coefficients] replaces an estimated value."""
    text = MBARI.read_text().replace("# Z_wdot = -1100.0", "Z_wdot = -1100.0")
    path = tmp_path / "v.toml"
    path.write_text(text)
    v = vehicle.load_vehicle(str(path), k.contract.plant_parameters)
    assert v.params["Z_wdot"] == -1100.0


@pytest.mark.parametrize("edit, message", [
    (("nose_length = 0.6", "nose_lenght = 0.6"), "unknown key 'hull.nose_lenght'"),
    (("mass = 1093.1", 'mass = "heavy"'), "table1.mass is 'heavy'; allowed: a number"),
    (("mass = 1093.1", "mass = nan"), "table1.mass is nan; allowed: a finite number"),
    (("nose_length = 0.6", "nose_length = -0.6"), "nose_length is -0.6; allowed: > 0"),
    (("# Z_wdot = -1100.0", "Z_wdotx = 1.0"), "unknown key 'coefficients.Z_wdotx'"),
    (("mass = 1093.1", "mass = -1093.1"), "table1.mass is -1093.1; allowed: > 0"),
    (("J_x = 36.677", "J_x = 0.0"), "table1.J_x is 0.0; allowed: > 0"),
    (("J_z = 2154.3", "J_z = -1.0"), "table1.J_z is -1.0; allowed: > 0"),
    (("thrust = 52.0", "thrust = 0.0"), "table1.thrust is 0.0; allowed: > 0"),
    (("g = 9.81", "g = 0.0"), "environment.g is 0.0; allowed: > 0"),
    (("rho = 1025.0", "rho = -1025.0"), "environment.rho is -1025.0; allowed: > 0"),
    (("max_deflection_deg = 15.0", "max_deflection_deg = 0.0"),
     "table1.max_deflection_deg is 0.0; allowed: > 0 and < 90"),
    (("max_deflection_deg = 15.0", "max_deflection_deg = 90.0"),
     "table1.max_deflection_deg is 90.0; allowed: > 0 and < 90"),
    (("gimbal_rate_limit_deg_s = 20.0", "gimbal_rate_limit_deg_s = -20.0"),
     "propulsion.gimbal_rate_limit_deg_s is -20.0; allowed: > 0"),
    (('structure = "thrust_vector_ring_wing"', 'structure = "fixed_thrust_fins"'),
     "(structure fixed_thrust_fins): unknown key 'table1'"),
    (("# Z_wdot = -1100.0", "J_y = -5.0"), "coefficients.J_y is -5.0; allowed: > 0"),
    (("# Z_wdot = -1100.0", "B = 0.0"), "coefficients.B is 0.0; allowed: > 0"),
    (('structure = "thrust_vector_ring_wing"', 'structure = "ring_wing"'),
     "structure is 'ring_wing'; allowed: thrust_vector_ring_wing, fixed_thrust_fins"),
])
def test_bad_vehicle_file(tmp_path, k, edit, message):
    """A bad vehicle file gives one line naming the field, the value and what is allowed."""
    path = tmp_path / "bad.toml"
    path.write_text(MBARI.read_text().replace(*edit))
    with pytest.raises(UserError, match=message.replace("(", r"\(").replace(")", r"\)")):
        vehicle.load_vehicle(str(path), k.contract.plant_parameters)


def test_cli_user_errors_exit_2():
    """`agdi vehicle` on an unknown vehicle: one line on stderr, exit status 2, no traceback."""
    out = subprocess.run([sys.executable, "-m", "agdi", "vehicle", "nautilus"],
                         capture_output=True, text=True, env=same_code_env())
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "nautilus" in out.stderr
    assert "allowed: mbari, remus or a path" in out.stderr
    assert "Traceback" not in out.stderr


def test_vehicle_command_prints_parameters_and_cruise_speed(k, mbari, capsys):
    """`agdi vehicle mbari`: the structure, one line per plant parameter in the kernels'
    order with its value, the hull estimate and the open-loop cruise speed (the end of a
    300 s run from rest, deflections centred)."""
    from agdi.cli import main

    assert main(["vehicle", "mbari"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("vehicle mbari (structure thrust_vector_ring_wing), kernels: ")
    names = k.contract.plant_parameters
    assert [ln.split()[0] for ln in lines[1:1 + len(names)]] == list(names)
    assert float(lines[1 + names.index("m")].split()[1]) == pytest.approx(
        mbari.params["m"], rel=1e-5)
    assert lines[-3].startswith("  hull volume ")
    speed = openloop.cruise_speed(k, mbari)
    assert speed == pytest.approx(1.5, abs=0.05)
    assert lines[-2] == f"  open-loop cruise speed, deflections centred: {speed:.4f} m/s"
    assert lines[-1] == ("  steady dive: descends faster the steeper it dives, up to the 30 deg "
                         "pitch limit (no dive limit)")


def test_vehicle_command_prints_the_steepest_steady_dive(capsys):
    """`agdi vehicle remus` ends with its steady dive at the limit (agdi/trim.py)."""
    from agdi.cli import main

    assert main(["vehicle", "remus"]) == 0
    last = capsys.readouterr().out.splitlines()[-1]
    assert last == ("  steepest steady dive (the corrected guidance's dive limit): 21.2 deg at "
                    "0.907 m/s, descending 0.268 m/s, planes -8.1 deg")


def test_output_cut_short_by_its_reader_is_quiet():
    """A reader that closes the pipe (`agdi vehicle mbari | head -1`): no error line, and
    the status a shell gives a command whose pipe closed (141). The pipe is closed before
    agdi has started, so its first write meets it closed."""
    proc = subprocess.Popen([sys.executable, "-m", "agdi", "vehicle", "mbari"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=same_code_env())
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141 and err == ""


def test_vehicle_file_without_the_toml_suffix(tmp_path, k):
    """A vehicle file is found by its path whatever its name ends with."""
    path = tmp_path / "my-vehicle"
    path.write_text(vehicle.vehicle_path("mbari").read_text())
    veh = vehicle.load_vehicle(str(path), k.contract.plant_parameters)
    assert veh.name == "mbari" and veh.params["m"] == pytest.approx(1093.1)
