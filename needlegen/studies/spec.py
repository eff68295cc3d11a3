"""A study: a case, the parameters to vary (a grid or distributions), the outputs to keep, how to run.

TOML layout (``examples/study.toml`` is a complete one)::

    name = "paper-fixed-mc"                 # names the output files inside --out
    case = "paper-fixed"                    # a built-in case, or a case file (relative to this file)
    [model]     basis = "ritz", modes = 4   (or basis = "fem", elements = 8)
    [sampling]  method = "lhs" | "sobol" | "random" | "grid"; samples = N; seed = 1
    [parameters.NAME]                       # a model parameter (SI units, as in the case)
                distribution = "uniform" (low, high) | "normal" (mean, std) |
                "lognormal" (median, sigma: of ln x) | "truncnormal" (mean, std, low, high)
                values = [...]              # with method = "grid": the grid's axis instead
    [outputs]   summaries = ["peak_force", "final_deflection", "max_abs(Fz)", ...]
                histories = ["Fz", "tip_z"] (optional: whole output columns, per sample)
    [run]       chunk = 32                  # samples per task (part of the study: results do not
                                            # depend on the number of workers)

With ``method = "sobol"`` the samples are Saltelli's design for Sobol indices (SALib): samples =
N gives N (d + 2) runs, and the report has first-order and total indices.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import CaseError
from ..spec.tables import check_keys, finite_number
from .outputs import check_summary

__all__ = ["DISTRIBUTIONS", "METHODS", "Varied", "Study", "load_study", "parse_study"]

#: distribution name -> its parameters (all in the parameter's own SI unit, except sigma: of ln x)
DISTRIBUTIONS: dict[str, tuple[str, ...]] = {
    "uniform": ("low", "high"),
    "normal": ("mean", "std"),
    "lognormal": ("median", "sigma"),
    "truncnormal": ("mean", "std", "low", "high"),
}
METHODS = ("lhs", "sobol", "random", "grid")
MAX_STUDY_BYTES = 1 << 16
MAX_RUNS = 10_000_000
_TOP = {"name", "case", "description", "model", "sampling", "parameters", "outputs", "run"}


@dataclass(frozen=True)
class Varied:
    """One varied parameter: a distribution with its parameters, or a grid axis (``values``)."""

    name: str
    distribution: str = ""
    args: tuple[float, ...] = ()
    values: tuple[float, ...] = ()

    def describe(self) -> str:
        if self.values:
            return f"{self.name} in {list(self.values)}"
        return f"{self.name} ~ {self.distribution}({', '.join(f'{a:g}' for a in self.args)})"


@dataclass(frozen=True)
class Study:
    """A parsed, checked study (module docstring)."""

    name: str
    case: str  #: a built-in case name, or the absolute path of a case file
    parameters: tuple[Varied, ...]
    model: dict[str, Any] = field(default_factory=lambda: {"basis": "ritz", "modes": 4})
    method: str = "lhs"
    samples: int = 64
    seed: int = 0
    summaries: tuple[str, ...] = ("peak_force", "final_deflection")
    histories: tuple[str, ...] = ()
    chunk: int = 32
    description: str = ""

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.parameters)

    def runs(self) -> int:
        """The number of samples (runs) the study makes."""
        if self.method == "grid":
            return math.prod(len(v.values) for v in self.parameters)
        if self.method == "sobol":
            return self.samples * (len(self.parameters) + 2)
        return self.samples

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "case": self.case,
            "model": dict(sorted(self.model.items())),
            "method": self.method,
            "samples": self.samples,
            "seed": self.seed,
            "parameters": [
                {"name": v.name, "distribution": v.distribution, "args": list(v.args), "values": list(v.values)}
                for v in self.parameters
            ],
            "summaries": list(self.summaries),
            "histories": list(self.histories),
            "chunk": self.chunk,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Study:
        """The study of :meth:`to_json` (as a results file stores it)."""
        params = tuple(
            Varied(v["name"], v["distribution"], tuple(v["args"]), tuple(v["values"])) for v in d["parameters"]
        )
        return cls(
            name=d["name"],
            case=d["case"],
            parameters=params,
            model=dict(d["model"]),
            method=d["method"],
            samples=int(d["samples"]),
            seed=int(d["seed"]),
            summaries=tuple(d["summaries"]),
            histories=tuple(d["histories"]),
            chunk=int(d["chunk"]),
        )

    def digest(self, extra: str = "") -> str:
        """A hash of everything that decides the results (with ``extra``: the case's text and the
        model's sources' hash, which the runner adds)."""
        text = json.dumps(self.to_json(), sort_keys=True) + "\n" + extra
        return hashlib.sha256(text.encode()).hexdigest()


_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,127}")


def _whole(v: Any, where: str, low: int, high: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or not low <= v <= high:
        raise CaseError(f"{where} must be a whole number in {low} .. {high}, got {v!r}")
    return v


def _varied(name: str, d: Any, method: str, source: str) -> Varied:
    where = f"{source} [parameters.{name}]"
    if not isinstance(d, dict):
        raise CaseError(f"{where} must be a table (distribution = ..., or values = [...])")
    if "values" in d:
        if method != "grid":
            raise CaseError(f"{where}: values = [...] is a grid axis; it needs [sampling] method = 'grid'")
        extra = sorted(set(d) - {"values"})
        if extra:
            raise CaseError(f"{where}: a grid axis has only values; unknown key(s) {', '.join(extra)}")
        vals = d["values"]
        if not isinstance(vals, list) or not vals or len(vals) > 100_000:
            raise CaseError(f"{where}: values must be a non-empty list of numbers")
        return Varied(name, values=tuple(finite_number(x, f"{where} values") for x in vals))
    if method == "grid":
        raise CaseError(f"{where}: a grid study gives each parameter its values = [...], not a distribution")
    dist = d.get("distribution")
    if dist not in DISTRIBUTIONS:
        raise CaseError(f"{where}: distribution must be one of {', '.join(DISTRIBUTIONS)}, got {dist!r}")
    keys = DISTRIBUTIONS[dist]
    unknown = sorted(set(d) - {"distribution", *keys})
    missing = [k for k in keys if k not in d]
    if unknown or missing:
        raise CaseError(
            f"{where}: a {dist} distribution takes {', '.join(keys)}"
            + (f"; missing {', '.join(missing)}" if missing else "")
            + (f"; unknown {', '.join(unknown)}" if unknown else "")
        )
    args = tuple(finite_number(d[k], f"{where} {k}") for k in keys)
    if dist in ("uniform",) and not args[0] < args[1]:
        raise CaseError(f"{where}: uniform needs low < high, got {args}")
    if dist in ("normal", "truncnormal") and not args[1] > 0:
        raise CaseError(f"{where}: std must be > 0, got {args[1]}")
    if dist == "truncnormal" and not args[2] < args[3]:
        raise CaseError(f"{where}: truncnormal needs low < high, got {args[2:]}")
    if dist == "lognormal" and not (args[0] > 0 and args[1] > 0):
        raise CaseError(f"{where}: lognormal needs median > 0 and sigma > 0, got {args}")
    return Varied(name, dist, args)


def parse_study(data: dict, source: str = "study", base: Path | None = None) -> Study:
    """A :class:`Study` from the parsed TOML; every fault is a :class:`~needlegen.errors.CaseError`."""
    unknown = sorted(set(data) - _TOP)
    if unknown:
        raise CaseError(f"{source}: unknown key(s) {', '.join(unknown)}; allowed: {', '.join(sorted(_TOP))}")
    name = data.get("name")
    if not isinstance(name, str) or not _NAME.fullmatch(name) or ".." in name:
        raise CaseError(
            f"{source}: name must be a plain file name (letters, digits, '-', '_', '.'; it names the output files), "
            f"got {name!r}"
        )
    case = data.get("case")
    if not isinstance(case, str) or not case:
        raise CaseError(f"{source}: case must name a built-in case or a case file")
    from ..simulation.cases import BUILTIN

    if case not in BUILTIN:
        path = Path(case) if base is None or Path(case).is_absolute() else base / case
        if not path.is_file():
            raise CaseError(f"{source}: case {case!r} is neither a built-in case ({', '.join(BUILTIN)}) nor a file")
        case = str(path.resolve())
    model = data.get("model", {"basis": "ritz", "modes": 4})
    if not isinstance(model, dict):
        raise CaseError(f"{source}: [model] must be a table (basis, and the shaft's options: modes or elements, ...)")
    samp = data.get("sampling", {})
    check_keys(samp, {"method", "samples", "seed"}, f"{source}: [sampling]")
    method = samp.get("method", "lhs")
    if method not in METHODS:
        raise CaseError(f"{source}: [sampling] method must be one of {', '.join(METHODS)}, got {method!r}")
    if method == "grid" and set(samp) & {"samples", "seed"}:
        raise CaseError(f"{source}: [sampling] a grid's runs are its axes' product: samples and seed do not apply")
    samples = _whole(samp.get("samples", 64), f"{source}: [sampling] samples", 1, MAX_RUNS)
    seed = _whole(samp.get("seed", 0), f"{source}: [sampling] seed", 0, 2**63 - 1)
    if method == "sobol" and samples & (samples - 1):
        raise CaseError(
            f"{source}: [sampling] samples = {samples}: Saltelli's design needs a power of 2 (SALib's Sobol sequence)"
        )
    params = data.get("parameters")
    if not isinstance(params, dict) or not params:
        raise CaseError(f"{source}: [parameters.NAME] tables are needed: at least one parameter to vary")
    varied = tuple(_varied(str(k), v, method, source) for k, v in params.items())
    outs = data.get("outputs", {})
    check_keys(outs, {"summaries", "histories"}, f"{source}: [outputs]")
    summaries = outs.get("summaries", ["peak_force", "final_deflection"])
    histories = outs.get("histories", [])
    if not isinstance(summaries, list) or not all(isinstance(s, str) for s in summaries) or not summaries:
        raise CaseError(f"{source}: [outputs] summaries must be a non-empty list of names")
    if not isinstance(histories, list) or not all(isinstance(s, str) for s in histories):
        raise CaseError(f"{source}: [outputs] histories must be a list of output columns")
    for s in summaries:
        check_summary(s, f"{source}: [outputs] summaries")
    for what, names in (("summaries", summaries), ("histories", histories)):
        twice = sorted({x for x in names if names.count(x) > 1})
        if twice:
            raise CaseError(f"{source}: [outputs] {what} names {', '.join(twice)} more than once")
    run = data.get("run", {})
    check_keys(run, {"chunk"}, f"{source}: [run]")
    chunk = _whole(run.get("chunk", 32), f"{source}: [run] chunk", 1, 100_000)
    study = Study(
        name=name,
        case=case,
        parameters=varied,
        model=dict(model),
        method=method,
        samples=samples,
        seed=seed,
        summaries=tuple(summaries),
        histories=tuple(histories),
        chunk=chunk,
        description=str(data.get("description", "")),
    )
    if len(set(study.names)) != len(study.names):
        raise CaseError(f"{source}: a parameter is varied twice")
    if study.runs() > MAX_RUNS:
        raise CaseError(f"{source}: {study.runs():,} runs; a study may have at most {MAX_RUNS:,}: split it")
    return study


def load_study(path: str | Path) -> Study:
    """A study file (TOML), parsed and checked."""
    path = Path(path)
    if not path.is_file():
        raise CaseError(f"{path} is not a study file; give the path of a .toml file")
    raw = path.read_bytes()[: MAX_STUDY_BYTES + 1]
    if len(raw) > MAX_STUDY_BYTES:
        raise CaseError(f"{path} has more than {MAX_STUDY_BYTES} bytes; a study file may have at most that")
    try:
        data = tomllib.loads(raw.decode("utf-8-sig"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError, ValueError) as exc:
        raise CaseError(f"{path}: not a TOML file needlegen can read: {exc}") from None
    return parse_study(data, source=str(path), base=path.parent)
