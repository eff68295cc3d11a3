"""Checks of the TOML tables of case and study files: known keys and finite numbers.

Each fault is a :class:`~needlegen.errors.CaseError` naming where it is (the file and table) and
what is allowed, so that a bad file gives one clear line.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import CaseError

__all__ = ["check_keys", "finite_number", "short"]


def short(v: Any) -> str:
    """repr of a value, cut to a readable length for a message."""
    try:
        r = repr(v)
    except ValueError:  # an integer of more digits than Python converts to text
        return "a number of thousands of digits"
    return r if len(r) <= 60 else r[:57] + "..."


def check_keys(d: Any, allowed: set[str], where: str) -> dict:
    """``d`` itself, checked to be a table with keys among ``allowed``."""
    if not isinstance(d, dict):
        raise CaseError(f"{where} must be a table ({', '.join(sorted(allowed))})")
    extra = sorted(set(d) - allowed)
    if extra:
        raise CaseError(f"{where}: unknown key(s) {', '.join(extra)}; allowed: {', '.join(sorted(allowed))}")
    return d


def finite_number(v: Any, where: str, low: float | None = None, strict: bool = False) -> float:
    """``v`` as a finite float, at least ``low`` (above it with ``strict``) when given."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise CaseError(f"{where} must be a number, got {short(v)}")
    try:
        x = float(v)
    except OverflowError:
        raise CaseError(f"{where} = {short(v)} is too large") from None
    if not math.isfinite(x):
        raise CaseError(f"{where} must be a finite number, got {x}")
    if low is not None and (x <= low if strict else x < low):
        raise CaseError(f"{where} must be {'>' if strict else '>='} {low:g}, got {x:g}")
    return x
