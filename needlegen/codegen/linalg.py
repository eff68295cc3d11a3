"""Small CasADi helpers shared by the converter, the trajectories and the function builder."""

from __future__ import annotations

import casadi as ca

__all__ = ["skew", "quat_to_rotation", "lu_solve", "lu_factor", "lu_back", "LUFactors"]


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


def lu_solve(S: ca.SX, B: ca.SX) -> ca.SX:
    """X with S X = B, by Gaussian elimination without pivoting on the sparsity of S (symbolic).

    The elimination runs in the given row/column order and touches only structural nonzeros and
    their fill, so a banded S (finite elements, node-major) costs O(n b^2) instructions for
    half-bandwidth b; CasADi's own ``solve`` on SX does a dense QR of each irreducible block,
    O(n^3). Without pivoting this is for matrices whose symmetric part is positive definite (the
    integrator's Newton matrix: mass plus stiffness plus a skew gyroscopic part, and the mass
    matrix itself), for which every pivot is positive (Golub & Van Loan, *Matrix Computations*,
    4th ed., sec. 4.2: LU of a positive definite, not necessarily symmetric, matrix).
    """
    return lu_back(lu_factor(S), B)


class LUFactors:
    """The factors of :func:`lu_factor`: the row operations (L) and the rows of U with 1/pivot."""

    def __init__(self, n: int, ops: list, rows: list, inv: list):
        self.n, self.ops, self.rows, self.inv = n, ops, rows, inv

    def entries(self) -> list:
        """The factors as one list: the multipliers, the rows of U, the pivots' inverses."""
        return [f for _, _, f in self.ops] + [v for row in self.rows for v in row.values()] + list(self.inv)

    def like(self, values) -> LUFactors:
        """Factors of the same structure holding ``values`` (a vector in the order of :meth:`entries`),
        e.g. symbols standing for the output of a separate factorisation function."""
        it = iter(values[i] for i in range(values.numel()))
        ops = [(i, k, next(it)) for i, k, _ in self.ops]
        rows = [{j: next(it) for j in row} for row in self.rows]
        return LUFactors(self.n, ops, rows, [next(it) for _ in self.inv])


def lu_factor(S: ca.SX, symmetric: bool = False) -> LUFactors:
    """Symbolic LU of S without pivoting (see :func:`lu_solve`); reuse it for many right-hand sides.

    ``symmetric``: S is symmetric (its upper triangle is used): the eliminated rows stay symmetric,
    so only their upper parts are formed and the multipliers come from the pivot rows, U = D L^T
    (Gaussian elimination in the form of LDL^T; half the operations)."""
    n = S.size1()
    if S.size2() != n:
        raise ValueError("lu_solve needs a square matrix")
    rows: list[dict[int, ca.SX]] = [dict() for _ in range(n)]
    r_idx, c_idx = S.sparsity().get_triplet()
    nz = S.nonzeros()
    for k, (i, j) in enumerate(zip(r_idx, c_idx)):
        if not ca.SX(nz[k]).is_zero() and not (symmetric and j < i):
            rows[i][j] = nz[k]
    if symmetric:
        return _ldl(n, rows)
    cols: list[set[int]] = [set() for _ in range(n)]  # rows below the diagonal holding column k
    for i in range(n):
        for j in rows[i]:
            if j < i:
                cols[j].add(i)
    inv: list = [None] * n
    ops: list[tuple[int, int, ca.SX]] = []  # (target row i, pivot row k, multiplier)
    for k in range(n):
        if k not in rows[k]:
            raise ValueError(f"lu_solve: structural zero pivot at {k}; reorder the unknowns")
        inv[k] = 1 / rows[k][k]
        upper = [(j, v) for j, v in rows[k].items() if j > k]
        for i in sorted(cols[k]):
            f = rows[i].pop(k) * inv[k]
            ops.append((i, k, f))
            for j, v in upper:
                if j in rows[i]:
                    rows[i][j] = rows[i][j] - f * v
                else:
                    rows[i][j] = -f * v
                    if j < i:
                        cols[j].add(i)
    return LUFactors(n, ops, rows, inv)


def _ldl(n: int, rows: list[dict[int, ca.SX]]) -> LUFactors:
    """The elimination of a symmetric matrix given by its upper rows: the multiplier of row i at
    pivot k is its (k, i) entry over the pivot; only entries j >= i are updated."""
    inv: list = [None] * n
    ops: list[tuple[int, int, ca.SX]] = []
    for k in range(n):
        if k not in rows[k]:
            raise ValueError(f"lu_solve: structural zero pivot at {k}; reorder the unknowns")
        inv[k] = 1 / rows[k][k]
        upper = sorted((j, v) for j, v in rows[k].items() if j > k)
        for i, vik in upper:
            f = vik * inv[k]
            ops.append((i, k, f))
            for j, v in upper:
                if j < i:
                    continue
                rows[i][j] = rows[i][j] - f * v if j in rows[i] else -f * v
    return LUFactors(n, ops, rows, inv)


def lu_back(fac: LUFactors, B: ca.SX) -> ca.SX:
    """X with S X = B from the factors of S (forward elimination, then back substitution)."""
    n = fac.n
    B = ca.SX(B)
    m = B.size2()
    rhs = [[B[i, c] for c in range(m)] for i in range(n)]
    for i, k, f in fac.ops:
        for c in range(m):
            rhs[i][c] = rhs[i][c] - f * rhs[k][c]
    x: list[list] = [None] * n  # type: ignore[list-item]
    for k in reversed(range(n)):
        acc = list(rhs[k])
        for j, v in fac.rows[k].items():
            if j > k:
                for c in range(m):
                    acc[c] = acc[c] - v * x[j][c]
        x[k] = [a * fac.inv[k] for a in acc]
    return ca.vertcat(*[ca.horzcat(*xx) for xx in x])
