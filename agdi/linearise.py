"""The plant linearised at cruise: eigenvalues and modes, and the depth-plane model.

The Jacobians are those of the generated plant kernel, taken by CasADi's automatic
differentiation on its serialised graph (generated/<structure>/*.casadi, the graph the C is
generated from; tests/test_linearise.py checks them against finite differences of the
compiled C). No SymPy. Cruise is straight and level at the speed where the thrust balances
the axial drag, T_p = -X_uu u^2, every other state zero. Away from neutral buoyancy (REMUS:
B - W = 7 N) that point is not an equilibrium; the Jacobian there is what Prestero's
Ch. 9 linearisation uses all the same (small motions about straight, level flight).

The depth plane in Prestero's form (Ch. 9) keeps [q, z, theta] and drops the heave
velocity (w = 0): q' = a_qq q + a_qt theta + b_q delta_s, z' = -u theta, theta' = q. The
full depth plane [w, q, theta] keeps it. Prestero's stern-plane angle is delta_s =
-delta_theta (agdi's stern plane is positive nose up), so his B is -dq'/d(delta_theta).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from agdi import packing
from agdi.kernels import Kernels
from derive.ports import Layout

# Mode groups for labelling eigenvalues: the share of an eigenvector on each group of
# velocity and attitude states (positions and heading are integrators of those).
MODES = {"surge": ("u",), "sway-yaw": ("v", "r"), "heave-pitch": ("w", "q", "theta"),
         "roll": ("p", "phi")}
# Prestero (2001), Ch. 9, at u = 1.54 m/s, delta_s input.
THESIS = {
    "A": [[-0.82, 0.0, -0.69], [0.0, 0.0, -1.54], [1.0, 0.0, 0.0]],
    "B": [-4.16, 0.0, 0.0],
    "G_num": [-3.18], "G_den": [1.0, 1.09, 0.52],
}


@dataclass(frozen=True)
class Linearisation:
    """A, B of x' = f(x, delta) at x0 (delta = 0): 12 x 12 and 12 x 2, in the order of the
    plant's state layout `x` and of its deflections (the contract's)."""

    speed: float
    x0: np.ndarray
    A: np.ndarray
    B: np.ndarray
    x: Layout
    delta: Layout

    def ix(self, *names: str) -> list[int]:
        """The state indices of `names`."""
        return list(self.x.indices(*names))


def cruise_speed(params: dict[str, float]) -> float:
    """The speed of straight, level flight: thrust T_p against the axial drag X_uu u|u|."""
    return math.sqrt(params["T_p"] / -params["X_uu"])


def linearise(kernels: Kernels, p: np.ndarray, speed: float) -> Linearisation:
    """Jacobians of the plant kernel at straight, level flight at `speed`, in still water.

    kernels: the VM kernels (`load_kernels(v, mode="vm")`), whose plant is a CasADi graph.
    """
    con = kernels.contract
    port = con.kernels["plant"].input
    plant = kernels.functions["plant"]
    x, delta = ca.SX.sym("x", port("x").shape[0]), ca.SX.sym("delta", port("delta").shape[0])
    x_dot = plant(x, delta, ca.DM(p), ca.DM.zeros(port("flow").shape[0]))
    jac = ca.Function("plant_jacobians", [x, delta],
                      [ca.jacobian(x_dot, x), ca.jacobian(x_dot, delta)])
    layout = con.layout("x")
    x0 = packing.by_name(layout, {"u": speed})
    a, b = jac(x0, np.zeros(delta.shape[0]))
    return Linearisation(speed, x0, np.asarray(a, dtype=float), np.asarray(b, dtype=float),
                         layout, con.port_layout("plant", "delta"))


def modes(lin: Linearisation) -> list[dict[str, Any]]:
    """Each eigenvalue of A with the mode it belongs to (the largest share of its
    eigenvector on a MODES group); zero eigenvalues are the position and heading
    integrators (x, y, z, psi)."""
    values, vectors = np.linalg.eig(lin.A)
    out = []
    for lam, vec in zip(values, vectors.T, strict=True):
        if abs(lam) < 1e-9:
            mode = "integrator"
        else:
            share = {m: float(np.sum(np.abs(vec[lin.ix(*names)]) ** 2))
                     for m, names in MODES.items()}
            mode = max(share, key=share.__getitem__)
        out.append({"mode": mode, "real": float(lam.real), "imag": float(lam.imag)})
    return sorted(out, key=lambda e: (list(MODES).index(e["mode"]) if e["mode"] in MODES
                                      else len(MODES), -e["real"], e["imag"]))


def transfer_function(a: np.ndarray, b: np.ndarray, out: int) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of x_out(s) / u(s) for x' = a x + b u, in powers of s
    (highest first): det(sI - a + b c) - det(sI - a) over det(sI - a), c selecting x_out."""
    c = np.zeros((1, a.shape[0]))
    c[0, out] = 1.0
    den = np.poly(a)
    num = np.poly(a - np.outer(b, c)) - den
    first = int(np.argmax(np.abs(num) > 1e-9 * np.max(np.abs(num)))) if np.any(num) else 0
    return num[first:], den


