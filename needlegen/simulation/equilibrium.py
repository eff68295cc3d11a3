r"""Linearised analysis about a loaded equilibrium: static deflection, tangent modes, buckling.

The base is frozen in its state at the time t of the case (pose, velocity, angular rates and
accelerations of the trajectory at t: a spinning clamp stays spinning), the loads are those of
the case at t, and the elastic equations of :meth:`needlegen.runtime.model.Model.residual` with
qd = qdd = 0 are solved for the equilibrium q* by Newton's method (the compiled Jacobian). About
it, the tangent problem

    M dq'' + G dq' + K_t dq = 0,   K_t = dr/dq,  G = (dr/dqd - (dr/dqd)^T) / 2,  M = dr/dqdd

(G gyroscopic: the Coriolis coupling of a rotating base; the damping is left out, so the
frequencies are the undamped ones) gives the frequencies of the loaded needle.

Buckling (linearised, eigenvalue buckling; Bazant and Cedolin, *Stability of Structures*, 1991,
sec. 2.1): the tangent is split into the elastic stiffness K, the part the base's motion adds
(K_b: the tangent at t minus the tangent at the same pose with the base at rest) and the part
the loads add, K_l = K_t(rest) - K. The critical load factor lambda is the smallest positive
lambda with

    det(K + K_b + lambda K_l) = 0,

the factor by which the case's loads may be multiplied before the shaft loses stability (a
compressive tip load softens, K_l negative along the bending modes). Without geometric
stiffening the loads add no stiffness along the shaft and no finite factor exists.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import CaseError, EquilibriumError
from ..runtime.model import limited_update

if TYPE_CHECKING:
    from ..runtime.modal import Mode
    from ..runtime.model import Model
    from .cases import Case

__all__ = ["Equilibrium", "Buckling", "equilibrium", "tangent_modes", "buckling", "family_label", "family_members"]


@dataclass(frozen=True)
class Equilibrium:
    """The static equilibrium of a case at time t (arrays in SI units, frames as README)."""

    case: str
    model: str
    t: float  #: time of the case's base and loads [s]
    q: np.ndarray  #: elastic coordinates (nf,)
    tip: np.ndarray  #: elastic tip displacement in F (3,) [m]
    F: np.ndarray  #: force the base applies to the shaft, in F (3,) [N]
    M: np.ndarray  #: moment about the clamp A, in F (3,) [N m]
    b: np.ndarray  #: the base kinematics at t (24,)
    p: np.ndarray  #: the parameter vector
    stiffening: bool
    iterations: int

    def to_json(self) -> dict:
        return {
            "case": self.case,
            "model": self.model,
            "t_s": self.t,
            "stiffening": self.stiffening,
            "tip_m": self.tip.tolist(),
            "F_N": self.F.tolist(),
            "M_Nm": self.M.tolist(),
            "newton_iterations": self.iterations,
        }


def _at(model: Model, case: Case, t: float | None, params: dict | None):
    from .run import check_case

    if model.stateful:
        raise CaseError(
            f"model {model.model_id} has loads with internal states or memory, whose equilibrium is not the "
            "shaft's alone: simulate the case to its steady state instead"
        )
    case, p, *_ = check_case(model, case, params, None, None, None)
    t = case.t_end if t is None else float(t)
    if not (np.isfinite(t) and 0.0 <= t <= case.t_end):
        raise CaseError(
            f"the time of the equilibrium must lie in the case's span [0, {case.t_end:g}] s, got {t:g}: give --time T"
        )
    b = case.trajectory().at(t)
    return case, p, t, b


def equilibrium(
    model: Model,
    case: Case,
    t: float | None = None,
    params: dict | None = None,
    iterations: int = 30,
    stable: bool = True,
) -> Equilibrium:
    """The static equilibrium under the case's loads at time ``t`` (default: the case's end).

    ``stable``: refuse an equilibrium whose tangent stiffness is not positive definite (beyond the
    buckling load the linear equations still have a solution, an unstable one; :func:`buckling`
    and :func:`tangent_modes` accept it)."""
    case, p, t, b = _at(model, case, t, params)
    eq = _solve(model, case.name, t, b, p, iterations)
    if stable:
        _, _, K = _tangent(model, eq)
        if np.linalg.eigvalsh(0.5 * (K + K.T))[0] <= 0.0:
            raise EquilibriumError(
                f"case {case.name!r} at t = {t:g} s: the equilibrium is unstable (the tangent stiffness is not "
                "positive definite: the loads exceed the buckling load, `needlegen buckling` gives the factor)"
            )
    return eq


def _solve(model: Model, name: str, t: float, b: np.ndarray, p: np.ndarray, iterations: int) -> Equilibrium:
    """Newton's method on r(q, 0, 0) = 0 from q = 0. Converged when the update is below 1e-10 of q,
    or when it stops shrinking at the rounding floor (an element shaft's tangent has a condition
    number of 1e9 and more: its updates stall near 1e-12 of q)."""
    nf = model.nf
    zero = np.zeros(nf)
    u = np.zeros(3)
    q = np.zeros(nf)
    last = np.inf
    limit = model.spec.shaft.newton_step_limit
    budget = iterations if limit is None else 4 * iterations  # limited updates take more of them
    for k in range(1, budget + 1):
        r = model.residual(t, q, zero, zero, b, p, u)
        J = model.evaluate("residual_jac_q", t=t, q=q, qd=zero, qdd=zero, b=b, p=p, u=u)["dr_dq"]
        try:
            dq = np.linalg.solve(np.asarray(J), r)
        except np.linalg.LinAlgError:
            raise EquilibriumError(
                f"case {name!r} at t = {t:g} s: the tangent stiffness is singular (the shaft is at its buckling "
                "load): lower the loads"
            ) from None
        dq = limited_update(dq, limit)
        q = q - dq
        if not np.all(np.isfinite(q)):
            break
        size, scale = np.max(np.abs(dq)), np.max(np.abs(q))
        if size <= 1e-10 * scale or size == 0.0 or (size >= 0.5 * last and size <= 1e-7 * scale):
            problem = model.spec.shaft.state_problem(q)
            if problem:
                raise EquilibriumError(f"case {name!r} at t = {t:g} s: {problem}")
            F, M = model.reaction(t, q, zero, zero, b, p, u)
            return Equilibrium(
                name, model.model_id, t, q, model.tip(q, b, p), F, M, b, p, model.spec.geometric_stiffness, k
            )
        last = size
    raise EquilibriumError(
        f"case {name!r} at t = {t:g} s: no static equilibrium found in {budget} Newton iterations "
        "(loads that do not settle, or a tangent near singular): check `needlegen buckling`"
    )


def _tangent(model: Model, eq: Equilibrium, b: np.ndarray | None = None):
    nf = model.nf
    zero = np.zeros(nf)
    args = dict(t=eq.t, q=eq.q, qd=zero, qdd=zero, b=eq.b if b is None else b, p=eq.p, u=np.zeros(3))
    K = np.asarray(model.evaluate("residual_jac_q", **args)["dr_dq"])
    C = np.asarray(model.evaluate("residual_jac_qd", **args)["dr_dqd"])
    M = np.asarray(model.evaluate("residual_jac_qdd", **args)["dr_dqdd"])
    return M, 0.5 * (C - C.T), K


def tangent_modes(model: Model, eq: Equilibrium) -> list[Mode]:
    """The undamped modes of the tangent problem about ``eq``, by family, ascending.

    Without gyroscopic coupling and with a symmetric K_t, :func:`needlegen.runtime.modal.classify_modes`
    (families solved apart); otherwise the quadratic eigenproblem in first-order form. Families that
    the tangent couples (M, G or K_t blocks between them) form a group; a mode is assigned to the
    family that carries most of its kinetic energy, or, where another family of its group carries
    more than a fifth, to the group, named by :func:`family_label` ("bending" for the two bending
    planes of a rolling base: its whirl modes are half in each). A mode beyond its stability
    limit (K_t not positive along it) has frequency 0."""
    from ..runtime.modal import Mode, classify_modes, family_of_coordinates
    from ..shafts.base import FAMILIES

    M, G, K = _tangent(model, eq)
    scale = max(np.max(np.abs(K)), 1e-300)
    if np.max(np.abs(G)) == 0.0 and np.max(np.abs(K - K.T)) <= 1e-12 * scale:
        return classify_modes(M, 0.5 * (K + K.T), model.layout)
    from scipy.linalg import eig

    nf = model.nf
    fam = family_of_coordinates(model.layout)
    present = [k for k in range(len(FAMILIES)) if np.any(fam == k)]
    group = {k: {k} for k in present}  # families coupled by the tangent, joined
    for a in present:
        for c in present:
            blocks = [X[np.ix_(fam == a, fam == c)] for X in (M, G, K)]
            if a < c and any(
                np.max(np.abs(B)) > 1e-9 * max(np.max(np.abs(X)), 1e-300) for B, X in zip(blocks, (M, G, K))
            ):
                joined = group[a] | group[c]
                for k in joined:
                    group[k] = joined
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((nf, nf)), np.eye(nf)], [-Minv @ K, -Minv @ G]])
    lam, V = eig(A)
    out: list[Mode] = []
    count: dict[str, int] = {}
    keep = [i for i in range(lam.size) if lam[i].imag > 0 or (lam[i].imag == 0 and lam[i].real >= 0)]
    keep.sort(key=lambda i: abs(lam[i].imag))
    for i in keep[:nf]:
        x = V[nf:, i]
        share = {k: abs(np.real(np.conj(x[fam == k]) @ (M[np.ix_(fam == k, fam == k)] @ x[fam == k]))) for k in present}
        total = max(sum(share.values()), 1e-300)
        best = max(present, key=lambda k: share[k])
        rivals = sorted((share[j] for j in group[best] if j != best), reverse=True)
        if rivals and rivals[0] > 0.2 * total:  # shared between coupled families: the group's name
            label = family_label([FAMILIES[j] for j in sorted(group[best])])
            purity = sum(share[j] for j in group[best]) / total
        else:
            label, purity = FAMILIES[best], share[best] / total
        count[label] = count.get(label, 0) + 1
        out.append(Mode(label, count[label], float(abs(lam[i].imag)) / (2 * np.pi), float(purity)))
    return out


def family_label(families: list[str]) -> str:
    """The name of coupled families: the family itself, "bending" for both bending planes, else
    the names joined by "+"."""
    if len(families) == 1:
        return families[0]
    if sorted(families) == ["bending-y", "bending-z"]:
        return "bending"
    return "+".join(families)


def family_members(label: str) -> list[str]:
    """The families a :func:`family_label` stands for."""
    return ["bending-y", "bending-z"] if label == "bending" else label.split("+")


@dataclass(frozen=True)
class Buckling:
    """The critical load factor of a case's loads at time t (None: the loads cannot buckle the shaft)."""

    equilibrium: Equilibrium
    load_factor: float | None  #: smallest positive lambda with det(K + K_b + lambda K_l) = 0
    reverse_factor: float | None  #: the same for the reversed loads (-lambda), if any
    mode_family: str | None  #: the family of the buckling mode

    def to_json(self) -> dict:
        return {
            **self.equilibrium.to_json(),
            "load_factor": self.load_factor,
            "reverse_load_factor": self.reverse_factor,
            "mode_family": self.mode_family,
        }


