"""The one run loop: a case prepared once (checks, defaults, inputs), then swept through the compiled steps.

:func:`prepare` checks a case against a model and fixes the time grid, parameters, inputs and
initial values; :func:`sweep` advances the run through a compiled batch function (``batch_steps``
steps per call) and its single-step twin for the remainder, with every buffer addressed by the
names in the model's metadata, base kinematics evaluated a block at a time, and one divergence
check (:func:`needlegen.runtime.divergence.first_failed_step`) on every chunk. simulate, the
forward sensitivities and the adjoint's forward sweep all run through it.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import CaseError
from ..runtime.divergence import first_failed_step, raise_divergence

if TYPE_CHECKING:
    from ..runtime.model import Model
    from .cases import Case
    from .trajectory import Trajectory

__all__ = ["Run", "prepare", "check_case", "sweep"]

#: internal steps whose base kinematics are evaluated together, in batches (bounded memory)
KINEMATICS_BLOCK_BATCHES = 64


@dataclass
class Run:
    """A fixed-step run, checked and prepared: case, parameters, time grid, inputs, initial values."""

    case: Case
    p: np.ndarray
    dt: float
    every: int  #: internal steps per output sample
    n: int  #: internal steps
    times: np.ndarray  #: (n + 1,) internal step times [s]
    rho: float
    traj: Trajectory
    U: np.ndarray  #: (n + 1, 3) tip force input in F at every step time [N]
    q0: np.ndarray
    qd0: np.ndarray

    @property
    def integ(self) -> np.ndarray:
        """The integrator settings input [h (s), rho_inf (-)]."""
        return np.array([self.dt, self.rho])

    @property
    def n_out(self) -> int:
        return self.n // self.every

    def chunks(self, Nb: int) -> Iterator[tuple[int, int]]:
        """(k, m): steps k + 1 .. k + m, in whole batches of Nb, then the remainder one step at a time."""
        k = 0
        while k < self.n:
            m = Nb if self.n - k >= Nb else 1
            yield k, m
            k += m


def available_memory() -> int:
    """Bytes of memory available to a new allocation (Linux: MemAvailable; else physical memory)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not a POSIX system
        return 1 << 34


def run_bytes(model: Model, n: int, every: int, step: str = "step", keep: str = "samples") -> int:
    """An estimate of the memory a run of ``n`` steps needs: the step times and inputs (4 floats a
    step), and per kept row (every ``every``-th step, or every step with ``keep="all"``) the step
    function's outputs and the base kinematics, twice (the kept arrays and the result's copies)."""
    sig = model.meta["functions"].get(step, {"outputs": []})
    width = sum(int(np.prod(o["shape"])) for o in sig["outputs"]) + 24
    rows = n // (every if keep == "samples" else 1) + 1
    return 8 * (4 * (n + 1) + 2 * rows * width)


def check_size(model: Model, name: str, n: int, every: int, dt: float, step: str = "step", keep: str = "samples"):
    """Refuse a run that cannot fit in memory, with the numbers and the fix, before anything is allocated."""
    need, have = run_bytes(model, n, every, step, keep), available_memory()
    if need > 0.8 * have:
        raise CaseError(
            f"case {name!r}: {n:,} steps of dt = {dt:g} s need about {need / 2**30:.3g} GiB of memory, and "
            f"{have / 2**30:.3g} GiB are available: shorten t_end, take a larger dt or output_dt, or split the run"
        )


def check_case(model: Model, case: Case | None, params, dt, output_dt, t_end, step: str = "step", keep="samples"):
    """The case (or a default one), its parameter vector and time grid, checked against ``model``
    (and the run's size against the memory available, for the step function ``step``)."""
    from .cases import MAX_STEPS, Case

    case = case or Case(name="custom")
    need = case.model_spec(model.spec.shaft, stiffening=model.spec.stiffening)
    exact = case.stiffening and model.spec.geometric_stiffness  # a geometrically exact shaft meets the need
    if case.stiffening is not None and case.stiffening != model.spec.stiffening and not exact:
        raise CaseError(
            f"case {case.name!r} asks for stiffening = {str(case.stiffening).lower()} (its [model] table); this "
            f"model is {model.model_id}: load the case's model with needlegen.load_for_case(case)"
        )
    if need.structure_key() != model.spec.structure_key():
        raise CaseError(
            f"case {case.name!r} needs a model with its own loads ({need.model_id}); "
            f"this model is {model.model_id}: load it with needlegen.load_for_case(case)"
        )
    declared = {q.name: q.default for q in case.extra_params if np.isfinite(q.default)}
    values = {**declared, **case.params, **(params or {})}
    p = model.parameters(values)
    for name, v in (("dt", dt), ("output_dt", output_dt), ("t_end", t_end)):
        if v is not None and not (np.isfinite(v) and v > 0):
            raise CaseError(f"{name} must be a positive number of seconds, got {v}")
    dt = float(dt if dt is not None else case.dt)
    output_dt = float(output_dt if output_dt is not None else case.output_dt)
    t_end = float(t_end if t_end is not None else case.t_end)
    if not (t_end / dt < MAX_STEPS and output_dt / dt < MAX_STEPS):
        raise CaseError(f"t_end / dt = {t_end / dt:.3g} steps; at most {MAX_STEPS:.0e} are possible: take a larger dt")
    n = int(round(t_end / dt))
    every = int(round(output_dt / dt))
    if every < 1 or abs(every * dt - output_dt) > 1e-9 * output_dt:
        raise CaseError(f"output_dt = {output_dt} s must be a whole multiple of dt = {dt} s")
    if abs(n * dt - t_end) > 1e-6 * t_end:
        raise CaseError(f"t_end = {t_end} s must be a whole multiple of dt = {dt} s")
    check_size(model, case.name, n, every, dt, step, keep)
    times = np.arange(n + 1) * dt
    return case, p, dt, every, n, times


