"""The exponential step: exact discretisation of the linear elastic equations where the base does
not rotate, and the rest (what the base's rotation and the loads add) to second order.

Linear models (elastic equations linear in q, qd, qdd) whose loads have no internal states are

    M qdd + C qd + K q = f(t, q, qd, b, u),

with M constant for a prescribed base (the floating frame's mass matrix of the elastic
coordinates). Split the force at the base's initial orientation A0 and angular rates (omega0,
alpha0; zero for a base at rest) into its linear part in the state (stiffness and damping, with
the Coriolis and centrifugal terms of those rates), a tabulated part, and a remainder:

    f = -K q - C qd + f_c(t) + H(t - t_B) f_B + M rho(t, q, qd),

where f_c (continuous) is affine in the inputs w (the entries of [b, u] it depends on: the
base's translation and acceleration, the tip input u, gravity) and H(t - t_B) f_B is the
paper's tip step. For a base that does not rotate, with the standard loads only, rho = 0 exactly.
In first-order form, with z = [q, qd] and g = M^-1 (f_c + H f_B),

    z' = A z + B (g(t) + rho),   A = [[0, I], [-M^-1 K, -M^-1 C]],   B = [[0], [I]].

The tabulated part. Over a step [t0, t1] of length h, with g_c held to first order (linear
between its values g0, g1 at the ends; exact for base accelerations and inputs linear in time),
the exact solution of z' = A z + B g is

    z1 = Phi z0 + G0 g0 + G1 (g1 - g0) + J,
    Phi = e^{A h},   G0 = int_0^h e^{A s} ds B = h phi_1(h A) B,
    G1 = int_0^h e^{A (h - s)} (s / h) ds B = h phi_2(h A) B,

(phi_1, phi_2 the exponential integrators' phi functions), and the step's jump adds
J = int_{t_B}^{t1} e^{A (t1 - s)} ds B g_B = G0(tau) g_B (tau = t1 - t_B) in the step that
contains t_B, G0 g_B in every later one, nothing before: the jump is placed exactly, wherever t_B
falls between steps. Phi, G0 and G1 come from one matrix exponential of an augmented matrix (Van
Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23, 1978):
expm([[A h, B h, 0], [0, 0, I], [0, 0, 0]]) = [[Phi, G0, G1], [0, I, I], [0, 0, I]].
With g = Gw w + gk + H(t - t_B) gB (Gw, gk, gB from the model's compiled ``exp_forcing``: the
forcing at rest with its exact Jacobians; M g = f solved once) the step is all matrices,

    z_k = Phi z_{k-1} + W0 w_{k-1} + W1 w_k + c + J_k,   W0 = (G0 - G1) Gw,  W1 = G1 Gw,  c = G0 gk.

Without a remainder, G0 and G1 are needed only on the m + 2 directions [Gw, gk, gB], so the Van
Loan matrix is built with B [Gw, gk, gB] in place of B (size n + 2 (m + 2), not 2 n: for 8
elements 112, not 192).

The remainder, rho(t, z) = M^-1 f(t, z, b, u) - A2 z - g(t) (A2 = the rows [-M^-1 K, -M^-1 C]; f
from the compiled ``exp_force``), is what the tabulation misses: the change of the base's
angular rates from the setup's (their Coriolis, centrifugal and Euler terms) and the turning of
gravity and base acceleration in f; for a model with other loads or a force that depends on time
otherwise, whatever of theirs is not the linear part (``layout["exp_remainder_every_step"]``).
It is integrated by the second-order exponential Runge-Kutta step of Cox and Matthews (ETD2RK;
J. Comput. Phys. 176:430-455, 2002; Hochbruck and Ostermann, Acta Numerica 19:209-286, 2010,
whose stiff order conditions it meets at order 2), around the exact step above:

    a   = z_k + G0 rho(t_{k-1}, z_{k-1}),          (z_k: the tabulated step)
    z_k <- a + G1 (rho(t_k, a) - rho(t_{k-1}, z_{k-1})),

with G0 and G1 on every direction of B. The stiff linear part stays exact (no phase error at any
step, A-stable); the error is O(h^2) in the remainder alone. Measured against the reference at
h = 1 ms (tests/test_exponential.py, 4+4 modes): a needle rolling about its axis at a constant
20 or 100 rad/s, 1e-9 of the peak force (the rates are the setup's: nothing is left to the
remainder); rocking by 0.3 sin(2 pi t) rad about y_f, 1e-6; spun up from rest to 20 rad/s in
1 s, 7e-4 (the change of the rate couples the bending planes through the Coriolis term at the
high modes' frequencies, where the remainder's linear interpolation is coarse; 4e-5 at 0.25 ms).
The remainder is explicit: a rate that changes by a good part of the shaft's frequencies within
a step needs a smaller step (the divergence test stops a run that blows up). The remainder is
skipped where the base is as at the setup at both ends of a step (rho = 0 there), so a base at
rest, or turning at a constant rate about a fixed axis with no gravity, pays nothing for it.

At output samples qdd_k = A2 z_k + Gw w_k + gk + H(t_k - t_B) gB + rho(t_k, z_k) (exact: M qdd =
f), then y_k from the compiled ``exp_out`` (the reaction moment is bilinear in q and the base
acceleration: evaluated, never tabulated). The setup (:class:`ExponentialStep`) depends on p, h,
t0 and the base's initial orientation only and is done once per run or Stepper (SciPy's
``expm``, scaling and squaring); the loop over steps (``needlegen_exp_steps`` in
``needlegen/codegen/c/exponential.c``, compiled into the model's library) is one call for a
whole run or a haptic tick.
"""

