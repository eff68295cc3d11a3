"""The one test of a failed step, shared by the Stepper, simulate, the sensitivities and the adjoint.

A step has failed when any state, tangent or output is not finite (the step's health output y[9]
is NaN or inf then, see :mod:`needlegen.codegen.functions`), when the relative residual of its
equations after the Newton iterations exceeds :data:`RESIDUAL_TOL`, or when the shaft runs away:
the tip (or, where outputs are not at hand, an elastic coordinate) beyond :data:`RUNAWAY_LENGTHS`
free lengths.
"""

from __future__ import annotations

import numpy as np

from ..errors import DivergenceError

__all__ = ["RESIDUAL_TOL", "RUNAWAY_LENGTHS", "first_failed_step", "raise_divergence"]

RESIDUAL_TOL = 1e-6
RUNAWAY_LENGTHS = 10.0


def first_failed_step(L: float, nf: int, states: list[np.ndarray], Y: np.ndarray | None = None) -> int | None:
    """Index of the first failed row of a chunk of steps, else None.

    ``states``: arrays (m, ...) of the chunk's accumulated states (and tangents); ``Y`` (m, ny) the
    step outputs [F, M, tip, res, ...] when the chunk has them.
    """
    m = states[0].shape[0]
    bad = np.zeros(m, dtype=bool)
    for X in states:
        bad |= ~np.isfinite(X.reshape(m, -1)).all(axis=1)
    if Y is not None:
        bad |= ~np.isfinite(Y).all(axis=1)
        bad |= ~(Y[:, 9] <= RESIDUAL_TOL)
        bad |= np.linalg.norm(Y[:, 6:9], axis=1) > RUNAWAY_LENGTHS * L
    else:
        bad |= np.abs(states[0][:, :nf]).max(axis=1) > RUNAWAY_LENGTHS * L
    return int(np.argmax(bad)) if bad.any() else None


def raise_divergence(what: str, t: float, step: int, dt: float, y: np.ndarray | None, before: np.ndarray) -> None:
    detail = f"y = {one_line(y)}, " if y is not None else ""
    fix = "reduce dt, lower rho_inf or check the loads"
    if y is not None and np.all(np.isfinite(y)) and y[9] > RESIDUAL_TOL:  # finite, but not converged
        fix = (
            f"the step's Newton updates left a relative residual of {y[9]:.2g} (> {RESIDUAL_TOL:g}): "
            "raise newton_iterations (ModelSpec; on the rigid-finite-element shaft a count given replaces its "
            "3 updates and refresh: give 8 or more), reduce dt or check the loads"
        )
    raise DivergenceError(
        f"{what} diverged at t = {t:.6g} s (step {step}, dt = {dt} s): {detail}state before = {one_line(before)}; {fix}"
    )


def one_line(a: np.ndarray, edge: int = 6) -> str:
    """An array in one line of a message (the first and last ``edge`` entries of a long one)."""
    return np.array2string(np.asarray(a), precision=4, max_line_width=10**6, threshold=2 * edge, edgeitems=edge)
