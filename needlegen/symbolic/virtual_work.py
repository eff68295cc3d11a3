r"""Equations of motion of the floating-frame needle from the principle of virtual work.

Frames (README, "Frames and signs"): F inertial; f attached to the base A (the clamp), x_f along
the undeformed shaft. A (3x3) rotates f-components into F-components. A shaft point at arc
coordinate x in [0, L] sits, relative to A and in f, at

    u(x) = [x, 0, 0]^T + Phi(x) q_f,          r(x) = R + A u(x).

With the base angular velocity omega and acceleration alpha in f (body components), the
acceleration and the virtual displacement of the point, in f, are (Shabana, *Dynamics of
Multibody Systems*, 3rd ed., eqs. 5.17, 5.45)

    rdd_f = a_f + alpha x u + omega x (omega x u) + 2 omega x Phi qd_f + Phi qdd_f,
    delta r_f = delta R_f + delta pi x u + Phi delta q_f = Lx(x) delta z,
    Lx(x) = [I_3, -u~, Phi]     (3 x (6 + nf)),   z = (R_f, pi, q_f),   a_f = A^T Rdd_F.

d'Alembert's principle, int rho A delta r . rdd dx = delta W_ext + delta W_c - delta W_int, gives

    M(q_f) zdd + h(q_f, qd_f, omega) = Q_ext + Q_c - [0; 0; C qd_f + K q_f],
    M = int rho A Lx^T Lx dx + diag(m_h I_3, J_s + J_h, 0),
    h = int rho A Lx^T (omega x (omega x u) + 2 omega x Phi qd_f) dx + [0; omega x (J_s + J_h) omega; 0],

with the sections' rigid rotary inertia J_s = diag(rho J, rho I, rho I) L (the shaft as a line of
rigid discs turning with the base; the bending slope's rotary inertia is neglected, as in
Euler-Bernoulli theory), the hub (m_h, J_h = diag(Jh_x, Jh_t, Jh_t)) at A, K_ff = int E I
Phi''^T Phi'' dx and Rayleigh damping C = mu M_ff + kappa K_ff on the elastic coordinates
(internal forces: no rigid-row component). The integrals are the shape invariants of the basis
(:mod:`needlegen.symbolic.bases`).

External loads enter through their virtual work: a force F_f at the shaft point x gives
Q = Lx(x)^T F_f = [F_f; u(x) x F_f; Phi(x)^T F_f].

With the base motion prescribed, the last nf rows are the elastic equations and the first six
rows give the constraint wrench lambda = (M zdd + h - Q_ext)[0:6]: the force and the moment about
A that the base applies to the shaft (plus hub), in f; the reaction outputs are A lambda (in F).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import SpecError
from ..expressions import build_sympy, parse
from ..spec import ModelSpec
from .bases import ShaftBasis, make_basis

__all__ = ["Symbols", "DerivedModel", "derive", "skew", "BASE_LAYOUT"]

#: Layout of the base-kinematics input b (24,): name, size, unit, meaning.
BASE_LAYOUT: tuple[tuple[str, int, str, str], ...] = (
    ("R", 3, "m", "position of the clamp A in F"),
    ("A", 9, "-", "rotation matrix f -> F, row-major"),
    ("Rd", 3, "m/s", "velocity of A in F"),
    ("omega", 3, "rad/s", "angular velocity of f, components in f"),
    ("Rdd", 3, "m/s^2", "acceleration of A in F"),
    ("alpha", 3, "rad/s^2", "angular acceleration of f, components in f"),
)


def skew(w) -> sp.Matrix:
    """w~ with w~ v = w x v."""
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


@dataclass
class Symbols:
    """All SymPy symbols of a model, in the order of the compiled functions' inputs."""

    t: sp.Symbol
    q: sp.Matrix
    qd: sp.Matrix
    qdd: sp.Matrix
    R: sp.Matrix
    A: sp.Matrix
    Rd: sp.Matrix
    w: sp.Matrix
    Rdd: sp.Matrix
    al: sp.Matrix
    u: sp.Matrix
    p: dict[str, sp.Symbol]

    @property
    def b(self) -> list[sp.Symbol]:
        return [*self.R, *self.A.reshape(9, 1), *self.Rd, *self.w, *self.Rdd, *self.al]

    @property
    def pvec(self) -> list[sp.Symbol]:
        return list(self.p.values())


