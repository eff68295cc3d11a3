"""Needle presets (gauge, material) and section properties.

Source of the values: docs/reference-needle.md (the defaults
of :mod:`needlegen.spec.parameters`). Section of a hollow round tube, outer diameter Do [m], inner Di [m]:

    A = pi/4 (Do^2 - Di^2)      [m^2]
    I = pi/64 (Do^4 - Di^4)     [m^4]   (both bending planes)
    J = 2 I                      [m^4]   (polar moment)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["GAUGES", "MATERIALS", "Section", "section", "needle_parameters"]

#: Gauge -> (outer diameter, inner diameter) [m], regular wall.
GAUGES: dict[str, tuple[float, float]] = {
    "18G": (1.270e-3, 0.840e-3),
    "17G": (1.473e-3, 1.067e-3),
    "16G": (1.651e-3, 1.194e-3),
}

#: Material -> (Young's modulus E [Pa], Poisson's ratio nu [-], density rho [kg/m^3]).
MATERIALS: dict[str, tuple[float, float, float]] = {
    "steel304": (193e9, 0.29, 8000.0),
    "nitinol": (75e9, 0.33, 6450.0),
}


@dataclass(frozen=True)
class Section:
    """Cross-section properties of a hollow round tube (SI units)."""

    A: float  #: area [m^2]
    I: float  #: second moment of area about a transverse axis [m^4]  # noqa: E741
    J: float  #: polar second moment [m^4]


def section(Do: float, Di: float) -> Section:
    """Section of a tube with outer diameter ``Do`` [m] and inner diameter ``Di`` [m]."""
    A = math.pi / 4.0 * (Do**2 - Di**2)
    I = math.pi / 64.0 * (Do**4 - Di**4)  # noqa: E741
    return Section(A=A, I=I, J=2.0 * I)


def needle_parameters(gauge: str = "18G", material: str = "steel304", length: float = 0.2) -> dict[str, float]:
    """Parameter values (names of :mod:`needlegen.spec.parameters`) for a preset needle."""
    from ..errors import ParameterError

    if gauge not in GAUGES:
        raise ParameterError(f"unknown gauge {gauge!r}; choose one of {sorted(GAUGES)}")
    if material not in MATERIALS:
        raise ParameterError(f"unknown material {material!r}; choose one of {sorted(MATERIALS)}")
    Do, Di = GAUGES[gauge]
    E, nu, rho = MATERIALS[material]
    return {"L": float(length), "Do": Do, "Di": Di, "E": E, "nu": nu, "rho": rho}
