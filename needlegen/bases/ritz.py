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
    """Composite Gauss-Legendre nodes and weights on [0, 1]: ``panels`` panels of ``npts`` points."""
    z, w = np.polynomial.legendre.leggauss(npts)
    edges = np.linspace(0.0, 1.0, panels + 1)
    xs, ws = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        xs.append(0.5 * (b - a) * z + 0.5 * (a + b))
        ws.append(0.5 * (b - a) * w)
    return np.concatenate(xs), np.concatenate(ws)


class CantileverModes:
    """The first ``n`` orthonormal cantilever modes phi_k(xi), k = 1..n (nondimensional)."""

    def __init__(self, n: int):
        if n < 1:
            raise ValueError("at least one mode is needed")
        self.n = int(n)
        self.b = cantilever_roots(self.n)
        b = self.b
        em = np.exp(-b)
        den = 1.0 - em**2 + 2.0 * em * np.sin(b)
        #: s_k = (cosh b + cos b) / (sinh b + sin b), stable
        self.sigma = (1.0 + em**2 + 2.0 * em * np.cos(b)) / den
        # (1 - s) e^{b xi} = c_plus * e^{b (xi - 1)}
        self._c_plus = 2.0 * (np.sin(b) - np.cos(b) - em) / den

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

    def invariants(self) -> dict[str, np.ndarray]:
        """Nondimensional shape integrals on [0, 1], by composite Gauss-Legendre quadrature.

        Returns a dict of arrays: ``a`` int phi_k, ``b`` int xi phi_k, ``c`` int phi_k phi_l,
        ``k`` int phi_k'' phi_l'', ``tip`` phi_k(1), ``tip_slope`` phi_k'(1).
        Dimensional forms: int_0^L rho A psi_k dx = rho A L a_k with psi_k(x) = phi_k(x / L), etc.
        """
        xi, w = self.quadrature()
        ph = self.eval(xi)
        d2 = self.eval(xi, 2)
        return {
            "a": ph @ w,
            "b": ph @ (w * xi),
            "c": (ph * w) @ ph.T,
            "k": (d2 * w) @ d2.T,
            "tip": self.eval(1.0)[:, 0],
            "tip_slope": self.eval(1.0, 1)[:, 0],
        }
