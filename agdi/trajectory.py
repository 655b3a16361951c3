"""trajectory.npz: the arrays of one run, each array of columns with the names of its columns.

`state` (N x 12) is the plant block of the kernels' state in contract order (x, y, z, phi,
theta, psi, u, v, w, p, q, r), `delta` and `delta_cmd` the actuator and command blocks,
`reference` the vehicle's x with the outer reference y_d, z_d; each comes with
`<key>_names`, and every reader here takes columns by those names.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from agdi.driver import Run
from derive.ports import Layout

# Blocks of z that are the plant and its actuator; the rest is the controller's.
PLANT_BLOCKS = ("plant", "actuator")
REFERENCE_NAMES = ("x", "y_d", "z_d")


def arrays(run: Run, z_layout: Layout, ref_layout: Layout) -> dict[str, np.ndarray]:
    """The arrays of trajectory.npz from a run's log."""
    z = run.z

    def named(key: str, *names: str) -> dict[str, np.ndarray]:
        idx = z_layout.indices(*names)
        consecutive = idx == list(range(idx[0], idx[0] + len(idx)))
        # a run of consecutive columns is a view of the log, not a copy
        cols = z[:, idx[0]:idx[0] + len(idx)] if consecutive else z[:, idx]
        return {key: cols, f"{key}_names": np.array(z_layout.names)[idx]}

    ctrl = [b for b in z_layout.block_names if b not in PLANT_BLOCKS]
    reference = np.column_stack([z[:, z_layout.index("x")],
                                 run.reference[:, ref_layout.indices("y_d", "z_d")]])
    return {
        "t": run.t, **named("state", "plant"), **named("delta", "actuator"),
        "reference": reference, "reference_names": np.array(REFERENCE_NAMES),
        **named("delta_cmd", "command"), **named("attitude_cmd", "theta_cmd", "psi_cmd"),
        **named("attitude_ref", "theta_f", "psi_f"), **named("controller_states", *ctrl),
    }


def column(data: Mapping[str, np.ndarray], key: str, name: str) -> np.ndarray:
    """The column `name` of the array `key` (e.g. column(d, "state", "y"))."""
    names = [str(n) for n in data[f"{key}_names"]]
    return np.asarray(data[key])[:, names.index(name)]


def columns(data: Mapping[str, np.ndarray], key: str, *names: str) -> np.ndarray:
    """Several columns of the array `key`, in the order given (a view when they are
    consecutive)."""
    known = [str(n) for n in data[f"{key}_names"]]
    idx = [known.index(n) for n in names]
    array = np.asarray(data[key])
    if idx == list(range(idx[0], idx[0] + len(idx))):
        return array[:, idx[0]:idx[0] + len(idx)]
    return array[:, idx]
