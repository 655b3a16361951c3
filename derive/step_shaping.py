"""The corrected law's step shaping: a step of the reference given to the guidance as a
transition through a triple pole, with its rates (a third-order reference model in front of
the outer loop; off by default, docs/derivation.md 6.8).

A reference step has no rate. The guidance then answers it through its feedback alone: the
demand jumps by c_3 times the step while its feed-forward (the reference's rate and
acceleration, derive/guidance.py) says nothing, and the heading's lag behind the command
filter and the attitude loop makes an unclipped step overshoot (on REMUS's 0.8 m east step
15%, docs/comparison.md). Marine guidance passes a step through a reference model whose
output the vehicle can follow (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and
Motion Control, 2011, the guidance chapter's reference models). Here the model acts on the
steps only, so that a smooth reference (a helix) reaches the guidance as it is:

- the jump of a sample is the change of the reference its rate does not explain, by the
  trapezoid rule over the control period T: j = r - r_prev - T (r' + r_prev') / 2 (per
  axis, east and depth; O(T^3 r''') on a smooth reference);
- an offset o takes the jump away, o <- o - j, so that r + o does not jump, and then
  decays through a triple pole at omega, o''' = -omega^3 o - 3 omega^2 o' - 3 omega o''
  (Fossen's third-order reference model, a low-pass in series with a critically damped
  pair): its rate and acceleration start from 0, so the demand's acceleration does not
  jump either. (A critically damped pair, o'' = -omega^2 o - 2 omega o', jumps the
  acceleration by omega^2 o at the step: 0.5 m/s^2 at 2 m, more than REMUS turns with,
  and through the feed-forward its staircase was saturated 19% of the time against 2.7%.)
  Advanced over T exactly, o = e^(-omega t) (a + b t + c t^2), so stable at any omega T;
- |o| <= o_max: a step larger than o_max jumps by all but its last o_max, which the
  vehicle answers at its demand's limits as without the shaping; the shaped part's peak
  rate, 0.27 omega o_max (at t = 2 / omega), stays within what the guidance's bounds
  allow (limiting the offset's rate instead winds the shaping up: docs/comparison.md,
  "Tried and dropped").

The guidance gets r + o, r' + o' and r'' + o''. The first sample (t < T_c / 2) takes the
vehicle's position for r_prev, so that the error the run starts with is shaped as a step.
Off (on = 0) o stays 0 and the reference passes unchanged.
"""

from __future__ import annotations

import sympy as sp

from derive.discrete import LOOP, clip, first_sample, loop_symbols
from derive.layers import Layer, column
from derive.outer_loop import REF_O
from derive.ports import block
from derive.symbols import STATE, y, z

# The shaping's states: the last sample's reference (position and rate), then per axis
# (east, depth) the offset o, its rate and its acceleration.
SHAPING_NAMES = ("y_d_prev", "z_d_prev", "y_d_dot_prev", "z_d_dot_prev",
                 "o_y", "o_z", "o_y_dot", "o_z_dot", "o_y_ddot", "o_z_ddot")
SHAPING_BLOCK = block("shaping", SHAPING_NAMES,
                      ("m", "m", "m/s", "m/s", "m", "m", "m/s", "m/s", "m/s^2", "m/s^2"))


def triple_pole_step(o: sp.Expr, o_dot: sp.Expr, o_ddot: sp.Expr, omega: sp.Expr,
                     T: sp.Expr) -> list[sp.Expr]:
    """[o, o', o''] after T of (d/dt + omega)^3 o = 0, exactly: o = e^(-omega t) (a + b t +
    c t^2) with a = o(0), b = o'(0) + omega a, c = (o''(0) + 2 omega b - omega^2 a) / 2."""
    t = sp.Symbol("t_shape", real=True)
    a = o
    b = o_dot + omega * a
    c = (o_ddot + 2 * omega * b - omega**2 * a) / 2
    path = sp.exp(-omega * t) * (a + b * t + c * t**2)
    return [sp.diff(path, t, k).subs(t, T) for k in range(3)]


def step_shaping_layer() -> Layer:
    """The shaped reference [r + o, r' + o', r'' + o''] and the states after one period
    (module docstring); gains [omega, on, o_max]."""
    ref, t = REF_O, sp.Symbol("t", real=True)
    state = column(*SHAPING_NAMES)
    omega, on, o_max = sp.symbols("omega on o_max", real=True)
    T = loop_symbols()["T_c"]
    first = first_sample(t)
    prev = [first * start + (1 - first) * held
            for start, held in zip((y, z, ref[2], ref[3]), state[0:4], strict=True)]
    now, moved = [], []  # per axis: [o, o', o''] at this sample, and after T
    for k in range(2):
        jump = ref[k] - prev[k] - T * (ref[2 + k] + prev[2 + k]) / 2
        now.append([clip(state[4 + k] - on * jump, o_max), state[6 + k], state[8 + k]])
        moved.append(triple_pole_step(*now[k], omega, T))
    # ordered as REF_O and SHAPING_NAMES: by derivative order, then axis
    shaped = [ref[2 * order + k] + now[k][order] for order in range(3) for k in range(2)]
    state_next = [*ref[0:4], *(moved[k][order] for order in range(3) for k in range(2))]
    return Layer("step_shaping", {"t": sp.Matrix([t]), "x": sp.Matrix(STATE), "ref": ref,
                                  "state": state, "loop": LOOP,
                                  "gains": sp.Matrix([omega, on, o_max])},
                 {"ref_shaped": sp.Matrix(shaped), "state_next": sp.Matrix(state_next)})
