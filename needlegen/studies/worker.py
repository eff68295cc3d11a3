"""What a Dask worker runs: a chunk of a study's samples on the study's model, shipped to it.

The compiled model reaches a worker as its generated sources (``model.c``, ``model_aux.c``,
``metadata.json``, ``casadi.json``: a few MB) with the hash of its C sources, never as a compiled
library (a remote worker may have another CPU or C library). A worker on the client's machine, or
on a shared file system, finds the client's own model folder holding the same hash and uses it
as it is; any other writes the sources into a models root of its own (under the system's
temporary folder, atomically, one writer at a time) and compiles them once (it needs a C
compiler). Either way the model is loaded only if its sources' hash is the client's
(:class:`~needlegen.errors.CorruptModelError` otherwise), and kept for the worker's next chunks.

A run that fails (divergence, a sample outside a parameter's physical range) is recorded with its
reason; the chunk goes on.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import CorruptModelError, NeedlegenError

if TYPE_CHECKING:
    from ..runtime.model import Model
    from ..simulation.cases import Case
    from ..spec.model import ModelSpec

__all__ = ["ShippedModel", "ship", "model_of", "warm", "run_chunk", "MODEL_FILES"]

#: the generated files of a model folder that make it (the compiled library is built from them)
MODEL_FILES = ("metadata.json", "model.c", "model_aux.c", "casadi.json")

_LOADED: dict[str, Model] = {}  # this worker process's models, by their sources' hash


@dataclass(frozen=True)
class ShippedModel:
    """A model as it travels to the workers: its spec, its generated files and their hash."""

    spec: ModelSpec
    model_id: str
    c_sha256: str
    files: dict[str, bytes]
    origin: str  #: the client's model folder


def ship(model: Model) -> ShippedModel:
    path = Path(model.path)
    files = {name: (path / name).read_bytes() for name in MODEL_FILES if (path / name).exists()}
    return ShippedModel(model.spec, model.model_id, str(model.meta["c_sha256"]), files, str(path))


def _holds(folder: Path, sha: str) -> bool:
    try:
        return json.loads((folder / "metadata.json").read_text()).get("c_sha256") == sha
    except (OSError, ValueError):
        return False


def _same_files(folder: Path, files: dict[str, bytes]) -> bool:
    """Whether the folder holds exactly the shipped files (a copy damaged since is rewritten)."""
    try:
        return all((folder / name).read_bytes() == data for name, data in files.items())
    except OSError:
        return False


def model_of(shipped: ShippedModel) -> Model:
    """The shipped model in this process: the client's folder where it is the same, else the
    worker's own copy (written once, compiled on first use)."""
    got = _LOADED.get(shipped.c_sha256)
    if got is not None:
        return got
    from ..runtime.model import load_spec
    from ..store.locks import model_lock

    origin = Path(shipped.origin)
    if _holds(origin, shipped.c_sha256):
        root = origin.parent
    else:
        root = Path(tempfile.gettempdir()) / f"needlegen-study-models-{os.getuid()}"
        root.mkdir(parents=True, exist_ok=True)
        folder = root / shipped.model_id
        with model_lock(root, shipped.model_id):
            if not _same_files(folder, shipped.files):
                tmp = Path(tempfile.mkdtemp(prefix=f".tmp-{shipped.model_id}-", dir=root))
                for name, data in shipped.files.items():
                    (tmp / name).write_bytes(data)
                if folder.exists():
                    shutil.rmtree(folder)
                os.replace(tmp, folder)
    model = load_spec(shipped.spec, root=root, generate=False)
    if model.meta["c_sha256"] != shipped.c_sha256:
        raise CorruptModelError(
            f"the worker's model {shipped.model_id} under {root} is not the client's (its sources' hash differs); "
            "remove that folder and run the study again"
        )
    _LOADED[shipped.c_sha256] = model
    return model


def warm(shipped: ShippedModel) -> str:
    """Load the model in this worker now (its first chunk would otherwise pay for it); its id."""
    return model_of(shipped).model_id


def _one_line(exc: BaseException) -> str:
    return " ".join(f"{type(exc).__name__}: {exc}".split())[:500]


def run_chunk(
    shipped: ShippedModel,
    case: Case,
    names: tuple[str, ...],
    index: np.ndarray,
    X: np.ndarray,
    summaries: tuple[str, ...],
    histories: tuple[str, ...],
) -> dict[str, Any]:
    """Runs ``index`` (k,) with parameter values X (k, d) named ``names``: their summaries and
    histories, and for each its status ("ok" or "failed") and error message ("" when ok); and
    ``seconds``, the chunk's time in the worker."""
    import time

    from .outputs import summarise

    t0 = time.perf_counter()
    model = model_of(shipped)
    k = len(index)
    out: dict[str, Any] = {
        "sample": np.asarray(index, dtype=np.int64),
        "status": ["ok"] * k,
        "error": [""] * k,
        **{s: np.full(k, np.nan) for s in summaries},
        **{f"history_{c}": [None] * k for c in histories},
    }
    for i in range(k):
        params = {n: float(v) for n, v in zip(names, X[i])}
        try:
            res = model.simulate(case, params=params)
            values = summarise(res, summaries)
        except (NeedlegenError, FloatingPointError) as exc:  # a failed run: recorded, the chunk goes on
            out["status"][i], out["error"][i] = "failed", _one_line(exc)
            continue
        for s, v in zip(summaries, values):
            out[s][i] = v
        for c in histories:
            out[f"history_{c}"][i] = res.column(c).tolist()
        if "t" not in out:
            out["t"] = res.t.tolist()
    out["seconds"] = time.perf_counter() - t0  # the chunk's time in the worker
    return out
