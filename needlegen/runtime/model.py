"""A loaded, compiled model (:class:`Model`) and :func:`load_spec`, which finds or generates one.

Loading checks that the C files match the hash recorded in the metadata and that the model was
made by this generator version (else :class:`StaleModelError`); the shared library is the one
built from exactly those sources, compiler and flags (built on demand when missing). Never
imports SymPy: generation (SymPy, CasADi's code generator) is imported only when a model is
missing or ``rebuild`` asks for it.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import logging
import math
import threading
import warnings
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np

from ..errors import CorruptModelError, ModelNotFoundError, NeedlegenError, ParameterError, StaleModelError
from ..spec.model import ModelSpec
from ..spec.parameters import Parameter, ParameterTable
from ..store.build import compile_model, find_library, library_path, verify_library
from ..store.files import CASADI_FILE
from ..store.folders import model_status, models_root, read_verified
from ..store.hashing import IDENTITY_SYMBOL, generator_hash
from ..store.locks import model_lock
from .cfunction import CFunction
from .stepper import Stepper, identity_base

if TYPE_CHECKING:
    from ..results.result import SimulationResult
    from ..simulation.cases import Case
    from ..simulation.sensitivity import MisfitResult

__all__ = ["Model", "Stepper", "identity_base", "load_spec"]

log = logging.getLogger("needlegen")


def _base(b) -> np.ndarray:
    """b as a float array, the base at rest at the origin when None."""
    return identity_base() if b is None else np.asarray(b, float)


def open_library(lib: Path, meta: dict, want: str) -> ctypes.CDLL:
    """Load the shared library ``lib`` and check that it was built for the model of ``meta``: its
    identity must be ``want`` (:func:`~needlegen.store.folders.read_verified`).

    Every model library exports :data:`~needlegen.store.hashing.IDENTITY_SYMBOL`, which returns
    the model id and the digest of the metadata it was generated with; a library of another model
    or of other metadata (copied over this one's, or built before metadata.json was edited) is
    refused before any of its functions is called."""
    fix = f"delete {lib} (it is rebuilt from the model's C files on next use)"
    try:
        cdll = ctypes.CDLL(str(lib))
    except OSError as exc:
        raise CorruptModelError(f"{lib} is not a loadable shared library ({exc}); {fix}") from None
    try:
        ident_fn = getattr(cdll, IDENTITY_SYMBOL)
    except AttributeError:
        raise CorruptModelError(f"{lib} is not a needlegen model library (it has no identity); {fix}") from None
    ident_fn.restype = ctypes.c_char_p
    ident_fn.argtypes = []
    raw = ident_fn() or b""
    if raw.decode(errors="replace") != want:
        try:
            got = json.loads(raw)
            what = f"model {got.get('model_id')!r} with metadata {str(got.get('metadata_sha256'))[:12]}"
        except (ValueError, AttributeError):
            what = "an unreadable identity"
        raise CorruptModelError(
            f"{lib} was built for {what}, not for model {meta['model_id']!r} with this metadata.json "
            f"({json.loads(want)['metadata_sha256'][:12]}): the library was swapped or the metadata edited; {fix}, "
            f"or regenerate the model with `needlegen generate ... --force`"
        )
    return cdll


class Model:
    """A compiled needle model. Build with :func:`needlegen.load` or ``Model(path)``.

    Conventions (README, "Frames and signs"): q (nf,) elastic coordinates (ritz: y-bending modes,
    then z-bending modes [m]; fem: per node u, v, w [m], phi [rad], v', w' [-], see
    ``layout["q"]``); b (24,) base kinematics; p (n_p,) parameters in :attr:`param_names`
    order; u (3,) tip force input in F [N].
    """

    def __init__(self, path: Path | str, allow_stale: bool = False, build: bool = True):
        self.path = Path(path)
        # raises CorruptModelError: unreadable, or edited after generation
        self.meta, identity = read_verified(self.path)
        src = self.path / "model.c"
        sha = self.meta["c_sha256"]
        try:
            self.spec = ModelSpec.from_json(self.meta["spec"])
        except NeedlegenError as exc:
            raise CorruptModelError(f"{self.path}: the model's spec does not load ({exc}); regenerate it") from None
        how = self.spec.cli_args
        if self.meta["generator_hash"] != generator_hash(self.spec.plugin_sources()) and not allow_stale:
            fix = (
                f"delete the folder {self.path} (the case's loads are in it: it is generated again on first use)"
                if self.spec.custom_loads
                else f"regenerate it with `needlegen generate {how} --force`"
            )
            raise StaleModelError(
                f"model {self.meta['model_id']} at {self.path} was generated by another version of the "
                f"generator; {fix} (or load(..., rebuild=True))"
            )
        made_with = self.meta.get("tools", {}).get("casadi")
        if made_with and made_with != ca.__version__:
            warnings.warn(
                f"model {self.meta['model_id']} was generated with CasADi {made_with}, this is CasADi "
                f"{ca.__version__}; its serialised functions may not load: regenerate it with "
                f"`needlegen generate {how} --force`",
                RuntimeWarning,
                stacklevel=2,
            )
        self.params = ParameterTable.from_json(self.meta["parameters"])
        self.layout = self.meta["layout"]
        self.nf = int(self.layout["n_elastic"])
        self.shaft = self.spec.shaft
        self.basis = self.shaft.name
        #: deprecated: modes per bending plane (ritz) or 0; elements (fem) or 0 (use ``model.shaft``)
        self.modes = int(self.layout.get("modes", 0))
        self.elements = int(self.layout.get("elements", 0))
        found = find_library(self.path, sha)
        lib = found if found is not None else library_path(self.path, sha)
        if found is None:
            if not build:
                raise CorruptModelError(f"{lib} is not built; call with build=True or run `needlegen generate`")
            with model_lock(self.path.parent, self.meta["model_id"]):  # one compiler per model at a time
                found = find_library(self.path, sha)
                if found is None:
                    kb = src.stat().st_size // 1024
                    log.info("compiling %s (first use; %d kB of C)", self.meta["model_id"], kb)
                    lib = compile_model(self.path, sha)
                else:
                    lib = found
        self.library = lib
        problem = verify_library(lib, sha)
        if problem:
            raise CorruptModelError(f"{problem}; delete {lib} (it is rebuilt from the model's C files on next use)")
        self._cdll = open_library(lib, self.meta, identity)
        self._ext: dict[str, ca.Function] = {}
        self._local = threading.local()  # per-thread ctypes buffers (see cfunction)
        self._casadi: dict[str, ca.Function] = {}

    def declare_values(self, params: Iterable[Parameter]) -> None:
        """Use the values (and docs) of declared load parameters as this Model's defaults.

        Those values are not part of a generated model (editing them reuses it); :func:`load_spec`
        calls this with the spec's ``extra_params``, a run with its case's."""
        given = {p.name: p.default for p in params if math.isfinite(p.default) and p.name in self.params.index}
        if given:
            docs = {p.name: p.doc for p in params}
            self.params = self.params.with_values(given, docs)

    # ------------------------------------------------------------------ basics
    def __repr__(self) -> str:
        return f"<needlegen.Model {self.meta['model_id']}: {self.shaft.describe()}, {self.path}>"

    @property
    def model_id(self) -> str:
        return self.meta["model_id"]

    @property
    def param_names(self) -> tuple[str, ...]:
        return self.params.names

    def function(self, name: str) -> ca.Function:
        """The compiled function ``name`` as a casadi.Function (callable on numbers)."""
        if name not in self.meta["functions"]:
            raise KeyError(f"model has no function {name!r}; it has {', '.join(self.meta['functions'])}")
        f = self._ext.get(name)
        if f is None:
            f = self._ext[name] = ca.external(name, str(self.library))
        return f

    def casadi_function(self, name: str) -> ca.Function:
        """The model's symbolic CasADi function ``name`` (ode, reaction, tip, step, init).

        Unlike :meth:`function` (the compiled C), this is the full SX/MX expression graph, so it can
        be called on symbolic MX inside a user's own ``casadi.Opti`` or ``nlpsol`` problem and
        differentiated to any order; named inputs and outputs as in ``meta["functions"]``.
        """
        if name not in self._casadi:
            path = self.path / CASADI_FILE
            if not path.exists():
                raise CorruptModelError(f"{path} is missing; regenerate the model with `needlegen generate --force`")
            text = path.read_bytes()
            if hashlib.sha256(text).hexdigest() != self.meta.get("casadi_sha256"):
                raise CorruptModelError(
                    f"{path} does not match the hash recorded in its metadata; regenerate the model"
                )
            table = json.loads(text)
            if name not in table:
                raise KeyError(f"no serialised function {name!r}; available: {', '.join(sorted(table))}")
            self._casadi[name] = ca.Function.deserialize(table[name])
        return self._casadi[name]

    def parameters(self, values: dict | None = None, **overrides: float) -> np.ndarray:
        """Parameter vector p (n_p,): defaults (reference needle), then ``values``, then overrides."""
        return self.params.vector(values, **overrides)

    def _p(self, p) -> np.ndarray:
        if p is None:
            return self.parameters()
        if isinstance(p, dict):
            return self.parameters(p)
        p = np.asarray(p, dtype=float).ravel()
        if p.size != len(self.params):
            raise ParameterError(f"p has {p.size} entries; this model takes {len(self.params)}: {self.param_names}")
        return p

    @property
    def state_names(self) -> tuple[str, ...]:
        """The loads' internal states z (``load-kind[index].name``), empty for most models."""
        return tuple(self.layout.get("states", ()))

    @property
    def memory_names(self) -> tuple[str, ...]:
        """The loads' discrete memory m."""
        return tuple(self.layout.get("memory", ()))

    @property
    def output_names(self) -> tuple[str, ...]:
        """The loads' output columns (after tip_z in results and CSV)."""
        return tuple(self.layout.get("outputs", ()))

    @property
    def stateful(self) -> bool:
        return bool(self.state_names or self.memory_names or self.output_names)

    def _zm(self, z, m) -> list[np.ndarray]:
        """The (z, m) inputs of the elastic functions of a model with load states (none otherwise)."""
        if not self.stateful:
            if z is not None or m is not None:
                raise ParameterError(f"model {self.model_id} has no load states or memory (z, m)")
            return []
        nz, nm = len(self.state_names), len(self.memory_names)
        z = np.zeros(nz) if z is None else np.asarray(z, float).ravel()
        m = np.zeros(nm) if m is None else np.asarray(m, float).ravel()
        if z.size != nz or m.size != nm:
            raise ParameterError(f"z needs {nz} and m {nm} entries ({self.state_names}, {self.memory_names})")
        return [z, m]

    def split_state(self, x) -> dict[str, np.ndarray]:
        """The parts of an integrator state x by name: q, qd, qdd, a and, with load states, z, zd, w,
        m (the memory used in the last step) and m_next (after it)."""
        x = np.asarray(x, float)
        nf, nz, nm = self.nf, len(self.state_names), len(self.memory_names)
        sizes = [("q", nf), ("qd", nf), ("qdd", nf), ("a", nf), ("z", nz), ("zd", nz), ("w", nz)]
        sizes += [("m", nm), ("m_next", nm)]
        out, o = {}, 0
        for name, n in sizes:
            out[name] = x[..., o : o + n]
            o += n
        return out

    def new_cfunction(self, name: str) -> CFunction:
        """A fresh ctypes wrapper of compiled function ``name``, its named buffers sized from the metadata."""
        sig = self.meta["functions"].get(name)
        if sig is None:
            raise KeyError(f"model has no function {name!r}; it has {', '.join(self.meta['functions'])}")
        return CFunction(self._cdll, name, sig)

    def driver(self, name: str):
        """The library's hand-written loop ``name`` (``needlegen/codegen/c/``: ``needlegen_tick``,
        ``needlegen_exp_steps``), a ctypes function returning int, called with ctypes arguments."""
        fn = getattr(self._cdll, name, None)
        if fn is None:
            raise CorruptModelError(
                f"the library of {self.model_id} has no {name}: it was built from older sources; regenerate the "
                "model with `needlegen generate ... --force`"
            )
        fn.restype = ctypes.c_int
        return fn

    def cfunction(self, name: str) -> CFunction:
        """This thread's ctypes wrapper of ``name`` (dense column-major buffers, reused by its calls).

        Each thread has its own buffers, so one Model may be used from several threads at once."""
        table = getattr(self._local, "cfun", None)
        if table is None:
            table = self._local.cfun = {}
        f = table.get(name)
        if f is None:
            f = table[name] = self.new_cfunction(name)
        return f

    def evaluate(self, name: str, **inputs: Any) -> dict[str, np.ndarray]:
        """Evaluate compiled function ``name`` with inputs by name; its outputs by name, as arrays of
        their recorded shapes (dense). Inputs not given are zero, except ``p`` (the defaults) and
        ``b``/``b1`` (a base at rest at the origin). ``meta["functions"][name]`` lists the names.

        For example the Jacobians of the elastic equations:
        ``model.evaluate("residual_jac_q", t=0.0, q=q, qd=qd, qdd=qdd)["dr_dq"]``.
        """
        sig = self.meta["functions"].get(name)
        if sig is None:
            raise KeyError(f"model has no function {name!r}; it has {', '.join(self.meta['functions'])}")
        names = [a["name"] for a in sig["inputs"]]
        unknown = sorted(set(inputs) - set(names))
        if unknown:
            raise KeyError(f"{name} has no input(s) {', '.join(unknown)}; its inputs: {', '.join(names)}")
        args = []
        for a in sig["inputs"]:
            nm = a["name"]
            if nm in inputs:
                v = self._p(inputs[nm]) if nm == "p" else inputs[nm]
            elif nm == "p":
                v = self.parameters()
            elif nm in ("b", "b1") and a["shape"] == [24, 1]:
                v = identity_base()
            else:
                v = np.zeros(a["shape"])
            args.append(v)
        out = self._call(name, *args)
        return {o["name"]: arr for o, arr in zip(sig["outputs"], out)}

    def _call(self, name: str, *args) -> list[np.ndarray]:
        """Positional form of :meth:`evaluate` (inputs in signature order; matrices column-major)."""
        sig = self.meta["functions"][name]
        if any(o["nnz"] != int(np.prod(o["shape"])) for o in sig["outputs"]):
            out = self.function(name)(*[np.asarray(a, dtype=float) for a in args])
            out = out if isinstance(out, (list, tuple)) else [out]
            return [np.array(ca.densify(o)) for o in out]
        f = self.cfunction(name)
        if len(args) != len(f.inputs):
            raise ValueError(f"{name} takes {len(f.inputs)} inputs ({', '.join(f.in_names)}), got {len(args)}")
        for nm, a in zip(f.in_names, args):
            f.set_matrix(nm, a)
        f()
        return [o.reshape(shp, order="F").copy() for o, shp in zip(f.outputs, f.shapes_out)]

    # ------------------------------------------------------------------ full system
    def mass_matrix(self, q, p=None) -> np.ndarray:
        """M(q) (6 + nf, 6 + nf) [kg, kg m, kg m^2] of the full system.

        q (7 + nf,) = [R in F (m), unit quaternion f -> F (scalar first), q_f (m)];
        velocity coordinates [Rd in F, omega in f, qd_f].
        """
        return self._call("mass", np.asarray(q, float), self._p(p))[0]

    def force(self, t, q, v, p=None, u=(0.0, 0.0, 0.0), z=None, m=None) -> np.ndarray:
        """f (6 + nf,) = Q_ext + Q_v - [0; 0; C qd + K q] so that M(q) v' = f + Q_c."""
        return self._call(
            "force",
            float(t),
            np.asarray(q, float),
            np.asarray(v, float),
            self._p(p),
            np.asarray(u, float),
            *self._zm(z, m),
        )[0].ravel()

    def elastic_matrices(self, p=None, q=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M_ff, C_ff, K_ff), each (nf, nf): elastic mass [kg], damping [kg/s], stiffness [N/m]."""
        q = np.zeros(self.nf) if q is None else np.asarray(q, float)
        return tuple(self._call("elastic_matrices", q, self._p(p)))  # type: ignore[return-value]

    def natural_frequencies(self, p=None) -> np.ndarray:
        """Undamped natural frequencies [Hz] of the clamped needle (fixed base), ascending."""
        from scipy.linalg import eigh

        M, _, K = self.elastic_matrices(p)
        w2 = eigh(K, M, eigvals_only=True)
        return np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi)

    def natural_modes(self, p=None) -> list:
        """Natural modes of the clamped needle by family (:func:`needlegen.runtime.modal.classify_modes`)."""
        from .modal import classify_modes

        M, _, K = self.elastic_matrices(p)
        return classify_modes(M, K, self.layout)

    # ------------------------------------------------------------------ prescribed base
    def residual(self, t, q, qd, qdd, b=None, p=None, u=(0.0, 0.0, 0.0), z=None, m=None) -> np.ndarray:
        """Elastic equations r (nf,) [N]; zero on the motion."""
        b = _base(b)
        args = (float(t), q, qd, qdd, b, self._p(p), np.asarray(u, float), *self._zm(z, m))
        return self._call("residual", *args)[0].ravel()

    def reaction(
        self, t, q, qd, qdd, b=None, p=None, u=(0.0, 0.0, 0.0), z=None, m=None
    ) -> tuple[np.ndarray, np.ndarray]:
        """(F, M): force [N] and moment about A [N m] that the base applies to the shaft, in F.

        The haptic force felt at the hand is -F (and -M)."""
        b = _base(b)
        F, M = self._call("reaction", float(t), q, qd, qdd, b, self._p(p), np.asarray(u, float), *self._zm(z, m))
        return F.ravel(), M.ravel()

    def acceleration(self, t, q, qd, b=None, p=None, u=(0.0, 0.0, 0.0), z=None, m=None) -> np.ndarray:
        """qdd (nf,) [m/s^2] from the elastic equations (explicit ODE form)."""
        b = _base(b)
        return self._call("ode", float(t), q, qd, b, self._p(p), np.asarray(u, float), *self._zm(z, m))[0].ravel()

    def energy(self, q, qd, b=None, p=None) -> tuple[float, float]:
        """(T, V) [J]: kinetic energy (absolute velocities, shaft and hub) and potential (strain + gravity)."""
        b = _base(b)
        T, V = self._call("energy", q, qd, b, self._p(p))
        return float(T.ravel()[0]), float(V.ravel()[0])

    def tip(self, q, b=None, p=None) -> np.ndarray:
        """Elastic tip displacement in F [m] (3,) (with stiffening, its axial foreshortening too,
        which depends on the length in ``p``)."""
        b = _base(b)
        return self._call("tip", q, b, self._p(p))[0].ravel()

    def centreline(self, q, p=None) -> np.ndarray:
        """Points of the deformed shaft from the clamp A to the tip B, relative to A in f [m] (n, 3):
        4 N + 1 on N beam elements (their quarter points and the tip), 4 n + 1 equally spaced for n
        modes per plane, or A, the N joints and B of N rigid elements (straight between them). For
        drawing: a point in F is R + A u. It leaves out the second-order axial foreshortening of
        stiffened models."""
        return self._call("centreline", q, self._p(p))[0].T.copy()

    def static_deflection(
        self, t=0.0, b=None, p=None, u=(0.0, 0.0, 0.0), iterations: int = 20, z=None, m=None
    ) -> np.ndarray:
        """q (nf,) [m] with qd = qdd = 0 solving the elastic equations (Newton, compiled Jacobian)."""
        q = np.zeros(self.nf)
        zero = np.zeros(self.nf)
        p = self._p(p)
        b = _base(b)
        limit = self.spec.shaft.newton_step_limit
        for _ in range(iterations if limit is None else 4 * iterations):
            r = self.residual(t, q, zero, zero, b, p, u, z, m)
            J = self._call("residual_jac_q", float(t), q, zero, zero, b, p, np.asarray(u, float), *self._zm(z, m))[0]
            dq = limited_update(np.linalg.solve(J, r), limit)
            q = q - dq
            if np.max(np.abs(dq)) <= 1e-14 * max(1.0, np.max(np.abs(q))):
                break
        return q

    # ------------------------------------------------------------------ stepping
    def stepper(
        self,
        p=None,
        dt: float = 1e-3,
        rho_inf: float = 0.9,
        t0: float = 0.0,
        q0=None,
        qd0=None,
        b0=None,
        u0=None,
        integrator: str = "generalised-alpha",
    ) -> Stepper:
        """A single-step integrator for haptic loops, fixed step ``dt`` [s]: ``"generalised-alpha"``
        (any model; the default, whose state x is ``layout["x"]``), ``"exponential"`` (linear models
        whose loads have no states: exact for a base that does not rotate, second order in what
        rotation adds; :mod:`needlegen.runtime.exponential`, its matrices set up here, once; x =
        [q, qd]) or ``"auto"`` (exponential where the model has it)."""
        return Stepper(self, self._p(p), dt, rho_inf, t0, q0, qd0, b0, u0, integrator)

    def initial_state(self, t0, q0, qd0, b0, p, u0) -> np.ndarray:
        return self._call("init", float(t0), q0, qd0, b0, p, u0)[0].ravel()

    def simulate(self, case: Case | None = None, sensitivities=None, **kwargs) -> SimulationResult:
        """Fixed-step simulation (:func:`needlegen.simulation.simulate.simulate`); with ``sensitivities`` (names of
        parameters, or ``"q0[i]"`` / ``"qd0[i]"`` for initial values) also the exact derivatives of
        every output column, ``res.sens[column][name]`` (:mod:`needlegen.simulation.sensitivity`)."""
        if sensitivities:
            from ..simulation.sensitivity import simulate_sensitivities

            return simulate_sensitivities(self, case, list(sensitivities), **kwargs)
        return self._simulate(case, **kwargs)

    def _simulate(self, case: Case | None = None, **kwargs) -> SimulationResult:
        """Simulate a :class:`~needlegen.simulation.cases.Case` with the compiled fixed-step integrator."""
        from ..simulation.simulate import simulate

        return simulate(self, case, **kwargs)

    def sensitivity_model(self, directions: int) -> Model:
        """The companion model of this structure with the K-direction sensitivity functions
        (``ModelSpec(sensitivity_directions=K)``), generated next to this one on first use."""
        if self.spec.sensitivity_directions == directions:
            return self
        return load_spec(self.spec.replace(sensitivity_directions=int(directions)), root=self.path.parent)

    def misfit_gradient(self, case: Case | None = None, measured: dict | None = None, **kwargs) -> MisfitResult:
        """Least-squares misfit of simulated outputs and its gradient over all parameters (adjoint).

        See :func:`needlegen.simulation.sensitivity.misfit_gradient`.
        """
        from ..simulation.sensitivity import misfit_gradient

        return misfit_gradient(self, case, measured or {}, **kwargs)

    def simulate_reference(self, case: Case | None = None, **kwargs) -> SimulationResult:
        """The same case integrated by SciPy's Radau at tight tolerance (the reference path)."""
        from ..simulation.simulate import simulate_reference

        return simulate_reference(self, case, **kwargs)


def load_spec(
    spec: ModelSpec,
    *,
    root: Path | str | None = None,
    rebuild: bool = False,
    generate: bool = True,
    regenerate: bool | None = None,
) -> Model:
    """The compiled model of ``spec`` under ``root`` (default :func:`~needlegen.store.models_root`).

    A missing model is generated (``generate=False``: :class:`ModelNotFoundError`). A stale or
    corrupt one raises :class:`~needlegen.errors.StaleModelError` or
    :class:`~needlegen.errors.CorruptModelError` naming the fix, unless ``rebuild=True``, which
    regenerates it (a current, intact model is reused even then); ``regenerate`` is its deprecated name.
    """
    if regenerate is not None:
        warnings.warn("regenerate= is deprecated; use rebuild=", DeprecationWarning, stacklevel=2)
        rebuild = bool(rebuild or regenerate)
    root = Path(root) if root else models_root()
    path = root / spec.model_id
    # a model folder appears complete or not at all (atomic rename): reading needs no lock
    if path.exists() and not rebuild:
        return _with_values(Model(path), spec)
    if not path.exists() and not generate:
        raise ModelNotFoundError(f"no model {spec.model_id} under {root}; run `needlegen generate {spec.cli_args}`")
    with model_lock(root, spec.model_id):  # another process generating it: wait, then reuse its result
        if path.exists():
            st = model_status(path)
            if st.ok and not st.stale:
                return _with_values(Model(path), spec)
        from ..codegen.pipeline import generate as run_pipeline

        log.info("generating model %s under %s", spec.model_id, root)
        run_pipeline(spec, root=root, force=path.exists())
        return _with_values(Model(path), spec)


def _with_values(model: Model, spec: ModelSpec) -> Model:
    model.declare_values(spec.extra_params)
    return model


def limited_update(dq: np.ndarray, limit: float | None) -> np.ndarray:
    """A Newton update scaled so that no coordinate changes by more than ``limit`` (None: as it is)."""
    size = float(np.max(np.abs(dq))) if dq.size else 0.0
    return dq if limit is None or size <= limit else dq * (limit / size)
