
/* ------------------------------------------------------------------------------------------------
 * needlegen_tick (needlegen/codegen/c/drivers.c, after prelude.c): the haptic tick of the
 * generalised-alpha step, and the geodesic interpolation of the base kinematics it uses.
 * ---------------------------------------------------------------------------------------------- */

/* Base kinematics at s in [0, 1] of the way from b0 to b1: R, Rd, omega, Rdd and alpha linear in
 * s; the orientation along the geodesic A(s) = A0 exp(s log(A0^T A1)) (Rodrigues' formula, with
 * series for small angles), so that it stays a rotation. At a relative rotation of pi the
 * geodesic is not unique (either way round); one of the two is taken. */
static void ng_interpolate_base(const casadi_real* b0, const casadi_real* b1, casadi_real s, casadi_real* b) {
  casadi_int i, r, c, k;
  casadi_real Q[9], v[3], ax[3], phi[3], th2, sth, cth, th, f, a, d, K[9], K2[9], E[9];
  const casadi_real *A0 = b0 + 3, *A1 = b1 + 3;
  for (i = 0; i < NG_B; ++i) b[i] = b0[i] + s * (b1[i] - b0[i]);
  for (r = 0; r < 3; ++r)
    for (c = 0; c < 3; ++c) Q[3 * r + c] = A0[r] * A1[c] + A0[3 + r] * A1[3 + c] + A0[6 + r] * A1[6 + c];
  /* the rotation vector of Q = A0^T A1: theta from atan2 (accurate at every angle), the axis
   * from the skew part, or near pi (where that vanishes) from the symmetric part,
   * sym(Q) = cos(theta) I + (1 - cos(theta)) a a^T, its sign from the skew part */
  v[0] = Q[7] - Q[5], v[1] = Q[2] - Q[6], v[2] = Q[3] - Q[1]; /* 2 sin(theta) a */
  sth = 0.5 * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  cth = 0.5 * (Q[0] + Q[4] + Q[8] - 1.0);
  th = atan2(sth, cth);
  if (th < 3.0) {
    f = th < 1e-6 ? 0.5 + th * th / 12.0 : 0.5 * th / sth;
    for (i = 0; i < 3; ++i) phi[i] = s * f * v[i];
  } else {
    k = Q[0] >= Q[4] && Q[0] >= Q[8] ? 0 : (Q[4] >= Q[8] ? 1 : 2);
    for (i = 0; i < 3; ++i) ax[i] = 0.5 * (Q[3 * i + k] + Q[3 * k + i]) - (i == k ? cth : 0.0);
    f = sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]); /* (1 - cos(theta)) |a_k|, a unit */
    f = f > 0.0 ? 1.0 / f : 0.0;
    d = ax[0] * v[0] + ax[1] * v[1] + ax[2] * v[2] < 0.0 ? -1.0 : 1.0; /* a . (2 sin(theta) a) >= 0 */
    for (i = 0; i < 3; ++i) phi[i] = s * th * d * f * ax[i];
  }
  th2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
  th = sqrt(th2);
  /* exp(K) = I + (sin th / th) K + ((1 - cos th) / th^2) K^2, K = skew(phi) */
  a = th < 1e-4 ? 1.0 - th2 / 6.0 : sin(th) / th;
  d = th < 1e-4 ? 0.5 - th2 / 24.0 : (1.0 - cos(th)) / th2;
  K[0] = 0.0, K[1] = -phi[2], K[2] = phi[1];
  K[3] = phi[2], K[4] = 0.0, K[5] = -phi[0];
  K[6] = -phi[1], K[7] = phi[0], K[8] = 0.0;
  for (r = 0; r < 3; ++r)
    for (c = 0; c < 3; ++c) K2[3 * r + c] = K[3 * r] * K[c] + K[3 * r + 1] * K[3 + c] + K[3 * r + 2] * K[6 + c];
  for (i = 0; i < 9; ++i) E[i] = (i % 4 == 0 ? 1.0 : 0.0) + a * K[i] + d * K2[i];
  for (r = 0; r < 3; ++r)
    for (c = 0; c < 3; ++c)
      b[3 + 3 * r + c] = A0[3 * r] * E[c] + A0[3 * r + 1] * E[3 + c] + A0[3 * r + 2] * E[6 + c];
}

