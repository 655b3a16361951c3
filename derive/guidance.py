"""The corrected outer (position) loop: per-axis guidance in a current, track-centred limits.

Departures from the printed outer loop (34)-(54), each derived here:
- the linearised kinematics (36) are taken with the velocity through the water:
  x_o' = [T_1 nu_r + v_c]_(y, z) with nu_r = nu - T_1^T v_w and v_c = [c_N, c_E, 0] the
  observer's current (derive/current_observer.py); v_w, the water at the vehicle, is v_c
  or, with a water-track sensor, its measurement (wave orbital motion included), which
  sets the speed through the water while the steady offsets keep the estimate v_c; N is
  the measured rate (the same either way) but M = d[T_1 nu_r]_(y,z) / d[theta, psi]
  holds nu_r, not the velocity over ground, fixed: turning the vehicle turns its velocity
  through the water, not the current;
- the scalar xi_o = e_o^T D e_o >= 0 of (37) is replaced by one constraint per axis on the
  signed errors, e_o' + c_3 e_o = 0 (the derived first order, docs/derivation.md), so
  A_o = M (2x2, det M ~ u^2 cos(theta)^2 cos(psi)) and B_o = x_od' - N - c_3 e_o; the signed
  surface s_o = e_o + c_3 int(e_o) of derive/sliding.py gives the integral action that holds
  a crab angle in a cross current;
- the descent (the demand's depth rate and the pitch command nose down) is limited at
  the vehicle's steepest steady dive min(theta_max, dive_max) (agdi/trim.py), the climb
  at theta_max, instead of +-theta_max both ways;
- the heading command is limited about the track heading psi_t, the heading whose
  velocity through the water gives the reference's east rate in the estimated current,
  psi_t = asin((y_d' - c_E) / U_w) (the track runs north, x is free), instead of about north;
  far from the level it is widened towards the path by the crab angle, up to a cap, once
  the vehicle has shown the turn rate the wider turn back needs (heading_widening,
  turn_rate_layer, widening_gate); in a dive it is the heading whose east rate at the
  commanded pitch reaches the demand's bound, faded near the level, its rate fed forward
  (dive_heading_limit, dive_fade_layer);
- the command filter gets the rate of the command as a feed-forward,
  x_f'' = w^2 (cmd - x_f) + 2 zeta w (ff r_ff - x_f'), r_ff = A_o* B_o' the rate of the
  command along (36) for the rate at fixed attitude of B_o = d - N: the rate d' of the
  demanded velocity less the rate a (dN/du) u' at which the vehicle's change of speed
  moves N (a the switch ff_accel), zero on an axis whose demand or command is limited: a
  command that moves as a ramp is then followed without the filter's lag 2 zeta / w, so
  the filter's own w and zeta (gains of this law) can be chosen low enough to keep the
  wave out of the command; and when the vehicle speeds up or slows down (a dive's end),
  the crab angle that holds it against a cross current, psi_t = asin((y_d' - c_E) / U_w),
  is followed as it moves. u' is the model's in straight flight through the water at the
  present speed and attitude (straight_flight_layer): the speed's own dynamics (thrust,
  drag, the buoyancy's component), not the fast couplings of a turn or a deflected gimbal,
  which would close a loop gimbal -> u' -> command -> gimbal through the model's errors.
"""

from __future__ import annotations

import sympy as sp

from derive.discrete import (
    FILTER_STATES,
    LOOP,
    between,
    clip,
    clip_between,
    dive_limit,
    filter_parts,
    loop_symbols,
)
from derive.kinematics import T1
from derive.layers import Layer, column, vec
from derive.outer_loop import REF_O, X_OD, X_OD_DDOT, X_OD_DOT
from derive.symbols import STATE, psi, r, theta, u, v, w, y, z

CURRENT = column("c_N", "c_E", "c_D")
# The water's velocity at the vehicle for the speed through it: the estimated current, or
# the measured water velocity (derive/current_observer.model_water_layer).
WATER = column("wc_N", "wc_E", "wc_D")
NU_R = column("u_r", "v_r", "w_r")


