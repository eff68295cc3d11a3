"""The ordered table of runtime parameters of every generated model.

Physical parameters are inputs of the compiled functions, never constants baked into the C
code: one generated model per structure (basis and mode count) serves every needle. The
defaults are the reference needle of docs/reference-needle.md (18G x 200 mm, stainless
steel 304) with the seed paper's step load.

The order of a model's table (:meth:`needlegen.spec.ModelSpec.parameter_table`) is the order of
the parameter vector ``p`` of every compiled function: the shaft's geometry and material, the
damping, the standard loads' parameters, the hub, then the parameters of the model's own loads.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..errors import ParameterError

if TYPE_CHECKING:  # NumPy is imported where vectors are made (the command line starts without it)
    import numpy as np

__all__ = [
    "Parameter",
    "UNIFORM_SHAFT_PARAMETERS",
    "DAMPING_PARAMETERS",
    "HUB_PARAMETERS",
    "SECTION_NAMES",
    "ParameterTable",
    "segmented_shaft_parameters",
    "validate_physical",
    "param_range",
]


@dataclass(frozen=True)
class Parameter:
    """One runtime parameter: name, SI unit, default value and meaning."""

    name: str
    unit: str
    default: float
    doc: str


#: Geometry and material of a uniform shaft (the tube of the reference needle).
UNIFORM_SHAFT_PARAMETERS: tuple[Parameter, ...] = (
    Parameter("L", "m", 0.200, "free length of the shaft (clamp A to tip B)"),
    Parameter("Do", "m", 1.270e-3, "outer diameter of the tube"),
    Parameter("Di", "m", 0.840e-3, "inner diameter of the tube (0 for a solid rod)"),
    Parameter("E", "Pa", 193e9, "Young's modulus"),
    Parameter("nu", "-", 0.29, "Poisson's ratio (G = E / (2 (1 + nu)); used by torsion only)"),
    Parameter("rho", "kg/m^3", 8000.0, "density"),
)
#: Rayleigh damping of the elastic coordinates (every model).
DAMPING_PARAMETERS: tuple[Parameter, ...] = (
    Parameter("mu", "1/s", 5.0, "mass-proportional Rayleigh damping, C = mu M_ff + kappa K_ff"),
    Parameter("kappa", "s", 5.0e-5, "stiffness-proportional Rayleigh damping"),
)
#: The rigid hub (handle) at the clamp A (every model).
HUB_PARAMETERS: tuple[Parameter, ...] = (
    Parameter("m_h", "kg", 0.0, "mass of the rigid hub (handle) at the clamp A"),
    Parameter("Jh_x", "kg m^2", 0.0, "hub moment of inertia about the shaft axis x_f, at A"),
    Parameter("Jh_t", "kg m^2", 0.0, "hub moment of inertia about a transverse axis through A"),
)

#: The parameters that describe the shaft's section and material (one set per segment when segmented).
SECTION_NAMES = ("Do", "Di", "E", "nu", "rho")


def segmented_shaft_parameters(n_segments: int) -> list[Parameter]:
    """Geometry and material parameters of a needle made of ``n_segments`` segments, from the clamp A.

    L stays the free length; segment k (1-based) has its own section and material (``Do_k``,
    ``Di_k``, ``E_k``, ``nu_k``, ``rho_k``) and, except the last, its length ``len_k``; the last
    segment runs to the tip: len_S = L - sum(len_k). Defaults: the reference needle, equal lengths.
    """
    by_name = {p.name: p for p in UNIFORM_SHAFT_PARAMETERS}
    out = [by_name["L"]]
    L0 = by_name["L"].default
    for k in range(1, n_segments):
        out.append(Parameter(f"len_{k}", "m", L0 / n_segments, f"length of segment {k} (from the clamp A)"))
    for k in range(1, n_segments + 1):
        for nm in SECTION_NAMES:
            b = by_name[nm]
            out.append(Parameter(f"{nm}_{k}", b.unit, b.default, f"segment {k}: {b.doc}"))
    return out


class ParameterTable:
    """An ordered list of :class:`Parameter` with conversion between dicts and vectors."""

    def __init__(self, params: Sequence[Parameter]):
        names = [p.name for p in params]
        if len(set(names)) != len(names):
            raise ParameterError(f"duplicate parameter names in {names}")
        self.params: tuple[Parameter, ...] = tuple(params)
        self.names: tuple[str, ...] = tuple(names)
        self.index: dict[str, int] = {n: i for i, n in enumerate(names)}

    def __len__(self) -> int:
        return len(self.params)

    def defaults(self) -> dict[str, float]:
        return {p.name: p.default for p in self.params}

    def vector(self, values: Mapping[str, float] | None = None, **overrides: float) -> np.ndarray:
        """Parameter vector p (n_p,) in table order: defaults, then ``values``, then ``overrides``.

        Unknown names raise :class:`ParameterError`; the result is checked with
        :func:`validate_physical`.
        """
        merged = self.defaults()
        for source in (values or {}), overrides:
            for k, v in source.items():
                if k not in self.index:
                    raise ParameterError(f"unknown parameter {k!r}; this model has {', '.join(self.names)}")
                try:
                    merged[k] = float(v)
                except (TypeError, ValueError):
                    raise ParameterError(f"parameter {k!r} must be a number, got {v!r}") from None
        given = set(values or {}) | set(overrides)
        missing = [p.name for p in self.params if math.isnan(p.default) and p.name not in given]
        if missing:
            raise ParameterError(
                f"parameter(s) {', '.join(missing)} have no value (declared by a load, their values are run-time "
                "inputs): give them in the case's [params] or [loads.params.NAME] value, or as parameters"
            )
        validate_physical(merged)
        import numpy as np

        return np.array([merged[n] for n in self.names], dtype=float)

    def as_dict(self, p: Sequence[float] | np.ndarray) -> dict[str, float]:
        import numpy as np

        arr = np.asarray(p, dtype=float).ravel()
        if arr.size != len(self):
            raise ParameterError(f"parameter vector has {arr.size} entries, this model has {len(self)}")
        return {n: float(v) for n, v in zip(self.names, arr)}

    def to_json(self) -> list[dict]:
        """Rows of name, unit, default (null for a parameter without one) and doc."""
        return [
            {"name": p.name, "unit": p.unit, "default": p.default if math.isfinite(p.default) else None, "doc": p.doc}
            for p in self.params
        ]

    @classmethod
    def from_json(cls, rows: Sequence[Mapping]) -> ParameterTable:
        return cls(
            [
                Parameter(r["name"], r["unit"], math.nan if r["default"] is None else float(r["default"]), r["doc"])
                for r in rows
            ]
        )

    def with_values(self, values: Mapping[str, float], doc: Mapping[str, str] | None = None) -> ParameterTable:
        """The table with new defaults (and docs) for some parameters (the values a spec or case declares)."""
        doc = doc or {}
        return ParameterTable(
            [
                Parameter(p.name, p.unit, float(values.get(p.name, p.default)), doc.get(p.name, p.doc) or p.doc)
                for p in self.params
            ]
        )


def validate_physical(values: Mapping[str, float]) -> None:
    """Raise :class:`ParameterError` for non-physical values of the base parameters."""
    for k, v in values.items():
        if not math.isfinite(v):
            raise ParameterError(f"parameter {k!r} = {v} is not finite")

    def need(cond: bool, msg: str) -> None:
        if not cond:
            raise ParameterError(msg)

    def g(name: str) -> float:
        return values[name]

    segments = sorted({int(k[3:]) for k in values if k.startswith("Do_") and k[3:].isdigit()})
    for j in segments:  # a segmented needle: check each segment like the uniform one
        sub = {nm: values[f"{nm}_{j}"] for nm in SECTION_NAMES if f"{nm}_{j}" in values}
        try:
            validate_physical(sub)
        except ParameterError as exc:
            names = ", ".join(f"{nm}_{j}" for nm in sub)
            raise ParameterError(f"segment {j}: {exc} (parameters {names})") from None
    lens = [v for k, v in values.items() if k.startswith("len_")]
    for k, v in values.items():
        if k.startswith("len_"):
            need(v > 0, f"segment length {k} must be > 0 m, got {v}")
    if lens and "L" in values:
        need(
            sum(lens) < g("L"),
            f"the segment lengths len_k add up to {sum(lens)} m, which leaves no last segment within L = {g('L')} m",
        )
    if "L" in values:
        need(g("L") > 0, f"length L must be > 0 m, got {g('L')}")
    if "Do" in values:
        need(g("Do") > 0, f"outer diameter Do must be > 0 m, got {g('Do')}")
    if "Di" in values:
        need(g("Di") >= 0, f"inner diameter Di must be >= 0 m (0 for a solid rod), got {g('Di')}")
    if "Do" in values and "Di" in values:
        need(
            g("Di") < g("Do"),
            f"inner diameter Di = {g('Di')} m must be smaller than outer diameter Do = {g('Do')} m",
        )
    if "E" in values:
        need(g("E") > 0, f"Young's modulus E must be > 0 Pa, got {g('E')}")
    if "rho" in values:
        need(g("rho") > 0, f"density rho must be > 0 kg/m^3, got {g('rho')}")
    if "nu" in values:
        need(-1.0 < g("nu") < 0.5, f"Poisson's ratio nu must lie in (-1, 0.5), got {g('nu')}")
    if "bevel_angle" in values:
        need(
            0.0 < g("bevel_angle") <= math.pi / 2,
            f"bevel_angle must lie in (0, pi/2] rad (the face's angle to the shaft axis), got {g('bevel_angle')}",
        )
    for k in ("mu", "kappa", "m_h", "Jh_x", "Jh_t"):
        if k in values:
            need(g(k) >= 0, f"{k} must be >= 0, got {g(k)}")


#: the range of each parameter :func:`validate_physical` checks on its own: (low, high, low open,
#: high open); a name ``<base>_<k>`` of a segment takes its base's
_RANGES: dict[str, tuple[float, float, bool, bool]] = {
    "L": (0.0, math.inf, True, True),
    "Do": (0.0, math.inf, True, True),
    "Di": (0.0, math.inf, False, True),
    "E": (0.0, math.inf, True, True),
    "rho": (0.0, math.inf, True, True),
    "nu": (-1.0, 0.5, True, True),
    "bevel_angle": (0.0, math.pi / 2, True, False),
    "len": (0.0, math.inf, True, True),
    **{k: (0.0, math.inf, False, True) for k in ("mu", "kappa", "m_h", "Jh_x", "Jh_t")},
}


def param_range(name: str) -> tuple[float, float, bool, bool]:
    """The range :func:`validate_physical` allows parameter ``name`` on its own, as (low, high, low
    open, high open); (-inf, inf, True, True) for a parameter it does not check (only finiteness).
    Checks that need two parameters (Di < Do, the segment lengths within L) are not ranges. The
    exported C runtime checks these ranges (:mod:`needlegen.embed`); a test holds them to
    :func:`validate_physical`."""
    base = name
    head, _, tail = name.rpartition("_")
    if tail.isdigit() and (head in SECTION_NAMES or head == "len"):
        base = head
    return _RANGES.get(base, (-math.inf, math.inf, True, True))
