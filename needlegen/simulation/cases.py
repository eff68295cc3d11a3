"""Simulation cases: the seed paper's built-ins and TOML case files.

A case is what to simulate: base trajectory, parameter values, time span and step, and (for
custom structure) compiled-in loads. Formulas in case files are text, parsed against a whitelist
(:mod:`needlegen.spec.expressions`): a case file cannot run code.

TOML layout (``needlegen case show paper-moving`` prints a complete example)::

    name = "my-case"
    description = "..."
    [time]      t_end, dt, output_dt, rho_inf, breakpoints (times of discontinuities),
                integrator ("auto", the default; "generalised-alpha", "exponential")
    [model]     stiffening = true | false (geometric stiffening; absent: the model's choice)
    [params]    values of model parameters (names of needlegen.spec.parameters, and loads.params)
    [base]      position = [3 formulas of t] (m, in F); euler_zyx = [3 formulas of t] (rad)
    [[loads.tip]]           frame = "f" | "F"; force = [3 formulas] (N)
    [[loads.distributed]]   frame = "f" | "F"; force = [3 formulas] (N/m)
    [loads.params.NAME]     value, unit, doc: a new parameter for the load formulas
    [tissue]    layered tissue for needle insertion (README, "Needle insertion"): surface_point,
                surface_normal, motion, tip_stiffness, track_nodes, points_per_layer, and
                [[tissue.layers]] name, thickness, stiffness, damping, cutting, friction = {...},
                puncture = {...}
"""

from __future__ import annotations

import functools
import math
import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from ..errors import CaseError, NeedlegenError
from ..loads import LOADS, DistributedLoad, Load, PointLoad
from ..loads.tissue import Tissue, tissue_from_case, tissue_to_case
from ..shafts import make_shaft
from ..shafts.base import Shaft
from ..spec.expressions import three_formulas
from ..spec.model import BASE_PARAMETERS, ModelSpec
from ..spec.parameters import Parameter
from ..spec.tables import check_keys, finite_number
from .trajectory import Trajectory

#: the largest case file read (a case is a few hundred bytes; this bounds what a parser is fed)
MAX_CASE_BYTES = 1_000_000
#: the most steps a run may have (beyond it the step count is not a whole number in doubles)
MAX_STEPS = 1e15
#: what a case name may be: it names the output files (no folders, no leading dot)
_CASE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,127}")

__all__ = [
    "Case",
    "paper_fixed",
    "paper_moving",
    "BUILTIN",
    "builtin",
    "load_case",
    "parse_case",
    "parse_case_text",
    "case_to_toml",
]


