"""Orthonormal Euler-Bernoulli cantilever mode shapes, evaluated stably, and their invariants.

Mode shapes of a uniform clamped-free beam on the nondimensional coordinate xi = x / L in [0, 1]
(Meirovitch, *Fundamentals of Vibrations*, 2001, sec. 7.6; Blevins, *Formulas for Natural
Frequency and Mode Shape*, table 8-1):

    phi_n(xi) = cosh(b xi) - cos(b xi) - s (sinh(b xi) - sin(b xi)),
    s = (cosh b + cos b) / (sinh b + sin b),    cos b cosh b = -1,   b = beta_n L,

normalised so that int_0^1 phi_m phi_n dxi = delta_mn (then phi_n(1) = +-2).

Stable evaluation. For large b the textbook form subtracts two numbers of size e^b / 2 and
loses every digit (mode 15: b ~ 45.6, e^b ~ 6e19). Writing cosh - s sinh with exponentials,

    cosh(b xi) - s sinh(b xi) = 1/2 [(1 - s) e^{b xi} + (1 + s) e^{-b xi}],
    (1 - s) e^{b xi} = 2 e^{b (xi - 1)} (sin b - cos b - e^{-b}) / (1 - e^{-2b} + 2 e^{-b} sin b),
    s = (1 + e^{-2b} + 2 e^{-b} cos b) / (1 - e^{-2b} + 2 e^{-b} sin b),

leaves only exponentials of non-positive arguments. The derivatives follow term by term.

Closed forms used by the tests (integrate phi'''' = b^4 phi by parts with the boundary
conditions phi(0) = phi'(0) = 0, phi''(1) = phi'''(1) = 0):

    int_0^1 phi_n dxi = 2 s / b,   int_0^1 xi phi_n dxi = 2 / b^2,   int_0^1 phi_m'' phi_n'' dxi = b^4 delta_mn.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache

import numpy as np

__all__ = ["cantilever_roots", "CantileverModes", "gauss_legendre"]


def cantilever_roots(n: int) -> np.ndarray:
    """The first ``n`` roots b_k = beta_k L of cos b cosh b = -1 (ascending, nondimensional).

    Solved as cos b + 1 / cosh b = 0 (no overflow) by Newton's method from (k - 1/2) pi.
    """
    roots = np.empty(n)
    for k in range(1, n + 1):
        b = (k - 0.5) * math.pi
        for _ in range(50):
            sech = 1.0 / math.cosh(b) if b < 700 else 0.0
            f = math.cos(b) + sech
            df = -math.sin(b) - sech * math.tanh(b)
            step = f / df
            b -= step
            if abs(step) < 1e-15 * b:
                break
        roots[k - 1] = b
    return roots


@cache
def gauss_legendre(npts: int, panels: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre nodes and weights on [0, 1]: ``panels`` panels of ``npts`` points.

    Nodes by Newton's method on the Legendre polynomial in plain IEEE arithmetic (no LAPACK), so
    that the generated code is bit-for-bit reproducible across NumPy and BLAS builds.
    """
    z, w = [], []
    for i in range(1, npts + 1):
        x = math.cos(math.pi * (i - 0.25) / (npts + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, npts + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = npts * (x * p1 - p0) / (x * x - 1.0)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-16:
                break
        p0, p1 = 1.0, x
        for k in range(2, npts + 1):
            p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
        dp = npts * (x * p1 - p0) / (x * x - 1.0)
        z.append(-x)
        w.append(2.0 / ((1.0 - x * x) * dp * dp))
    xs, ws = [], []
    for j in range(panels):
        a, b = j / panels, (j + 1) / panels
        for zi, wi in zip(z, w):
            xs.append(0.5 * (b - a) * zi + 0.5 * (a + b))
            ws.append(0.5 * (b - a) * wi)
    return np.array(xs), np.array(ws)


class CantileverModes:
    """The first ``n`` orthonormal cantilever modes phi_k(xi), k = 1..n (nondimensional)."""

    def __init__(self, n: int):
        if n < 1:
            raise ValueError("at least one mode is needed")
        self.n = int(n)
        self.b = cantilever_roots(self.n)
        # scalar math (not NumPy's SIMD kernels) keeps these bit-for-bit reproducible
        sig, cpl = [], []
        for b in self.b.tolist():
            em = math.exp(-b)
            den = 1.0 - em * em + 2.0 * em * math.sin(b)
            sig.append((1.0 + em * em + 2.0 * em * math.cos(b)) / den)  # (cosh b + cos b) / (sinh b + sin b)
            cpl.append(2.0 * (math.sin(b) - math.cos(b) - em) / den)  # (1 - s) e^{b xi} = c_plus e^{b (xi - 1)}
        self.sigma = np.array(sig)
        self._c_plus = np.array(cpl)

    def eval(self, xi, deriv: int = 0) -> np.ndarray:
        """d^deriv phi_k / dxi^deriv at ``xi`` (array); shape (n, len(xi)). deriv in 0..3."""
        xi = np.atleast_1d(np.asarray(xi, dtype=float))[None, :]
        b = self.b[:, None]
        s = self.sigma[:, None]
        ep = self._c_plus[:, None] * np.exp(b * (xi - 1.0))  # (1 - s) e^{b xi}
        en = (1.0 + s) * np.exp(-b * xi)  # (1 + s) e^{-b xi}
        c, sn = np.cos(b * xi), np.sin(b * xi)
        if deriv == 0:
            val = 0.5 * (ep + en) - c + s * sn
        elif deriv == 1:
            val = 0.5 * (ep - en) + sn + s * c
        elif deriv == 2:
            val = 0.5 * (ep + en) + c - s * sn
        elif deriv == 3:
            val = 0.5 * (ep - en) - sn - s * c
        else:
            raise ValueError("deriv must be 0, 1, 2 or 3")
        return val * b**deriv

    def eval_textbook(self, xi) -> np.ndarray:
        """The textbook form cosh - cos - s (sinh - sin): loses all digits for high modes."""
        xi = np.atleast_1d(np.asarray(xi, dtype=float))[None, :]
        b = self.b[:, None]
        s = (np.cosh(b) + np.cos(b)) / (np.sinh(b) + np.sin(b))
        return np.cosh(b * xi) - np.cos(b * xi) - s * (np.sinh(b * xi) - np.sin(b * xi))

    def quadrature(self) -> tuple[np.ndarray, np.ndarray]:
        """Nodes and weights on [0, 1] that integrate products of two modes to round-off."""
        panels = max(4, int(math.ceil(self.b[-1] / 4.0)))
        return gauss_legendre(24, panels)

    def eval_exact(self, xi: float, deriv: int = 0) -> list[float]:
        """The stable form at one point with Python's math module (reproducible bit for bit)."""
        out = []
        for b, s, cp in zip(self.b.tolist(), self.sigma.tolist(), self._c_plus.tolist()):
            ep = cp * math.exp(b * (xi - 1.0))
            en = (1.0 + s) * math.exp(-b * xi)
            c, sn = math.cos(b * xi), math.sin(b * xi)
            val = (
                0.5 * (ep + en) - c + s * sn,
                0.5 * (ep - en) + sn + s * c,
                0.5 * (ep + en) + c - s * sn,
                0.5 * (ep - en) - sn - s * c,
            )[deriv]
            out.append(val * b**deriv)
        return out

    def slope_integrals(self, points: Sequence[float] = ()) -> dict[str, np.ndarray]:
        """Integrals of products of the mode slopes phi_k' (d/dxi) on [0, 1], for the foreshortening.

        ``gam`` int_0^1 phi_k' phi_l', ``gam0`` int_0^1 (1 - xi) phi_k' phi_l' and ``gam1``
        int_0^1 (1 - xi^2) / 2 phi_k' phi_l' (the mass-weighted forms, by parts:
        int_0^1 int_0^xi f ds dxi = int_0^1 (1 - s) f ds), each (n, n); ``at`` (len(points), n, n)
        the partial integrals int_0^xi_p phi_k' phi_l' up to each point. Composite Gauss-Legendre
        and ``math.fsum``, as :meth:`invariants` (reproducible bit for bit).
        """
        n = self.n
        fs = math.fsum

        def table(a: float, b: float, weight) -> list[list[float]]:
            xi, w = self.quadrature()
            xs = [a + (b - a) * x for x in xi.tolist()]
            ws = [(b - a) * wj * weight(x) for x, wj in zip(xs, w.tolist())]
            d1 = [self.eval_exact(x, 1) for x in xs]
            return [[fs(wj * d1[j][k] * d1[j][m] for j, wj in enumerate(ws)) for m in range(n)] for k in range(n)]

        return {
            "gam": np.array(table(0.0, 1.0, lambda x: 1.0)),
            "gam0": np.array(table(0.0, 1.0, lambda x: 1.0 - x)),
            "gam1": np.array(table(0.0, 1.0, lambda x: 0.5 * (1.0 - x * x))),
            "at": np.array([table(0.0, float(xp), lambda x: 1.0) for xp in points]).reshape(len(points), n, n),
        }

    def invariants(self) -> dict[str, np.ndarray]:
        """Nondimensional shape integrals on [0, 1], by composite Gauss-Legendre quadrature.

        Returns a dict of arrays: ``a`` int phi_k, ``b`` int xi phi_k, ``c`` int phi_k phi_l,
        ``k`` int phi_k'' phi_l'', ``tip`` phi_k(1), ``tip_slope`` phi_k'(1).
        Dimensional forms: int_0^L rho A psi_k dx = rho A L a_k with psi_k(x) = phi_k(x / L), etc.
        Sums are correctly rounded (math.fsum) and the modes evaluated with ``math``: the values do
        not depend on summation order, BLAS or SIMD, so generated code is reproducible.
        """
        xi, w = self.quadrature()
        xs, ws = xi.tolist(), w.tolist()
        ph = [self.eval_exact(x) for x in xs]  # [point][mode]
        d2 = [self.eval_exact(x, 2) for x in xs]
        n = self.n
        fs = math.fsum
        a = [fs(wj * ph[j][k] for j, wj in enumerate(ws)) for k in range(n)]
        bb = [fs(wj * xs[j] * ph[j][k] for j, wj in enumerate(ws)) for k in range(n)]
        c = [[fs(wj * ph[j][k] * ph[j][m] for j, wj in enumerate(ws)) for m in range(n)] for k in range(n)]
        kk = [[fs(wj * d2[j][k] * d2[j][m] for j, wj in enumerate(ws)) for m in range(n)] for k in range(n)]
        return {
            "a": np.array(a),
            "b": np.array(bb),
            "c": np.array(c),
            "k": np.array(kk),
            "tip": np.array(self.eval_exact(1.0)),
            "tip_slope": np.array(self.eval_exact(1.0, 1)),
        }
