"""A compiled CasADi function called directly through ctypes, with named, preallocated dense buffers.

The buffers are sized and named from the signature recorded in the model's metadata
(``meta["functions"][name]``: inputs and outputs with their shapes); they are column-major, as
CasADi's generated C expects. One instance is not safe to share between threads (its buffers are
the call's state); make one per thread with :meth:`needlegen.runtime.Model.new_cfunction`.
"""

from __future__ import annotations

import ctypes
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import DivergenceError

__all__ = ["CFunction"]

_real_p = ctypes.POINTER(ctypes.c_double)


class CFunction:
    """Direct ctypes call of a CasADi-generated C function: ``f.set("x", x); f(); f.out("x1")``."""

    def __init__(self, lib: ctypes.CDLL, name: str, signature: Mapping[str, Any]):
        self.name = name
        ins: Sequence[Mapping[str, Any]] = signature["inputs"]
        outs: Sequence[Mapping[str, Any]] = signature["outputs"]
        self.in_names = [str(a["name"]) for a in ins]
        self.out_names = [str(a["name"]) for a in outs]
        self.shapes_in = [tuple(int(n) for n in a["shape"]) for a in ins]
        self.shapes_out = [tuple(int(n) for n in a["shape"]) for a in outs]
        try:
            self.fn = getattr(lib, name)
        except AttributeError:
            from ..errors import CorruptModelError

            raise CorruptModelError(
                f"the library has no function {name}: it does not belong to this model; delete its build/ "
                "folder (it is rebuilt on next use)"
            ) from None
        self.fn.restype = ctypes.c_int
        _check_signature(lib, name, self.shapes_in, self.shapes_out)
        work = getattr(lib, name + "_work")
        sz = [ctypes.c_longlong() for _ in range(4)]
        work(*[ctypes.byref(s) for s in sz])
        n_arg, n_res, n_iw, n_w = (int(s.value) for s in sz)
        self.iw = np.zeros(max(n_iw, 1), dtype=np.int64)
        self.w = np.zeros(max(n_w, 1))
        self.inputs = [np.zeros(int(np.prod(s))) for s in self.shapes_in]
        self.outputs = [np.zeros(int(np.prod(s))) for s in self.shapes_out]
        self._in = dict(zip(self.in_names, self.inputs))
        self._out = dict(zip(self.out_names, self.outputs))
        self.arg = (ctypes.c_void_p * max(n_arg, len(self.inputs)))()
        self.res = (ctypes.c_void_p * max(n_res, len(self.outputs)))()
        for i, a in enumerate(self.inputs):
            self.arg[i] = a.ctypes.data
        for i, a in enumerate(self.outputs):
            self.res[i] = a.ctypes.data
        checkout = getattr(lib, name + "_checkout", None)
        self.mem = int(checkout()) if checkout else 0
        self._args = (
            self.arg,
            self.res,
            self.iw.ctypes.data_as(ctypes.c_void_p),
            self.w.ctypes.data_as(_real_p),
            self.mem,
        )

    def input(self, name: str) -> np.ndarray:
        """The flat (column-major) buffer of input ``name``; write into it."""
        try:
            return self._in[name]
        except KeyError:
            raise KeyError(f"{self.name} has no input {name!r}; its inputs: {', '.join(self.in_names)}") from None

    def output(self, name: str) -> np.ndarray:
        """The flat (column-major) buffer of output ``name``, overwritten by each call."""
        try:
            return self._out[name]
        except KeyError:
            raise KeyError(f"{self.name} has no output {name!r}; its outputs: {', '.join(self.out_names)}") from None

    def set(self, name: str, value: Any) -> None:
        """Copy ``value`` into input ``name``, flattened row by row: an (m, n) array fills an (n, m)
        input column by column (one row per step of a batch). For a matrix input use :meth:`set_matrix`."""
        self._fill(name, np.asarray(value, dtype=float).ravel())

    def set_matrix(self, name: str, value: Any) -> None:
        """Copy the matrix ``value`` (the input's own shape; a vector or a scalar for one column) into
        input ``name``, column-major. A matrix of another shape (a transposed one) is refused."""
        a = np.asarray(value, dtype=float)
        shape = self.shapes_in[self.in_names.index(name)] if name in self.in_names else None
        if a.ndim == 2 and shape is not None and a.shape != shape and not (1 in a.shape and 1 in shape):
            raise ValueError(
                f"{self.name}: input {name!r} is {shape[0]} x {shape[1]}, got a {a.shape[0]} x {a.shape[1]} array"
            )
        self._fill(name, a.ravel(order="F"))

    def _fill(self, name: str, a: np.ndarray) -> None:
        buf = self.input(name)
        if a.size != buf.size:
            raise ValueError(f"{self.name}: input {name!r} has {a.size} entries where {buf.size} are expected")
        buf[:] = a

    def __call__(self) -> None:
        if self.fn(*self._args):
            raise DivergenceError(f"the compiled function {self.name} reported an error")


def _check_signature(lib: ctypes.CDLL, name: str, ins: Sequence[tuple], outs: Sequence[tuple]) -> None:
    """Refuse a library whose function ``name`` has other inputs or outputs than the metadata says
    (CasADi's generated ``<name>_n_in``, ``<name>_sparsity_in`` ...): the buffers would not fit."""
    from ..errors import CorruptModelError

    for kind, shapes in (("in", ins), ("out", outs)):
        count = getattr(lib, f"{name}_n_{kind}")
        count.restype = ctypes.c_longlong
        sparsity = getattr(lib, f"{name}_sparsity_{kind}")
        sparsity.restype = ctypes.POINTER(ctypes.c_longlong)
        sparsity.argtypes = [ctypes.c_longlong]
        got = [(int(sp[0]), int(sp[1])) for sp in (sparsity(i) for i in range(int(count())))]
        if got != [tuple(s) for s in shapes]:
            raise CorruptModelError(
                f"the compiled function {name} has {kind}puts {got}, its metadata says {[tuple(s) for s in shapes]}: "
                "the library does not belong to this model; delete its build/ folder (it is rebuilt on next use)"
            )
