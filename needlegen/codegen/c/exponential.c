
/* ------------------------------------------------------------------------------------------------
 * needlegen exponential step (needlegen/codegen/c/exponential.c, appended by the generator after
 * prelude.c to the model.c of every model that has it). The matrices come from the run's setup; the
 * derivation is in needlegen/runtime/exponential.py. With z = [q, qd] and w the inputs (the live
 * entries of the base kinematics b and the tip input u), step k (t_{k-1} -> t_k = t0 + k h) is
 *
 *   z_k = [Phi | W0 | W1] [z_{k-1}; w_{k-1}; w_k] + c + J_k,   J_k = 0 (k < kj), Jtau (k = kj), Jfull (k > kj)
 *
 * (exact for the tabulated forcing), plus, where the base is not as at the setup at either end of
 * the step (its orientation or angular rates changed; or at every step, when the forcing depends
 * on time otherwise), the remainder r (the acceleration the tabulation misses) by the second-order
 * exponential Runge-Kutta step of Cox and Matthews:
 *
 *   a = z_k + G0 r(t_{k-1}, z_{k-1}),   z_k <- a + G1 (r(t_k, a) - r(t_{k-1}, z_{k-1})),
 *   r(t, z) = Minv f(t, z, b, u) - A2 z - Gw w - gk - H(t - t_B) gB   (f: exp_force).
 *
 * At output steps qdd_k = A2 z_k + Gw w_k + gk + H(t_k - t_B) gB (+ r(t_k, z_k)), then
 * y_k = exp_out(t_k, q_k, qd_k, qdd_k, b_k, p, u_k). The generated functions are called through
 * the pointers the host passes (as in drivers.c), each with its own buffers (p filled).
 *
 * dims: n (= 2 nf), nf, m, ny, kj, rem (0: no remainder, a rotating base is refused; 1: where the
 *   base rotates; 2: every step), then idx (m): the entries of [b (24), u (3)] that make w.
 * S (row-major): [Phi | W0 | W1] (n x (n + 2 m)) | c (n) | c + Jfull (n) | c + Jtau (n) | A2 (nf x n) |
 *   Gw (nf x m) | gk (nf) | gB (nf) | A0 (9: the setup's base orientation) | omega0 (3) | alpha0 (3)
 *   (the setup's angular rates) | t0 | h | t_B | runaway |
 *   with rem > 0: Minv (nf x nf) | G0 (n x nf) | G1 (n x nf).
 * st: k (steps taken) | z (n) | w of the last step (m) | scratch w_k (m) | [b (24), u (3)] of the
 *   last step | scratch: z_k (n), qdd_k (nf), [b, u] of step k (27), r0 (nf), r1 (nf).
 * ---------------------------------------------------------------------------------------------- */

#define NG_BAD_ARGUMENTS 2147483647

/* y = A x (mode 0), y += A x (1) or y -= A x (-1) for a row-major r x c matrix A; four partial
 * sums a row (they break the chain of dependent additions, which otherwise sets the speed) */
static void ng_mv(casadi_int r, casadi_int c, const casadi_real* A, const casadi_real* x, casadi_real* y, int mode) {
  casadi_int i, j;
  casadi_real s0, s1, s2, s3;
  const casadi_real* a;
  for (i = 0; i < r; ++i) {
    a = A + i * c;
    s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (j = 0; j + 3 < c; j += 4) {
      s0 += a[j] * x[j];
      s1 += a[j + 1] * x[j + 1];
      s2 += a[j + 2] * x[j + 2];
      s3 += a[j + 3] * x[j + 3];
    }
    for (; j < c; ++j) s0 += a[j] * x[j];
    s0 = (s0 + s1) + (s2 + s3);
    y[i] = mode == 0 ? s0 : (mode > 0 ? y[i] + s0 : y[i] - s0);
  }
}

