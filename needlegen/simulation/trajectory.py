"""Prescribed base motion: position R(t) in F and orientation A(t) (f -> F) of the clamp A.

A trajectory is a pair of CasADi expressions of t. Velocities and accelerations come from
exact algorithmic differentiation (never finite differences):

    Rd = dR/dt,  Rdd = d^2R/dt^2,  omega~ = A^T dA/dt  (body components, in f),  alpha = d omega/dt.

Orientation inputs: a rotation-matrix expression, or ZYX Euler angles (yaw psi about z, pitch
theta about y, roll phi about x; A = Rz(psi) Ry(theta) Rx(phi)) as an input convenience only: the
model itself uses A, omega and alpha, free of singularities.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Sequence

import casadi as ca
import numpy as np

from ..errors import CaseError

__all__ = ["Trajectory", "euler_zyx_to_rotation"]

#: the parts of b (24,) and where each starts (needlegen.symbolic.virtual_work.BASE_LAYOUT)
_B_PARTS = (
    "position R",
    "orientation A",
    "velocity Rd",
    "angular velocity omega",
    "acceleration Rdd",
    "angular acceleration alpha",
)
_B_OFFSETS = (0, 3, 12, 15, 18, 21)


def euler_zyx_to_rotation(psi, theta, phi):
    """A = Rz(psi) Ry(theta) Rx(phi) (CasADi)."""
    cz, sz = ca.cos(psi), ca.sin(psi)
    cy, sy = ca.cos(theta), ca.sin(theta)
    cx, sx = ca.cos(phi), ca.sin(phi)
    Rz = ca.vertcat(ca.horzcat(cz, -sz, 0), ca.horzcat(sz, cz, 0), ca.horzcat(0, 0, 1))
    Ry = ca.vertcat(ca.horzcat(cy, 0, sy), ca.horzcat(0, 1, 0), ca.horzcat(-sy, 0, cy))
    Rx = ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, cx, -sx), ca.horzcat(0, sx, cx))
    return Rz @ Ry @ Rx


def _orientation(rotation, euler):
    """A from a thunk giving the rotation matrix, or one giving three ZYX Euler angles, or identity."""
    if rotation is not None and euler is not None:
        raise CaseError("give either a rotation or Euler angles, not both")
    if rotation is not None:
        return rotation()
    if euler is not None:
        return euler_zyx_to_rotation(*euler())
    return ca.SX.eye(3)


class Trajectory:
    """Base motion as CasADi functions of time; :meth:`kinematics` gives the model's input b."""

    def __init__(self, t: ca.SX, R: ca.SX, A: ca.SX, description: str = ""):
        R = ca.SX(R)
        A = ca.SX(A)
        if R.shape != (3, 1) or A.shape != (3, 3):
            raise CaseError("a trajectory needs a 3-vector position and a 3x3 rotation matrix")
        if ca.symvar(ca.vertcat(R, ca.vec(A))) and not set(str(s) for s in ca.symvar(ca.vertcat(R, ca.vec(A)))) <= {
            str(t)
        }:
            raise CaseError("trajectory expressions may depend on time t only")
        Rd = ca.jacobian(R, t)
        Rdd = ca.jacobian(Rd, t)
        Ad = ca.reshape(ca.jacobian(ca.vec(A), t), 3, 3)
        W = A.T @ Ad
        w = ca.vertcat(W[2, 1], W[0, 2], W[1, 0])
        al = ca.jacobian(w, t)
        b = ca.vertcat(R, ca.reshape(A.T, 9, 1), Rd, w, Rdd, al)
        self.function = ca.Function("base_kinematics", [t], [ca.densify(b)], ["t"], ["b"])
        self.description = description
        #: whether the orientation changes with time (the exponential step needs it constant)
        self.rotates = bool(ca.depends_on(ca.vec(A), t))
        #: whether the base is at rest: b the same at every time (evaluated once, then repeated)
        self.constant = not bool(ca.depends_on(b, t))

    # ------------------------------------------------------------------ builders
    @classmethod
    def from_callables(
        cls,
        position: Callable[[ca.SX], Sequence] | None = None,
        rotation: Callable[[ca.SX], ca.SX] | None = None,
        euler_zyx: Callable[[ca.SX], Sequence] | None = None,
        description: str = "",
    ) -> Trajectory:
        """From Python callables of the CasADi time symbol (returning expressions)."""
        t = ca.SX.sym("t")
        R = ca.vertcat(*position(t)) if position else ca.SX.zeros(3)
        rot = (lambda: ca.SX(rotation(t))) if rotation else None
        eul = (lambda: euler_zyx(t)) if euler_zyx else None
        A = _orientation(rot, eul)
        return cls(t, R, A, description)

    @classmethod
    def from_sympy(cls, t, position=None, rotation=None, euler_zyx=None, description: str = "") -> Trajectory:
        """From SymPy expressions of the SymPy symbol ``t`` (converted node by node to CasADi)."""
        from ..codegen.to_casadi import to_casadi

        tc = ca.SX.sym("t")

        def conv(exprs):
            return to_casadi(list(exprs), {t: tc})

        R = ca.vertcat(*conv(position)) if position is not None else ca.SX.zeros(3)
        A = _orientation(
            None if rotation is None else (lambda: ca.reshape(ca.vertcat(*conv(list(rotation.T))), 3, 3)),
            None if euler_zyx is None else (lambda: conv(euler_zyx)),
        )
        return cls(tc, R, A, description)

    @classmethod
    def from_text(
        cls, position: Sequence[str] = ("0", "0", "0"), euler_zyx: Sequence[str] = ("0", "0", "0")
    ) -> Trajectory:
        """From formulas of t as text (whitelisted; see :mod:`needlegen.spec.expressions`)."""
        from ..spec.expressions import build_casadi, parse

        if len(position) != 3 or len(euler_zyx) != 3:
            raise CaseError("base position and euler_zyx need three formulas each")
        t = ca.SX.sym("t")
        env = {"t": t}
        whats = [f"base position {c}" for c in "xyz"] + [f"base euler_zyx[{i}]" for i in range(3)]
        built = [build_casadi(parse(s, {"t"}, w), env, w) for s, w in zip((*position, *euler_zyx), whats)]
        desc = f"R(t) = [{', '.join(position)}] m, ZYX Euler = [{', '.join(euler_zyx)}] rad"
        return cls(t, ca.vertcat(*built[:3]), euler_zyx_to_rotation(*built[3:]), desc)

    @classmethod
    def fixed(cls, R0: Sequence[float] = (0.0, 0.0, 0.0)) -> Trajectory:
        return cls.from_callables(position=lambda t: [float(v) + 0 * t for v in R0], description="fixed base")

    @classmethod
    def sinusoid(cls, amplitude: Sequence[float] = (0.0, 0.0, 0.2), frequency: float = 2.0) -> Trajectory:
        """R(t) = amplitude sin(2 pi frequency t) [m], constant orientation."""
        return cls.from_callables(
            position=lambda t: [a * ca.sin(2 * np.pi * frequency * t) for a in amplitude],
            description=f"R(t) = {list(amplitude)} sin(2 pi {frequency} t) m",
        )

    @classmethod
    def constant_acceleration(cls, acceleration: Sequence[float]) -> Trajectory:
        """R(t) = a t^2 / 2 [m], starting at rest, constant orientation."""
        return cls.from_callables(
            position=lambda t: [0.5 * a * t**2 for a in acceleration],
            description=f"R(t) = {list(acceleration)} t^2 / 2 m",
        )

    # ------------------------------------------------------------------ evaluation
    def at(self, t: float) -> np.ndarray:
        """b (24,) at one time, through an allocation-free CasADi buffer (about a microsecond)."""
        if not hasattr(self, "_buf"):
            self._tin = np.zeros(1)
            self._bout = np.zeros(24)
            self._buf, self._trig = self.function.buffer()
            self._buf.set_arg(0, self._tin.data)
            self._buf.set_res(0, self._bout.data)
        self._tin[0] = t
        self._trig()
        out = self._bout.copy()
        self._check_finite(np.array([t]), out[None, :])
        return out

    def kinematics(self, times) -> np.ndarray:
        """b at each time: array (len(times), 24) in the layout of BASE_LAYOUT.

        Evaluated in chunks of 1024 times by one mapped CasADi function through an
        allocation-free buffer (about 1 us per time); a base at rest once.
        """
        ts = np.ascontiguousarray(np.atleast_1d(np.asarray(times, dtype=float)))
        if self.constant and ts.size:
            out = np.empty((ts.size, 24))
            out[:] = self.at(float(ts[0]))
            return out
        chunk = 1024
        if not hasattr(self, "_mbuf"):
            self._min = np.zeros(chunk)
            self._mout = np.zeros((chunk, 24))
            self._mbuf, self._mtrig = self.function.map(chunk).buffer()
            self._mbuf.set_arg(0, self._min.data)
            self._mbuf.set_res(0, self._mout.reshape(-1).data)
        out = np.empty((ts.size, 24))
        for k in range(0, ts.size, chunk):
            m = min(chunk, ts.size - k)
            self._min[:m] = ts[k : k + m]
            self._min[m:] = ts[k + m - 1]
            self._mtrig()
            out[k : k + m] = self._mout[:m]
        self._check_finite(ts, out)
        return out

    def _check_finite(self, ts: np.ndarray, b: np.ndarray) -> None:
        """Refuse base kinematics that are NaN or infinite, naming the first time and the quantity."""
        bad = ~np.isfinite(b)
        if bad.any():
            i, j = np.argwhere(bad)[0]
            what = _B_PARTS[bisect.bisect_right(_B_OFFSETS, int(j)) - 1]
            raise CaseError(
                f"the base motion is not finite at t = {ts[i]:.6g} s (its {what} is {b[i, j]}): check the base "
                f"formulas ({self.description or 'the trajectory'}) over the whole run"
            )
