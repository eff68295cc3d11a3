"""What to generate: the structure of a model (basis, mode count, compiled-in loads).

A :class:`ModelSpec` is everything that changes the generated code. Physical parameters are not
part of it (they are runtime inputs). Its canonical JSON gives the model id and the hash used to
detect stale generated models.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field

from .errors import SpecError
from .expressions import FUNCTIONS
from .params import BASE_PARAMETERS, Parameter, ParameterTable, segmented_parameters

__all__ = [
    "BASES",
    "MAX_MODES",
    "MAX_ELEMENTS",
    "LOAD_SYMBOLS",
    "PointLoad",
    "DistributedLoad",
    "ModelSpec",
]

BASES = ("ritz", "fem")
MAX_MODES = 40
MAX_ELEMENTS = 64
FRAMES = ("f", "F")

#: Symbols a load formula may use besides the parameter names (see README, "Loads").
LOAD_SYMBOLS: dict[str, str] = {
    "t": "time [s]",
    "x": "arc coordinate of the loaded point along the undeformed shaft [m] (x = L at the tip)",
    "px": "position of the loaded point in F, x [m]",
    "py": "position in F, y [m]",
    "pz": "position in F, z [m]",
    "vx": "absolute velocity of the loaded point in F, x [m/s]",
    "vy": "absolute velocity in F, y [m/s]",
    "vz": "absolute velocity in F, z [m/s]",
    "ux": "position of the loaded point relative to the clamp A, in f, x [m]",
    "uy": "the same, y [m] (the elastic deflection along y_f)",
    "uz": "the same, z [m] (the elastic deflection along z_f)",
    "dux": "velocity of the loaded point relative to the floating frame, in f, x [m/s]",
    "duy": "the same, y [m/s]",
    "duz": "the same, z [m/s]",
}

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
#: Names of the derivation's own symbols (states, base kinematics, shape invariants): not for parameters.
_RESERVED = re.compile(r"^(t|x|pi|A_s|I_s|(q|qd|qdd|R|Rd|Rdd|w|al|u|psi|a|b|beta)\d+|A\d\d)$")
#: Per-segment parameter names of a segmented FEM needle (k = 1..S): also not for custom parameters.
_SEGMENT = re.compile(r"^(len|Do|Di|E|nu|rho)_\d+$")


@dataclass(frozen=True)
class PointLoad:
    """A force at the tip B: three formulas [N] of the load symbols, components in ``frame``."""

    force: tuple[str, str, str]
    frame: str = "f"

    def to_json(self) -> dict:
        return {"force": list(self.force), "frame": self.frame}


@dataclass(frozen=True)
class DistributedLoad:
    """A force per unit length along the shaft: three formulas [N/m], components in ``frame``."""

    force: tuple[str, str, str]
    frame: str = "f"

    def to_json(self) -> dict:
        return {"force": list(self.force), "frame": self.frame}


@dataclass(frozen=True)
class ModelSpec:
    """The structure of a generated model.

    ``basis="ritz"``: ``modes`` orthonormal cantilever modes per bending plane (nf = 2 modes).
    ``basis="fem"``: ``elements`` 3D Euler-Bernoulli frame elements (nf = 6 elements: axial,
    two bending planes with slopes, torsion), grouped into ``segments`` (element counts per
    segment from the clamp; empty: one uniform segment) whose sections and materials are runtime
    parameters; ``rotary_inertia`` adds the rotary inertia of the bending slopes (Rayleigh beam).

    Every model holds the standard loads (the paper's tip step F_B^f = [0, 0, F_B H(t - t_B)],
    gravity g in F, and a runtime tip-force input u in F); ``tip_loads`` and
    ``distributed_loads`` add compiled-in formulas, whose own parameters are ``extra_params``.
    """

    basis: str = "ritz"
    modes: int = 4
    elements: int = 0
    segments: tuple[int, ...] = ()
    rotary_inertia: bool = False
    tip_loads: tuple[PointLoad, ...] = ()
    distributed_loads: tuple[DistributedLoad, ...] = ()
    extra_params: tuple[Parameter, ...] = ()
    batch_steps: int = 1000
    newton_iterations: int = 0  #: 0: 1 when the elastic equations are linear, else 4
    quadrature_points: int = 0  #: 0: automatic (distributed loads)
    linear_solver: str = "auto"  #: Newton update: "symbolic" (expanded sparse QR), "qr" (generated routine), "auto"
    #: K > 0 adds the forward-sensitivity step for K directions and the adjoint step (sensitivity models)
    sensitivity_directions: int = 0
    _checked: bool = field(default=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.validate()

    # ------------------------------------------------------------------ validation
    def validate(self) -> None:
        if self.basis not in BASES:
            raise SpecError(f"unknown basis {self.basis!r}; available: {', '.join(BASES)}")
        if self.basis == "ritz":
            if isinstance(self.modes, bool) or not isinstance(self.modes, int):
                raise SpecError(f"modes must be a whole number, got {self.modes!r}")
            if not 1 <= self.modes <= MAX_MODES:
                raise SpecError(
                    f"modes = {self.modes} is out of range: choose 1 to {MAX_MODES} modes per bending plane"
                )
            if self.elements or self.segments or self.rotary_inertia:
                raise SpecError("elements, segments and rotary_inertia belong to basis 'fem'; use basis='fem'")
        else:
            if isinstance(self.elements, bool) or not isinstance(self.elements, int):
                raise SpecError(f"elements must be a whole number, got {self.elements!r}")
            if not 1 <= self.elements <= MAX_ELEMENTS:
                raise SpecError(
                    f"elements = {self.elements} is out of range: choose 1 to {MAX_ELEMENTS} finite elements"
                )
            if self.segments:
                if any(isinstance(n, bool) or not isinstance(n, int) or n < 1 for n in self.segments):
                    raise SpecError(f"segments must be element counts >= 1, got {list(self.segments)}")
                if sum(self.segments) != self.elements:
                    raise SpecError(
                        f"segments {list(self.segments)} hold {sum(self.segments)} elements, "
                        f"but elements = {self.elements}; make them add up"
                    )
        if not 1 <= self.batch_steps <= 100_000:
            raise SpecError(f"batch_steps = {self.batch_steps} must lie in 1..100000")
        if not 0 <= self.newton_iterations <= 20:
            raise SpecError(f"newton_iterations = {self.newton_iterations} must lie in 0..20")
        if self.linear_solver not in ("auto", "symbolic", "lu", "qr"):
            raise SpecError(
                f"linear_solver must be 'auto', 'symbolic', 'lu' or 'qr', got {self.linear_solver!r}"
            )
        if not 0 <= self.sensitivity_directions <= 64:
            raise SpecError(f"sensitivity_directions = {self.sensitivity_directions} must lie in 0..64")
        if not 0 <= self.quadrature_points <= 400:
            raise SpecError(f"quadrature_points = {self.quadrature_points} must lie in 0..400")
        base = {p.name for p in BASE_PARAMETERS}
        for p in self.extra_params:
            if not _NAME.match(p.name):
                raise SpecError(f"parameter name {p.name!r} is not a valid identifier")
            if (
                p.name in base
                or p.name in LOAD_SYMBOLS
                or _RESERVED.match(p.name)
                or _SEGMENT.match(p.name)
                or p.name in FUNCTIONS
            ):
                raise SpecError(f"parameter name {p.name!r} is already taken by needlegen; choose another name")
        self.parameter_table()
        for load in (*self.tip_loads, *self.distributed_loads):
            if load.frame not in FRAMES:
                raise SpecError(f"load frame must be 'f' (floating) or 'F' (inertial), got {load.frame!r}")
            if len(load.force) != 3:
                raise SpecError("a load needs three force components")
            from .expressions import parse

            for k, text in enumerate(load.force):
                parse(text, self.load_symbols(), what=f"load component {'xyz'[k]}")

    def load_symbols(self) -> set[str]:
        return set(LOAD_SYMBOLS) | set(self.parameter_table().names)

    # ------------------------------------------------------------------ derived
    @property
    def n_elastic(self) -> int:
        """Number of elastic coordinates: 2 modes (ritz) or 6 elements (fem)."""
        return 2 * self.modes if self.basis == "ritz" else 6 * self.elements

    @property
    def size(self) -> int:
        """Modes per plane (ritz) or elements (fem)."""
        return self.modes if self.basis == "ritz" else self.elements

    @property
    def n_segments(self) -> int:
        return len(self.segments) if self.segments else 1

    def shaft(self) -> dict:
        """The discretisation fields (basis and its size options), as keyword arguments."""
        if self.basis == "ritz":
            return {"basis": "ritz", "modes": self.modes}
        return {
            "basis": "fem",
            "elements": self.elements,
            "segments": self.segments,
            "rotary_inertia": self.rotary_inertia,
        }

    @property
    def cli_args(self) -> str:
        """The ``needlegen generate`` options of this structure (for messages)."""
        if self.basis == "ritz":
            return f"--modes {self.modes}"
        return f"--basis fem --elements {self.elements}"

    @property
    def custom_loads(self) -> bool:
        return bool(self.tip_loads or self.distributed_loads)

    def parameter_table(self) -> ParameterTable:
        base = list(BASE_PARAMETERS) if self.n_segments == 1 else segmented_parameters(self.n_segments)
        return ParameterTable(base + list(self.extra_params))

    def to_json(self) -> dict:
        size = (
            {"modes": self.modes}
            if self.basis == "ritz"
            else {"elements": self.elements, "segments": list(self.segments), "rotary_inertia": self.rotary_inertia}
        )
        return {
            "basis": self.basis,
            **size,
            "tip_loads": [ld.to_json() for ld in self.tip_loads],
            "distributed_loads": [ld.to_json() for ld in self.distributed_loads],
            "extra_params": [
                {"name": p.name, "unit": p.unit, "default": p.default, "doc": p.doc} for p in self.extra_params
            ],
            "batch_steps": self.batch_steps,
            "newton_iterations": self.newton_iterations,
            "quadrature_points": self.quadrature_points,
            "linear_solver": self.linear_solver,
            **({"sensitivity_directions": self.sensitivity_directions} if self.sensitivity_directions else {}),
        }

    @classmethod
    def from_json(cls, d: dict) -> ModelSpec:
        try:
            fem = d["basis"] == "fem"
            return cls(
                basis=d["basis"],
                modes=4 if fem else int(d["modes"]),
                elements=int(d["elements"]) if fem else 0,
                segments=tuple(int(n) for n in d.get("segments", ())),
                rotary_inertia=bool(d.get("rotary_inertia", False)),
                tip_loads=tuple(PointLoad(tuple(x["force"]), x["frame"]) for x in d.get("tip_loads", [])),
                distributed_loads=tuple(
                    DistributedLoad(tuple(x["force"]), x["frame"]) for x in d.get("distributed_loads", [])
                ),
                extra_params=tuple(
                    Parameter(x["name"], x["unit"], float(x["default"]), x["doc"]) for x in d.get("extra_params", [])
                ),
                batch_steps=int(d.get("batch_steps", 1000)),
                newton_iterations=int(d.get("newton_iterations", 0)),
                quadrature_points=int(d.get("quadrature_points", 0)),
                linear_solver=str(d.get("linear_solver", "auto")),
                sensitivity_directions=int(d.get("sensitivity_directions", 0)),
            )
        except (KeyError, TypeError) as exc:
            raise SpecError(f"malformed model spec: {exc}") from None

    def structure_key(self) -> str:
        """What a case must agree with: basis, modes and the compiled-in loads (not solver options)."""
        d = self.to_json()
        keep = ("basis", "modes", "elements", "segments", "rotary_inertia", "tip_loads", "distributed_loads")
        keep += ("extra_params",)
        return json.dumps({k: d[k] for k in keep if k in d}, sort_keys=True, separators=(",", ":"))

    def canonical(self) -> str:
        return json.dumps(self.to_json(), sort_keys=True, separators=(",", ":"))

    def spec_hash(self) -> str:
        return hashlib.sha256(self.canonical().encode()).hexdigest()

    @property
    def model_id(self) -> str:
        """Folder name of the model: ``ritz-n04`` or ``fem-e16``, with a hash suffix for custom structure."""
        if self.basis == "ritz":
            base = f"ritz-n{self.modes:02d}"
            default = ModelSpec(basis="ritz", modes=self.modes)
        else:
            base = f"fem-e{self.elements:02d}"
            default = ModelSpec(basis="fem", elements=self.elements)
        if self.canonical() != default.canonical():
            base += "-" + self.spec_hash()[:10]
        return base