def _symbols(spec: ModelSpec) -> Symbols:
    nf = spec.n_elastic

    def vec(name, n):
        return sp.Matrix([sp.Symbol(f"{name}{i}", real=True) for i in range(n)])

    return Symbols(
        t=sp.Symbol("t", real=True),
        q=vec("q", nf),
        qd=vec("qd", nf),
        qdd=vec("qdd", nf),
        R=vec("R", 3),
        A=sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"A{i}{j}", real=True)),
        Rd=vec("Rd", 3),
        w=vec("w", 3),
        Rdd=vec("Rdd", 3),
        al=vec("al", 3),
        u=vec("u", 3),
        p={pp.name: sp.Symbol(pp.name, real=True) for pp in spec.parameter_table().params},
    )


@dataclass
class DerivedModel:
    """The derived equations (SymPy), all in f-frame components unless named otherwise.

    Shapes: nz = 6 + nf. ``M`` (nz, nz), ``h`` (nz,), ``Q`` (nz,), ``K`` and ``C`` (nf, nf),
    ``T`` and ``V`` scalars [J], ``tip_f`` (3,) elastic tip displacement in f [m].
    """

    spec: ModelSpec
    s: Symbols
    basis: ShaftBasis
    M: sp.Matrix
    h: sp.Matrix
    Q: sp.Matrix
    K: sp.Matrix
    C: sp.Matrix
    T: sp.Expr
    V: sp.Expr
    tip_f: sp.Matrix
    section: dict[str, sp.Expr] = field(default_factory=dict)

    @property
    def nf(self) -> int:
        return self.spec.n_elastic

    def zdd(self) -> sp.Matrix:
        s = self.s
        return sp.Matrix([*(s.A.T * s.Rdd), *s.al, *s.qdd])

    def _lhs(self) -> sp.Matrix:
        return self.M * self.zdd() + self.h - self.Q

    def elastic_residual(self) -> sp.Matrix:
        """r_e = (M zdd + h - Q)[6:] + C qd + K q  (nf,) [N]: zero on the motion."""
        s = self.s
        return self._lhs()[6:, 0] + self.C * s.qd + self.K * s.q

    def reaction(self) -> tuple[sp.Matrix, sp.Matrix]:
        """(force, moment about A) that the base applies to the shaft and hub, in F [N, N m]."""
        lam = self._lhs()[:6, 0]
        return self.s.A * lam[:3, 0], self.s.A * lam[3:, 0]

    def tip_F(self) -> sp.Matrix:
        return self.s.A * self.tip_f


