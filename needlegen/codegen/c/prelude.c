
/* ------------------------------------------------------------------------------------------------
 * needlegen C prelude (needlegen/codegen/c/prelude.c, appended by the generator to model.c before
 * the drivers): what drivers.c and exponential.c share (the function pointer type, the geodesic
 * interpolation of the base kinematics between ticks).
 *
 * The drivers are hand-written loops around the functions CasADi generated above, so that many
 * steps cost one call from the host: needlegen_tick (drivers.c) advances the generalised-alpha
 * `step` by k substeps (a haptic tick); needlegen_exp_steps (exponential.c) advances the
 * exponential step (matrices from the run's setup, needlegen/runtime/exponential.py) by k
 * substeps or over a whole run. Every buffer is the caller's (no allocation, no global state: any
 * number of instances in one process); errors are return codes. Matrices are row-major; vectors
 * and CasADi buffers as the generated code expects.
 * ---------------------------------------------------------------------------------------------- */

#include <math.h>
#include <string.h>

#define NG_B 24 /* size of the base kinematics b: R (3), A (9, row-major), Rd, omega, Rdd, alpha */

/* The generated functions are called through pointers the host passes (its own dlsym of the name):
 * a direct call of `step` from here binds, in a shared library, to the first `step` the dynamic
 * linker knows, which is glibc's legacy regexp step(3), not this file's. */
typedef int (*ng_function)(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);

/* Base kinematics at s in [0, 1] of the way from b0 to b1: R, Rd, omega, Rdd and alpha linear in
 * s; the orientation along the geodesic A(s) = A0 exp(s log(A0^T A1)) (Rodrigues' formula, with
 * series for small angles), so that it stays a rotation. At a relative rotation of pi the
 * geodesic is not unique (either way round); one of the two is taken. */
static void ng_interpolate_base(const casadi_real* b0, const casadi_real* b1, casadi_real s, casadi_real* b) {
  casadi_int i, r, c, k;
  casadi_real Q[9], v[3], ax[3], phi[3], th2, sth, cth, th, f, a, d, K[9], K2[9], E[9];
  const casadi_real *A0 = b0 + 3, *A1 = b1 + 3;
  for (i = 0; i < NG_B; ++i) b[i] = b0[i] + s * (b1[i] - b0[i]);
  for (i = 0; i < 9 && A0[i] == A1[i]; ++i) {
  }
  if (i == 9) return; /* the same orientation at both ends: the linear part is all (A0 exactly) */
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
