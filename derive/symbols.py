"""The symbols of the derivation: state, inputs and vehicle parameters.

Every physical quantity stays a symbol, so a change of a number (a mass, a coefficient)
needs no regeneration; only a change of model structure does. The parameter order here
is the order of the parameter vector of every generated kernel (written to the manifest).
"""

from __future__ import annotations

import re

import sympy as sp

from derive.ports import Block, Layout, block

# State in the order of trajectory.npz: position (NED), Euler angles, body velocities, rates.
x, y, z, phi, theta, psi = sp.symbols("x y z phi theta psi", real=True)
u, v, w, p, q, r = sp.symbols("u v w p q r", real=True)
STATE = (x, y, z, phi, theta, psi, u, v, w, p, q, r)
NU = sp.Matrix(STATE[6:])
STATE_BLOCK: Block = block("plant", (str(s) for s in STATE),
                           ("m",) * 3 + ("rad",) * 3 + ("m/s",) * 3 + ("rad/s",) * 3)
STATE_LAYOUT = Layout("x", (STATE_BLOCK,))

# Body accelerations, the unknowns of the Newton-Euler equations (2)-(7).
u_dot, v_dot, w_dot, p_dot, q_dot, r_dot = sp.symbols(
    "u_dot v_dot w_dot p_dot q_dot r_dot", real=True
)
NU_DOT = sp.Matrix([u_dot, v_dot, w_dot, p_dot, q_dot, r_dot])

# The water at the vehicle, in NED: velocity (current plus wave orbital velocity) and its
# local acceleration. The plant sees it; the controller's model does not.
FLOW = sp.Matrix(sp.symbols("vc_N vc_E vc_D ac_N ac_E ac_D", real=True))

# Gimbal deflections u_i = [delta_theta, delta_psi] (paper, below (10)).
delta_theta, delta_psi = sp.symbols("delta_theta delta_psi", real=True)
DELTA = sp.Matrix([delta_theta, delta_psi])

# Vehicle parameters of the thrust-vectored ring-wing vehicle: (name, meaning and unit).
PLANT_PARAMETERS: tuple[tuple[str, str], ...] = (
    ("rho", "water density [kg/m^3]"),
    ("g", "gravitational acceleration [m/s^2]"),
    ("m", "mass [kg] (Table I)"),
    ("J_x", "roll moment of inertia about the origin [kg m^2] (Table I)"),
    ("J_y", "pitch moment of inertia about the origin [kg m^2] (Table I)"),
    ("J_z", "yaw moment of inertia about the origin [kg m^2] (Table I)"),
    ("x_g", "centre of gravity, body x [m]"),
    ("y_g", "centre of gravity, body y [m]"),
    ("z_g", "centre of gravity, body z [m]"),
    ("x_b", "centre of buoyancy, body x [m]"),
    ("y_b", "centre of buoyancy, body y [m]"),
    ("z_b", "centre of buoyancy, body z [m]"),
    ("B", "buoyancy force [N]"),
    ("X_udot", "added mass, surge [kg]"),
    ("Y_vdot", "added mass, sway [kg]"),
    ("Z_wdot", "added mass, heave [kg]"),
    ("K_pdot", "added inertia, roll [kg m^2]"),
    ("M_qdot", "added inertia, pitch [kg m^2]"),
    ("N_rdot", "added inertia, yaw [kg m^2]"),
    ("M_wdot", "added mass coupling heave-pitch [kg m] (= Z_qdot, potential flow)"),
    ("N_vdot", "added mass coupling sway-yaw [kg m] (= Y_rdot, potential flow)"),
    ("X_uu", "axial drag [kg/m]"),
    ("Y_vv", "cross-flow drag, sway [kg/m]"),
    ("Z_ww", "cross-flow drag, heave [kg/m]"),
    ("Y_rr", "cross-flow drag, sway from yaw rate [kg m]"),
    ("Z_qq", "cross-flow drag, heave from pitch rate [kg m]"),
    ("M_ww", "cross-flow drag moment, pitch from heave [kg]"),
    ("N_vv", "cross-flow drag moment, yaw from sway [kg]"),
    ("M_qq", "cross-flow drag moment, pitch [kg m^2]"),
    ("N_rr", "cross-flow drag moment, yaw [kg m^2]"),
    ("K_pp", "roll drag [kg m^2]"),
    ("Y_uvl", "body lift force, sway [kg/m]"),
    ("Z_uwl", "body lift force, heave [kg/m]"),
    ("M_uwl", "body lift moment, pitch [kg]"),
    ("N_uvl", "body lift moment, yaw [kg]"),
    ("x_w", "ring-wing centre of pressure, body x [m]"),
    ("S_w", "ring-wing projected area [m^2]"),
    ("CLa_w", "ring-wing lift slope on S_w [1/rad]"),
    ("T_p", "propeller thrust [N] (Table I)"),
    ("x_R", "gimbal point, body x [m] (thrust moment arm)"),
    ("K_prop", "propeller torque about body x [N m]"),
)

PARAM = {name: sp.Symbol(name, real=True) for name, _ in PLANT_PARAMETERS}

# Model structures: how the two deflections act. Both have a lifting surface at the tail
# that turns with them (the MBARI ring-wing, the REMUS fins: x_w, S_w, CLa_w); only the
# thrust differs. The MBARI vehicle is the default of every derivation function.
RING_WING = "thrust_vector_ring_wing"  # propeller and ring-wing on the double gimbal
FINS = "fixed_thrust_fins"             # propeller fixed on the axis, the fins deflect
STRUCTURES = (RING_WING, FINS)

# Inverse of the 6x6 mass matrix, entered as symbols: it is a function of the parameters
# only, so the runtime evaluates it once per parameter set (kernel `mass_inverse`) instead
# of solving a 6x6 system at every step. derive/eom.py states the identity it must satisfy.
MINV = sp.Matrix(6, 6, lambda i, j: sp.Symbol(f"Minv_{i}{j}", real=True))


def parameter_vector() -> sp.Matrix:
    """All plant parameters followed by the entries of M^-1 (row-major): the kernels' `p`."""
    return sp.Matrix([PARAM[n] for n, _ in PLANT_PARAMETERS] + list(MINV))


def parameter_names() -> list[str]:
    """Names of the entries of `parameter_vector()`, in order."""
    return list(PARAMETER_LAYOUT.names)


def _unit(meaning: str) -> str:
    """The unit in brackets of a parameter's meaning ("mass [kg] (Table I)" -> "kg")."""
    found = re.search(r"\[([^\]]+)\]", meaning)
    if found is None:
        raise ValueError(f"no [unit] in {meaning!r}")
    return found.group(1)


# The kernels' p: the plant parameters (from the vehicle file), then M^-1 (row-major; its
# rows are accelerations per force or moment, so its entries have mixed units).
PARAMETER_LAYOUT = Layout("p", (
    block("plant", (n for n, _ in PLANT_PARAMETERS), (_unit(m) for _, m in PLANT_PARAMETERS)),
    block("mass_inverse", (str(s) for s in MINV), "1/kg, 1/(kg m), 1/(kg m^2)"),
))


def d_dt(expr: sp.Expr | sp.Matrix, rates: dict[sp.Symbol, sp.Expr]) -> sp.Expr | sp.Matrix:
    """Total time derivative by the chain rule: sum over s of d(expr)/ds * rates[s].

    Symbols absent from `rates` are taken as constant (parameters, gains).
    """
    return sum((sp.diff(expr, s) * rate for s, rate in rates.items()), sp.zeros(*expr.shape)
               if isinstance(expr, sp.MatrixBase) else sp.Integer(0))
