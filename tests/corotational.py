r"""A planar co-rotational Euler-Bernoulli beam: an independent geometrically exact reference for the shafts.

Written for the tests from the textbook formulation, not from needlegen (Crisfield, *Non-linear
Finite Element Analysis of Solids and Structures*, vol. 1, 1991, sec. 7.3; Battini and Pacoste,
CMAME 191, 2002). The cantilever [0, L] lies along x of the base frame f and bends in the x-z plane;
node i has (x_i, z_i, theta_i) in f (theta about -y, positive from x towards z), node 0 clamped at A.
Each element follows its chord: length l, angle beta; in the chord frame it is a linear beam with
the local axial stretch u = l - l0 and end rotations theta_a - beta, theta_b - beta (straight
reference), local forces

    N = EA u / l0,   [M_a, M_b] = EI / l0 [[4, 2], [2, 4]] [theta_a - beta, theta_b - beta],

and global internal force f = N r + M_a (e_a - g) + M_b (e_b - g), r = [-c, -s, 0, c, s, 0] the
variation of l and g = [s, -c, 0, -s, c, 0] / l that of beta. Its tangent is B^T D B + N / l z z^T +
(M_a + M_b) / l^2 (r z^T + z r^T), z = l g. Mass lumped at the nodes (rho A l0 per element shared by its
two nodes, rotary inertia rho I l0), so the inertia force is exactly m a: the model converges to the
geometrically exact Kirchhoff rod at second order in l0 (statics: a test against the elastica).

Damping as the shafts define it (Rayleigh, on the motion relative to f): mu m v at the nodes and kappa
times the rate of the elements' local elastic forces, B^T D B v.

Time integration: generalised-alpha (Chung and Hulbert, J. Appl. Mech. 60, 1993) with rho_inf, Newton
on the displacements with the tangent above. The base translates along z_f with a prescribed
acceleration a_b(t) (the paper's moving case; f does not rotate): each node carries -m a_b. The
reaction Fz (the force the base applies to the shaft and hub, along z) is sum m_i (a_i + a_b) + m_h
a_b - F_tip,z.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


class CorotationalBeam:
    """The planar co-rotational cantilever of ``n`` elements (module docstring); SI units."""

    def __init__(self, n: int, L: float, EA: float, EI: float, rhoA: float, rhoI: float = 0.0):
        self.n, self.L, self.EA, self.EI = n, L, EA, EI
        self.l0 = L / n
        m = np.full(n + 1, rhoA * self.l0)
        m[0] = m[-1] = rhoA * self.l0 / 2
        self.m_node = m
        J = np.full(n + 1, max(rhoI, 1e-6 * rhoA * self.l0**2 / 12) * self.l0)
        self.mass = np.column_stack([m, m, J]).ravel()[3:]  # the free nodes' (x, z, theta)
        self.x0 = np.arange(n + 1) * self.l0

    # ------------------------------------------------------------------ statics of the elements
    def _elements(self, u: np.ndarray):
        n, l0 = self.n, self.l0
        d = np.concatenate([np.zeros(3), u]).reshape(n + 1, 3)
        X = self.x0 + d[:, 0]
        Z = d[:, 1]
        th = d[:, 2]
        dX, dZ = np.diff(X), np.diff(Z)
        length = np.hypot(dX, dZ)
        c, s = dX / length, dZ / length
        beta = np.arctan2(dZ, dX)
        ta, tb = th[:-1] - beta, th[1:] - beta
        N = self.EA * (length - l0) / l0
        k = self.EI / l0
        Ma, Mb = k * (4 * ta + 2 * tb), k * (2 * ta + 4 * tb)
        zero = np.zeros(n)
        r = np.stack([-c, -s, zero, c, s, zero], axis=1)
        zz = np.stack([s, -c, zero, -s, c, zero], axis=1)
        g = zz / length[:, None]
        ea = np.zeros((n, 6))
        ea[:, 2] = 1.0
        eb = np.zeros((n, 6))
        eb[:, 5] = 1.0
        B = np.stack([r, ea - g, eb - g], axis=1)  # (n, 3, 6): variations of (l, theta_a', theta_b')
        D = np.zeros((n, 3, 3))
        D[:, 0, 0] = self.EA / l0
        D[:, 1:, 1:] = k * np.array([[4.0, 2.0], [2.0, 4.0]])
        f = np.einsum("eki,ek->ei", B, np.stack([N, Ma, Mb], axis=1))
        Kmat = np.einsum("eki,ekl,elj->eij", B, D, B)
        Kgeo = (N / length)[:, None, None] * np.einsum("ei,ej->eij", zz, zz)
        rz = np.einsum("ei,ej->eij", r, zz)
        Kgeo += ((Ma + Mb) / length**2)[:, None, None] * (rz + rz.transpose(0, 2, 1))
        return f, Kmat, Kmat + Kgeo

    def _assemble(self, fe: np.ndarray, Ke: list[np.ndarray]):
        nd = 3 * (self.n + 1)
        idx = 3 * np.arange(self.n)[:, None] + np.arange(6)[None, :]  # element DOFs in the global vector
        f = np.zeros(nd)
        np.add.at(f, idx, fe)
        Ks = []
        for k in Ke:
            K = np.zeros((nd, nd))
            np.add.at(K, (idx[:, :, None], idx[:, None, :]), k)
            Ks.append(K[3:, 3:])
        return f[3:], Ks

    def internal(self, u: np.ndarray):
        """(f_int, K_material, K_tangent) of the free DOFs at displacement u."""
        fe, Km, Kt = self._elements(u)
        f, (Km_, Kt_) = self._assemble(fe, [Km, Kt])
        return f, Km_, Kt_

    def tip_load(self, Fz: float) -> np.ndarray:
        f = np.zeros(3 * self.n)
        f[-2] = Fz
        return f

    def static(self, Fz: float, steps: int = 10) -> np.ndarray:
        """The equilibrium under a dead tip force Fz [N] along z (load steps, Newton)."""
        u = np.zeros(3 * self.n)
        for k in range(1, steps + 1):
            fext = self.tip_load(Fz * k / steps)
            for _ in range(50):
                f, _, Kt = self.internal(u)
                du = np.linalg.solve(Kt, fext - f)
                u += du
                if np.linalg.norm(du) < 1e-14 * self.L:
                    break
            else:
                raise RuntimeError(f"no static equilibrium at {Fz * k / steps} N in 50 iterations")
        return u

    # ------------------------------------------------------------------ dynamics
    def simulate(
        self,
        t_end: float,
        dt: float,
        tip_force: Callable[[float], float],
        base_acc: Callable[[float], float] = lambda t: 0.0,
        mu: float = 0.0,
        kappa: float = 0.0,
        rho_inf: float = 0.9,
        m_hub: float = 0.0,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(t, tip x, tip z, Fz) every step from rest at t = 0 (tip displacement relative to the
        undeformed tip, in f)."""
        am = (2 * rho_inf - 1) / (rho_inf + 1)
        af = rho_inf / (rho_inf + 1)
        gam = 0.5 - am + af
        bet = 0.25 * (1 - am + af) ** 2
        M = self.mass
        mz = np.zeros_like(M)
        mz[1::3] = M[1::3]  # the z masses (base acceleration, reaction)
        nd = M.size

        def forces(t, u, v):
            f, Km, Kt = self.internal(u)
            rhs = self.tip_load(tip_force(t)) - mz * base_acc(t) - mu * M * v - kappa * Km @ v - f
            return rhs, Km, Kt

        u, v = np.zeros(nd), np.zeros(nd)
        a = forces(0.0, u, v)[0] / M
        acc = a.copy()  # generalised-alpha's auxiliary acceleration
        steps = int(round(t_end / dt))
        out_t, out_x, out_z, out_F = [0.0], [0.0], [0.0], [self._reaction(0.0, a, tip_force, base_acc, m_hub)]
        for k in range(1, steps + 1):
            t = k * dt
            u1 = u + dt * v + 0.5 * dt**2 * acc  # predictor: the auxiliary acceleration held
            for _ in range(30):
                acc1 = (u1 - u - dt * v - dt**2 * (0.5 - bet) * acc) / (bet * dt**2)
                v1 = v + dt * ((1 - gam) * acc + gam * acc1)
                a1 = ((1 - am) * acc1 + am * acc - af * a) / (1 - af)
                rhs, Km, Kt = forces(t, u1, v1)
                res = M * a1 - rhs
                # d a1 / d u1 and d v1 / d u1
                ca_ = (1 - am) / ((1 - af) * bet * dt**2)
                cv = gam / (bet * dt)
                S = np.diag(M * ca_ + mu * M * cv) + kappa * cv * Km + Kt
                du = -np.linalg.solve(S, res)
                u1 += du
                if np.max(np.abs(du)) < 1e-12 * self.L:
                    break
            else:
                raise RuntimeError(f"Newton did not converge at t = {t} s")
            acc1 = (u1 - u - dt * v - dt**2 * (0.5 - bet) * acc) / (bet * dt**2)
            v = v + dt * ((1 - gam) * acc + gam * acc1)
            a = ((1 - am) * acc1 + am * acc - af * a) / (1 - af)
            u, acc = u1, acc1
            out_t.append(t)
            out_x.append(u[-3])
            out_z.append(u[-2])
            out_F.append(self._reaction(t, a, tip_force, base_acc, m_hub))
        return np.array(out_t), np.array(out_x), np.array(out_z), np.array(out_F)

    def _reaction(self, t, a, tip_force, base_acc, m_hub) -> float:
        ab = base_acc(t)
        return float(self.m_node[1:] @ (a[1::3] + ab) + (self.m_node[0] + m_hub) * ab - tip_force(t))
