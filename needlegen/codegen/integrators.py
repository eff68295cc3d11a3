"""Time integration: the generalised-alpha coefficients and the tight-tolerance reference path.

Fixed-step scheme: the generalised-alpha method of Chung and Hulbert (1993), in the form of
Arnold and Bruls (2007, Multibody Syst. Dyn. 18:185-202) that satisfies the equations of motion
at the step points t_{n+1} (so reactions are consistent there). With the spectral radius at
infinity rho_inf in [0, 1]:

    alpha_m = (2 rho_inf - 1) / (rho_inf + 1),   alpha_f = rho_inf / (rho_inf + 1),
    gamma = 1/2 + alpha_f - alpha_m,             beta = (gamma + 1/2)^2 / 4,

    (1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) qdd_{n+1} + alpha_f qdd_n,
    q_{n+1} = q_n + h qd_n + h^2 (1/2 - beta) a_n + h^2 beta a_{n+1},
    qd_{n+1} = qd_n + h (1 - gamma) a_n + h gamma a_{n+1},
    r(t_{n+1}, q_{n+1}, qd_{n+1}, qdd_{n+1}) = 0.

Second-order accurate and A-stable for every rho_inf in [0, 1]; rho_inf = 1 is the trapezoidal
rule (no numerical dissipation: energy of a linear undamped system is conserved exactly),
smaller values damp the unresolved high modes. Newton's method on qdd_{n+1} uses the iteration
matrix S = dr/dqdd + beta' h^2 dr/dq + gamma' h dr/dqd with beta' = beta (1 - alpha_f)/(1 - alpha_m),
gamma' = gamma (1 - alpha_f)/(1 - alpha_m); for the linear elastic equations of a prescribed base
one iteration is exact.

The tight-tolerance reference path is in :mod:`needlegen.simulation.reference`.
"""

from __future__ import annotations

__all__ = ["genalpha_coefficients"]


def genalpha_coefficients(rho_inf):
    """(alpha_m, alpha_f, gamma, beta) for the spectral radius ``rho_inf`` (float or CasADi)."""
    am = (2 * rho_inf - 1) / (rho_inf + 1)
    af = rho_inf / (rho_inf + 1)
    gamma = 0.5 + af - am
    beta = 0.25 * (gamma + 0.5) ** 2
    return am, af, gamma, beta
