"""The tight-tolerance reference path: SciPy's implicit Runge-Kutta (Radau IIA, order 5) or DOP853.

It integrates the continuous elastic equations qdd = ode(t, q, qd, b(t), p, u) (the compiled
right-hand side and, for Radau, its exact compiled Jacobian) independently of the fixed-step
scheme, and is used by the tests to validate it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["integrate_reference"]


def integrate_reference(
    rhs: Callable[[float, np.ndarray], np.ndarray],
    jac: Callable[[float, np.ndarray], np.ndarray] | None,
    y0: np.ndarray,
    t_out: np.ndarray,
    breakpoints: Sequence[float] = (),
    rtol: float = 1e-10,
    atol: float | np.ndarray = 1e-13,
    method: str = "Radau",
) -> np.ndarray:
    """Integrate y' = rhs(t, y) to the times ``t_out`` with Radau, restarting at ``breakpoints``.

    Between two breakpoints a and b the right-hand side is evaluated at times clipped to
    [a + eps, b - eps] (eps = 1e-12 (b - a)), so that a discontinuity at a breakpoint (the
    Heaviside step) is seen from the correct side. Returns y at ``t_out``, shape (len(t_out), ny).
    """
    from scipy.integrate import solve_ivp

    from ..errors import DivergenceError

    t_out = np.asarray(t_out, dtype=float)
    t0, t1 = float(t_out[0]), float(t_out[-1])
    cuts = [t0] + sorted(b for b in breakpoints if t0 < b < t1) + [t1]
    y = np.asarray(y0, dtype=float).copy()
    out = np.empty((t_out.size, y.size))
    out[0] = y
    for a, b in zip(cuts[:-1], cuts[1:]):
        eps = 1e-12 * (b - a)

        def f(t, yy, a=a, b=b, eps=eps):
            return rhs(min(max(t, a + eps), b - eps), yy)

        def fj(t, yy, a=a, b=b, eps=eps):
            return jac(min(max(t, a + eps), b - eps), yy)

        mask = (t_out > a) & (t_out <= b)
        te = t_out[mask]
        if te.size == 0 or te[-1] != b:
            te = np.append(te, b)
        sol = solve_ivp(
            f,
            (a, b),
            y,
            method=method,
            t_eval=te,
            rtol=rtol,
            atol=atol,
            **({"jac": fj} if jac is not None and method in ("Radau", "BDF", "LSODA") else {}),
        )
        if not sol.success:
            raise DivergenceError(f"reference integration failed on [{a}, {b}] s: {sol.message}")
        out[mask] = sol.y.T[: int(mask.sum())]
        y = sol.y[:, -1]
    return out