/* 0 when the base at b is as the setup's (its orientation A0 and its rates omega0, alpha0, which
 * follow A0 in S): the tabulation is then exact; 1 when one of them is not finite; -1 otherwise */
static int ng_orientation(const casadi_real* b, const casadi_real* A0) {
  casadi_int i;
  for (i = 3; i < 12; ++i)
    if (!isfinite(b[i])) return 1;
  for (i = 0; i < 3; ++i)
    if (!isfinite(b[15 + i]) || !isfinite(b[21 + i])) return 1;
  for (i = 0; i < 3; ++i)
    if (b[15 + i] != A0[9 + i] || b[21 + i] != A0[12 + i]) return -1;
  for (i = 0; i < 9; ++i)
    if (fabs(b[3 + i] - A0[i]) > 1e-12) return -1;
  return 0;
}

/* What needlegen_exp_steps reads and updates (one pointer per call; every field is 8 bytes). */
typedef struct {
  const casadi_int* dims; /* n (= 2 nf), nf, m, ny, kj, rem, idx (m) */
  const casadi_real* S;   /* the setup's matrices (above) */
  casadi_real* st;        /* the state and scratch (above) */
  const casadi_real* B;   /* base kinematics: N x 24 (mode 0) or 24 (the tick's end) */
  const casadi_real* U;   /* tip input: N x 3 or 3 */
  casadi_int N, mode, every;
  casadi_real* Y;         /* outputs, rows of ny + 1 */
  casadi_real* Z;         /* states, rows of n, or NULL */
  ng_function out;        /* exp_out and the buffers of one call (p filled) */
  const casadi_real** arg;
  casadi_real** res;
  casadi_int* iw;
  casadi_real* w;
  ng_function force;      /* exp_force and the buffers of one call (p filled); unused when rem = 0 */
  const casadi_real** farg;
  casadi_real** fres;
  casadi_int* fiw;
  casadi_real* fw;
} needlegen_exp_t;

/* The setup's matrices the remainder needs. */
typedef struct {
  casadi_int nf, m;
  const casadi_int* idx;
  const casadi_real *A2, *Gw, *gk, *gB, *Mi;
  casadi_real tB;
} ng_rem_t;

/* r = Minv f(t, z, b, u) - A2 z - Gw w - gk - H(t - t_B) gB at the state z with the inputs
 * bu = [b (24), u (3)] (w: their live entries); 0, or 1 when exp_force failed */
static int ng_remainder(const needlegen_exp_t* x, const ng_rem_t* c, casadi_real t, const casadi_real* z,
                        const casadi_real* bu, casadi_real* r) {
  casadi_int i, nf = c->nf;
  casadi_real w[NG_B + 3], H = t > c->tB ? 1.0 : (t < c->tB ? 0.0 : 0.5);
  const casadi_real** arg = x->farg;
  *(casadi_real*)arg[0] = t;
  memcpy((casadi_real*)arg[1], z, nf * sizeof(casadi_real));
  memcpy((casadi_real*)arg[2], z + nf, nf * sizeof(casadi_real));
  memcpy((casadi_real*)arg[3], bu, NG_B * sizeof(casadi_real));
  memcpy((casadi_real*)arg[5], bu + NG_B, 3 * sizeof(casadi_real));
  if (x->force(arg, x->fres, x->fiw, x->fw, 0)) return 1;
  ng_mv(nf, nf, c->Mi, x->fres[0], r, 0);
  ng_mv(nf, 2 * nf, c->A2, z, r, -1);
  for (i = 0; i < c->m; ++i) w[i] = bu[c->idx[i]];
  ng_mv(nf, c->m, c->Gw, w, r, -1);
  for (i = 0; i < nf; ++i) r[i] -= c->gk[i] + H * c->gB[i];
  return 0;
}

