"""The text of a model folder: C sources (two files) and metadata, produced before anything is written.

A model folder (``generated/<model-id>/``) holds ``model.c`` (the functions of the stepping and
simulation loops), ``model_aux.c`` (the analysis functions: Jacobians, full-system matrices) and
``metadata.json``; the two C files are compiled with different optimisation
(:data:`needlegen.store.hashing.C_FILES`). The text is produced here, then written by
:func:`needlegen.store.files.write_model` (atomically). Same spec, same generator, same tool
versions: the same bytes (no timestamps, sorted keys).
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from ..errors import SpecError
from ..spec.model import ModelSpec
from ..store.hashing import (
    C_FILES,
    IDENTITY_MARKER,
    IDENTITY_SYMBOL,
    c_string_literal,
    digest_of_texts,
    generator_hash,
    identity_text,
)

__all__ = ["RenderedModel", "render", "signatures", "tool_versions", "FORMAT_VERSION", "HOT_FUNCTIONS"]

FORMAT_VERSION = 1


def tool_versions() -> dict[str, str]:
    import sympy

    return {"casadi": ca.__version__, "sympy": sympy.__version__, "format": str(FORMAT_VERSION)}


#: Functions generated into model.c (compiled with optimisation); the rest go to model_aux.c.
HOT_FUNCTIONS: tuple[str, ...] = ("tip", "ode", "step", "init", "batch", "sens_step", "sens_batch", "sens_out")
HOT_FUNCTIONS += ("sens_out_map", "adj_step", "adj_batch", "out_adj", "init_sens", "init_adj", "exp_out")
HOT_FUNCTIONS += ("exp_force",)
#: Functions also stored as serialised CasADi functions (``casadi.json``), for use on symbolic MX
#: in a user's own optimal control or estimation problem (differentiable to any order).
SERIALIZED_FUNCTIONS = ("ode", "reaction", "tip", "step", "init")


@dataclass
class RenderedModel:
    """The text of a model folder: C sources (file name -> text) and metadata JSON."""

    model_id: str
    c_sources: dict[str, str]
    metadata: dict
    casadi_text: str = ""

    @property
    def c_source(self) -> str:
        """The main C file (model.c)."""
        return self.c_sources["model.c"]

    @property
    def metadata_text(self) -> str:
        return json.dumps(self.metadata, indent=1, sort_keys=True) + "\n"


def _shape(sp: ca.Sparsity) -> list[int]:
    return [int(sp.size1()), int(sp.size2())]


def signatures(functions: list[ca.Function]) -> dict:
    out = {}
    for f in functions:
        out[f.name()] = {
            "inputs": [{"name": f.name_in(i), "shape": _shape(f.sparsity_in(i))} for i in range(f.n_in())],
            "outputs": [
                {"name": f.name_out(i), "shape": _shape(f.sparsity_out(i)), "nnz": int(f.nnz_out(i))}
                for i in range(f.n_out())
            ],
        }
    return out


#: CasADi's helper definitions (casadi_fmax, casadi_fabs, casadi_copy, ...): global functions in its C
_HELPER = re.compile(r"^(casadi_real|casadi_int|void|int) (casadi_[a-z0-9_]+)\(", re.MULTILINE)


def _file_local(text: str) -> str:
    """The C with CasADi's helper functions made ``static``: each file has its own copy, and global
    functions in a shared library are called through the procedure linkage table and never
    inlined (about a fifth of a tissue model's step went to calls of casadi_fmax and casadi_fabs)."""
    return _HELPER.sub(r"static \1 \2(", text)


def render(spec: ModelSpec, functions: list[ca.Function], extra: dict) -> RenderedModel:
    """C sources (model.c: :data:`HOT_FUNCTIONS`; model_aux.c: the others) and metadata for ``spec``."""
    names = [f.name() for f in functions]
    for n in names:
        if n in ("jac", "hess") or n.startswith("jac_"):
            raise SpecError(f"function name {n!r} is reserved by CasADi")
    main, aux = C_FILES
    gens = {nm: ca.CodeGenerator(nm, {"with_header": False, "verbose": False}) for nm in C_FILES}
    for f in functions:
        gens[main if f.name() in HOT_FUNCTIONS else aux].add(f)
    sources = {nm: _file_local(g.dump()) for nm, g in gens.items()}
    sources[main] += driver_text(names)
    by_name = {f.name(): f for f in functions}
    serialized = {nm: by_name[nm].serialize() for nm in SERIALIZED_FUNCTIONS if nm in by_name}
    casadi_text = json.dumps(serialized, indent=0, sort_keys=True) + "\n"
    # the structure only: values and docs of the loads' declared parameters are runtime inputs
    structure = spec.structure()
    meta = {
        "model_id": spec.model_id,
        "spec": structure.to_json(),
        "spec_hash": spec.spec_hash(),
        "generator_hash": generator_hash(spec.plugin_sources()),
        "casadi_sha256": hashlib.sha256(casadi_text.encode()).hexdigest(),
        "tools": tool_versions(),
        "parameters": structure.parameter_table().to_json(),
        "functions": signatures(functions),
        **extra,
    }
    # the identity goes into the C text (so into the library) after everything it covers is known
    sources[main] += identity_function(identity_text(spec.model_id, meta, digest_of_texts(sources)))
    meta["c_sha256"] = digest_of_texts(sources)
    meta["c_files"] = {nm: hashlib.sha256(t.encode()).hexdigest() for nm, t in sources.items()}
    meta["c_bytes"] = sum(len(t.encode()) for t in sources.values())
    return RenderedModel(model_id=spec.model_id, c_sources=sources, metadata=meta, casadi_text=casadi_text)


#: The hand-written C appended to model.c (``needlegen/codegen/c/``): what the drivers share, then
#: loops that call the generated functions many times in one call (the haptic tick; the exponential
#: step), each for the models that have the function it calls (None: every model).
DRIVERS: tuple[tuple[str, str | None], ...] = (("prelude.c", None), ("drivers.c", "step"), ("exponential.c", "exp_out"))


def driver_text(names: list[str]) -> str:
    """The drivers (:data:`DRIVERS`) whose generated function is among ``names``, in order."""
    here = Path(__file__).resolve().parent / "c"
    return "".join((here / f).read_text() for f, needs in DRIVERS if needs is None or needs in names)


def identity_function(identity: str) -> str:
    """C text of the exported function that returns the model's identity (a JSON string)."""
    literal = c_string_literal(identity)
    return IDENTITY_MARKER + f'CASADI_SYMBOL_EXPORT const char* {IDENTITY_SYMBOL}(void) {{ return "{literal}"; }}\n'
