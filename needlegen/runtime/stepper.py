"""One fixed step at a time, for haptic loops: the compiled step called through ctypes, no per-call conversion."""

from __future__ import annotations

import ctypes
import math
import threading
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ConcurrentUseError, DivergenceError, ParameterError
from .divergence import RESIDUAL_TOL, RUNAWAY_LENGTHS, one_line
from .exponential import ExponentialStep, InputBuffer, whole_substeps

if TYPE_CHECKING:
    from .model import Model

__all__ = ["Stepper", "identity_base"]


def identity_base() -> np.ndarray:
    """b (24,) of a base at rest at the origin with f = F."""
    b = np.zeros(24)
    b[3:12] = np.eye(3).ravel()
    return b


class Stepper:
    """Step the model one fixed step, or one haptic tick of k substeps, at a time (no per-call conversions).

    ``step(b1, u1)`` advances from t to t + dt with base kinematics b1 (24,) and tip input u1 (3,)
    at the new time, and returns y: [F (3), M (3), tip (3), res, load outputs...] (a view,
    overwritten by the next step; copy it to keep it). Writing into :attr:`b` and :attr:`u` and
    calling ``step()`` without arguments avoids even that copy. ``tick(b1, u1, substeps)`` advances
    ``substeps`` steps in one compiled call (the base kinematics and input interpolated from the
    last step's, or held) and returns the tick's last y.

    ``integrator="generalised-alpha"``: the compiled ``step``; the state :attr:`x` is
    ``model.layout["x"]``. ``"exponential"`` (a linear model, loads without states;
    :mod:`needlegen.runtime.exponential`): the exponential step (exact while the base does not
    rotate), set up once here; :attr:`x` is [q, qd]. A Stepper is one trajectory and owns its
    buffers: use one per thread; a step called while another thread's step on the same Stepper runs
    raises :class:`~needlegen.errors.ConcurrentUseError`.
    """

    b = InputBuffer("The base kinematics (24,) of the next step or tick's end (write into it, or assign).")
    u = InputBuffer("The tip input (3,) [N] in F of the next step or tick's end (write into it, or assign).")

    def __init__(self, model: Model, p, dt, rho_inf, t0, q0, qd0, b0, u0, integrator: str = "generalised-alpha"):
        nf = model.nf
        if not (math.isfinite(dt) and dt > 0):
            raise ParameterError(f"time step dt must be a finite number > 0 s, got {dt}")
        if not math.isfinite(t0):
            raise ParameterError(f"the start time t0 must be a finite number of seconds, got {t0}")
        if not 0.0 <= rho_inf <= 1.0:
            raise ParameterError(f"rho_inf must lie in [0, 1], got {rho_inf}")
        self.model = model
        self.dt = float(dt)
        self._t0 = float(t0)
        b0 = identity_base() if b0 is None else np.asarray(b0, float)
        u0 = np.zeros(3) if u0 is None else np.asarray(u0, float)
        q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
        qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
        if integrator == "auto":
            from .exponential import supports_exponential

            integrator = "exponential" if supports_exponential(model) else "generalised-alpha"
        if integrator not in ("generalised-alpha", "exponential"):
            raise ParameterError(f"integrator must be 'generalised-alpha', 'exponential' or 'auto', got {integrator!r}")
        self.integrator = integrator
        self._busy = threading.Lock()
        self._exp: ExponentialStep | None = None
        self._runaway = RUNAWAY_LENGTHS * float(p[model.params.index["L"]])
        if integrator == "exponential":
            self._exp = ExponentialStep(model, p, dt, t0, q0, qd0, b0, u0)
            self._b, self._u, self.y = self._exp.b, self._exp.u, self._exp.y
            return
        f = model.new_cfunction("step")
        self._f = f  # owns every buffer the tick struct points into: it must live as long as the Stepper
        f.set("x", model.initial_state(t0, q0, qd0, b0, p, u0))
        f.set("integ", (dt, rho_inf))
        f.set("b1", b0)
        f.set("u1", u0)
        f.set("p", p)
        self._b, self._u = b0.copy(), u0.copy()  # the next step's inputs (the loop holds their addresses)
        self.y = f.output("y1")
        self._xbuf = f.input("x")
        # one compiled call a step or tick (needlegen_tick in needlegen/codegen/c/drivers.c), its
        # arguments in one struct; `last` = [b, u] of the last step taken
        self._last = np.concatenate([b0, u0])
        vp = ctypes.c_void_p
        self._tick = _Tick(
            fn=ctypes.cast(f.fn, vp),
            arg=ctypes.cast(f.arg, vp),
            res=ctypes.cast(f.res, vp),
            iw=f.iw.ctypes.data,
            w=f.w.ctypes.data,
            last=self._last.ctypes.data,
            b1=self._b.ctypes.data,
            u1=self._u.ctypes.data,
            nx=self._xbuf.size,
            substeps=1,
            interpolate=1,
            steps=0,
            t0=self._t0,
            h=self.dt,
            tol=RESIDUAL_TOL,
            runaway=self._runaway,
        )
        self._tick_ptr = ctypes.byref(self._tick)
        self._tick_key: tuple[int, bool] = (1, True)
        self._tick_fn = model.driver("needlegen_tick")

    @property
    def x(self) -> np.ndarray:
        """Current state (a view)."""
        if self._exp is not None:
            return self._exp.z
        return self._xbuf

    @property
    def k(self) -> int:
        """Steps taken."""
        return self._exp.k if self._exp is not None else int(self._tick.steps)

    @property
    def t(self) -> float:
        """The time of the state [s]."""
        return self._t0 + self.k * self.dt

    def step(self, b1=None, u1=None) -> np.ndarray:
        """One step of dt to the base kinematics b1 (24,) and tip input u1 (3,) (default: what is in
        :attr:`b` and :attr:`u`); y (a view)."""
        return self.tick(b1, u1, 1)

    def tick(self, b1=None, u1=None, substeps: int = 1, interpolate: bool = True) -> np.ndarray:
        """``substeps`` steps of dt in one compiled call to the base kinematics b1 (24,) and tip
        input u1 (3,) at the tick's end (default: what is in :attr:`b` and :attr:`u`), each
        substep's interpolated from the last step's (``interpolate``: R, Rd, omega, Rdd, alpha and
        u linearly, the orientation along the geodesic) or held at them. Returns the last substep's
        y (a view). The same numbers as that many :meth:`step` calls with those inputs."""
        if not self._busy.acquire(False):
            raise _concurrent()
        try:
            k = whole_substeps(substeps)
            if b1 is not None:
                self._b[:] = b1
            if u1 is not None:
                self._u[:] = u1
            if self._exp is not None:
                return self._exp.tick(k, interpolate)
            if (k, interpolate) != self._tick_key:  # a Python tuple: reading the struct's fields costs more
                self._tick.substeps, self._tick.interpolate = k, bool(interpolate)
                self._tick_key = (k, interpolate)
            if self._tick_fn(self._tick_ptr):
                raise DivergenceError(
                    f"step to t = {self.t + self.dt:.6g} s failed: y = {one_line(self.y)}; state before "
                    f"x = {one_line(self.x)}; reduce dt or check the loads"
                )
            return self.y
        finally:
            self._busy.release()


class _Tick(ctypes.Structure):
    """needlegen_tick_t of needlegen/codegen/c/drivers.c (every field 8 bytes, in its order)."""

    _fields_ = [
        *((name, ctypes.c_void_p) for name in ("fn", "arg", "res", "iw", "w", "last", "b1", "u1")),
        *((name, ctypes.c_longlong) for name in ("nx", "substeps", "interpolate", "steps")),
        *((name, ctypes.c_double) for name in ("t0", "h", "tol", "runaway")),
    ]


def _concurrent() -> ConcurrentUseError:
    return ConcurrentUseError(
        "this Stepper is already stepping in another thread (a Stepper is one trajectory); "
        "make one Stepper per thread with model.stepper(...)"
    )
