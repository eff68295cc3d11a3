"""Exact discretisation of the elastic equations for a base that does not rotate (the exponential step).

For a base that is fixed or translates (orientation constant, omega = alpha = 0), the linear
elastic equations of every model without load plugins are

    M qdd + C qd + K q = f(t) = f_c(t) + H(t - t_B) f_B,

with constant M, C, K (for given parameters p) and a force f that depends on time only through the
base acceleration, the tip input u, gravity (f_c, continuous) and the paper's tip step (a jump of
f_B at t_B). In first-order form, with z = [q, qd] and g = M^-1 f,

    z' = A z + B g(t),   A = [[0, I], [-M^-1 K, -M^-1 C]],   B = [[0], [I]].

Over a step [t0, t1] of length h, with g_c held to first order (linear between its values g0, g1 at
the ends; exact for base accelerations and inputs linear in time), the exact solution is

    z1 = Phi z0 + G0 g0 + G1 (g1 - g0) + J,
    Phi = e^{A h},   G0 = int_0^h e^{A s} ds B,   G1 = int_0^h e^{A (h - s)} (s / h) ds B,

(the linear equations give the acceleration at the step's end as qdd1 = A2 z1 + g(t1)),

and the step's jump adds J = int_{t_B}^{t1} e^{A (t1 - s)} ds B g_B = G0(tau) g_B (tau = t1 - t_B)
in the step that contains t_B, G0 g_B in every later one, nothing before: the jump is placed
exactly, wherever t_B falls between steps. Phi, G0 and G1 come from one matrix exponential of an
augmented matrix (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23,
1978): expm([[A h, B h, 0], [0, 0, I], [0, 0, 0]]) = [[Phi, G0, G1], [0, I, I], [0, 0, I]].

They depend on p, h and t_B only: :func:`exponential_setup` computes them once per run (SciPy's
``expm``, scaling and squaring), and the compiled ``exp_step`` of the model applies them. The
error of the scheme is the first-order hold of g_c alone: zero for a fixed base, O(h^2) in the
forcing of a smoothly moving one, with no phase error at any step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import CaseError

if TYPE_CHECKING:
    from .model import Model

__all__ = ["ExponentialSetup", "exponential_setup", "supports_exponential", "van_loan"]


def supports_exponential(model: Model) -> bool:
    """Whether the model has the exponential step (linear elastic equations, only the standard loads)."""
    return "exp_step" in model.meta["functions"]


def van_loan(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Phi, G0, G1) of z' = A z + B g over a step h with g linear across it (module docstring)."""
    from scipy.linalg import expm

    n, m = B.shape
    E = np.zeros((n + 2 * m, n + 2 * m))
    E[:n, :n] = A * h
    E[:n, n : n + m] = B * h
    E[n : n + m, n + m :] = np.eye(m)
    F = expm(E)
    return F[:n, :n], F[:n, n : n + m], F[:n, n + m :]


@dataclass(frozen=True)
class ExponentialSetup:
    """The step matrices of one run: p, h and the step time t_B fixed (inputs of ``exp_step``)."""

    Phi: np.ndarray  #: (2 nf, 2 nf) e^{A h}
    G0: np.ndarray  #: (2 nf, nf) int_0^h e^{A s} ds B
    G1: np.ndarray  #: (2 nf, nf) first-order-hold term
    Gtau: np.ndarray  #: (2 nf, nf) G0 over tau = t_jump - t_B, the part of the jump's step after t_B
    A2: np.ndarray  #: (nf, 2 nf) [dqdd/dq, dqdd/dqd], the lower rows of A
    gB: np.ndarray  #: (nf,) the jump of M^-1 f at t_B [m/s^2]
    t_jump: float  #: end time of the step that contains t_B (the jump), on the run's grid [s]

    def inputs(self) -> dict[str, np.ndarray]:
        """The setup inputs of the compiled ``exp_step``, by name."""
        return {
            "Phi": self.Phi,
            "G0": self.G0,
            "G1": self.G1,
            "Gtau": self.Gtau,
            "A2": self.A2,
            "gB": self.gB,
            "jump": np.array([self.t_jump]),
        }


def exponential_setup(model: Model, p: np.ndarray, h: float, t0: float, b0: np.ndarray) -> ExponentialSetup:
    """The matrices of the exponential step for parameters ``p``, step ``h`` [s] from ``t0`` [s],
    for the (non-rotating) base state ``b0``; the jump's step from ``p``'s t_B, exactly."""
    if not supports_exponential(model):
        raise CaseError(
            f"model {model.model_id} has no exponential step (it has load plugins or nonlinear elastic "
            "equations): use integrator='generalised-alpha'"
        )
    nf = model.nf
    z = np.zeros(nf)
    jac = model.evaluate("ode_jac", t=t0, q=z, qd=z, b=b0, p=p)
    A = np.zeros((2 * nf, 2 * nf))
    A[:nf, nf:] = np.eye(nf)
    A[nf:, :nf] = jac["dqdd_dq"]
    A[nf:, nf:] = jac["dqdd_dqd"]
    B = np.vstack([np.zeros((nf, nf)), np.eye(nf)])
    Phi, G0, G1 = van_loan(A, B, h)
    t_B = float(p[model.params.index["t_B"]])
    # the jump of g = M^-1 f at t_B: the tip step's (the forcing at rest just after and before it)
    gB = model.acceleration(t_B + 1.0, z, z, b0, p) - model.acceleration(t_B - 1.0, z, z, b0, p)
    # the step (t_{k-1}, t_k] that contains t_B: k = the first grid index with t_k > t_B (k <= 0:
    # the jump came before the run, every step takes all of it); the loops mend the floor's rounding
    k = math.floor((t_B - t0) / h) + 1
    while t0 + (k - 1) * h > t_B:
        k -= 1
    while t0 + k * h <= t_B:
        k += 1
    t_jump = t0 + k * h
    tau = t_jump - t_B
    Gtau = van_loan(A, B, tau)[1] if 0.0 < tau < h else (G0 if tau >= h else np.zeros_like(G0))
    return ExponentialSetup(Phi, G0, G1, Gtau, A[nf:].copy(), gB, t_jump)
