"""The shaft plugin interface: what a discretisation of the flexible shaft owns.

A shaft plugin is a subclass of :class:`Shaft` registered under its ``name``
(:func:`needlegen.shafts.register_shaft`). It owns

- its options (:class:`Option`: name, default, range, help; the CLI flags are made from them)
  and their validation, its model-id stem and its ``needlegen`` command-line arguments;
- its runtime parameters (geometry, sections, materials; :meth:`Shaft.parameters`);
- its coordinates: how many (:attr:`Shaft.n_elastic`), their names and the mode family each
  belongs to (bending-y, bending-z, axial, torsion), which the modal analysis uses;
- its symbolic basis (:meth:`Shaft.basis`: the shape field Phi, the section rotations Theta, the
  inertia shape invariants and the stiffness, in SymPy; see
  :class:`needlegen.symbolic.basis.ShaftBasis`), imported only when a model is derived, so that
  the runtime never imports SymPy;
- its choice of linear solver for the step's Newton matrix and whether its large matrix outputs
  are stored sparse.

Nothing outside the plugin tests which shaft it has: the spec, the derivation, the code
generation, the runtime, the CLI and the benchmark ask the plugin.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from ..errors import SpecError
from ..spec.parameters import UNIFORM_SHAFT_PARAMETERS, Parameter

if TYPE_CHECKING:
    from ..symbolic.basis import ShaftBasis

__all__ = ["FAMILIES", "Option", "Shaft"]

#: Mode families a coordinate can belong to (the closed forms of :mod:`needlegen.runtime.modal`).
FAMILIES = ("bending-y", "bending-z", "axial", "torsion")


@dataclass(frozen=True)
class Option:
    """One option of a shaft: a whole number in [low, high], a flag (bool) or a tuple of counts.

    ``size`` marks the count option (modes, elements): ``needlegen generate`` takes several values
    of it, one model each. ``cli=False`` keeps an option out of the command line (Python and case
    files only).
    """

    name: str
    default: Any
    help: str
    low: int = 1
    high: int | None = None
    size: bool = False
    cli: bool = True

    @property
    def kind(self) -> type:
        return type(self.default)

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")

    def check(self, value: Any, shaft: str) -> Any:
        """The validated value (ints, bools and tuples of ints), else :class:`SpecError` naming the fix."""
        where = f"{shaft}: {self.name}"
        if self.kind is bool:
            if not isinstance(value, bool):
                raise SpecError(f"{where} must be True or False, got {value!r}")
            return value
        if self.kind is int:
            if isinstance(value, bool) or not isinstance(value, int):
                raise SpecError(f"{where} must be a whole number, got {value!r}")
            if value < self.low or (self.high is not None and value > self.high):
                top = f"{self.high}" if self.high is not None else "any larger number"
                raise SpecError(f"{self.name} = {value} is out of range: choose {self.low} to {top} ({self.help})")
            return value
        if self.kind is tuple:
            try:
                items = tuple(value)
            except TypeError:
                raise SpecError(f"{where} must be a list of whole numbers, got {value!r}") from None
            if any(isinstance(n, bool) or not isinstance(n, int) or n < self.low for n in items):
                raise SpecError(f"{where} must be whole numbers >= {self.low}, got {list(items)}")
            return items
        raise SpecError(f"{where}: unsupported option type {self.kind.__name__}")  # pragma: no cover


class Shaft:
    """A discretisation of the flexible shaft (a plugin). Instances are immutable and hashable.

    Subclasses set :attr:`name`, :attr:`title`, :attr:`options` and :attr:`id_format` and implement
    :attr:`n_elastic`, :meth:`coordinate_names`, :meth:`coordinate_families` and :meth:`basis`.
    """

    #: basis name (``ModelSpec(basis=...)``, ``--basis``)
    name: ClassVar[str] = ""
    #: one line for help texts
    title: ClassVar[str] = ""
    options: ClassVar[tuple[Option, ...]] = ()
    #: model-id stem, formatted with the option values (``"ritz-n{modes:02d}"``)
    id_format: ClassVar[str] = ""
    #: matrix outputs (Jacobians, elastic and full-system matrices) stored sparse in the C
    sparse_matrices: ClassVar[bool] = False
    #: counts ``needlegen bench --basis NAME`` tabulates by default
    bench_sizes: ClassVar[tuple[int, ...]] = (2, 4, 8)
    #: the shaft's equations are geometrically exact (large rotations): the stiffening of axial
    #: loads and spin is in them, and ``ModelSpec(stiffening=True)`` is refused as redundant
    geometrically_exact: ClassVar[bool] = False
    #: the largest change of a coordinate in one Newton update of a static solve (None: no limit);
    #: a geometrically exact shaft's first update under a large load would overshoot its rotations
    newton_step_limit: ClassVar[float | None] = None

    def __init__(self, **values: Any) -> None:
        known = {o.name: o for o in self.options}
        for k in values:
            if k not in known:
                raise SpecError(f"{k!r} is not an option of basis {self.name!r} (its options: {', '.join(known)})")
        vals = {o.name: o.check(values.get(o.name, o.default), self.name) for o in self.options}
        object.__setattr__(self, "_values", vals)
        self.check()

    # ------------------------------------------------------------------ value object
    def __getattr__(self, name: str) -> Any:
        vals = self.__dict__.get("_values", {})
        if name in vals:
            return vals[name]
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable; use .replace({name}=...)")

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Shaft) and type(other) is type(self) and other.values == self.values

    def __reduce__(self):  # copy and pickle by the option values
        return (_rebuild, (type(self), self.values))

    def __hash__(self) -> int:
        return hash((self.name, tuple(self._values.items())))

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self._values.items())
        return f"{type(self).__name__}({args})"

    @property
    def values(self) -> dict[str, Any]:
        """The option values, in declaration order."""
        return dict(self._values)

    def replace(self, **changes: Any) -> Shaft:
        return type(self)(**{**self._values, **changes})

    def check(self) -> None:
        """Checks across options (override); raise :class:`SpecError` naming the fix."""

    # ------------------------------------------------------------------ identity
    def to_json(self) -> dict[str, Any]:
        """The option values as JSON (tuples as lists), in declaration order."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in self._values.items()}

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> Shaft:
        kw = {}
        for o in cls.options:
            if o.name in d:
                v = d[o.name]
                kw[o.name] = tuple(v) if o.kind is tuple else v
        return cls(**kw)

    @classmethod
    def size_option(cls) -> Option:
        return next(o for o in cls.options if o.size)

    @property
    def size(self) -> int:
        """The value of the count option (modes per plane, elements)."""
        return int(self._values[self.size_option().name])

    def minimal(self) -> Shaft:
        """The shaft with only the count option set (the one whose models carry no hash suffix)."""
        return type(self)(**{self.size_option().name: self.size})

    @property
    def id_stem(self) -> str:
        return self.id_format.format(**self._values)

    @property
    def cli_args(self) -> str:
        """The ``needlegen generate`` options of this shaft (for messages)."""
        out = [f"--basis {self.name}"]
        for o in self.options:
            v = self._values[o.name]
            if not o.cli or (v == o.default and not o.size):
                continue
            out.append(o.flag if o.kind is bool else f"{o.flag} {v}")
        return " ".join(out)

    def describe(self) -> str:
        """A few words for messages and repr (override)."""
        return f"{self.size_option().name} = {self.size}"

    # ------------------------------------------------------------------ the model it makes
    @property
    def n_elastic(self) -> int:  # pragma: no cover - abstract
        raise NotImplementedError

    def parameters(self) -> list[Parameter]:
        """Runtime parameters of the shaft's geometry and material (default: the uniform tube)."""
        return list(UNIFORM_SHAFT_PARAMETERS)

    def coordinate_names(self) -> list[str]:  # pragma: no cover - abstract
        """A name with its unit for every elastic coordinate, in order."""
        raise NotImplementedError

    def coordinate_families(self) -> list[str]:  # pragma: no cover - abstract
        """The mode family (one of :data:`FAMILIES`) of every elastic coordinate."""
        raise NotImplementedError

    def layout(self) -> dict[str, Any]:
        """Fields of the model layout in the metadata (default: the option values)."""
        return self.to_json()

    def linear_solver(self, newton_nnz: int) -> str:
        """Linear solver of the step's Newton update given the non-zeros of its matrix (``linear_solver="auto"``).

        "symbolic": CasADi's sparse symbolic QR, small for block-structured matrices; "lu": the
        symbolic banded LU (:func:`needlegen.codegen.linalg.lu_solve`), for banded matrices; "qr": a
        generated sparse QR routine, for dense matrices, which would expand into O(nf^3)
        instructions symbolically.
        """
        nf = self.n_elastic
        return "symbolic" if (newton_nnz <= 4 * nf or nf <= 8) else "qr"

    def basis(self, symbolic_invariants: bool = False) -> ShaftBasis:  # pragma: no cover - abstract
        """The SymPy basis of this shaft (imports SymPy)."""
        raise NotImplementedError

    def state_problem(self, q) -> str:
        """Why the coordinates q are outside what the shaft's equations hold ("" when they are fine; override)."""
        return ""

    def equations_notes(self, symbol_values: Mapping[Any, float]) -> list[str]:
        """Comment lines for ``needlegen equations`` explaining the coordinates (override)."""
        return [f"# q0..q{self.n_elastic - 1}: " + ", ".join(self.coordinate_names())]


def _rebuild(cls: type[Shaft], values: dict[str, Any]) -> Shaft:
    return cls(**values)
