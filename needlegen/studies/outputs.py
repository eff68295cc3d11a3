"""The summaries a study keeps of each run: named physical ones and functions of an output column.

Named (SI units):

- ``peak_force`` [N]: max over t of |F(t)|, the reaction force at the handle;
- ``peak_moment`` [N m]: max over t of |M(t)|;
- ``final_deflection`` [m]: |tip(t_end)|, the magnitude of the tip's elastic displacement;
- ``max_deflection`` [m]: max over t of |tip(t)|.

Functions of one output column c (Fx .. tip_z, or a load's output), in c's unit:
``max(c)``, ``min(c)``, ``max_abs(c)``, ``final(c)``, ``mean(c)`` (over the output samples),
``rms(c)``. (Insertion summaries, such as depth and puncture time, come with the tissue model.)
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import TYPE_CHECKING

from ..errors import CaseError

if TYPE_CHECKING:
    import numpy as np

    from ..results.result import SimulationResult

__all__ = ["NAMED", "FUNCTIONS", "check_summary", "summarise", "unit_of"]

COLUMNS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz", "tip_x", "tip_y", "tip_z")
NAMED: dict[str, str] = {
    "peak_force": "N",
    "peak_moment": "N m",
    "final_deflection": "m",
    "max_deflection": "m",
}
FUNCTIONS = ("max", "min", "max_abs", "final", "mean", "rms")
_CALL = re.compile(r"^(max|min|max_abs|final|mean|rms)\(([A-Za-z_][A-Za-z0-9_]*)\)$")


def check_summary(name: str, where: str, columns: tuple[str, ...] | None = None) -> None:
    """Refuse a summary that is not one of the named ones or f(column) (with ``columns``: of one of
    them; without, the column is checked against the model later)."""
    if name in NAMED:
        return
    m = _CALL.match(name)
    if m is None:
        raise CaseError(
            f"{where}: unknown summary {name!r}; use {', '.join(NAMED)} or f(column) with f in {', '.join(FUNCTIONS)}"
        )
    if columns is not None and m.group(2) not in columns:
        raise CaseError(f"{where}: {name!r}: {m.group(2)!r} is not an output column ({', '.join(columns)})")


def unit_of(name: str) -> str:
    if name in NAMED:
        return NAMED[name]
    m = _CALL.match(name)
    col = m.group(2) if m else ""
    return "N" if col.startswith("F") else "N m" if col.startswith("M") else "m" if col.startswith("tip") else ""


def _norm(a: np.ndarray) -> np.ndarray:
    import numpy as np

    return np.sqrt(np.sum(a * a, axis=1))


def summarise(res: SimulationResult, names: tuple[str, ...]) -> list[float]:
    """The summaries ``names`` of one run."""
    import numpy as np

    named: dict[str, Callable[[], float]] = {
        "peak_force": lambda: float(np.max(_norm(res.F))),
        "peak_moment": lambda: float(np.max(_norm(res.M))),
        "final_deflection": lambda: float(_norm(res.tip[-1:])[0]),
        "max_deflection": lambda: float(np.max(_norm(res.tip))),
    }
    out = []
    for name in names:
        if name in named:
            out.append(named[name]())
            continue
        m = _CALL.match(name)
        assert m is not None  # checked when the study was parsed
        f, c = m.group(1), res.column(m.group(2))
        if f == "max":
            value = np.max(c)
        elif f == "min":
            value = np.min(c)
        elif f == "max_abs":
            value = np.max(np.abs(c))
        elif f == "final":
            value = c[-1]
        elif f == "mean":
            value = np.mean(c)
        else:  # rms
            value = np.sqrt(np.mean(c * c))
        out.append(float(value))
    return out