def buckling(model: Model, case: Case, t: float | None = None, params: dict | None = None) -> Buckling:
    """Linearised buckling of the case's loads at time ``t`` (module docstring)."""
    from scipy.linalg import eig

    from ..runtime.modal import family_of_coordinates
    from ..shafts.base import FAMILIES

    eq = equilibrium(model, case, t, params, stable=False)
    rest = eq.b.copy()
    rest[12:] = 0.0  # the same pose, the base at rest
    _, _, Kt = _tangent(model, eq)
    _, _, Kr = _tangent(model, eq, rest)
    _, _, K = model.elastic_matrices(eq.p)
    Kb, Kl = Kt - Kr, Kr - K
    lam, X = eig(K + Kb, -Kl)
    ok = np.isfinite(lam) & (np.abs(lam.imag) <= 1e-9 * np.abs(lam))
    real = lam.real
    pos = [i for i in np.flatnonzero(ok) if real[i] > 0]
    neg = [i for i in np.flatnonzero(ok) if real[i] < 0]
    factor = min((float(real[i]) for i in pos), default=None)
    reverse = max((float(real[i]) for i in neg), default=None)
    family = None
    if factor is not None:
        i = min(pos, key=lambda j: real[j])
        x = np.real(X[:, i])
        fam = family_of_coordinates(model.layout)
        strain = [x[fam == k] @ K[np.ix_(fam == k, fam == k)] @ x[fam == k] for k in range(4)]
        family = FAMILIES[int(np.argmax(strain))]
    return Buckling(eq, factor, reverse, family)
