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
from .params import BASE_PARAMETERS, Parameter, ParameterTable

__all__ = [
    "BASES",
    "MAX_MODES",
    "LOAD_SYMBOLS",
    "PointLoad",
    "DistributedLoad",
    "ModelSpec",
]

BASES = ("ritz",)
MAX_MODES = 40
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

    Every model holds the standard loads (the paper's tip step F_B^f = [0, 0, F_B H(t - t_B)],
    gravity g in F, and a runtime tip-force input u in F); ``tip_loads`` and
    ``distributed_loads`` add compiled-in formulas, whose own parameters are ``extra_params``.
    """

    basis: str = "ritz"
    modes: int = 4
    tip_loads: tuple[PointLoad, ...] = ()
    distributed_loads: tuple[DistributedLoad, ...] = ()
    extra_params: tuple[Parameter, ...] = ()
    batch_steps: int = 1000
    newton_iterations: int = 0  #: 0: 1 when the elastic equations are linear, else 4
    quadrature_points: int = 0  #: 0: automatic (distributed loads)
    linear_solver: str = "auto"  #: Newton update: "symbolic" (expanded sparse QR), "qr" (generated routine), "auto"
    _checked: bool = field(default=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.validate()

    # ------------------------------------------------------------------ validation
    def validate(self) -> None:
        if self.basis not in BASES:
            raise SpecError(f"unknown basis {self.basis!r}; available: {', '.join(BASES)}")
        if isinstance(self.modes, bool) or not isinstance(self.modes, int):
            raise SpecError(f"modes must be a whole number, got {self.modes!r}")
        if not 1 <= self.modes <= MAX_MODES:
            raise SpecError(f"modes = {self.modes} is out of range: choose 1 to {MAX_MODES} modes per bending plane")
        if not 1 <= self.batch_steps <= 100_000:
            raise SpecError(f"batch_steps = {self.batch_steps} must lie in 1..100000")
        if not 0 <= self.newton_iterations <= 20:
            raise SpecError(f"newton_iterations = {self.newton_iterations} must lie in 0..20")
        if self.linear_solver not in ("auto", "symbolic", "qr"):
            raise SpecError(f"linear_solver must be 'auto', 'symbolic' or 'qr', got {self.linear_solver!r}")
        if not 0 <= self.quadrature_points <= 400:
            raise SpecError(f"quadrature_points = {self.quadrature_points} must lie in 0..400")
        base = {p.name for p in BASE_PARAMETERS}
        for p in self.extra_params:
            if not _NAME.match(p.name):
                raise SpecError(f"parameter name {p.name!r} is not a valid identifier")
            if p.name in base or p.name in LOAD_SYMBOLS or _RESERVED.match(p.name) or p.name in FUNCTIONS:
                raise SpecError(f"parameter name {p.name!r} is already taken by needlegen; choose another name")
        ParameterTable(list(BASE_PARAMETERS) + list(self.extra_params))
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
        """Number of elastic coordinates (modes per plane, two bending planes)."""
        return 2 * self.modes

    @property
    def custom_loads(self) -> bool:
        return bool(self.tip_loads or self.distributed_loads)

    def parameter_table(self) -> ParameterTable:
        return ParameterTable(list(BASE_PARAMETERS) + list(self.extra_params))

    def to_json(self) -> dict:
        return {
            "basis": self.basis,
            "modes": self.modes,
            "tip_loads": [ld.to_json() for ld in self.tip_loads],
            "distributed_loads": [ld.to_json() for ld in self.distributed_loads],
            "extra_params": [
                {"name": p.name, "unit": p.unit, "default": p.default, "doc": p.doc} for p in self.extra_params
            ],
            "batch_steps": self.batch_steps,
            "newton_iterations": self.newton_iterations,
            "quadrature_points": self.quadrature_points,
            "linear_solver": self.linear_solver,
        }

    @classmethod
    def from_json(cls, d: dict) -> ModelSpec:
        try:
            return cls(
                basis=d["basis"],
                modes=int(d["modes"]),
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
            )
        except (KeyError, TypeError) as exc:
            raise SpecError(f"malformed model spec: {exc}") from None

    def structure_key(self) -> str:
        """What a case must agree with: basis, modes and the compiled-in loads (not solver options)."""
        d = self.to_json()
        keep = ("basis", "modes", "tip_loads", "distributed_loads", "extra_params")
        return json.dumps({k: d[k] for k in keep}, sort_keys=True, separators=(",", ":"))

    def canonical(self) -> str:
        return json.dumps(self.to_json(), sort_keys=True, separators=(",", ":"))

    def spec_hash(self) -> str:
        return hashlib.sha256(self.canonical().encode()).hexdigest()

    @property
    def model_id(self) -> str:
        """Folder name of the model: ``ritz-n04``, with a hash suffix for custom structure."""
        base = f"{self.basis}-n{self.modes:02d}"
        default = ModelSpec(basis=self.basis, modes=self.modes)
        if self.canonical() != default.canonical():
            base += "-" + self.spec_hash()[:10]
        return base