def derive(spec: ModelSpec, symbolic_invariants: bool = False) -> DerivedModel:
    """Derive M, h, Q, K, C, the energies and the tip output for ``spec``.

    ``symbolic_invariants`` keeps the shape invariants as named symbols (a_k, b_k, beta_k) and the
    section as A_s = pi/4 (Do^2 - Di^2), I_s = pi/64 (Do^4 - Di^4), for display (``needlegen
    equations``); code generation uses numeric invariants and the section formulas.
    """
    s = _symbols(spec)
    own = {str(v) for v in (s.t, *s.q, *s.qd, *s.qdd, *s.b, *s.u)}
    clash = own & set(s.p)
    if clash:  # pragma: no cover - ModelSpec validation refuses these names first
        raise SpecError(f"parameter names {sorted(clash)} clash with the derivation's own symbols")
    basis = make_basis(spec, symbolic_invariants=symbolic_invariants)
    p = s.p
    L = p["L"]
    if symbolic_invariants:  # readable: section area and second moment as symbols
        Asec, Isec = sp.Symbol("A_s", positive=True), sp.Symbol("I_s", positive=True)
    else:
        Asec = sp.pi / 4 * (p["Do"] ** 2 - p["Di"] ** 2)
        Isec = sp.pi / 64 * (p["Do"] ** 4 - p["Di"] ** 4)
    Jsec = 2 * Isec
    rhoA = p["rho"] * Asec
    EI = p["E"] * Isec
    nf = spec.n_elastic
    nz = 6 + nf
    x = basis.x
    Phi = basis.Phi()
    u = sp.Matrix([x, 0, 0]) + Phi * s.q
    ut = skew(u)
    Lx = sp.Matrix.hstack(sp.eye(3), -ut, Phi)

    def integ(e):
        return basis.integrate(e, rhoA, L)

    # ---- mass matrix: int rho A Lx^T Lx dx, plus section and hub inertia
    M = sp.zeros(nz, nz)
    LtL = Lx.T * Lx
    for i in range(nz):
        for j in range(i, nz):
            M[i, j] = integ(LtL[i, j])
            M[j, i] = M[i, j]
    Jrot = sp.diag(p["rho"] * Jsec * L + p["Jh_x"], p["rho"] * Isec * L + p["Jh_t"], p["rho"] * Isec * L + p["Jh_t"])
    for i in range(3):
        M[i, i] += p["m_h"]
        for j in range(3):
            M[3 + i, 3 + j] += Jrot[i, j]

    # ---- quadratic-velocity terms (inertia forces not proportional to accelerations)
    w = s.w
    wt = skew(w)
    acc_v = wt * (wt * u) + 2 * wt * (Phi * s.qd)
    hint = Lx.T * acc_v
    h = sp.Matrix([integ(hint[i]) for i in range(nz)])
    gyro = wt * (Jrot * w)
    for i in range(3):
        h[3 + i] += gyro[i]

    # ---- stiffness and Rayleigh damping on the elastic coordinates
    K = basis.stiffness(EI, L)
    Mff = M[6:, 6:]
    C = p["mu"] * Mff + p["kappa"] * K

    # ---- external loads
    A = s.A
    Q = sp.zeros(nz, 1)
    Phi_B = basis.Phi_tip()
    uB = sp.Matrix([L, 0, 0]) + Phi_B * s.q
    LB = sp.Matrix.hstack(sp.eye(3), -skew(uB), Phi_B)
    # paper's step at the tip, in f
    F_step = sp.Matrix([0, 0, p["F_B"] * sp.Heaviside(s.t - p["t_B"], sp.S.Half)])
    Q += LB.T * F_step
    # runtime input: tip force in F
    Q += LB.T * (A.T * s.u)
    # gravity, a distributed load rho A g (and m_h g on the hub)
    g_f = A.T * sp.Matrix([p["g_x"], p["g_y"], p["g_z"]])
    Qg = Lx.T * g_f
    Q += sp.Matrix([integ(Qg[i]) for i in range(nz)])
    for i in range(3):
        Q[i] += p["m_h"] * g_f[i]
    # compiled-in formulas
    allowed = spec.load_symbols()
    for k, load in enumerate(spec.tip_loads):
        Fv = _load_vector(load, allowed, s, L, uB, Phi_B * s.qd, f"tip load {k + 1}")
        Q += LB.T * Fv
    if spec.distributed_loads:
        xi, wq = basis.load_quadrature(spec.quadrature_points)
        Phis = basis.Phi_at(xi)
        for k, load in enumerate(spec.distributed_loads):
            for xg, wg, Pg in zip(xi, wq, Phis):
                xs = sp.Float(xg) * L
                ug = sp.Matrix([xs, 0, 0]) + Pg * s.q
                Fv = _load_vector(load, allowed, s, xs, ug, Pg * s.qd, f"distributed load {k + 1}")
                Lg = sp.Matrix.hstack(sp.eye(3), -skew(ug), Pg)
                Q += (sp.Float(wg) * L) * (Lg.T * Fv)

    # ---- energies: kinetic (absolute velocity) and potential (strain + gravity)
    vR_f = A.T * s.Rd
    rd_f = vR_f + wt * u + Phi * s.qd
    T = sp.Rational(1, 2) * integ((rd_f.T * rd_f)[0, 0])
    T += sp.Rational(1, 2) * (w.T * Jrot * w)[0, 0] + sp.Rational(1, 2) * p["m_h"] * (s.Rd.T * s.Rd)[0, 0]
    gF = sp.Matrix([p["g_x"], p["g_y"], p["g_z"]])
    V = sp.Rational(1, 2) * (s.q.T * K * s.q)[0, 0]
    V -= (rhoA * L + p["m_h"]) * (gF.T * s.R)[0, 0] + integ((g_f.T * u)[0, 0])

    return DerivedModel(
        spec=spec,
        s=s,
        basis=basis,
        M=M,
        h=h,
        Q=Q,
        K=K,
        C=C,
        T=T,
        V=V,
        tip_f=Phi_B * s.q,
        section={"A": Asec, "I": Isec, "J": Jsec, "rhoA": rhoA, "EI": EI},
    )


def _load_vector(load, allowed, s: Symbols, xpos, u_pt, du_pt, what: str) -> sp.Matrix:
    """The load's force in f at a point with relative position u_pt and velocity du_pt (f)."""
    A = s.A
    r = s.R + A * u_pt
    v = s.Rd + A * (skew(s.w) * u_pt + du_pt)
    env = {"t": s.t, "x": xpos, **s.p}
    for c, name in enumerate("xyz"):
        env["p" + name] = r[c]
        env["v" + name] = v[c]
        env["u" + name] = u_pt[c]
        env["du" + name] = du_pt[c]
    comps = [build_sympy(parse(txt, allowed, what=f"{what}, {'xyz'[c]}"), env) for c, txt in enumerate(load.force)]
    Fv = sp.Matrix(comps)
    return A.T * Fv if load.frame == "F" else Fv