/* needlegen_exp_steps: N exponential steps.
 *
 * mode 0: a run; B (N x 24) and U (N x 3) hold every step's base kinematics and tip input.
 * mode 1 and 2: a tick of N substeps to the inputs (B, U) (one row each); mode 1 interpolates them
 * from the last step's (ng_interpolate_base, u linearly), mode 2 holds them (the first substep's
 * first-order hold still starts from the last step's). Outputs at every `every`-th step (mode 0:
 * of the run's own count, k; modes 1, 2: the last substep): row r of Y (ny + 1 wide: y, then 0
 * for the residual slot of the step's outputs) and, if Z is not NULL, of Z (n wide). Returns 0;
 * j in 1 .. N: step j gave a value that is not finite or, at an output step, a tip farther than
 * `runaway` [m] from the clamp (the divergence test of needlegen/runtime/divergence.py); -j: the
 * base at step j rotates and the setup has no remainder (rem = 0) (the state is that after step
 * j - 1 in both cases); NG_BAD_ARGUMENTS: N outside 1 .. 2^30 or every below 1 or more than 27
 * inputs, nothing done. */
CASADI_SYMBOL_EXPORT int needlegen_exp_steps(needlegen_exp_t* x) {
  const casadi_int *dims = x->dims, N = x->N, mode = x->mode, every = x->every;
  const casadi_real *S = x->S, *B = x->B, *U = x->U;
  casadi_real *st = x->st, *Y = x->Y, *Z = x->Z, **res = x->res;
  const casadi_real** arg = x->arg;
  const casadi_int n = dims[0], nf = dims[1], m = dims[2], ny = dims[3], kj = dims[4], rem = dims[5];
  const casadi_int* idx = dims + 6;
  const casadi_real *M = S, *c = M + n * (n + 2 * m), *Jf = c + n, *Jt = Jf + n;
  const casadi_real *A2 = Jt + n, *Gw = A2 + nf * n, *gk = Gw + nf * m, *gB = gk + nf, *A0 = gB + nf;
  const casadi_real t0 = A0[15], h = A0[16], tB = A0[17], runaway = A0[18];
  const casadi_real *Mi = A0 + 19, *G0 = Mi + nf * nf, *G1 = G0 + n * nf;
  casadi_real *kk = st, *z = st + 1, *wl = z + n, *wj = wl + m, *bl = wj + m, *z1 = bl + NG_B + 3;
  casadi_real *a = z1 + n, *bj = a + nf, *r0 = bj + NG_B + 3, *r1 = r0 + nf;
  casadi_real *q = (casadi_real*)arg[1], *qd = (casadi_real*)arg[2], *qdd = (casadi_real*)arg[3];
  casadi_real *bo = (casadi_real*)arg[4], *uo = (casadi_real*)arg[6], *t = (casadi_real*)arg[0];
  casadi_real bs[NG_B + 3], s, H, sum, tk, *yr;
  const casadi_real* J;
  ng_rem_t rc;
  casadi_int i, k, r = 0;
  int j, rot_l, rot_j, have_r0 = 0; /* have_r0: r0 already holds r(t_{k-1}, z_{k-1}) (this call's) */
  if (m > NG_B + 3 || N < 1 || N > (1 << 30) || every < 1 || rem < 0 || rem > 2) return NG_BAD_ARGUMENTS;
  rc.nf = nf, rc.m = m, rc.idx = idx, rc.A2 = A2, rc.Gw = Gw, rc.gk = gk, rc.gB = gB, rc.Mi = Mi, rc.tB = tB;
  memcpy(bs, bl, (NG_B + 3) * sizeof(casadi_real)); /* the tick's start */
  rot_l = rem == 2 || ng_orientation(bl, A0) < 0;
  for (j = 1; j <= N; ++j) {
    k = (casadi_int)kk[0] + 1;
    tk = t0 + (casadi_real)k * h;
    if (mode == 0) {
      memcpy(bj, B + (j - 1) * NG_B, NG_B * sizeof(casadi_real));
      memcpy(bj + NG_B, U + (j - 1) * 3, 3 * sizeof(casadi_real));
    } else if (mode == 1 && j < N) {
      s = (casadi_real)j / (casadi_real)N;
      ng_interpolate_base(bs, B, s, bj);
      for (i = 0; i < 3; ++i) bj[NG_B + i] = bs[NG_B + i] + s * (U[i] - bs[NG_B + i]);
    } else { /* held, or the tick's end: exactly the inputs given */
      memcpy(bj, B, NG_B * sizeof(casadi_real));
      memcpy(bj + NG_B, U, 3 * sizeof(casadi_real));
    }
    i = ng_orientation(bj, A0);
    if (i > 0) return j;
    if (i < 0 && rem == 0) return -j;
    rot_j = rem == 2 || i < 0;
    for (i = 0; i < m; ++i) wj[i] = bj[idx[i]];
    ng_mv(n, n + 2 * m, M, z, z1, 0); /* [z; wl; wj] are consecutive in st */
    J = k < kj ? c : (k == kj ? Jt : Jf); /* c + the tip step's share (set up so) */
    for (i = 0; i < n; ++i) z1[i] += J[i];
    if (rot_l || rot_j) { /* the remainder, by the exponential Runge-Kutta step */
      if (rot_l) {
        if (!have_r0 && ng_remainder(x, &rc, tk - h, z, bl, r0)) return j;
      } else {
        memset(r0, 0, nf * sizeof(casadi_real));
      }
      ng_mv(n, nf, G0, r0, z1, 1); /* the predictor a */
      if (rot_j) {
        if (ng_remainder(x, &rc, tk, z1, bj, r1)) return j;
      } else {
        memset(r1, 0, nf * sizeof(casadi_real));
      }
      for (i = 0; i < nf; ++i) r1[i] -= r0[i];
      ng_mv(n, nf, G1, r1, z1, 1);
    }
    have_r0 = 0;
    sum = 0.0;
    for (i = 0; i < n; ++i) sum += z1[i];
    if (!isfinite(sum)) return j; /* a NaN or inf anywhere (or values near overflow) */
    if (mode == 0 ? k % every == 0 : j == N) {
      ng_mv(nf, n, A2, z1, a, 0);
      ng_mv(nf, m, Gw, wj, a, 1);
      t[0] = tk;
      H = tk > tB ? 1.0 : (tk < tB ? 0.0 : 0.5);
      for (i = 0; i < nf; ++i) a[i] += gk[i] + H * gB[i];
      if (rot_j) { /* the remainder at the step's end: also the next step's start, within this call */
        if (ng_remainder(x, &rc, tk, z1, bj, r0)) return j;
        for (i = 0; i < nf; ++i) a[i] += r0[i];
        have_r0 = 1;
      }
      memcpy(q, z1, nf * sizeof(casadi_real));
      memcpy(qd, z1 + nf, nf * sizeof(casadi_real));
      memcpy(qdd, a, nf * sizeof(casadi_real));
      memcpy(bo, bj, NG_B * sizeof(casadi_real));
      memcpy(uo, bj + NG_B, 3 * sizeof(casadi_real));
      if (x->out(arg, res, x->iw, x->w, 0)) return j;
      yr = Y + r * (ny + 1);
      for (i = 0; i < ny; ++i) {
        yr[i] = res[0][i];
        if (!isfinite(yr[i])) return j;
      }
      if (yr[6] * yr[6] + yr[7] * yr[7] + yr[8] * yr[8] > runaway * runaway) return j; /* the tip ran away */
      yr[ny] = 0.0;
      if (Z) memcpy(Z + r * n, z1, n * sizeof(casadi_real));
      ++r;
    }
    memcpy(z, z1, n * sizeof(casadi_real));
    memcpy(wl, wj, m * sizeof(casadi_real));
    memcpy(bl, bj, (NG_B + 3) * sizeof(casadi_real));
    kk[0] = (casadi_real)k;
    rot_l = rot_j;
  }
  return 0;
}
