"""Small CasADi helpers shared by the converter, the trajectories and the function builder."""

from __future__ import annotations

import casadi as ca

__all__ = ["heaviside", "skew", "quat_to_rotation"]


def heaviside(z):
    """H(z): 0 for z < 0, 1/2 at z = 0, 1 for z > 0 (SymPy's Heaviside(z, 1/2))."""
    return ca.if_else(z > 0, 1.0, ca.if_else(z < 0, 0.0, 0.5))


def skew(w):
    """The 3x3 matrix w~ with w~ v = w x v."""
    return ca.vertcat(
        ca.horzcat(0, -w[2], w[1]),
        ca.horzcat(w[2], 0, -w[0]),
        ca.horzcat(-w[1], w[0], 0),
    )


def quat_to_rotation(e):
    """Rotation matrix (f -> F) of the unit quaternion e = [e0, e1, e2, e3] (scalar first).

    A = (e0^2 - e.e) I + 2 e e^T + 2 e0 e~ (Shabana, Dynamics of Multibody Systems, eq. 2.48).
    """
    e0, e1, e2, e3 = e[0], e[1], e[2], e[3]
    return ca.vertcat(
        ca.horzcat(1 - 2 * (e2**2 + e3**2), 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)),
        ca.horzcat(2 * (e1 * e2 + e0 * e3), 1 - 2 * (e1**2 + e3**2), 2 * (e2 * e3 - e0 * e1)),
        ca.horzcat(2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), 1 - 2 * (e1**2 + e2**2)),
    )