/* A tick: what needlegen_tick reads and updates, in one struct so that the host's call passes one
 * pointer (each argument of a ctypes call costs about 0.1 us). Every field is 8 bytes. */
typedef struct {
  ng_function fn;         /* the model's `step` (or a function of its signature) */
  const casadi_real** arg; /* the buffers of one call: inputs x, t1, integ, b1, p, u1 (integ, p filled) */
  casadi_real** res;      /* outputs x1, y1 */
  casadi_int* iw;
  casadi_real* w;
  casadi_real* last;      /* [b (24), u (3)] of the last step taken (updated) */
  const casadi_real* b1;  /* the base kinematics (24) and tip input (3) at the tick's end */
  const casadi_real* u1;
  casadi_int nx;          /* the size of the state x */
  casadi_int substeps;    /* substeps of the tick, 1 .. 2^30 */
  casadi_int interpolate; /* 1: the substeps' inputs interpolated from `last` to (b1, u1); 0: held */
  casadi_int steps;       /* steps taken (updated); step k ends at t0 + k h */
  casadi_real t0, h;      /* the time of step 0 and the step [s] */
  casadi_real tol, runaway; /* the divergence test's residual bound and tip distance [m] */
} needlegen_tick_t;

/* needlegen_tick: `substeps` generalised-alpha steps of h [s] in one call.
 *
 * The state is read from and left in arg[0] (res[0] is copied back after each substep). The
 * substeps' base kinematics and tip input go from `last` to (b1, u1): interpolated
 * (ng_interpolate_base, u linear) or held at (b1, u1); the last substep's are (b1, u1). Each
 * substep passes the divergence test of needlegen/runtime/divergence.py (health y1[9] <= tol,
 * tip within `runaway` [m] of the clamp). Returns 0; j > 0: substep j failed (the state, `last` and
 * `steps` are those after substep j - 1, res[1] the failed step's outputs); -1: substeps outside
 * 1 .. 2^30, nothing done. */
CASADI_SYMBOL_EXPORT int needlegen_tick(needlegen_tick_t* s) {
  casadi_int i;
  int j;
  const casadi_real** arg = s->arg;
  casadi_real f, *x = (casadi_real*)arg[0], *t = (casadi_real*)arg[1];
  casadi_real *b = (casadi_real*)arg[3], *u = (casadi_real*)arg[5], *y;
  casadi_real b0[NG_B], u0[3];
  if (s->substeps < 1 || s->substeps > (1 << 30)) return -1;
  memcpy(b0, s->last, NG_B * sizeof(casadi_real));
  memcpy(u0, s->last + NG_B, 3 * sizeof(casadi_real));
  for (j = 1; j <= s->substeps; ++j) {
    f = (casadi_real)j / (casadi_real)s->substeps;
    t[0] = s->t0 + (casadi_real)(s->steps + 1) * s->h;
    if (s->interpolate && j < s->substeps) {
      ng_interpolate_base(b0, s->b1, f, b);
      for (i = 0; i < 3; ++i) u[i] = u0[i] + f * (s->u1[i] - u0[i]);
    } else {
      memcpy(b, s->b1, NG_B * sizeof(casadi_real));
      memcpy(u, s->u1, 3 * sizeof(casadi_real));
    }
    if (s->fn(arg, s->res, s->iw, s->w, 0)) return j;
    y = s->res[1];
    if (!(y[9] <= s->tol) || y[6] * y[6] + y[7] * y[7] + y[8] * y[8] > s->runaway * s->runaway) return j;
    memcpy(x, s->res[0], s->nx * sizeof(casadi_real));
    memcpy(s->last, b, NG_B * sizeof(casadi_real));
    memcpy(s->last + NG_B, u, 3 * sizeof(casadi_real));
    s->steps += 1;
  }
  return 0;
}