def prepare(
    model: Model,
    case,
    params,
    dt,
    output_dt,
    t_end,
    rho_inf,
    q0,
    qd0,
    inputs,
    trajectory,
    step: str = "step",
    keep: str = "samples",
) -> Run:
    """The checks and defaults every fixed-step run shares (simulate, sensitivities, adjoint);
    ``step`` and ``keep`` are those of its sweep (for the memory estimate)."""
    case, p, dt, every, n, times = check_case(model, case, params, dt, output_dt, t_end, step, keep)
    rho = case.rho_inf if rho_inf is None else float(rho_inf)
    if not 0.0 <= rho <= 1.0:
        raise CaseError(f"rho_inf must lie in [0, 1], got {rho}")
    if inputs is None:
        U = np.zeros((n + 1, 3))
    else:
        U = np.ascontiguousarray(inputs, dtype=float)
        if U.shape != (n + 1, 3):
            raise CaseError(f"inputs must have shape ({n + 1}, 3), got {U.shape}")
    nf = model.nf
    q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
    qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
    if q0.shape != (nf,) or qd0.shape != (nf,):
        raise CaseError(f"q0 and qd0 must have {nf} entries (the elastic coordinates), got {q0.size} and {qd0.size}")
    return Run(case, p, dt, every, n, times, rho, trajectory or case.trajectory(), U, q0, qd0)


def sweep(
    model: Model,
    run: Run,
    *,
    batch: str,
    step: str,
    state: Mapping[str, np.ndarray],
    fixed: Mapping[str, Any],
    keep: str = "samples",
    what: str = "simulation",
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, np.ndarray]:
    """Advance ``run`` through compiled ``batch``/``step`` from ``state`` (accumulated inputs by name).

    The accumulated inputs (``x``, or ``x`` and ``dx``) are the first inputs of both functions and
    their first outputs continue them; ``t1``, ``b1`` and ``u1`` are filled per step, ``fixed``
    (``integ``, ``p``, ``dp``) once. ``keep="samples"``: rows at the output samples (index 0 the
    initial state, left for the caller); ``"all"``: every step. Returns each output by its
    single-step name, (rows, size), ``"b1"``, the base kinematics at the kept rows, and
    ``"max_residual"`` (1,), the largest relative residual of all steps (0 without outputs y).
    Raises :class:`~needlegen.errors.DivergenceError` naming the time and state of a failed step.
    ``progress(done, total)`` is called after every chunk of steps.
    """
    fb, fs = model.new_cfunction(batch), model.new_cfunction(step)
    names = list(state)
    for f in (fb, fs):
        for fixed_name, v in fixed.items():
            f.set_matrix(fixed_name, v)
    Nb = int(model.layout["batch_steps"])
    stride = run.every if keep == "samples" else 1
    rows = run.n // stride + 1
    out_names = fs.out_names
    sizes = [int(np.prod(s)) for s in fs.shapes_out]
    kept = {nm: np.empty((rows, sz)) for nm, sz in zip(out_names, sizes)}
    kept["b1"] = np.empty((rows, 24))
    cur = {nm: np.asarray(v, float).ravel(order="F").copy() for nm, v in state.items()}
    has_y = "y1" in out_names
    L = float(run.p[model.params.index["L"]])
    block = KINEMATICS_BLOCK_BATCHES * Nb
    Bblk, blk0 = np.empty((0, 24)), 1
    dt = run.dt
    max_res = 0.0
    for k, m in run.chunks(Nb):
        f = fb if m == Nb else fs
        idx = np.arange(k + 1, k + 1 + m)
        if idx[-1] >= blk0 + len(Bblk):
            blk0 = k + 1
            Bblk = run.traj.kinematics(np.arange(blk0, min(run.n, k + block) + 1) * dt)
        B = Bblk[k + 1 - blk0 : k + 1 - blk0 + m]
        for state_name in names:
            f.set(state_name, cur[state_name])
        f.set("t1", idx * dt)
        f.set("b1", B)
        f.set("u1", run.U[k + 1 : k + 1 + m])
        f()
        segs = [o.reshape(m, -1) for o in f.outputs]
        states = segs[: len(names)]
        Y = segs[out_names.index("y1")] if has_y else None
        i = first_failed_step(L, model.nf, states, Y)
        if i is not None:
            before = states[0][i - 1] if i > 0 else cur[names[0]]
            raise_divergence(
                f"{what} of {run.case.name!r}", idx[i] * dt, int(idx[i]), dt, None if Y is None else Y[i], before
            )
        if Y is not None:
            max_res = max(max_res, float(Y[:, 9].max()))
        sel = (idx % stride == 0) if stride > 1 else slice(None)
        rows_k = idx[sel] // stride
        for out_name, seg in zip(out_names, segs):
            kept[out_name][rows_k] = seg[sel]
        kept["b1"][rows_k] = B[sel]
        for nm, seg in zip(names, states):
            cur[nm] = seg[-1].copy()
        if progress is not None:
            progress(k + m, run.n)
    kept["max_residual"] = np.array([max_res])
    return kept