@dataclass(frozen=True)
class Case:
    """A simulation case. Times in s; ``params`` override the model's defaults."""

    name: str
    description: str = ""
    t_end: float = 3.0
    dt: float = 1e-4
    output_dt: float = 1e-3
    rho_inf: float = 0.9
    params: dict[str, float] = field(default_factory=dict)
    position: tuple[str, str, str] = ("0", "0", "0")
    euler_zyx: tuple[str, str, str] = ("0", "0", "0")
    tip_loads: tuple[PointLoad, ...] = ()
    distributed_loads: tuple[DistributedLoad, ...] = ()
    extra_params: tuple[Parameter, ...] = ()
    breakpoints: tuple[float, ...] | None = None  #: None: the standard step time t_B
    loads: tuple[Load, ...] = ()  #: load plugins other than the formula loads
    integrator: str = "auto"  #: "auto" (exponential where the model has it), "generalised-alpha" or "exponential"
    #: geometric stiffening the case needs (True, False) or None: runs on either model
    stiffening: bool | None = None

    def __post_init__(self) -> None:
        # the name becomes the output file name (<out>/<name>.csv): a plain file name only
        if not isinstance(self.name, str) or not _CASE_NAME.fullmatch(self.name) or ".." in self.name:
            raise CaseError(
                f"case name {self.name!r} is not a plain file name: use letters, digits, '-', '_' and '.' "
                "(it names the output files inside --out)"
            )
        for k in ("t_end", "dt", "output_dt"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise CaseError(f"case {self.name!r}: {k} must be a positive number of seconds, got {v!r}")
        if not 0.0 <= self.rho_inf <= 1.0:
            raise CaseError(f"case {self.name!r}: rho_inf must lie in [0, 1], got {self.rho_inf}")
        if self.integrator not in ("auto", "generalised-alpha", "exponential"):
            raise CaseError(
                f"case {self.name!r}: integrator must be 'auto', 'generalised-alpha' or 'exponential', "
                f"got {self.integrator!r}"
            )
        ratio = self.output_dt / self.dt
        steps = self.t_end / self.dt
        if not (ratio < MAX_STEPS and steps < MAX_STEPS):
            raise CaseError(
                f"case {self.name!r}: t_end / dt = {steps:.3g} and output_dt / dt = {ratio:.3g} steps; at most "
                f"{MAX_STEPS:.0e} are possible: take a larger dt"
            )
        if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
            raise CaseError(
                f"case {self.name!r}: output_dt = {self.output_dt} s must be a whole multiple of dt = {self.dt} s"
            )
        if abs(steps - round(steps)) > 1e-6 * steps:
            raise CaseError(f"case {self.name!r}: t_end = {self.t_end} s must be a whole multiple of dt = {self.dt} s")

    def model_spec(self, shaft: str | Shaft | None = None, **options) -> ModelSpec:
        """The structure this case needs (its loads) on ``shaft`` (a Shaft, or a basis name with its
        options, e.g. ``case.model_spec("fem", elements=8)``; default: the Rayleigh-Ritz shaft)."""
        if isinstance(shaft, str) and "basis" in options:  # pragma: no cover - defensive
            raise CaseError("give the basis once")
        basis = options.pop("basis", None)
        if "stiffening" not in options or options["stiffening"] is None:
            # a geometrically exact shaft meets the case's need with its own equations
            exact = make_shaft(shaft if shaft is not None else (basis or "ritz")).geometrically_exact
            options["stiffening"] = bool(self.stiffening) and not exact
        return ModelSpec(
            shaft=shaft if shaft is not None else (basis or "ritz"),
            **options,
            tip_loads=self.tip_loads,
            distributed_loads=self.distributed_loads,
            loads=self.loads,
            extra_params=self.extra_params,
        )

    def trajectory(self) -> Trajectory:
        """The base motion of the case's formulas (parsed once per distinct set of formulas)."""
        return _trajectory_of(tuple(self.position), tuple(self.euler_zyx))

    def with_params(self, **values: float) -> Case:
        return replace(self, params={**self.params, **values})

    def with_time(self, **kw) -> Case:
        return replace(self, **kw)


@functools.lru_cache(maxsize=64)
def _trajectory_of(position: tuple[str, ...], euler_zyx: tuple[str, ...]) -> Trajectory:
    """Trajectory.from_text, cached: parsing and building the CasADi functions costs milliseconds,
    and a Trajectory is not changed by its users (its functions are evaluated, never modified)."""
    return Trajectory.from_text(position, euler_zyx)


def paper_fixed(**params: float) -> Case:
    """Seed paper, Fig. 2a: tip step F_B^f = [0, 0, F_B H(t - 1)] N, fixed base, t in [0, 3] s."""
    return Case(
        name="paper-fixed",
        description="Martsopoulos et al. 2020, Fig. 2a: tip step load in f at t = 1 s, base fixed",
        params={"F_B": 0.5, "t_B": 1.0, **params},
    )


def paper_moving(**params: float) -> Case:
    """Seed paper, Fig. 2b: the same step, base R(t) = [0, 0, 0.2 sin(2 pi 2 t)] m."""
    return Case(
        name="paper-moving",
        description="Martsopoulos et al. 2020, Fig. 2b: tip step in f at t = 1 s, base moving sinusoidally in z",
        params={"F_B": 0.5, "t_B": 1.0, **params},
        position=("0", "0", "0.2*sin(2*pi*2.0*t)"),
    )


BUILTIN = {"paper-fixed": paper_fixed, "paper-moving": paper_moving}


def builtin(name: str) -> Case:
    if name not in BUILTIN:
        raise CaseError(f"unknown built-in case {name!r}; built-ins are {', '.join(BUILTIN)} (or give a .toml file)")
    return BUILTIN[name]()


_TOP = {"name", "description", "time", "model", "params", "base", "loads", "tissue"}
_TIME = {"t_end", "dt", "output_dt", "rho_inf", "breakpoints", "integrator"}
_BASE = {"position", "euler_zyx"}
_LPARAM = {"value", "unit", "doc"}


def parse_case(d: dict, source: str = "case") -> Case:
    """Build a :class:`Case` from a TOML table, checking every key and value."""
    if not isinstance(d, dict):
        raise CaseError(f"{source}: a case is a table of keys and values")
    check_keys(d, _TOP, source)
    if "name" not in d or not isinstance(d["name"], str) or not d["name"]:
        raise CaseError(f"{source}: missing value: 'name' (a non-empty string)")
    if not isinstance(d.get("description", ""), str):
        raise CaseError(f"{source}: description must be text")
    kw: dict = {"name": d["name"], "description": d.get("description", "")}
    time = d.get("time", {})
    if not isinstance(time, dict):
        raise CaseError(f"{source}: [time] must be a table")
    check_keys(time, _TIME, f"{source} [time]")
    for k in ("t_end", "dt", "output_dt", "rho_inf"):
        if k in time:
            kw[k] = finite_number(time[k], f"{source} [time] {k}")
    if "integrator" in time:
        if not isinstance(time["integrator"], str):
            raise CaseError(f"{source} [time] integrator must be text ('auto', 'generalised-alpha', 'exponential')")
        kw["integrator"] = time["integrator"]
    if "breakpoints" in time:
        if not isinstance(time["breakpoints"], list):
            raise CaseError(f"{source} [time] breakpoints must be a list of times")
        kw["breakpoints"] = tuple(finite_number(v, f"{source} [time] breakpoints") for v in time["breakpoints"])
    model = d.get("model", {})
    if not isinstance(model, dict):
        raise CaseError(f"{source}: [model] must be a table")
    check_keys(model, {"stiffening"}, f"{source} [model]")
    if "stiffening" in model:
        if not isinstance(model["stiffening"], bool):
            raise CaseError(f"{source} [model] stiffening must be true or false")
        kw["stiffening"] = model["stiffening"]
    loads = d.get("loads", {})
    if not isinstance(loads, dict):
        raise CaseError(f"{source}: [loads] must be a table")
    extra = []
    declared = loads.get("params", {})
    if not isinstance(declared, dict):
        raise CaseError(f"{source}: [loads.params] must be a table of [loads.params.NAME] tables")
    for name, spec in declared.items():
        where = f"{source} [loads.params.{name}]"
        if not isinstance(spec, dict):
            raise CaseError(f"{where} must be a table with value, unit, doc")
        check_keys(spec, _LPARAM, where)
        if "value" not in spec:
            raise CaseError(f"{where}: missing value: 'value'")
        unit, doc = spec.get("unit", "-"), spec.get("doc", "")
        if not isinstance(unit, str) or not isinstance(doc, str):
            raise CaseError(f"{where}: unit and doc must be text")
        extra.append(Parameter(name, unit, finite_number(spec["value"], f"{where} value"), doc))
    kw["extra_params"] = tuple(extra)
    tables = {cls.table: cls for cls in LOADS.values() if cls.table}
    check_keys(loads, set(tables) | {"params"}, f"{source} [loads]")
    by_kind: dict[str, list[Load]] = {"tip": [], "distributed": [], "other": []}
    for key, items in loads.items():
        if key == "params":
            continue
        cls = tables[key]
        if not isinstance(items, list):
            raise CaseError(f"{source}: loads.{key} must be an array of tables ([[loads.{key}]])")
        for i, ld in enumerate(items):
            where = f"{source} [[loads.{key}]] #{i + 1}"
            if not isinstance(ld, dict):
                raise CaseError(f"{where} must be a table")
            load = cls.from_case(ld, where)
            by_kind[key if key in ("tip", "distributed") else "other"].append(load)
    kw["tip_loads"] = tuple(by_kind["tip"])
    kw["distributed_loads"] = tuple(by_kind["distributed"])
    tissue_values: dict[str, float] = {}
    if "tissue" in d:
        tissue, tissue_values = tissue_from_case(d["tissue"], source)
        by_kind["other"].append(tissue)
    kw["loads"] = tuple(by_kind["other"])
    base = d.get("base", {})
    if not isinstance(base, dict):
        raise CaseError(f"{source}: [base] must be a table")
    check_keys(base, _BASE, f"{source} [base]")
    for k in _BASE:
        if k in base:
            kw[k] = three_formulas(base[k], f"{source} [base] {k}")
    params = d.get("params", {})
    if not isinstance(params, dict):
        raise CaseError(f"{source}: [params] must be a table")
    known = {p.name for p in BASE_PARAMETERS} | {p.name for p in extra}
    known |= {q.name for ld in kw["loads"] for q in ld.parameters()}
    check_keys(params, known, f"{source} [params]")
    # [params] overrides the [tissue] table's values (and gives those it leaves at their defaults)
    kw["params"] = {**tissue_values, **{k: finite_number(v, f"{source} [params] {k}") for k, v in params.items()}}
    try:
        case = Case(**kw)
        # check every formula now (whitelist), before anything is generated
        case.model_spec()
        case.trajectory()
    except CaseError:
        raise
    except NeedlegenError as exc:
        raise CaseError(f"{source}: {exc}") from None
    return case


def load_case(name_or_path: str | Path) -> Case:
    """A built-in case by name, or a TOML case file by path."""
    s = str(name_or_path)
    if s in BUILTIN:
        return builtin(s)
    path = Path(s)
    if not path.exists():
        raise CaseError(f"{s!r} is neither a built-in case ({', '.join(BUILTIN)}) nor an existing file")
    if path.is_dir():
        raise CaseError(f"{path} is a folder, not a case file; give the path of a .toml file")
    if not path.is_file():
        raise CaseError(f"{path} is not a regular file (a device or a pipe); give the path of a .toml file")
    try:
        size = path.stat().st_size
        if size > MAX_CASE_BYTES:  # checked before reading: a huge file is never read
            raise CaseError(f"{path} is {size} bytes; a case file may have at most {MAX_CASE_BYTES} bytes")
        with path.open("rb") as fh:
            raw = fh.read(MAX_CASE_BYTES + 1)
    except OSError as exc:
        raise CaseError(f"cannot read {path}: {exc.strerror or exc}; check its permissions") from None
    if len(raw) > MAX_CASE_BYTES:
        raise CaseError(f"{path} has more than {MAX_CASE_BYTES} bytes; a case file may have at most that")
    try:
        text = raw.decode("utf-8-sig")  # a byte-order mark (some editors write one) is allowed
    except UnicodeDecodeError as exc:
        raise CaseError(
            f"{path} is not UTF-8 text (byte {exc.start}: {raw[exc.start : exc.start + 1]!r}); save it as UTF-8"
        ) from None
    return parse_case_text(text, source=str(path))


def parse_case_text(text: str, source: str = "case") -> Case:
    """A :class:`Case` from the text of a TOML case file: every fault is a :class:`CaseError` naming it."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CaseError(f"{source}: not valid TOML: {exc}") from None
    except ValueError as exc:  # e.g. an integer of thousands of digits
        raise CaseError(f"{source}: not a value needlegen can read: {str(exc)[:200]}") from None
    except RecursionError:
        raise CaseError(f"{source}: not valid TOML: arrays or tables nested too deeply") from None
    try:
        return parse_case(data, source=source)
    except RecursionError:
        raise CaseError(f"{source}: values nested too deeply") from None


def case_to_toml(case: Case) -> str:
    """The case as TOML text (round-trips through :func:`parse_case`)."""
    import tomli_w

    d: dict = {"name": case.name, "description": case.description}
    time: dict[str, float | list[float] | str] = {
        "t_end": case.t_end,
        "dt": case.dt,
        "output_dt": case.output_dt,
        "rho_inf": case.rho_inf,
    }
    if case.breakpoints is not None:
        time["breakpoints"] = list(case.breakpoints)
    if case.integrator != "auto":
        time["integrator"] = case.integrator
    d["time"] = time
    if case.stiffening is not None:
        d["model"] = {"stiffening": case.stiffening}
    tissues = [ld for ld in case.loads if isinstance(ld, Tissue)]
    own = {q.name for ld in tissues for q in ld.parameters()}
    d["params"] = {k: v for k, v in case.params.items() if k not in own}
    d["base"] = {"position": list(case.position), "euler_zyx": list(case.euler_zyx)}
    loads: dict = {}
    for ld in (*case.tip_loads, *case.distributed_loads, *case.loads):
        if type(ld).table:
            loads.setdefault(type(ld).table, []).append(ld.to_case())
    if case.extra_params:
        loads["params"] = {p.name: {"value": p.default, "unit": p.unit, "doc": p.doc} for p in case.extra_params}
    if loads:
        d["loads"] = loads
    if tissues:
        d["tissue"] = tissue_to_case(tissues[0], case.params)
    return tomli_w.dumps(d)
