
/* ------------------------------------------------------------------------------------------------
 * needlegen_tick (needlegen/codegen/c/drivers.c, after prelude.c): the haptic tick of the
 * generalised-alpha step.
 * ---------------------------------------------------------------------------------------------- */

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
