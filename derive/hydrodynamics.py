"""External forces and moments [X, Y, Z, K, M, N] on the thrust-vectored ring-wing AUV.

The right-hand sides of (2)-(7), which the paper leaves to its reference [17], in the
Prestero (MIT/WHOI 2001, chapter 3) form, each term from its physical origin:
- added mass from the fluid kinetic energy (Kirchhoff's equations): the acceleration part
  goes to the mass matrix, the velocity part gives the Munk moment and its kin;
- viscous: axial drag, cross-flow drag (Prestero's split into v|v| and r|r| terms), body lift;
- restoring: weight at the CG and buoyancy at the CB, rotated into the body frame;
- ring-wing lift at its centre of pressure, proportional to u^2 times its angle of attack,
  the wing turning with the gimbal;
- thrust T_p along the gimballed propeller axis, with the exact sin/cos of the double gimbal;
- with a flow (current, waves), the hydrodynamic terms see the velocity relative to the
  water and the water's acceleration adds its added-mass and Froude-Krylov forces.
"""

from __future__ import annotations

import sympy as sp

from derive.kinematics import T1
from derive.symbols import (
    DELTA,
    FLOW,
    NU,
    PARAM,
    RING_WING,
    STRUCTURES,
    delta_psi,
    delta_theta,
    p,
    q,
    r,
    u,
    v,
    w,
)

P = PARAM


def added_mass_matrix() -> sp.Matrix:
    """M_A of a vehicle with port-starboard and top-bottom symmetry (Prestero 3.2).

    Potential flow makes M_A symmetric, so Z_qdot = M_wdot and Y_rdot = N_vdot.
    """
    m_a = sp.diag(P["X_udot"], P["Y_vdot"], P["Z_wdot"], P["K_pdot"], P["M_qdot"], P["N_rdot"])
    m_a[2, 4] = m_a[4, 2] = P["M_wdot"]
    m_a[1, 5] = m_a[5, 1] = P["N_vdot"]
    return -m_a


def added_mass_coriolis() -> sp.Matrix:
    """The velocity-dependent added-mass forces, from Kirchhoff's equations.

    With the fluid kinetic energy T = nu^T M_A nu / 2, the fluid momenta are
    p_f = dT/dv and h_f = dT/domega, and the fluid acts on the body with
        F = -(p_f' + omega x p_f),   M = -(h_f' + omega x h_f + v x p_f).
    The primed (acceleration) parts are -M_A nu_dot and move to the mass matrix; this
    returns the rest. The v x p_f term is the Munk moment (X_udot - Z_wdot) u w.
    """
    vel, omega = NU[:3, 0], NU[3:, 0]
    momenta = added_mass_matrix() * NU
    p_f, h_f = momenta[:3, 0], momenta[3:, 0]
    return sp.Matrix.vstack(-omega.cross(p_f), -(omega.cross(h_f) + vel.cross(p_f)))


def viscous_forces() -> sp.Matrix:
    """Axial drag (Prestero 3.3), cross-flow drag (3.4) and body lift (3.5)."""
    X = P["X_uu"] * u * sp.Abs(u)
    Y = P["Y_vv"] * v * sp.Abs(v) + P["Y_rr"] * r * sp.Abs(r) + P["Y_uvl"] * u * v
    Z = P["Z_ww"] * w * sp.Abs(w) + P["Z_qq"] * q * sp.Abs(q) + P["Z_uwl"] * u * w
    K = P["K_pp"] * p * sp.Abs(p)
    M = P["M_ww"] * w * sp.Abs(w) + P["M_qq"] * q * sp.Abs(q) + P["M_uwl"] * u * w
    N = P["N_vv"] * v * sp.Abs(v) + P["N_rr"] * r * sp.Abs(r) + P["N_uvl"] * u * v
    return sp.Matrix([X, Y, Z, K, M, N])


def force_at(point: sp.Matrix, force: sp.Matrix) -> sp.Matrix:
    """[F; r x F]: a body-frame force applied at a body-frame point, as a 6-vector about O."""
    return sp.Matrix.vstack(force, point.cross(force))


def restoring_forces() -> sp.Matrix:
    """Weight W = m g down at the CG, buoyancy B up at the CB, in body axes (Prestero 3.1).

    NED has z down, so the earth-frame forces are [0, 0, W] and [0, 0, -B]; T_1^T takes
    them into the body frame.
    """
    to_body = T1().T
    weight = to_body * sp.Matrix([0, 0, P["m"] * P["g"]])
    buoyancy = to_body * sp.Matrix([0, 0, -P["B"]])
    r_g = sp.Matrix([P["x_g"], P["y_g"], P["z_g"]])
    r_b = sp.Matrix([P["x_b"], P["y_b"], P["z_b"]])
    return force_at(r_g, weight) + force_at(r_b, buoyancy)


