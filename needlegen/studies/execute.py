"""Running a study on Dask: chunks of samples as tasks, each chunk's results a Parquet part, resumable.

The client draws every sample (:mod:`.sampling`, seeded), loads the case and the model, and ships
the model to the workers (:mod:`.worker`). Chunks of ``study.chunk`` samples (a property of the
study, so the results do not depend on the number of workers) are Dask tasks; each finished
chunk is written at once as ``OUT/<name>.parts/chunk-<k>.parquet`` (atomically, with the study's
hash in its metadata). An interrupted study (killed, or stopped by ``max_chunks``) resumes: the
parts already written with the same hash are kept and only the missing chunks run. When every
chunk is in, the parts are joined into ``OUT/<name>.parquet`` (one row per sample, sorted: the
varied parameters, the summaries, ``status`` and ``error``, and the histories as list columns;
the output times and the study in the file's metadata), atomically, and the parts folder is
removed. The hash covers the study, the case's text and the model's sources: a changed study
never mixes with old parts (it is refused, naming the folder to remove).

Cluster: a :class:`distributed.LocalCluster` of worker processes (one per core, one thread each)
by default, or an existing scheduler by address (``scheduler="tcp://host:8786"``).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import shutil
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import CaseError, NeedlegenError
from ..results.files import atomic_write
from .spec import Study, load_study

__all__ = ["StudyResult", "run_study", "read_results"]

log = logging.getLogger("needlegen")
META_KEY = b"needlegen.study"


@dataclass
class StudyResult:
    """The results of a study: one row per sample (columns by name), and how the run went."""

    study: Study
    path: Path
    columns: dict[str, np.ndarray]
    t: np.ndarray  #: the output times of the histories [s]
    info: dict[str, Any] = field(default_factory=dict)
    complete: bool = True  #: False: stopped (max_chunks) with chunks missing; no columns yet
    summary: dict[str, Any] = field(default_factory=dict)  #: the report's statistics and indices, once written

    def _check(self) -> None:
        if not self.complete:
            raise CaseError(
                f"study {self.study.name!r} stopped with {self.info.get('chunks_missing')} chunks missing (its parts "
                f"are in {self.path}): run it again to finish it"
            )

    @property
    def ok(self) -> np.ndarray:
        """True for the samples whose run succeeded."""
        self._check()
        return self.columns["status"] == "ok"

    def __len__(self) -> int:
        self._check()
        return len(self.columns["sample"])


def _table(study: Study, part: dict[str, Any], X: np.ndarray):
    import pyarrow as pa

    cols: dict[str, Any] = {"sample": pa.array(part["sample"], pa.int64())}
    for j, name in enumerate(study.names):
        cols[name] = pa.array(X[part["sample"], j], pa.float64())
    for s in study.summaries:
        cols[s] = pa.array(part[s], pa.float64())
    cols["status"] = pa.array(part["status"], pa.string())
    cols["error"] = pa.array(part["error"], pa.string())
    for c in study.histories:
        cols[f"history_{c}"] = pa.array(part[f"history_{c}"], pa.list_(pa.float64()))
    return pa.table(cols)


def code_digest() -> str:
    """A hash of the Python code that turns a study's samples into results (needlegen's runtime,
    simulation, results and studies sources): a study resumed after an upgrade that changed it
    starts afresh rather than joining parts of two versions."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for sub in ("runtime", "simulation", "studies", "results"):
        for f in sorted((root / sub).glob("*.py")):
            h.update(f.name.encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


def _write_parquet(path: Path, table, meta: dict[str, Any]) -> None:
    import pyarrow.parquet as pq

    table = table.replace_schema_metadata({META_KEY: json.dumps(meta, sort_keys=True).encode()})
    atomic_write(path, lambda tmp: pq.write_table(table, tmp))


def _meta_of(path: Path) -> dict[str, Any] | None:
    import pyarrow.parquet as pq

    try:
        md = pq.read_schema(path).metadata or {}
        return json.loads(md[META_KEY])
    except Exception:  # missing, cut short (pyarrow's ArrowInvalid), or not ours: not a part
        return None


def read_results(path: str | Path) -> StudyResult:
    """A study's results file, read back."""
    import pyarrow.parquet as pq

    path = Path(path)
    meta = _meta_of(path)
    if meta is None:
        raise CaseError(f"{path} is not a needlegen study's results file")
    table = pq.read_table(path)
    cols = {}
    for name in table.column_names:
        col = table.column(name)
        cols[name] = np.array(col.to_pylist(), dtype=object) if name.startswith("history_") else col.to_numpy()
    study = Study.from_json(meta["study"])
    return StudyResult(study, path, cols, np.array(meta.get("t") or []), dict(meta.get("info", {})))


@contextlib.contextmanager
def _sigint_ignored() -> Iterator[None]:
    """SIGINT ignored while the cluster's processes are started: they inherit it (Python keeps an
    ignored SIGINT ignored), so a Ctrl-C at the terminal, sent to the whole process group, stops the
    client alone, which then closes the cluster (and the workers print no tracebacks)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _dependencies(study: Study) -> None:
    """The study extra's packages, checked before anything is drawn or written."""
    import importlib.util

    need = ["dask", "distributed", "pyarrow", *(["SALib"] if study.method == "sobol" else [])]
    missing = [m for m in need if importlib.util.find_spec(m) is None]
    if missing:
        raise CaseError(
            f"studies need {', '.join(missing)}, which {'is' if len(missing) == 1 else 'are'} not installed: "
            "pip install 'needlegen[study]'"
        )


def _client(workers: int | None, scheduler: str | None):
    """A Dask client: of a new local cluster of ``workers`` processes, or of the given scheduler."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise CaseError(
            "studies run on Dask, which is not installed: pip install 'needlegen[study]' (dask, distributed, "
            "pyarrow, SALib)"
        ) from None
    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), None
        except (OSError, TimeoutError, ValueError) as exc:
            raise CaseError(
                f"cannot reach the Dask scheduler at {scheduler!r}: {exc}; check the address (tcp://host:port)"
            ) from None
    import dask

    n = workers or os.cpu_count() or 1
    # Dask sets MALLOC_TRIM_THRESHOLD_ in its workers, which turns off glibc's adaptive mmap
    # threshold: every run's arrays of kinematics and outputs are then mapped and unmapped afresh,
    # and a run costs 40 % more (measured, 9.2 against 6.5 ms). The one-thread settings are kept.
    # (dashboard_address=None still binds the HTTP server to 8787 and warns when that port is taken;
    # ":0" takes any free port, quietly.)
    environ = {"OMP_NUM_THREADS": 1, "MKL_NUM_THREADS": 1, "OPENBLAS_NUM_THREADS": 1}
    try:
        with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}), _sigint_ignored():
            cluster = LocalCluster(
                n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=logging.ERROR
            )
    except (RuntimeError, OSError) as exc:
        raise CaseError(
            f"could not start a local Dask cluster of {n} worker processes ({exc}); the worker processes re-import "
            'the main module: in a script, call the study under `if __name__ == "__main__":` (or use the command '
            "line, or give a scheduler)"
        ) from None
    return Client(cluster), cluster


def run_study(
    study: Study | str | Path,
    *,
    out: str | Path = "results",
    workers: int | None = None,
    scheduler: str | None = None,
    max_chunks: int | None = None,
    report: bool = True,
    progress: bool = False,
) -> StudyResult:
    """Run ``study`` (a :class:`Study` or a study file) on Dask; its results (module docstring).

    ``workers``: processes of the local cluster (default: one per core); ``scheduler``: the address
    of an existing Dask scheduler instead. ``max_chunks``: run at most that many of the missing
    chunks and stop (the rest on the next call). ``report``: write the report PNG and the summary
    statistics JSON next to the results. ``progress``: a progress bar on stderr."""
    from ..runtime.model import load_spec
    from ..simulation.cases import case_to_toml, load_case
    from .outputs import check_summary
    from .sampling import samples
    from .worker import ship

    if not isinstance(study, Study):
        study = load_study(study)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 1024):
        raise CaseError(f"workers must be a whole number in 1 .. 1024, got {workers!r}")
    if workers is not None and scheduler:
        raise CaseError("give either workers (a local cluster) or a scheduler (an existing cluster), not both")
    if max_chunks is not None and (
        isinstance(max_chunks, bool) or not isinstance(max_chunks, int) or not 1 <= max_chunks <= 10**9
    ):
        raise CaseError(f"max_chunks must be a whole number >= 1, got {max_chunks!r}")
    _dependencies(study)
    t_start = time.perf_counter()
    case = load_case(study.case)
    model = load_spec(case.model_spec(**study.model))
    unknown = [n for n in study.names if n not in model.param_names]
    if unknown:
        raise CaseError(
            f"study {study.name!r} varies {', '.join(unknown)}, which model {model.model_id} does not have; "
            f"its parameters: {', '.join(model.param_names)}"
        )
    columns = ("Fx", "Fy", "Fz", "Mx", "My", "Mz", "tip_x", "tip_y", "tip_z", *model.output_names)
    for s in study.summaries:
        check_summary(s, f"study {study.name!r}", columns)
    for c in study.histories:
        if c not in columns:
            raise CaseError(f"study {study.name!r}: history {c!r} is not an output column ({', '.join(columns)})")
    X = samples(study)
    n = len(X)
    # what decides the results: the study, the case, the model's sources, the samples drawn (a
    # SciPy or SALib that draws differently) and the code that runs them
    samples_hash = hashlib.sha256(np.ascontiguousarray(X).tobytes()).hexdigest()
    digest = study.digest("\n".join([case_to_toml(case), str(model.meta["c_sha256"]), samples_hash, code_digest()]))
    out = Path(out)
    final = out / f"{study.name}.parquet"
    parts = out / f"{study.name}.parts"
    if final.exists() and (m := _meta_of(final)) is not None and m.get("digest") == digest:
        shutil.rmtree(parts, ignore_errors=True)  # left by a clean-up that was interrupted
        res = read_results(final)
        res.info.update(chunks_run=0, workers=0, seconds=time.perf_counter() - t_start, already_complete=True)
        if report:
            _report(res, out)
        return res
    n_chunks = math.ceil(n / study.chunk)
    manifest = parts / "study.json"
    if manifest.exists():
        try:
            old = json.loads(manifest.read_text()).get("digest")
        except (OSError, ValueError):
            old = None
        if old != digest:
            raise CaseError(
                f"{parts} holds the parts of another version of study {study.name!r} (its study, case, model or "
                "needlegen changed): remove that folder, or give another --out"
            )
    done = set()
    for k in range(n_chunks):
        m = _meta_of(parts / f"chunk-{k:06d}.parquet")
        if m is not None and m.get("digest") == digest and m.get("chunk") == k:
            done.add(k)
    todo = [k for k in range(n_chunks) if k not in done]
    if max_chunks is not None:
        todo = todo[:max_chunks]
    nworkers = 0
    worker_seconds = 0.0
    t_runs = time.perf_counter()
    if todo:
        client, cluster = _client(workers, scheduler)  # before anything is written: a bad address writes nothing
        try:
            if not manifest.exists():
                parts.mkdir(parents=True, exist_ok=True)
                text = json.dumps({"digest": digest, "study": study.to_json()})
                atomic_write(manifest, lambda tmp: _write_text(tmp, text))
            nworkers = len(client.scheduler_info()["workers"])
            from distributed import as_completed

            from .worker import run_chunk, warm

            package = ship(model)
            shipped = client.scatter(package, broadcast=True)
            case_f = client.scatter(case, broadcast=True)
            client.run(warm, package)  # every worker loads the model (and its imports) before the clock starts
            t_runs = time.perf_counter()  # the chunks' run, from the first task submitted
            futures = []
            for k in todo:
                idx = np.arange(k * study.chunk, min(n, (k + 1) * study.chunk))
                fut = client.submit(
                    run_chunk,
                    shipped,
                    case_f,
                    study.names,
                    idx,
                    X[idx],
                    study.summaries,
                    study.histories,
                    key=f"needlegen-study-{digest[:12]}-chunk-{k}",
                    pure=False,
                )
                futures.append(fut)
            bar = _bar(progress, sum(min(n, (k + 1) * study.chunk) - k * study.chunk for k in todo), study.name)
            try:
                for fut in as_completed(futures):
                    part = fut.result()
                    worker_seconds += float(part.get("seconds", 0.0))
                    k = int(part["sample"][0]) // study.chunk
                    t_out = part.get("t", [])
                    meta = {"digest": digest, "chunk": k, "t": t_out}
                    _write_parquet(parts / f"chunk-{k:06d}.parquet", _table(study, part, X), meta)
                    done.add(k)
                    if bar is not None:
                        bar.update(len(part["sample"]))
            finally:
                if bar is not None:
                    bar.close()
            run_seconds = time.perf_counter() - t_runs
        except NeedlegenError:
            raise
        except Exception as exc:  # a worker's task failed outside a run (a bug, a lost worker)
            why = " ".join(str(exc).split())[:300]
            raise CaseError(
                f"study {study.name!r} stopped: a task failed ({type(exc).__name__}: {why}); "
                f"the chunks finished are kept in {parts}: run the study again to resume"
            ) from None
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    missing = [k for k in range(n_chunks) if k not in done]  # the parts checked or written here
    info = {
        "runs": n,
        "chunks": n_chunks,
        "chunks_run": len(todo),
        "workers": nworkers,
        "run_seconds": run_seconds if todo else 0.0,  # wall time of the chunks' run
        "worker_seconds": worker_seconds,  # the chunks' own time in the workers, summed
        "digest": digest,
    }
    if missing:
        info["chunks_missing"] = len(missing)
        return StudyResult(study, parts, {}, np.zeros(0), info, complete=False)
    res = _join(study, parts, final, digest, n_chunks, info)
    shutil.rmtree(parts, ignore_errors=True)
    res.info["seconds"] = time.perf_counter() - t_start
    if report:
        _report(res, out)
    return res


def _join(study: Study, parts: Path, final: Path, digest: str, n_chunks: int, info: dict) -> StudyResult:
    import pyarrow as pa
    import pyarrow.parquet as pq

    t: list[float] = []  # the output times, from the first part that has any (a part of failed runs has none)
    for k in range(n_chunks):
        m = _meta_of(parts / f"chunk-{k:06d}.parquet")
        if m is None or m.get("digest") != digest or m.get("chunk") != k:
            raise CaseError(f"{parts}: chunk {k} is not this study's; remove that folder and run the study again")
        t = t or list(m.get("t") or [])
    tables = [pq.read_table(parts / f"chunk-{k:06d}.parquet") for k in range(n_chunks)]
    table = pa.concat_tables(tables).sort_by("sample")
    failed = int(pa.compute.sum(pa.compute.equal(table.column("status"), "failed")).as_py() or 0)
    info = {**info, "failed": failed}
    _write_parquet(final, table, {"digest": digest, "t": t, "study": study.to_json(), "info": info})
    return read_results(final)


def _bar(on: bool, total: int, name: str):
    if not on:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=f"study {name}", unit="run", leave=False)


def _report(res: StudyResult, out: Path) -> None:
    from .report import write_report

    res.summary = write_report(res, out)


def _write_text(path: str, text: str) -> None:
    Path(path).write_text(text)
