"""Layers: SymPy-derived functions with named vector inputs and outputs, and their backends.

Each derivation module produces small layers (a function of its direct inputs only, e.g.
the constraint Jacobian A_i of abstract A_r, B_r, H). The controller and the closed loop
are compositions of layers written once against a backend:
- `CasadiBackend` turns each layer into a CasADi SX function; calling it on SX values
  inlines it, so the composition becomes one SX graph exported with common subexpressions;
- `NumpyBackend` lambdifies each layer (SymPy + NumPy, no CasADi), the reference against
  which the compiled C is tested, and the path a SymPy user without CasADi would write.
The two backends are interchangeable and tested against each other (as in pydy).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
import sympy as sp


def column(*names: str, prefix: str = "") -> sp.Matrix:
    """A column of real symbols named prefix + name."""
    return sp.Matrix([sp.Symbol(prefix + n, real=True) for n in names])


def vec(m: sp.Matrix) -> sp.Matrix:
    """A matrix flattened row-major into a column (the layout of every layer port)."""
    return sp.Matrix(list(m))


@dataclass(frozen=True)
class Layer:
    """One derived function: inputs are columns of distinct symbols, outputs columns of exprs."""

    name: str
    inputs: Mapping[str, sp.Matrix]
    outputs: Mapping[str, sp.Matrix]

    def __post_init__(self) -> None:
        known = set().union(*(set(m) for m in self.inputs.values()))
        for key, expr in self.outputs.items():
            free = set().union(*(e.free_symbols for e in expr)) if len(expr) else set()
            missing = free - known
            if missing:
                names = ", ".join(sorted(map(str, missing)))
                raise ValueError(f"layer {self.name}: output {key} uses undeclared {names}")


# --- SymPy -> CasADi ---------------------------------------------------------------------

_UNARY: dict[type, Callable[[Any], Any]] = {
    sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.tanh: ca.tanh, sp.exp: ca.exp,
    sp.log: ca.log, sp.Abs: ca.fabs, sp.sign: ca.sign, sp.atan: ca.atan, sp.asin: ca.asin,
}


def to_casadi(expr: sp.Expr, env: dict[sp.Basic, Any]) -> Any:
    """Translate a SymPy expression to CasADi SX; `env` maps symbols and memoises subtrees.

    Shared SymPy subtrees become shared SX nodes, so the graph keeps SymPy's sharing.
    """
    if expr in env:
        return env[expr]
    if expr.is_number:  # numbers and constants such as pi
        out = ca.SX(float(expr))
    elif isinstance(expr, sp.Add):
        out = 0
        for a in expr.args:
            out = out + to_casadi(a, env)
    elif isinstance(expr, sp.Mul):
        out = 1
        for a in expr.args:
            out = out * to_casadi(a, env)
    elif isinstance(expr, sp.Pow):
        base, e = to_casadi(expr.base, env), expr.exp
        if e == sp.Rational(1, 2):
            out = ca.sqrt(base)
        elif e.is_Integer and abs(int(e)) <= 4:
            k = abs(int(e))
            out = base
            for _ in range(k - 1):
                out = out * base
            out = 1 / out if e < 0 else out
        else:
            out = ca.power(base, to_casadi(e, env))
    elif type(expr) in _UNARY:
        out = _UNARY[type(expr)](to_casadi(expr.args[0], env))
    elif isinstance(expr, sp.atan2):
        out = ca.atan2(to_casadi(expr.args[0], env), to_casadi(expr.args[1], env))
    elif isinstance(expr, (sp.Max, sp.Min)):
        op = ca.fmax if isinstance(expr, sp.Max) else ca.fmin
        args = [to_casadi(a, env) for a in expr.args]
        out = args[0]
        for a in args[1:]:
            out = op(out, a)
    elif isinstance(expr, sp.Piecewise):
        out = to_casadi(expr.args[-1][0], env)
        for value, cond in reversed(expr.args[:-1]):
            out = ca.if_else(_condition(cond, env), to_casadi(value, env), out)
    else:
        raise TypeError(f"no CasADi translation for {type(expr).__name__}: {expr}")
    env[expr] = out
    return out


def _condition(cond: sp.Basic, env: dict[sp.Basic, Any]) -> Any:
    ops = {sp.StrictLessThan: lambda a, b: a < b, sp.LessThan: lambda a, b: a <= b,
           sp.StrictGreaterThan: lambda a, b: a > b, sp.GreaterThan: lambda a, b: a >= b}
    for kind, op in ops.items():
        if isinstance(cond, kind):
            return op(to_casadi(cond.lhs, env), to_casadi(cond.rhs, env))
    raise TypeError(f"no CasADi translation for condition {cond}")


class CasadiBackend:
    """Layers as CasADi SX functions; values are SX column vectors."""

    def __init__(self) -> None:
        self._functions: dict[str, ca.Function] = {}

    def function(self, layer: Layer) -> ca.Function:
        """The layer as a CasADi Function with named inputs and outputs (cached)."""
        if layer.name not in self._functions:
            sx_in = [ca.SX.sym(k, len(m)) for k, m in layer.inputs.items()]
            env: dict[sp.Basic, Any] = {}
            for sym_col, sx in zip(layer.inputs.values(), sx_in, strict=True):
                env.update({s: sx[i] for i, s in enumerate(sym_col)})
            sx_out = [ca.vertcat(*[to_casadi(e, env) for e in m]) if len(m) else ca.SX(0, 1)
                      for m in layer.outputs.values()]
            self._functions[layer.name] = ca.Function(
                layer.name, sx_in, sx_out, list(layer.inputs), list(layer.outputs)
            )
        return self._functions[layer.name]

    def call(self, layer: Layer, **values: Any) -> dict[str, Any]:
        """Evaluate a layer on SX (or numeric) values given by input name."""
        missing = set(layer.inputs) - set(values)
        if missing:
            raise KeyError(f"layer {layer.name}: missing inputs {sorted(missing)}")
        return self.function(layer).call({k: values[k] for k in layer.inputs})

    @staticmethod
    def vertcat(*parts: Any) -> Any:
        return ca.vertcat(*parts)

    @staticmethod
    def take(value: Any, index: list[int]) -> Any:
        return ca.vertcat(*[value[i] for i in index])


class NumpyBackend:
    """Layers lambdified to NumPy (SymPy's own numeric path); values are 1-D float arrays."""

    def __init__(self) -> None:
        self._functions: dict[str, Callable[..., list[Any]]] = {}

    def call(self, layer: Layer, **values: Any) -> dict[str, np.ndarray]:
        """Evaluate a layer on float arrays given by input name."""
        if layer.name not in self._functions:
            args = [list(m) for m in layer.inputs.values()]
            outs = [list(m) for m in layer.outputs.values()]
            self._functions[layer.name] = sp.lambdify(args, outs, modules="numpy", cse=True)
        res = self._functions[layer.name](*[np.asarray(values[k], float).ravel()
                                            for k in layer.inputs])
        return {k: np.array(o, dtype=float).reshape(-1)
                for k, o in zip(layer.outputs, res, strict=True)}

    @staticmethod
    def vertcat(*parts: Any) -> np.ndarray:
        return np.concatenate([np.asarray(p, float).reshape(-1) for p in parts])

    @staticmethod
    def take(value: Any, index: list[int]) -> np.ndarray:
        return np.asarray(value, float).reshape(-1)[index]


Backend = CasadiBackend | NumpyBackend


def parts(bk: Backend, value: Any, names: tuple[str, ...] | list[str]) -> dict[str, Any]:
    """The entries of a vector by name (one scalar each): vectors are indexed by name only."""
    return {n: bk.take(value, [i]) for i, n in enumerate(names)}


def gather(bk: Backend, named: Mapping[str, Any], names: tuple[str, ...] | list[str]) -> Any:
    """The column of the named entries, in the order of `names`."""
    return bk.vertcat(*[named[n] for n in names])
