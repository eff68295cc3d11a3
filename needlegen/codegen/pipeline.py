"""generate(spec): derivation -> CasADi functions -> C text -> model folder -> shared library.

Each stage is its own call (:func:`derive_stage`, :func:`casadi_stage`, :func:`render_stage`,
:func:`write_model`, :func:`compile_model`); :func:`generate` runs them all and reports timings.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ModelExistsError
from ..spec.model import ModelSpec
from ..store.build import compile_model, find_library, verify_library
from ..store.files import write_model
from ..store.folders import model_status, models_root, read_metadata
from ..store.hashing import C_FILES
from ..store.locks import model_lock
from .render import RenderedModel, render

__all__ = ["GenerationReport", "derive_stage", "casadi_stage", "render_stage", "generate"]

log = logging.getLogger("needlegen")


@dataclass
class GenerationReport:
    model_id: str
    path: Path
    timings: dict[str, float] = field(default_factory=dict)  #: seconds per stage
    c_bytes: int = 0
    library: Path | None = None
    reused: bool = False  #: the model existed, intact and current, and was not generated again

    def to_json(self) -> dict:
        return {
            "model_id": self.model_id,
            "path": str(self.path),
            "timings_s": self.timings,
            "c_bytes": self.c_bytes,
            "library": str(self.library) if self.library else None,
            "reused": self.reused,
        }


def derive_stage(spec: ModelSpec):
    from ..symbolic import derive

    return derive(spec)


def casadi_stage(derived):
    from .functions import build_functions

    return build_functions(derived)


def _layout(spec: ModelSpec, mf) -> dict:
    from ..symbolic.virtual_work import BASE_LAYOUT
    from .functions import SENS_OUT_CHUNK, Y_NAMES

    shaft = spec.shaft
    return {
        "basis": shaft.name,
        **shaft.layout(),
        "n_elastic": spec.n_elastic,
        "q": shaft.coordinate_names(),
        "families": shaft.coordinate_families(),
        "b": [{"name": nm, "size": sz, "unit": un, "doc": doc} for nm, sz, un, doc in BASE_LAYOUT],
        "t": "time [s]",
        "u": "tip force input in F [N] (3)",
        "qfull": "full-system coordinates [R in F (m), unit quaternion f -> F (scalar first), q_f (m)] (7 + n_elastic)",
        "vfull": "full-system velocities [Rd in F (m/s), omega in f (rad/s), qd_f (m/s)] (6 + n_elastic)",
        "integ": "integrator settings [h (s), rho_inf (-)]",
        "x": "integrator state [q (m), qd (m/s), qdd (m/s^2), a (m/s^2)], each n_elastic"
        + (
            "; then the loads' states [z, zd, w], each n_states, and memory [m used in the step, m after it]"
            if mf.state_names or mf.memory_names or mf.output_names
            else ""
        ),
        "y": [*Y_NAMES, *mf.output_names],
        **(
            {"states": list(mf.state_names), "memory": list(mf.memory_names), "outputs": list(mf.output_names)}
            if mf.state_names or mf.memory_names or mf.output_names
            else {}
        ),
        "linear": bool(mf.linear),
        "exp_remainder_every_step": bool(mf.exp_remainder_every_step),
        "newton_iterations": int(mf.newton_iterations),
        "linear_solver": mf.linear_solver,
        "batch_steps": spec.batch_steps,
        "sensitivity_directions": spec.sensitivity_directions,
        "sens_out_chunk": SENS_OUT_CHUNK,
        # which parameters the step (state and outputs) depends on at all (structurally)
        "depends_on_p": [bool(v) for v in mf.by_name()["step"].which_depends("p", ["x1", "y1"], 1, False)],
    }


def render_stage(spec: ModelSpec, mf) -> RenderedModel:
    return render(spec, mf.functions, {"layout": _layout(spec, mf)})


def generate(
    spec: ModelSpec,
    root: Path | None = None,
    force: bool = False,
    compile: bool = True,
    progress: Callable[[str], None] | None = None,
) -> GenerationReport:
    """Generate (and compile) the model of ``spec`` under ``root``; return timings and sizes.

    Holds the model's lock (:func:`~needlegen.store.locks.model_lock`): a second process asking
    for the same model waits and then reuses it. An existing model that is intact and current is
    reused unless ``force`` (``report.reused``); one that is stale or corrupt is replaced only with
    ``force`` (else :class:`ModelExistsError`, before any derivation). The root is checked for
    writability first.
    """
    root = Path(root) if root else models_root()
    say = progress or (lambda s: log.info("%s: %s", spec.model_id, s))
    path = root / spec.model_id
    with model_lock(root, spec.model_id):
        if path.exists() and not force:
            st = model_status(path)
            if not (st.ok and not st.stale):
                raise ModelExistsError(
                    f"{path} exists but is {'stale' if st.ok else 'corrupt'} ({st.problem}); "
                    f"pass force=True (CLI: --force) to regenerate it"
                )
            size = sum((path / name).stat().st_size for name in C_FILES)
            report = GenerationReport(spec.model_id, path, {}, size, reused=True)
            if compile:
                sha = read_metadata(path)["c_sha256"]
                lib = find_library(path, sha)
                problem = verify_library(lib, sha) if lib is not None else ""
                if problem:  # generate is the repair command: a damaged library is rebuilt
                    log.warning("%s; rebuilding it", problem)
                report.library = lib if lib is not None and not problem else _compile(path, sha, say, report.timings)
            return report
        timings: dict[str, float] = {}
        t0 = time.perf_counter()
        say("deriving equations (SymPy)")
        derived = derive_stage(spec)
        timings["derivation"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        say("building CasADi functions")
        mf = casadi_stage(derived)
        timings["casadi"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        say("generating C")
        rendered = render_stage(spec, mf)
        path = write_model(rendered, root, force=force)
        timings["c_generation"] = time.perf_counter() - t0
        report = GenerationReport(spec.model_id, path, timings, rendered.metadata["c_bytes"])
        if compile:
            report.library = _compile(path, rendered.metadata["c_sha256"], say, timings)
        return report


def _compile(path: Path, sha: str, say: Callable[[str], None], timings: dict[str, float]) -> Path:
    t0 = time.perf_counter()
    say("compiling")
    lib = compile_model(path, sha)
    timings["compile"] = time.perf_counter() - t0
    return lib