def depth_plane(lin: Linearisation) -> dict[str, Any]:
    """The [q, z, theta] model with w = 0 (Prestero's form, delta_s input) and the pitch
    transfer functions from the stern plane (delta_s): of that model and of [w, q, theta]."""
    keep = lin.ix("q", "z", "theta")
    a3 = lin.A[np.ix_(keep, keep)]
    stern = lin.delta.index("delta_theta")
    b3 = -lin.B[keep, stern]  # delta_s = -delta_theta
    num2, den2 = transfer_function(a3[np.ix_([0, 2], [0, 2])], b3[[0, 2]], 1)
    full = lin.ix("w", "q", "theta")
    num3, den3 = transfer_function(lin.A[np.ix_(full, full)], -lin.B[full, stern], 2)
    thesis_num, thesis_den = transfer_function(
        np.array(THESIS["A"])[np.ix_([0, 2], [0, 2])], np.array(THESIS["B"])[[0, 2]], 1)
    return {
        "A": a3.tolist(), "B": b3.tolist(),
        "G_w0": {"num": num2.tolist(), "den": den2.tolist(),
                 "poles": _roots(den2)},
        "G_full": {"num": num3.tolist(), "den": den3.tolist(), "poles": _roots(den3),
                   "zeros": _roots(num3)},
        "thesis": {**THESIS, "G_poles": _roots(np.array(THESIS["G_den"])),
                   "G_of_A_B": {"num": thesis_num.tolist(), "den": thesis_den.tolist()}},
    }


def _roots(poly: np.ndarray) -> list[list[float]]:
    return sorted(([float(z.real), float(z.imag)] for z in np.roots(poly)),
                  key=lambda z: (z[0], z[1]))


def report(vehicle: str, lin: Linearisation) -> dict[str, Any]:
    """What `agdi linearise` prints and writes as JSON."""
    sub = {"sway-yaw": ("v", "r"), "heave-pitch": ("w", "q", "theta")}
    planes = {m: _roots(np.poly(lin.A[np.ix_(idx, idx)])) for m, idx in
              ((m, lin.ix(*names)) for m, names in sub.items())}
    return {"vehicle": vehicle, "speed_m_s": lin.speed, "state": list(lin.x.names),
            "eigenvalues": modes(lin), "plane_eigenvalues": planes,
            "depth_plane": depth_plane(lin), "A": lin.A.tolist(), "B": lin.B.tolist()}


def format_report(doc: dict[str, Any], thesis: bool) -> str:
    """The report as text: eigenvalues by mode, the planes, the depth-plane model."""
    lines = [f"{doc['vehicle']}: plant linearised at straight, level flight, u = "
             f"{doc['speed_m_s']:.4f} m/s (all other states zero, fins centred)",
             "eigenvalues of the 12-state linearisation [1/s]:"]
    for e in doc["eigenvalues"]:
        lines.append(f"  {e['mode']:12s} {_c(e['real'], e['imag'])}"
                     + ("   UNSTABLE" if e["real"] > 1e-9 else ""))
    for plane, roots in doc["plane_eigenvalues"].items():
        lines.append(f"{plane} plane alone: " + ", ".join(_c(*z) for z in roots))
    dp = doc["depth_plane"]
    lines.append("depth plane [q, z, theta], w = 0, input delta_s = -delta_theta [rad]:")
    thesis_a = dp["thesis"]["A"] if thesis else None
    for i, row in enumerate(dp["A"]):
        text = f"  A[{i}] = [{', '.join(f'{v:8.4f}' for v in row)}]   B[{i}] = {dp['B'][i]:8.4f}"
        if thesis_a:
            text += (f"   thesis A[{i}] = [{', '.join(f'{v:6.2f}' for v in thesis_a[i])}]"
                     f"   B[{i}] = {dp['thesis']['B'][i]:6.2f}")
        lines.append(text)
    lines.append(f"  theta/delta_s (w = 0):      {_tf(dp['G_w0'])}")
    lines.append(f"  theta/delta_s ([w, q, theta]): {_tf(dp['G_full'])}")
    if thesis:
        th = dp["thesis"]
        given = {"num": th["G_num"], "den": th["G_den"], "poles": th["G_poles"]}
        of_a_b = {**th["G_of_A_B"], "poles": _roots(np.array(th["G_of_A_B"]["den"]))}
        lines.append(f"  thesis G(s):                {_tf(given)}")
        lines.append(f"  thesis A, B give:           {_tf(of_a_b)}")
    return "\n".join(lines)


def _c(re: float, im: float) -> str:
    return f"{re:+.4f}" + (f" {'+' if im >= 0 else '-'} {abs(im):.4f}i" if abs(im) > 1e-9 else "")


def _tf(g: dict[str, Any]) -> str:
    num = " ".join(f"{v:+.4f}" for v in g["num"])
    den = " ".join(f"{v:+.4f}" for v in g["den"])
    return f"[{num}] / [{den}] (powers of s, highest first); poles " + ", ".join(
        _c(*z) for z in g["poles"])
