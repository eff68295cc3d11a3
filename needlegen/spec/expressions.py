"""Safe parsing of user-written expressions (load and trajectory formulas in case files).

Text is parsed with Python's :mod:`ast` and walked node by node against a whitelist of
operators, functions and symbol names; nothing is ever evaluated with ``eval``, ``sympify`` or
``parse_expr`` (which run Python). The checked tree is then built in one of two backends:
SymPy (at model generation) or CasADi (at run time, without importing SymPy).

Grammar: numbers, whitelisted names, ``+ - * / **``, unary ``-``/``+``, and calls of

    sin cos tan exp log sqrt sinh cosh tanh asin acos atan atan2 abs sign heaviside min max

``heaviside(x)`` is 0 for x < 0, 1/2 at x = 0 and 1 for x > 0. ``pi`` is the constant.
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from ..errors import CaseError, ExpressionError

__all__ = ["FUNCTIONS", "parse", "free_names", "build_sympy", "build_casadi", "heaviside", "three_formulas"]

MAX_LENGTH = 2000
MAX_DEPTH = 60

#: function name -> number of arguments
FUNCTIONS: dict[str, int] = {
    "sin": 1,
    "cos": 1,
    "tan": 1,
    "exp": 1,
    "log": 1,
    "sqrt": 1,
    "sinh": 1,
    "cosh": 1,
    "tanh": 1,
    "asin": 1,
    "acos": 1,
    "atan": 1,
    "atan2": 2,
    "abs": 1,
    "sign": 1,
    "heaviside": 1,
    "min": 2,
    "max": 2,
}
CONSTANTS = {"pi"}
_BINOPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}


def parse(text: str, allowed: Iterable[str], what: str = "expression") -> ast.expr:
    """Parse ``text`` and check it against the whitelist; return the checked AST.

    ``allowed`` are the symbol names the expression may use. Raises :class:`ExpressionError`
    naming the first offending part.
    """
    if not isinstance(text, str):
        if isinstance(text, (int, float)) and not isinstance(text, bool):
            text = repr(float(text))
        else:
            raise ExpressionError(f"{what}: expected a formula as text or a number, got {text!r}")
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"{what}: longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ExpressionError(f"{what}: cannot parse {text!r}: {exc.msg}") from None
    allowed = set(allowed)
    _check(tree.body, allowed, what, 0)
    _fold(tree.body, f"{what}: {text.strip()!r}")
    return tree.body


#: math-module twins of the functions, for the constant parts of a formula (checked at parse time)
_MATH: dict[str, Callable[..., float]] = {
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "exp": math.exp,
    "log": math.log,
    "sqrt": math.sqrt,
    "sinh": math.sinh,
    "cosh": math.cosh,
    "tanh": math.tanh,
    "asin": math.asin,
    "acos": math.acos,
    "atan": math.atan,
    "atan2": math.atan2,
    "abs": abs,
    "sign": lambda z: float((z > 0) - (z < 0)),
    "heaviside": lambda z: 1.0 if z > 0 else (0.0 if z < 0 else 0.5),
    "min": min,
    "max": max,
}


def _fold(node: ast.AST, what: str) -> float | None:
    """The value of ``node`` in floating point if it is constant (None if it has a symbol).

    Every constant part of a formula is computed here once, in IEEE doubles, so a constant that
    overflows (``10**10**10``), divides by zero (``1/0``), leaves a function's domain
    (``log(0)``, ``sqrt(-1)``) or is not finite (``1e999``) is refused naming the formula, and the
    backends never meet an unbounded integer power (a double's exponent is bounded)."""
    if isinstance(node, ast.Constant):
        if not isinstance(node.value, (int, float)):  # pragma: no cover - _check admits numbers only
            return None
        try:
            v = float(node.value)
        except OverflowError:
            raise ExpressionError(f"{what}: the number {str(node.value)[:30]}... is too large") from None
        if not math.isfinite(v):
            raise ExpressionError(f"{what}: the number {v} is not finite (largest is about 1.8e308)")
        return v
    if isinstance(node, ast.Name):
        return math.pi if node.id == "pi" else None
    if isinstance(node, ast.UnaryOp):
        w = _fold(node.operand, what)
        return None if w is None else (-w if isinstance(node.op, ast.USub) else w)
    if isinstance(node, ast.BinOp):
        a, b = _fold(node.left, what), _fold(node.right, what)
        if a is None or b is None:
            return None
        return _checked(what, _BINOPS[type(node.op)], lambda: _FLOAT_OPS[type(node.op)](a, b))
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
        args = [_fold(x, what) for x in node.args]
        if any(v is None for v in args):
            return None
        name = node.func.id
        return _checked(what, f"{name}()", lambda: float(_MATH[name](*args)))
    return None  # pragma: no cover - _check admits nothing else


_FLOAT_OPS: dict[type, Callable[[float, float], float]] = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
    ast.Pow: math.pow,
}


def _checked(what: str, op: str, compute: Callable[[], float]) -> float:
    try:
        v = compute()
    except ZeroDivisionError:
        raise ExpressionError(f"{what}: division by zero in a constant part") from None
    except OverflowError:
        raise ExpressionError(
            f"{what}: a constant part overflows (at {op}; the largest number is about 1.8e308)"
        ) from None
    except ValueError:
        raise ExpressionError(f"{what}: a constant part is outside the domain of {op} (not a real number)") from None
    if not math.isfinite(v):
        raise ExpressionError(f"{what}: a constant part is not finite (at {op})")
    return v