def relative_velocity() -> sp.Matrix:
    """nu_r = [u, v, w] - T_1^T v_w: the body velocity through the water v_w at the vehicle."""
    return sp.Matrix([u, v, w]) - T1().T * WATER


def planned_velocity(u_min: sp.Expr) -> sp.Matrix:
    """nu_r with its surge no slower than u_min: the velocity through the water the
    guidance inverts (36) with. Near u_r = 0 M of (36) is singular and, past it, changes
    sign; but the thrust holds u_r near cruise speed, so a u_r near 0 is momentary (at the
    surface in a 2 m wave the orbital surge matches the 1.5 m/s cruise speed for the first
    seconds): inverted at the speed it sees, the command points the wrong way until u_r
    has recovered. N keeps the true u_r (it is the rate the vehicle moves at)."""
    nu_r = relative_velocity()
    return sp.Matrix([sp.Max(nu_r[0], u_min), nu_r[1], nu_r[2]])


def water_kinematics(course: bool, u_min: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """M and N of (36) in a current, M the Jacobian of N in [theta, psi] (row-major) with
    the velocity through the water held, at its surge no slower than u_min
    (planned_velocity).

    course = False: N = [T_1 nu]_(y,z), the measured rate (= [T_1 nu_r + v_c]_(y,z));
    course = True: N = [T_1 [u_r, 0, 0] + v_c]_(y,z), the rate of travel along the body
    axis through the water: the sway and heave through the water (fast, and driven by the
    wave's orbital velocity) are left to the feedback on e_o instead of being inverted at
    once (a 0.12 m/s orbital velocity at 30 m would otherwise swing the command by 5 deg).
    """
    held = sp.Matrix([NU_R[0], 0, 0]) if course else NU_R
    through_water = (T1() * held)[1:3, 0]
    M = through_water.jacobian(sp.Matrix([theta, psi])).xreplace(
        dict(zip(NU_R, planned_velocity(u_min), strict=True)))
    if not course:
        return M, (T1() * sp.Matrix([u, v, w]))[1:3, 0]
    return M, through_water.xreplace({NU_R[0]: relative_velocity()[0]}) + CURRENT[1:3, 0]


def straight_flight_layer() -> Layer:
    """The state and gimbal of straight flight through the water at the vehicle's present
    position, attitude and speed u: sway and heave those of the water v_w at the vehicle
    ([v, w] = [T_1^T v_w]_(v,w), so that v_r = w_r = 0), no rotation (p = q = r = 0), the
    gimbal centred. The model's u' there is the speed's own rate, which the guidance's
    feed-forward takes (module docstring)."""
    x = sp.Matrix(STATE)
    water_body = T1().T * WATER
    held = {v: water_body[1], w: water_body[2],
            **{s: 0 for s in STATE[9:12]}}
    return Layer("straight_flight", {"x": x, "water": WATER},
                 {"x_straight": x.xreplace(held), "delta": sp.zeros(2, 1)})


def guidance_layer() -> Layer:
    """e_o, the per-axis constraint A_o u_o = B_o, the rate of B_o and the track heading.

    The constraint e_o' + c_3 e_o = 0 asks for the velocity d = x_od' - c_3 e_o; d is
    limited to what the vehicle can fly at its speed through the water U = |nu_r|: the
    climb rate to U sin(theta_max), the descent rate to U sin(min(theta_max, dive_max)),
    dive_max the steepest dive the vehicle holds in steady flight (agdi/trim.py: a
    positively buoyant vehicle slows as it dives, and asked for a steeper descent it holds
    its planes at their limit while descending no faster), the east rate through the water
    to U sin(psi_max) about the track. Then B_o = d_limited - N; `limited` is 1 on a
    clipped axis. Limited per axis, the demand stays consistent across the coupling of M:
    a depth error that asks for more than the pitch limit gives no heading increment
    through M[0, 0] = dy'/dtheta.
    B_o' = x_od'' - c_3 e_o' - a (dN/du) u' (zero on a limited axis), the rate of B_o at
    fixed attitude and current for the change of speed u' (straight_flight_layer), is what
    the command filter's feed-forward needs; a = ff_accel switches the speed's part.
    """
    c_3, course, ff_accel, u_min = sp.symbols("c_3 course ff_accel u_min", real=True)
    f_omega, f_zeta = sp.symbols("omega zeta", real=True)
    L = loop_symbols()
    (M_c, N_c), (M_m, N_m) = water_kinematics(True, u_min), water_kinematics(False, u_min)
    M, N = course * M_c + (1 - course) * M_m, course * N_c + (1 - course) * N_m
    e = sp.Matrix([y, z]) - X_OD
    e_dot = N - X_OD_DOT
    nu_r = planned_velocity(u_min)
    speed = sp.sqrt(nu_r[0] ** 2 + nu_r[1] ** 2 + nu_r[2] ** 2)
    psi_t = sp.asin(clip((X_OD_DOT[0] - CURRENT[1]) / speed, sp.sin(L["psi_max"])))
    demand = X_OD_DOT - c_3 * e
    offset = CURRENT[1:3, 0]
    # (lower, upper) of each axis's demand through the water; z is positive down
    east = speed * sp.sin(L["psi_max"])
    bounds = ((-east, east), (-speed * sp.sin(L["theta_max"]), speed * sp.sin(dive_limit())))
    free = [demand[k] - offset[k] for k in range(2)]
    limited = sp.Matrix([offset[k] + clip_between(free[k], *bounds[k]) for k in range(2)])
    within = [between(free[k], *bounds[k]) for k in range(2)]
    # the rate of N at fixed attitude and water for the change of speed along the body axis
    u_dot = sp.Symbol("u_dot", real=True)
    N_rate = N.jacobian(sp.Matrix([u])) * u_dot
    B_rate = sp.Matrix([sp.Piecewise((X_OD_DDOT[k] - c_3 * e_dot[k] - ff_accel * N_rate[k],
                                      within[k]), (0, True)) for k in range(2)])
    clipped = sp.Matrix([sp.Piecewise((0, within[k]), (1, True)) for k in range(2)])
    gate = widening_gate(R_SHOWN, L["psi_widen_rate"])
    widen = heading_widening(e[0], psi_t, east / c_3, L["psi_widen"] * gate)
    # the dive's widening comes off later, by the command filter's lag, for a plant that has
    # shown the turn rate (dive_fade_layer)
    lead = 2 * f_zeta * c_3 / f_omega * gate
    return Layer(
        "guidance",
        {"x": sp.Matrix(STATE), "u_dot": sp.Matrix([u_dot]), "ref": REF_O, "current": CURRENT,
         "water": WATER, "turn": sp.Matrix([R_SHOWN]), "loop": LOOP,
         "gains": sp.Matrix([c_3, course, ff_accel, u_min, f_omega, f_zeta])},
        {"e": e, "e_dot": e_dot, "A": vec(M), "B": limited - N, "B_rate": B_rate,
         "psi_track": sp.Matrix([psi_t]), "limited": clipped, "psi_widen": widen,
         "near": sp.Matrix([east / c_3, lead])},
    )


def east_fade(e_y: sp.Expr, near: sp.Expr, lead: sp.Expr = 0) -> sp.Expr:
    """1 at |e_y| >= (2 - lead) near, 0 at |e_y| <= (1 - lead) near, linear between: how
    much of a widening of the heading limit applies while the east error is large (near =
    U sin(psi_max) / c_3, where the constraint's demand c_3 |e_y| comes off the east rate
    the vehicle can fly)."""
    return sp.Min(1, sp.Max(0, (sp.Abs(e_y) - (1 - lead) * near) / near))


def dive_fade_layer() -> Layer:
    """The share of dive_heading_limit's widening that applies, and its rate: east_fade
    with its window lead * near nearer the level, and its rate as e_y moves (the speed's,
    slow, left out); near and lead from guidance_layer. A layer of its own: folded into
    guidance_layer its window's comparisons hold the whole speed and gate, and SymPy's
    common subexpressions take minutes to find.

    The dive's limit is followed without lag (command_layer feeds its rate forward), while
    heading_widening's is followed through the command filter's lag 2 zeta / omega: at the
    approach's U sin(psi_max) that lag is lead = 2 zeta c_3 / omega of near (0.59 with the
    MBARI gains). A plant that has shown the turn rate (widening_gate) gets the dive's
    widening that much later, so that it turns back where heading_widening's command does;
    one that has not, at heading_widening's own window: the weak plants of the MBARI law
    campaign saturate past 5% otherwise (docs/derivation.md 6.4)."""
    e, e_dot, at = column("e_y", "e_z"), column("e_y_dot", "e_z_dot"), column("near", "lead")
    near, lead = at
    fade = east_fade(e[0], near, lead)
    rate = sp.Piecewise((sp.sign(e[0]) * e_dot[0] / near,
                         between(sp.Abs(e[0]), (1 - lead) * near, (2 - lead) * near)), (0, True))
    return Layer("dive_fade", {"e": e, "e_dot": e_dot, "near": at},
                 {"east_fade": sp.Matrix([fade, rate])})


def heading_widening(e_y: sp.Expr, psi_t: sp.Expr, near: sp.Expr,
                     widen_max: sp.Expr) -> sp.Matrix:
    """(w_lo, w_hi): how far the heading limit about the track heading psi_t is widened
    below and above, towards the path's own heading (0 for a staircase), while the east
    error is large.

    About psi_t the limit is the same on both sides in the water; about the path the PID's
    limit is not: in a current that helps towards the next level it lets the heading 45 deg
    off the path, |psi_t| further off the crab heading (docs/comparison.md, "What is left":
    the later east steps of the MBARI staircase in a cross current). Widened by the whole
    |psi_t| (the union of the two limits, "Tried and dropped") the turn back at the end of
    every step grows by |psi_t| too and the gimbal saturates past 5% in a 0.5 m/s current.
    So the widening is at most widen_max, and it fades out as the demand comes off its
    limit: at |e_y| >= 2 near it is whole, at |e_y| <= near none, linear between; near =
    U sin(psi_max) / c_3 is where the constraint's demand c_3 |e_y| meets the east rate
    the vehicle can fly. At widen_max = 8 deg alone held-out set V passed it and the MBARI
    law campaign did not (three 30% Table I staircases in a current past 5% saturated;
    docs/derivation.md 6.4); with widening_gate's gate it is the default."""
    fade = east_fade(e_y, near)
    return sp.Matrix([sp.Min(widen_max, sp.Max(0, psi_t)) * fade,
                      sp.Min(widen_max, sp.Max(0, -psi_t)) * fade])


# The turn rate the vehicle has shown with its yaw command at the limit (a state of the
# corrected law, 0 at the start: no turn shown yet).
R_SHOWN = sp.Symbol("r_shown", real=True)
# Its low-pass while the yaw command is at the limit [s]: a saturated turn's rate rises to
# its peak within about a second, so at a turn's end the estimate is near the rate the
# plant turns at with its gimbal at the limit; between such turns it is held.
TURN_TAU = 1.0
# The widening's gate opens over the last tenth below the rate it needs, so that the
# heading limit moves continuously as the estimate crosses it.
GATE_RAMP = 0.1


def turn_rate_layer() -> Layer:
    """r_shown after this sample: r_shown + k (|r| - r_shown) on a sample whose yaw command
    u_psi is at the gimbal's limit (|u_psi| >= delta_max, the saturation of the metrics),
    k = T / (T + TURN_TAU); unchanged on any other sample."""
    u_psi = sp.Symbol("u_psi", real=True)
    L = loop_symbols()
    k = L["T_c"] / (L["T_c"] + TURN_TAU)
    at_limit = sp.Piecewise((1, sp.Abs(u_psi) >= L["delta_max"]), (0, True))
    return Layer("turn_rate", {"x": sp.Matrix(STATE), "turn": sp.Matrix([R_SHOWN]),
                               "u_psi": sp.Matrix([u_psi]), "loop": LOOP},
                 {"r_next": sp.Matrix([R_SHOWN + at_limit * k * (sp.Abs(r) - R_SHOWN)])})


def widening_gate(r_shown: sp.Expr, r_need: sp.Expr) -> sp.Expr:
    """The share of heading_widening's cap allowed: 1 once the vehicle has shown the turn
    rate r_need with its yaw command at the limit (turn_rate_layer), 0 below
    (1 - GATE_RAMP) r_need, linear between; 1 at r_need = 0 (no gate).

    The widening's cost is the longer turn back at the end of a step, and a plant that
    turns slower than the model pays it in saturation and overshoot of the level
    (docs/comparison.md, "Tried and dropped": seed 30030 of the MBARI law campaign turns
    at 4.1-4.3 deg/s where the nominal vehicle turns at 6.2-6.4 deg/s). The model's own
    rate would not see such a plant; the rate it has shown does. With the cap at 8 deg and
    r_need 5.5 deg/s the seen sets A to V meet 376 of 378 rows and the law campaigns every
    case; held-out set W and campaign laws-mbari-held-out gained no row and lost a little
    RMS, held-out set X 17 of 17 rows against 15: the default since (docs/derivation.md
    6.4)."""
    # the Max keeps the branch not taken finite at r_need = 0 (a CasADi conditional
    # evaluates both)
    ramp = clip_between((r_shown - (1 - GATE_RAMP) * r_need) / (GATE_RAMP * sp.Max(r_need, 1e-9)),
                        0, 1)
    return sp.Piecewise((1, r_need <= 0), (ramp, True))


# The widest heading limit about the track dive_heading_limit gives, short of the
# singularity of (36) at 90 deg (det M ~ cos(psi)).
PSI_DIVE_CAP = sp.pi * 80 / 180


def dive_heading_limit(theta_f: sp.Expr, psi_max: sp.Expr, on: sp.Expr) -> sp.Expr:
    """The heading limit about the track at the commanded pitch theta_f:
    asin(sin(psi_max) / cos(theta_f)) (at most PSI_DIVE_CAP) with on = 1, psi_max with on = 0.

    guidance_layer bounds the demanded east rate through the water at U sin(psi_max), and
    the heading at which M of (36) delivers it is the one where U cos(theta) sin(psi) =
    U sin(psi_max): in level flight psi_max itself, in a 30 deg dive 54.7 deg. Held at
    psi_max in a dive, the bound the demand is clipped to is out of reach, and a diagonal
    step (the staircase's east and depth at once) crosses at U cos(theta) sin(psi_max),
    13% slower (docs/derivation.md 6.4). The command filter's pitch theta_f, not the
    measured one, so that the wave's pitching does not move the limit."""
    widened = _dive_heading(theta_f, psi_max)[2]
    return on * sp.Max(widened, psi_max) + (1 - on) * psi_max


def _dive_heading(theta_f: sp.Expr, psi_max: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(ratio, capped, W): sin(psi_max) / cos(theta_f), that ratio capped at
    sin(PSI_DIVE_CAP), and W = asin of the capped ratio."""
    ratio = sp.sin(psi_max) / sp.cos(theta_f)
    capped = sp.Min(ratio, sp.sin(PSI_DIVE_CAP))
    return ratio, capped, sp.asin(capped)


def dive_heading_limit_rate(theta_f: sp.Expr, theta_f_dot: sp.Expr, psi_max: sp.Expr,
                            on: sp.Expr, on_dot: sp.Expr) -> sp.Expr:
    """The rate of dive_heading_limit(theta_f, psi_max, on) as theta_f and on move (psi_max
    fixed): on' (W - psi_max) + on dW/dtheta_f theta_f', W = max(widened, psi_max); the
    widened heading's own rate where it is neither capped nor below psi_max."""
    ratio, capped, widened = _dive_heading(theta_f, psi_max)
    # d asin(sin(psi_max) / cos(theta)) / dtheta = ratio tan(theta) / sqrt(1 - ratio^2),
    # with the capped ratio, finite in the branch not taken (a CasADi conditional
    # evaluates both)
    free_rate = capped * sp.tan(theta_f) / sp.sqrt(1 - capped**2) * theta_f_dot
    # moving where neither capped nor below psi_max (the code generator translates single
    # comparisons)
    moving = sp.Piecewise((sp.Piecewise((free_rate, widened > psi_max), (0, True)),
                           ratio < sp.sin(PSI_DIVE_CAP)), (0, True))
    return on_dot * (sp.Max(widened, psi_max) - psi_max) + on * moving


def command_layer() -> Layer:
    """Increments -> limited attitude command -> command filter with rate feed-forward.

    theta_cmd = theta + dtheta (|dtheta| <= dtheta_max), within [-min(theta_max, dive_max),
    theta_max] (no steeper dive than the descent's bound of guidance_layer asks for);
    psi_cmd = psi + dpsi (|dpsi| <= dpsi_max), within [psi_t - psi_lim - w_lo, psi_t +
    psi_lim + w_hi] (heading_widening: w = 0 at loop.psi_widen_deg = 0; psi_lim =
    dive_heading_limit, psi_max in level flight or at loop.psi_dive = 0).
    """
    u_o, B_rate = column("u_dtheta", "u_dpsi"), column("B_dot_y", "B_dot_z")
    dsgi = sp.Matrix(2, 2, list(column("As00", "As01", "As10", "As11")))
    flt, psi_t = column(*FILTER_STATES), sp.Symbol("psi_t", real=True)
    gains = column("ff", "omega", "zeta")
    ff, w_f, zeta = gains
    L = loop_symbols()
    step_bound = (L["dtheta_max"], L["dpsi_max"])
    d_theta, d_psi = (clip(u_o[k], step_bound[k]) for k in range(2))
    free = sp.Matrix([theta + d_theta, psi + d_psi - psi_t])
    widen = column("psi_widen_lo", "psi_widen_hi")
    angles, rates = filter_parts(flt)
    fade = sp.Symbol("east_fade", real=True)
    psi_lim = dive_heading_limit(angles[0], L["psi_max"], L["psi_dive"] * fade)
    # the wider of the two widenings, not their sum
    bounds = ((-dive_limit(), L["theta_max"]),
              (-sp.Max(psi_lim, L["psi_max"] + widen[0]), sp.Max(psi_lim, L["psi_max"] + widen[1])))
    cmd = sp.Matrix([clip_between(free[k], *bounds[k]) for k in range(2)]) + sp.Matrix([0, psi_t])
    # the rate of the unlimited command along (36); on an axis whose command is limited the
    # rate of the limit where it is the dive's (moving with the fade and the pitch), else 0
    rate_free = dsgi * B_rate
    within = [between(free[k], *bounds[k]) for k in range(2)]
    fade_rate = sp.Symbol("east_fade_rate", real=True)
    lim_rate = dive_heading_limit_rate(angles[0], rates[0], L["psi_max"], L["psi_dive"] * fade,
                                       L["psi_dive"] * fade_rate)
    side_rate = [sp.Piecewise((lim_rate, psi_lim >= L["psi_max"] + widen[j]), (0, True))
                 for j in range(2)]
    rate_ff = sp.Matrix([
        sp.Piecewise((rate_free[0], within[0]), (0, True)),
        sp.Piecewise((rate_free[1], within[1]), (side_rate[1], free[1] > 0),
                     (-side_rate[0], True))])
    # 1 where the increment or the angle of an axis is clipped (derive/sliding.freeze_layer)
    clipped = sp.Matrix([sp.Max(sp.Piecewise((1, sp.Abs(u_o[k]) > step_bound[k]), (0, True)),
                                sp.Piecewise((0, within[k]), (1, True)))
                         for k in range(2)])
    accel = w_f**2 * (cmd - angles) + 2 * zeta * w_f * (ff * rate_ff - rates)
    return Layer(
        "guidance_command",
        {"x": sp.Matrix(STATE), "u_o": u_o, "B_rate": B_rate, "dsgi": vec(dsgi),
         "filter": flt,
         "psi_track": sp.Matrix([psi_t]), "psi_widen": widen,
         "east_fade": sp.Matrix([fade, fade_rate]), "loop": LOOP,
         "gains": gains},
        {"ref_i": sp.Matrix.vstack(angles, rates, accel), "accel": accel, "cmd": cmd,
         "u_o_limited": sp.Matrix([d_theta, d_psi]), "rate_ff": rate_ff, "limited": clipped},
    )