def gimbal_axis() -> sp.Matrix:
    """Unit propeller axis of the double gimbal in body axes.

    The pitch gimbal tilts the axis by delta_theta in the x-z plane, the yaw gimbal by
    delta_psi out of it. The signs give the thrust moments of the paper's B_r (10),
    M = -T_p x_R delta_theta and N = T_p x_R delta_psi for small angles.
    """
    return sp.Matrix([
        sp.cos(delta_theta) * sp.cos(delta_psi),
        sp.cos(delta_theta) * sp.sin(delta_psi),
        sp.sin(delta_theta),
    ])


def thrust_forces(structure: str = RING_WING) -> sp.Matrix:
    """Thrust T_p and the propeller torque K_prop.

    Ring-wing vehicle: along the gimbal axis, at the gimbal point [x_R, 0, 0].
    Fins: along the body axis (a fixed propeller on the axis makes no moment).
    """
    if structure not in STRUCTURES:
        raise ValueError(f"structure {structure!r}; allowed: {', '.join(STRUCTURES)}")
    axis = gimbal_axis() if structure == RING_WING else sp.Matrix([1, 0, 0])
    tau = force_at(sp.Matrix([P["x_R"], 0, 0]), P["T_p"] * axis)
    tau[3] += P["K_prop"]
    return tau


def ring_wing_forces() -> sp.Matrix:
    """Lift of the tail surface that turns with the deflections: the MBARI ring-wing on the
    gimbal (paper, Section II), or the REMUS fins (delta_theta the stern planes, positive
    nose up; delta_psi the rudder, positive nose to port).

    At its centre of pressure [x_w, 0, 0] the local velocity is v + omega x r_w =
    [u, v + r x_w, w - q x_w]. Its angles of attack relative to the wing axis are
    (w - q x_w)/u - delta_theta and (v + r x_w)/u - delta_psi; lift opposes them with
    the slope CLa_w on the projected area S_w, proportional to u^2 times the angle:
        Z_w = -rho/2 S_w CLa_w (u (w - q x_w) - u^2 delta_theta)   (and likewise Y_w).
    """
    k = sp.Rational(1, 2) * P["rho"] * P["S_w"] * P["CLa_w"]
    x_w = P["x_w"]
    lift = sp.Matrix([
        0,
        -k * (u * (v + r * x_w) - u**2 * delta_psi),
        -k * (u * (w - q * x_w) - u**2 * delta_theta),
    ])
    return force_at(sp.Matrix([x_w, 0, 0]), lift)


def relative_velocity() -> dict[sp.Symbol, sp.Expr]:
    """u, v, w -> the body velocity relative to the water, nu - [T_1^T v_c; 0].

    The flow is irrotational at the scale of the vehicle, so the rates p, q, r are unchanged.
    """
    v_c = T1().T * FLOW[:3, 0]
    return {u: u - v_c[0], v: v - v_c[1], w: w - v_c[2]}


def flow_acceleration_forces() -> sp.Matrix:
    """The forces of an accelerating flow: added mass M_A nu_c' and Froude-Krylov.

    With nu_r = nu - nu_c the added-mass force is -M_A nu_r' = -M_A nu' + M_A nu_c'; the
    first part is in the mass matrix. In body axes the water velocity v_c^b = T_1^T v_c has
    the rate T_1^T a_c - omega x v_c^b. The pressure gradient of the accelerating water
    (Froude-Krylov) pushes the displaced mass B/g with the water's acceleration, at the CB.
    """
    to_body = T1().T
    omega = NU[3:, 0]
    v_cb = to_body * FLOW[:3, 0]
    a_cb = to_body * FLOW[3:, 0]
    nu_c_dot = sp.Matrix.vstack(a_cb - omega.cross(v_cb), sp.zeros(3, 1))
    r_b = sp.Matrix([P["x_b"], P["y_b"], P["z_b"]])
    froude_krylov = force_at(r_b, P["B"] / P["g"] * a_cb)
    return added_mass_matrix() * nu_c_dot + froude_krylov


def external_forces(with_flow: bool = False, structure: str = RING_WING,
                    through_water: dict[sp.Symbol, sp.Expr] | None = None) -> sp.Matrix:
    """Sum of (2)-(7)'s right-hand sides except the added-mass acceleration terms.

    with_flow: the plant in moving water (inputs FLOW); without, still water (the
    controller's model, and the printed equations). through_water: the hydrodynamic terms
    on this map of u, v, w instead (a controller's model of the velocity through the
    water), with the flow's acceleration forces of FLOW (a steady current seen from the
    turning body still accelerates in body axes); it excludes with_flow.
    """
    hydro = added_mass_coriolis() + viscous_forces() + ring_wing_forces()
    rest = restoring_forces() + thrust_forces(structure)
    if through_water is not None:
        return hydro.xreplace(through_water) + rest + flow_acceleration_forces()
    if not with_flow:
        return hydro + rest
    return hydro.xreplace(relative_velocity()) + rest + flow_acceleration_forces()


def control_derivative(structure: str = RING_WING) -> sp.Matrix:
    """d(external forces)/d(delta) at delta = 0: the 6x2 control effectiveness."""
    forces = external_forces(structure=structure)
    return sp.simplify(forces.jacobian(DELTA).subs({d: 0 for d in DELTA}))