def _check(node: ast.AST, allowed: set[str], what: str, depth: int) -> None:
    if depth > MAX_DEPTH:
        raise ExpressionError(f"{what}: nested deeper than {MAX_DEPTH} levels")
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise ExpressionError(f"{what}: only numbers are allowed as constants, got {node.value!r}")
    elif isinstance(node, ast.Name):
        if node.id not in allowed and node.id not in CONSTANTS:
            raise ExpressionError(
                f"{what}: unknown name {node.id!r}; allowed symbols are {', '.join(sorted(allowed | CONSTANTS))}"
            )
    elif isinstance(node, ast.BinOp):
        if type(node.op) not in _BINOPS:
            raise ExpressionError(f"{what}: operator {type(node.op).__name__} is not allowed")
        _check(node.left, allowed, what, depth + 1)
        _check(node.right, allowed, what, depth + 1)
    elif isinstance(node, ast.UnaryOp):
        if not isinstance(node.op, (ast.USub, ast.UAdd)):
            raise ExpressionError(f"{what}: operator {type(node.op).__name__} is not allowed")
        _check(node.operand, allowed, what, depth + 1)
    elif isinstance(node, ast.Call):
        if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
            name = node.func.id if isinstance(node.func, ast.Name) else ast.dump(node.func)[:40]
            raise ExpressionError(
                f"{what}: function {name!r} is not allowed; allowed are {', '.join(sorted(FUNCTIONS))}"
            )
        if node.keywords or len(node.args) != FUNCTIONS[node.func.id]:
            raise ExpressionError(f"{what}: {node.func.id}() takes {FUNCTIONS[node.func.id]} positional argument(s)")
        for a in node.args:
            _check(a, allowed, what, depth + 1)
    else:
        raise ExpressionError(f"{what}: {type(node).__name__} is not allowed in a formula")


def free_names(tree: ast.expr) -> set[str]:
    """The symbol names a checked tree uses (constants excluded)."""
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id not in CONSTANTS}


def _build(tree: ast.expr, symbols: Mapping[str, Any], funcs: Mapping[str, Callable], pi: Any) -> Any:
    def rec(node: ast.AST) -> Any:
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.Name):
            return pi if node.id == "pi" else symbols[node.id]
        if isinstance(node, ast.UnaryOp):
            v = rec(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp):
            a, b = rec(node.left), rec(node.right)
            op = _BINOPS[type(node.op)]
            if op == "+":
                return a + b
            if op == "-":
                return a - b
            if op == "*":
                return a * b
            if op == "/":
                return a / b
            return a**b
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            return funcs[node.func.id](*[rec(a) for a in node.args])
        raise ExpressionError(f"unexpected node {type(node).__name__}")  # pragma: no cover

    return rec(tree)


def build_sympy(tree: ast.expr, symbols: Mapping[str, Any], what: str = "formula") -> Any:
    """The SymPy expression of a checked tree; ``symbols`` maps names to SymPy objects."""
    import sympy as sp

    funcs = {
        "sin": sp.sin,
        "cos": sp.cos,
        "tan": sp.tan,
        "exp": sp.exp,
        "log": sp.log,
        "sqrt": sp.sqrt,
        "sinh": sp.sinh,
        "cosh": sp.cosh,
        "tanh": sp.tanh,
        "asin": sp.asin,
        "acos": sp.acos,
        "atan": sp.atan,
        "atan2": sp.atan2,
        "abs": sp.Abs,
        "sign": sp.sign,
        "heaviside": lambda z: sp.Heaviside(z, sp.S.Half),
        "min": sp.Min,
        "max": sp.Max,
    }
    out = _build(tree, symbols, funcs, sp.pi)
    out = sp.sympify(out) if isinstance(out, (int, float)) else out
    if out.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise ExpressionError(f"{what}: {ast.unparse(tree)!r}: infinite or undefined for every value of its symbols")
    return out


def heaviside(z):
    """H(z) on CasADi expressions: 0 for z < 0, 1/2 at z = 0, 1 for z > 0 (SymPy's Heaviside(z, 1/2))."""
    import casadi as ca

    return ca.if_else(z > 0, 1.0, ca.if_else(z < 0, 0.0, 0.5))


def build_casadi(tree: ast.expr, symbols: Mapping[str, Any], what: str = "formula") -> Any:
    """The CasADi expression of a checked tree; ``symbols`` maps names to SX/MX objects."""
    import casadi as ca
    import numpy as np

    funcs = {
        "sin": ca.sin,
        "cos": ca.cos,
        "tan": ca.tan,
        "exp": ca.exp,
        "log": ca.log,
        "sqrt": ca.sqrt,
        "sinh": ca.sinh,
        "cosh": ca.cosh,
        "tanh": ca.tanh,
        "asin": ca.asin,
        "acos": ca.acos,
        "atan": ca.atan,
        "atan2": ca.atan2,
        "abs": ca.fabs,
        "sign": ca.sign,
        "heaviside": heaviside,
        "min": ca.fmin,
        "max": ca.fmax,
    }
    out = _build(tree, symbols, funcs, math.pi)
    out = ca.SX(out) if isinstance(out, (int, float)) else out
    if out.is_constant() and not np.all(np.isfinite(np.array(ca.DM(out)))):
        raise ExpressionError(f"{what}: {ast.unparse(tree)!r}: infinite or undefined for every value of its symbols")
    return out


def three_formulas(v: Any, where: str) -> tuple[str, str, str]:
    """A case file's list of three formulas (text, or numbers taken as text); :class:`CaseError` naming ``where``."""
    if not isinstance(v, (list, tuple)) or len(v) != 3:
        raise CaseError(f"{where} must be a list of three formulas, got {v!r}")
    out = []
    for x in v:
        if isinstance(x, bool) or not isinstance(x, (str, int, float)):
            raise CaseError(f"{where}: each entry must be a formula (text) or a number, got {x!r}")
        out.append(x if isinstance(x, str) else repr(float(x)))
    return (out[0], out[1], out[2])