from __future__ import annotations

import ctypes
import functools
import math
import operator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import CaseError, ParameterError
from .divergence import RUNAWAY_LENGTHS, one_line

if TYPE_CHECKING:
    from .model import Model

__all__ = [
    "ExpSetup",
    "ExponentialStep",
    "exponential_setup",
    "one_blas_thread",
    "InputBuffer",
    "supports_exponential",
    "van_loan",
    "rotation_refused",
    "whole_substeps",
]


def supports_exponential(model: Model) -> bool:
    """Whether the model has the exponential step (linear elastic equations; loads without states)."""
    return "exp_out" in model.meta["functions"]


@functools.cache
def _blas() -> Any:
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()  # (finding the BLAS libraries costs milliseconds: once)


def one_blas_thread() -> Any:
    """A context in which BLAS runs on one thread: SciPy's ``expm`` of a small matrix costs about
    8 ms with OpenBLAS's threads on a 2-core machine and 0.05 ms without them (measured)."""
    return _blas().limit(limits=1, user_api="blas")


def van_loan(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Phi, G0, G1) of z' = A z + B g over a step h with g linear across it (module docstring);
    B may be any n x m matrix (the forcing's own directions), G0 and G1 are then n x m."""
    from scipy.linalg import expm

    n, m = B.shape
    # G0 and G1 are linear in B: each column is scaled to unit size first (a forcing column of
    # 1e4 m/s^2 would otherwise set the norm, and with it expm's squarings), then scaled back. (A
    # similarity scaling of the velocities by omega_max was tried: it made the elements' step
    # ten times less accurate, their axial modes being far above the bending ones.)
    scale = np.max(np.abs(B), axis=0)
    scale[scale == 0.0] = 1.0
    E = np.zeros((n + 2 * m, n + 2 * m))
    E[:n, :n] = A * h
    E[:n, n : n + m] = (B / scale) * h
    E[n : n + m, n + m :] = np.eye(m)
    with one_blas_thread():
        F = expm(E)
    return F[:n, :n], F[:n, n : n + m] * scale, F[:n, n + m :] * scale


#: entries of [b (24), u (3)] the forcing may depend on at a fixed orientation (omega = alpha = 0):
#: the base's position R, velocity Rd and acceleration Rdd, and the tip input u
_CANDIDATES = (*range(0, 3), *range(12, 15), *range(18, 21), 24, 25, 26)


def whole_substeps(substeps) -> int:
    """``substeps`` (a count of steps: ticks' substeps, output strides) as an int in 1 .. 2^30, else a
    :class:`~needlegen.errors.ParameterError` (booleans and floats are refused, even whole ones)."""
    if type(substeps) is int and 1 <= substeps <= 1 << 30:  # the common case, at haptic rates
        return substeps
    try:
        k = -1 if isinstance(substeps, bool) else operator.index(substeps)
    except TypeError:
        k = -1
    if not 1 <= k <= 1 << 30:
        raise ParameterError(f"substeps must be a whole number in 1 .. 2^30, got {substeps!r}")
    return k


def _rotates(b: np.ndarray) -> bool:
    return bool(np.any(b[15:18] != 0.0) or np.any(b[21:24] != 0.0))


def rotation_refused(t: float) -> CaseError:
    """The error of a base that rotates under an exponential step set up without the remainder."""
    return CaseError(
        f"step to t = {t:.6g} s: the base rotates (omega or alpha is not zero, or its orientation changed), "
        "and this exponential step was set up for a base that does not (rotation=False); set it up with "
        "rotation=True"
    )


class InputBuffer:
    """An input array held as an attribute ``name`` (in ``_name``): reading it gives the array, to write
    into; assigning to it copies into the array (a compiled loop holds the array's address, so the
    array itself is never replaced)."""

    def __init__(self, doc: str):
        self.__doc__ = doc

    def __set_name__(self, owner: type, name: str) -> None:
        self.slot = "_" + name

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        return self if obj is None else getattr(obj, self.slot)

    def __set__(self, obj: Any, value: Any) -> None:
        getattr(obj, self.slot)[:] = value


@dataclass
class ExpSetup:
    """The exponential step's matrices for parameters p, step h from t0 at a base orientation (module
    docstring): what the compiled loop reads, and what its sensitivities differentiate."""

    h: float
    t0: float
    t_B: float
    live: tuple[int, ...]  #: the entries of [b (24), u (3)] that make the inputs w
    remainder: int  #: 0: none (a rotating base is refused), 1: where the base rotates, 2: every step
    bs: np.ndarray  #: the base kinematics of the tabulation and the linear part (b0: its orientation and rates)
    us: np.ndarray  #: the tip input the linear part is taken at (u0; with stiffening an axial u stiffens)
    A: np.ndarray  #: (n, n) the first-order system's matrix at bs
    F: np.ndarray  #: (n, m + 2) B [Gw, gk, gB]
    Mff: np.ndarray  #: (nf, nf) the elastic mass matrix
    Phi: np.ndarray  #: e^{A h}
    G0F: np.ndarray  #: G0 applied to F (n, m + 2)
    G1F: np.ndarray  #: G1 applied to F
    G0B: np.ndarray | None  #: G0 on every direction of B (n, nf), with a remainder
    G1B: np.ndarray | None
    k_jump: int  #: the step (t_{k-1}, t_k] that holds t_B
    tau: float  #: t_{k_jump} - t_B [s]
    within: np.ndarray  #: the tip step's share of its own step, G0(tau) gB

    @property
    def m(self) -> int:
        return len(self.live)

    @property
    def A2(self) -> np.ndarray:
        return self.A[self.A.shape[0] // 2 :]


def exponential_setup(
    model: Model, p: np.ndarray, h: float, t0: float, b0: np.ndarray, rotation: bool, u0: np.ndarray | None = None
) -> ExpSetup:
    """The step's matrices (module docstring): the linear part at b0 (orientation, angular rates and
    acceleration) and the tip input u0 (with geometric stiffening the equations' stiffness depends
    on both), the forcing at b0's orientation and rates; with a remainder where the base is not as
    at b0 (``rotation``) or at every step (the model's ``exp_remainder_every_step``: loads beyond
    the standard ones, forcing in time, or stiffening, whose stiffness follows a_f and u)."""
    nf, n = model.nf, 2 * model.nf
    every = bool(model.layout.get("exp_remainder_every_step", False))
    rem = 2 if every else (1 if rotation else 0)
    # the constant part: the equations at b0's orientation and angular rates (with them the
    # Coriolis and centrifugal terms of a base spinning at a constant rate are in the exact step,
    # not in the remainder: the remainder is then the change of the rates, and the turning of f)
    bs = b0.copy()
    us = np.zeros(3) if u0 is None else np.asarray(u0, float).ravel().copy()
    z = np.zeros(nf)
    jac = model.evaluate("ode_jac", t=t0, q=z, qd=z, b=bs, p=p, u=us)
    A = np.zeros((n, n))
    A[:nf, nf:] = np.eye(nf)
    A[nf:, :nf] = jac["dqdd_dq"]
    A[nf:, nf:] = jac["dqdd_dqd"]
    # the forcing at rest, tabulated: g = Gw w + gk + H(t - t_B) gB: the jump from its values just
    # before and just after t_B (one ulp either side: what else depends on time has not moved), the
    # rest at t0 (exact there; what else depends on time is the remainder's)
    t_B = float(p[model.params.index["t_B"]])
    if math.isnan(t_B):
        raise ParameterError("t_B (the time of the tip step) is not a number; give a time in s")
    zero3 = np.zeros(3)
    with np.errstate(all="ignore"):
        before = model.evaluate("exp_forcing", t=np.nextafter(t_B, -np.inf), b=bs, p=p, u=zero3)
        after = model.evaluate("exp_forcing", t=np.nextafter(t_B, np.inf), b=bs, p=p, u=zero3)
        # (before t_B, the forcing of a model without forcing in time is the same at t0: reused)
        start = before if rem < 2 and t0 < t_B else model.evaluate("exp_forcing", t=t0, b=bs, p=p, u=zero3)
        fB = after["f"].ravel() - before["f"].ravel()
        if rem == 2 and not np.all(np.isfinite(fB)):
            fB = np.zeros(nf)  # a load that overflows at t_B: the remainder carries all of it
        J = np.hstack([start["df_db"], start["df_du"]])
        live = [j for j in _CANDIDATES if np.any(J[:, j] != 0.0)]
        m = len(live)
        H0 = 1.0 if t0 > t_B else (0.0 if t0 < t_B else 0.5)
        fk = start["f"].ravel() - H0 * fB - J[:, live] @ np.concatenate([bs, zero3])[live]
        Mff = model.evaluate("elastic_matrices", q=z, p=p)["Mff"]
        parts = [A, J, fk, fB, Mff]
        if not all(np.all(np.isfinite(a)) for a in parts):
            raise ParameterError(
                f"the exponential step's setup at t0 = {t0:g} s is not finite (the equations or the forcing at "
                "rest overflow, or a parameter is not a number): check the parameters and loads"
            )
        g = np.linalg.solve(Mff, np.column_stack([J[:, live], fk, fB]))
    F = np.zeros((n, m + 2))
    F[nf:] = g
    G0B = G1B = None
    if rem:
        # the remainder takes any acceleration: G0 and G1 on every direction of B (n + 2 nf), and
        # the forcing's from them
        Bv = np.zeros((n, nf))
        Bv[nf:] = np.eye(nf)
        Phi, G0B, G1B = van_loan(A, Bv, h)
        G0F, G1F = G0B @ g, G1B @ g
    else:
        # g lies in the span of [Gw, gk, gB] (m + 2 columns, not nf): one Van Loan exponential of
        # size n + 2 (m + 2) gives G0 and G1 applied to them
        Phi, G0F, G1F = van_loan(A, F, h)
    # the step (t_{k-1}, t_k] that holds t_B: kj = the first k with t_k > t_B (kj <= 0: the jump
    # came before the run, every step takes all of it); the loops mend the floor's rounding
    steps = (t_B - t0) / h
    if steps >= 2.0**52:  # t_B beyond any run (inf included): the jump never comes
        kj, tau = 1 << 62, h
    elif steps < -1.0:  # t_B before the run: every step takes all of it
        kj, tau = 0, h
    else:
        kj = math.floor(steps) + 1
        while t0 + (kj - 1) * h > t_B:
            kj -= 1
        while t0 + kj * h <= t_B:
            kj += 1
        tau = t0 + kj * h - t_B
    jump = G0F[:, m + 1]  # G0 gB
    within = van_loan(A, F[:, m + 1 :], tau)[1][:, 0] if 0.0 < tau < h else (jump if tau >= h else 0 * jump)
    return ExpSetup(h, t0, t_B, tuple(live), rem, bs, us, A, F, Mff, Phi, G0F, G1F, G0B, G1B, kj, tau, within)


class ExponentialStep:
    """The exponential step of one run: its setup (:func:`exponential_setup`) and state, advanced by
    the model's compiled loop, a whole run (:meth:`run`) or a haptic tick (:meth:`tick`) per call.

    Built for parameters ``p``, step ``h`` [s] from ``t0`` [s] and the initial state (q0, qd0) with
    the base kinematics b0 (24,) and tip input u0 (3,) [N] at t0. ``rotation``: set up the
    remainder for a base that rotates (else a rotating base is refused: a run whose base does not
    rotate saves the larger setup). The state :attr:`z` = [q, qd] and the step count :attr:`k`
    (t_k = t0 + k h). One instance is one trajectory (its buffers are the loop's state): not for
    concurrent use.
    """

    b = InputBuffer("The base kinematics (24,) of the next tick's end.")
    u = InputBuffer("The tip input (3,) [N] in F of the next tick's end.")

    def __init__(self, model: Model, p, h: float, t0: float, q0, qd0, b0, u0, rotation: bool = True):
        if not supports_exponential(model):
            raise CaseError(
                f"model {model.model_id} has no exponential step (its equations are nonlinear or its loads "
                "have internal states): use integrator='generalised-alpha'"
            )
        nf, n = model.nf, 2 * model.nf
        p = np.asarray(p, float).ravel()
        b0 = np.asarray(b0, float).ravel()
        u0 = np.asarray(u0, float).ravel()
        if not rotation and not model.layout.get("exp_remainder_every_step", False) and _rotates(b0):
            raise rotation_refused(t0)
        self.h, self.t0 = float(h), float(t0)
        su = self.setup = exponential_setup(model, p, self.h, self.t0, b0, rotation, u0)
        m, live, rem, kj = su.m, list(su.live), su.remainder, su.k_jump
        G0F, G1F, g = su.G0F, su.G1F, su.F[nf:]  # g = [Gw, gk, gB]
        c = G0F[:, m]  # G0 gk: the constant forcing's share; with the tip step's after and within its step
        blocks = [np.hstack([su.Phi, G0F[:, :m] - G1F[:, :m], G1F[:, :m]]), c, c + G0F[:, m + 1], c + su.within]
        blocks += [su.A2, g[:, :m], g[:, m], g[:, m + 1], su.bs[3:12], su.bs[15:18], su.bs[21:24]]
        runaway = RUNAWAY_LENGTHS * float(p[model.params.index["L"]])  # the divergence test's tip distance [m]
        tail = [np.array([su.t0, su.h, su.t_B, runaway])]
        if su.G0B is not None and su.G1B is not None:  # with a remainder
            tail += [np.linalg.inv(su.Mff), su.G0B, su.G1B]
        self._S = np.concatenate([np.ascontiguousarray(a).ravel() for a in blocks + tail])
        self.ny = int(model.meta["functions"]["exp_out"]["outputs"][0]["shape"][0])
        self._dims = np.array([n, nf, m, self.ny, kj, rem, *live], dtype=np.int64)
        # the loop's state: k | z | w of the last step | w_k | [b, u] of the last step | scratch
        # (z_k, qdd_k, [b, u]_k, r0, r1)
        self._st = np.zeros(1 + n + 2 * m + 27 + n + nf + 27 + 2 * nf)
        self._st[1 : 1 + nf], self._st[1 + nf : 1 + n] = np.asarray(q0, float).ravel(), np.asarray(qd0, float).ravel()
        bu0 = np.concatenate([b0, u0])
        self._st[1 + n : 1 + n + m] = bu0[live]
        self._st[1 + n + 2 * m : 1 + n + 2 * m + 27] = bu0
        self._n, self._m = n, m
        out = model.new_cfunction("exp_out")
        out.set("p", p)
        force = model.new_cfunction("exp_force") if rem else None  # the remainder's (never called without)
        if force is not None:
            force.set("p", p)
        self._out, self._force = out, force  # own the buffers the loop's struct points into
        self._fn = model.driver("needlegen_exp_steps")
        self._b, self._u = b0.copy(), u0.copy()  # the next tick's end inputs (the loop holds their addresses)
        self.y = np.zeros(self.ny + 1)  #: the outputs of the last tick: y, then 0 (the residual slot)
        vp = ctypes.c_void_p
        self._x = _Exp(
            dims=self._dims.ctypes.data,
            S=self._S.ctypes.data,
            st=self._st.ctypes.data,
            B=self._b.ctypes.data,
            U=self._u.ctypes.data,
            N=1,
            mode=1,
            every=1,
            Y=self.y.ctypes.data,
            Z=None,
            out=ctypes.cast(out.fn, vp),
            arg=ctypes.cast(out.arg, vp),
            res=ctypes.cast(out.res, vp),
            iw=out.iw.ctypes.data,
            w=out.w.ctypes.data,
            force=None if force is None else ctypes.cast(force.fn, vp),
            farg=None if force is None else ctypes.cast(force.arg, vp),
            fres=None if force is None else ctypes.cast(force.res, vp),
            fiw=None if force is None else force.iw.ctypes.data,
            fw=None if force is None else force.w.ctypes.data,
        )
        self._ptr = ctypes.byref(self._x)
        self._tick_key = (1, 1)

    @property
    def live(self) -> tuple[int, ...]:
        """The entries of [b (24), u (3)] that make the inputs w."""
        return self.setup.live

    @property
    def remainder(self) -> int:
        """0: no remainder (a base not as at the setup is refused), 1: where it is not, 2: every step."""
        return self.setup.remainder

    @property
    def z(self) -> np.ndarray:
        """The state [q, qd] after the last step (a view)."""
        return self._st[1 : 1 + self._n]

    @property
    def k(self) -> int:
        """Steps taken."""
        return int(self._st[0])

    def run(self, B: np.ndarray, U: np.ndarray, every: int, Y: np.ndarray, Z: np.ndarray | None = None) -> None:
        """Steps k + 1 .. k + len(B) with base kinematics B (N, 24) and tip inputs U (N, 3) at their
        ends; the outputs of the steps whose count is a multiple of ``every`` into the rows of Y
        (rows, ny + 1) and, if given, their states into Z (rows, 2 nf), all C-contiguous."""
        B = np.ascontiguousarray(B, float)
        U = np.ascontiguousarray(U, float)
        N, k = len(B), self.k
        if B.shape != (N, 24) or U.shape != (N, 3) or not 1 <= N <= 1 << 30:
            raise ValueError(f"B must be (N, 24) and U (N, 3) with 1 <= N <= 2^30, got {B.shape} and {U.shape}")
        every = whole_substeps(every)
        rows = (k + N) // every - k // every
        for a, width in ((Y, self.ny + 1), (Z, self._n)):
            if a is not None and not (a.flags.c_contiguous and a.ndim == 2 and a.shape[1] == width and len(a) >= rows):
                raise ValueError(f"output rows must be a C-contiguous array of width {width} and {rows} rows or more")
        x = _Exp.from_buffer_copy(self._x)
        x.B, x.U, x.N, x.mode, x.every = B.ctypes.data, U.ctypes.data, N, 0, every
        x.Y, x.Z = Y.ctypes.data, None if Z is None else Z.ctypes.data
        code = self._fn(ctypes.byref(x))
        if code:
            self._raise(code)

    def tick(self, substeps: int = 1, interpolate: bool = True) -> np.ndarray:
        """``substeps`` (an int in 1 .. 2^30) steps to the inputs in :attr:`b` and :attr:`u`,
        interpolated linearly from the last step's or held at them; the outputs at the tick's end
        (:attr:`y`, a view)."""
        substeps = whole_substeps(substeps)
        if (substeps, interpolate) != self._tick_key:
            self._x.N, self._x.every, self._x.mode = substeps, substeps, 1 if interpolate else 2
            self._tick_key = (substeps, interpolate)
        code = self._fn(self._ptr)
        if code:
            self._raise(code)
        return self.y

    def _raise(self, code: int) -> None:
        from ..errors import DivergenceError

        if code == 2147483647:
            raise ValueError("the exponential loop refused its arguments (a bug: please report it)")
        t = self.t0 + (self.k + 1) * self.h  # the failed step follows the state left
        if code < 0:
            raise rotation_refused(t)
        raise DivergenceError(
            f"the exponential step diverged at t = {t:.6g} s (step {self.k + 1}, dt = {self.h} s): a value is not "
            f"finite or the tip ran beyond {RUNAWAY_LENGTHS:g} free lengths; state before = {one_line(self.z)}; "
            "check the inputs, parameters and loads (on a base turning fast, reduce dt: the step takes the change "
            "of its rates explicitly)"
        )


class _Exp(ctypes.Structure):
    """needlegen_exp_t of needlegen/codegen/c/exponential.c (every field 8 bytes, in its order)."""

    _fields_ = [
        *((name, ctypes.c_void_p) for name in ("dims", "S", "st", "B", "U")),
        *((name, ctypes.c_longlong) for name in ("N", "mode", "every")),
        *((name, ctypes.c_void_p) for name in ("Y", "Z", "out", "arg", "res", "iw", "w")),
        *((name, ctypes.c_void_p) for name in ("force", "farg", "fres", "fiw", "fw")),
    ]
