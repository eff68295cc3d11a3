"""One fixed step at a time, for haptic loops: the compiled step called through ctypes, no per-call conversion."""

from __future__ import annotations

import ctypes
import math
import threading
from typing import TYPE_CHECKING

import numpy as np

from ..errors import CaseError, ConcurrentUseError, DivergenceError, ParameterError
from .divergence import RESIDUAL_TOL, RUNAWAY_LENGTHS, one_line

if TYPE_CHECKING:
    from .model import Model

__all__ = ["Stepper", "identity_base"]


def identity_base() -> np.ndarray:
    """b (24,) of a base at rest at the origin with f = F."""
    b = np.zeros(24)
    b[3:12] = np.eye(3).ravel()
    return b


class Stepper:
    """Step the model one fixed step at a time through ctypes (no per-call conversions).

    ``step(b1, u1)`` advances from t to t + dt with base kinematics b1 (24,) and tip input u1 (3,)
    at the new time, and returns y: [F (3), M (3), tip (3), res, load outputs...] (a view,
    overwritten by the next step; copy it to keep it). Writing into :attr:`b` and :attr:`u` and
    calling ``step()`` without arguments avoids even that copy. The state is :attr:`x`
    (``model.layout["x"]``). A Stepper is one trajectory and owns its buffers: use one per thread;
    a step called while another thread's step on the same Stepper runs raises
    :class:`~needlegen.errors.ConcurrentUseError`.
    """

    def __init__(self, model: Model, p, dt, rho_inf, t0, q0, qd0, b0, u0, integrator: str = "generalised-alpha"):
        nf = model.nf
        if not dt > 0:
            raise ParameterError(f"time step dt must be > 0 s, got {dt}")
        if not 0.0 <= rho_inf <= 1.0:
            raise ParameterError(f"rho_inf must lie in [0, 1], got {rho_inf}")
        self.model = model
        self.dt = float(dt)
        self.t = float(t0)
        self._k = 0
        self._t0 = float(t0)
        b0 = identity_base() if b0 is None else np.asarray(b0, float)
        u0 = np.zeros(3) if u0 is None else np.asarray(u0, float)
        q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
        qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
        if integrator not in ("generalised-alpha", "exponential"):
            raise ParameterError(f"integrator must be 'generalised-alpha' or 'exponential', got {integrator!r}")
        self.integrator = integrator
        exponential = integrator == "exponential"
        f = model.new_cfunction("exp_step" if exponential else "step")
        self._f = f
        if exponential:
            from .exponential import exponential_setup

            setup = exponential_setup(model, p, dt, t0, b0)
            for name, v in setup.inputs().items():
                f.set_matrix(name, v)
            f.set("x", model._call("exp_init", float(t0), q0, qd0, b0, p, u0, setup.gB)[0].ravel())
        else:
            f.set("x", model.initial_state(t0, q0, qd0, b0, p, u0))
        f.set("integ", (dt, rho_inf))
        f.set("b1", b0)
        f.set("p", p)
        self.b = f.input("b1")  #: base kinematics buffer of the next step (write into it)
        self.u = f.input("u1")  #: tip-force input buffer of the next step
        self.y = f.output("y1")
        self._tbuf = f.input("t1")
        x_in, x_out = f.input("x"), f.output("x1")
        self._xbuf = (x_in, x_out)
        # two argument sets: odd steps read buffer 0 and write buffer 1, even steps the reverse
        ix, ox = f.in_names.index("x"), f.out_names.index("x1")
        arg2 = (ctypes.c_void_p * len(f.arg))(*f.arg)
        res2 = (ctypes.c_void_p * len(f.res))(*f.res)
        arg2[ix], res2[ox] = x_out.ctypes.data, x_in.ctypes.data
        self._argsets = (
            (arg2, res2) + f._args[2:],  # even k: x in buffer 1 -> buffer 0
            f._args,  # odd k: buffer 0 -> buffer 1
        )
        self._fn = f.fn
        self._runaway = RUNAWAY_LENGTHS * float(p[model.params.index["L"]])
        self._busy = threading.Lock()

    @property
    def x(self) -> np.ndarray:
        """Current state (a view)."""
        return self._xbuf[self._k & 1]

    def step(self, b1=None, u1=None) -> np.ndarray:
        if not self._busy.acquire(False):
            raise ConcurrentUseError(
                "this Stepper is already stepping in another thread (a Stepper is one trajectory); "
                "make one Stepper per thread with model.stepper(...)"
            )
        try:
            return self._step(b1, u1)
        finally:
            self._busy.release()

    def _step(self, b1, u1) -> np.ndarray:
        if b1 is not None:
            self.b[:] = b1
        if u1 is not None:
            self.u[:] = u1
        k = self._k + 1
        t1 = self._t0 + k * self.dt
        self._tbuf[0] = t1
        if self._fn(*self._argsets[k & 1]):
            raise DivergenceError(f"the compiled step to t = {t1:.6g} s reported an error")
        y = self.y
        # the checks of needlegen.runtime.divergence: NaN or inf anywhere makes the health value
        # y[9] NaN; the runaway is checked every 64 steps (it costs as much as the step)
        if not y[9] <= RESIDUAL_TOL or (not k & 63 and math.hypot(y[6], y[7], y[8]) > self._runaway):
            if self.integrator == "exponential" and (np.any(self.b[15:18] != 0.0) or np.any(self.b[21:24] != 0.0)):
                raise CaseError(
                    f"step to t = {t1:.6g} s: the base rotates (omega or alpha is not zero), which the exponential "
                    "step does not model; use integrator='generalised-alpha'"
                )
            raise DivergenceError(
                f"step to t = {t1:.6g} s failed: y = {one_line(y)}; state before "
                f"x = {one_line(self.x)}; reduce dt or check the loads"
            )
        self._k = k
        self.t = t1
        return y
