/* needlegen_model.c: the C runtime of a model exported by `needlegen export c` (written by hand in
 * needlegen/embed/c/, copied unchanged into every export). It keeps one instance's buffers, checks
 * what the host passes and calls the functions CasADi generated into model.c and model_aux.c: `init`
 * (the consistent initial state), the haptic tick `needlegen_tick` (drivers.c, appended to model.c)
 * around the time step `step`, and `reaction` and `tip` (or, for loads with states, `outputs`) for
 * the outputs at a reset. model_info.h, written by the export, holds the model's sizes and tables.
 * The interface is documented in needlegen_model.h.
 */
#include "needlegen_model.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_info.h"

typedef double casadi_real;
typedef long long int casadi_int;
typedef int (*ng_function)(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
typedef int (*ng_work)(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/* what the generated C defines (model.c, model_aux.c) */
int step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int step_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int init(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int init_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
#if NG_STATEFUL
int outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int outputs_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
#else
int reaction(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int reaction_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int tip(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int tip_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
#endif
const char* needlegen_identity(void);

/* needlegen_tick_t of drivers.c (every field 8 bytes, in this order) */
typedef struct {
  ng_function fn;
  const casadi_real** arg;
  casadi_real** res;
  casadi_int* iw;
  casadi_real* w;
  casadi_real* last;
  const casadi_real* b1;
  const casadi_real* u1;
  casadi_int nx, substeps, interpolate, steps;
  casadi_real t0, h, tol, runaway;
} needlegen_tick_t;
int needlegen_tick(needlegen_tick_t* s);

struct ng_model {
  double p[NG_NP];
  double x[NG_NX], x1[NG_NX], y[NG_NY];
  double t1, integ[2];
  double b[NG_B], u[3];           /* the next step's inputs (the host's) */
  double bs[NG_B], us[3];         /* the step's inputs (the tick writes each substep's here) */
  double last[NG_B + 3];          /* [b, u] of the last step taken */
  double dt, rho_inf;
  int ready;                      /* reset since the parameters or the step last changed */
  needlegen_tick_t tick;
  const casadi_real** arg;
  casadi_real** res;
  casadi_int* iw;
  casadi_real* w;
  char err[512];
};

static int fail(ng_model* m, int code, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m->err, sizeof m->err, fmt, ap);
  va_end(ap);
  return code;
}

/* ---- the model ---- */
const char* ng_model_id(void) { return NG_MODEL_ID; }
const char* ng_identity(void) { return needlegen_identity(); }
const char* ng_generator_version(void) { return NG_GENERATOR_VERSION; }
int ng_n_elastic(void) { return NG_NF; }
int ng_n_state(void) { return NG_NX; }
int ng_n_params(void) { return NG_NP; }
int ng_n_outputs(void) { return NG_NY; }

const char* ng_param_name(int i) { return i >= 0 && i < NG_NP ? ng_params[i].name : NULL; }
const char* ng_param_unit(int i) { return i >= 0 && i < NG_NP ? ng_params[i].unit : NULL; }
const char* ng_param_doc(int i) { return i >= 0 && i < NG_NP ? ng_params[i].doc : NULL; }
double ng_param_default(int i) { return i >= 0 && i < NG_NP ? ng_params[i].value : NAN; }
const char* ng_output_name(int i) { return i >= 0 && i < NG_NY ? ng_outputs_info[i].name : NULL; }
const char* ng_output_unit(int i) { return i >= 0 && i < NG_NY ? ng_outputs_info[i].unit : NULL; }

int ng_param_index(const char* name) {
  int i;
  if (name)
    for (i = 0; i < NG_NP; ++i)
      if (strcmp(ng_params[i].name, name) == 0) return i;
  return -1;
}

int ng_output_index(const char* name) {
  int i;
  if (name)
    for (i = 0; i < NG_NY; ++i)
      if (strcmp(ng_outputs_info[i].name, name) == 0) return i;
  return -1;
}

/* ---- instances ---- */
static void grow(ng_work work, casadi_int* a, casadi_int* r, casadi_int* iw, casadi_int* w) {
  casadi_int sa = 0, sr = 0, si = 0, sw = 0;
  work(&sa, &sr, &si, &sw);
  if (sa > *a) *a = sa;
  if (sr > *r) *r = sr;
  if (si > *iw) *iw = si;
  if (sw > *w) *w = sw;
}

ng_model* ng_new(void) {
  ng_model* m;
  casadi_int sa = 0, sr = 0, si = 0, sw = 0;
  int i;
  grow(step_work, &sa, &sr, &si, &sw);
  grow(init_work, &sa, &sr, &si, &sw);
#if NG_STATEFUL
  grow(outputs_work, &sa, &sr, &si, &sw);
#else
  grow(reaction_work, &sa, &sr, &si, &sw);
  grow(tip_work, &sa, &sr, &si, &sw);
#endif
  m = (ng_model*)calloc(1, sizeof *m);
  if (!m) return NULL;
  m->arg = (const casadi_real**)calloc((size_t)sa + 1, sizeof *m->arg);
  m->res = (casadi_real**)calloc((size_t)sr + 1, sizeof *m->res);
  m->iw = (casadi_int*)calloc((size_t)si + 1, sizeof *m->iw);
  m->w = (casadi_real*)calloc((size_t)sw + 1, sizeof *m->w);
  if (!m->arg || !m->res || !m->iw || !m->w) {
    ng_free(m);
    return NULL;
  }
  for (i = 0; i < NG_NP; ++i) m->p[i] = ng_params[i].value;
  m->dt = NG_DT;
  m->rho_inf = NG_RHO_INF;
  m->b[3] = m->b[7] = m->b[11] = 1.0; /* A = I: f = F */
  if (ng_reset(m, 0.0, NULL, NULL) != NG_OK) {
    ng_free(m); /* the export's own parameters are checked when it is made: not reached */
    return NULL;
  }
  return m;
}

void ng_free(ng_model* m) {
  if (!m) return;
  free((void*)m->arg);
  free(m->res);
  free(m->iw);
  free(m->w);
  free(m);
}

const char* ng_error(const ng_model* m) { return m ? m->err : "no instance (ng_new returned NULL: out of memory)"; }

/* One parameter against its own range (module model_info.h: from needlegen's parameter checks). */
static int check_param(ng_model* m, int i, double v) {
  const ng_param_info* q = &ng_params[i];
  if (!isfinite(v)) return fail(m, NG_EINVAL, "parameter %s = %g is not finite", q->name, v);
  if ((q->lo_open ? !(v > q->lo) : !(v >= q->lo)) || (q->hi_open ? !(v < q->hi) : !(v <= q->hi)))
    return fail(m, NG_EINVAL, "parameter %s = %g [%s] must lie in %c%g, %g%c", q->name, v, q->unit,
                q->lo_open ? '(' : '[', q->lo, q->hi, q->hi_open ? ')' : ']');
  return NG_OK;
}

/* The parameters together (what needs two of them): each inner diameter below its outer one, the
 * segment lengths within the free length. */
static int check_params(ng_model* m) {
  int k;
  double sum = 0.0;
  for (k = 0; k < NG_N_DIAMETERS; ++k) {
    const int* d = ng_diameters[k];
    if (!(m->p[d[0]] < m->p[d[1]]))
      return fail(m, NG_EINVAL, "inner diameter %s = %g m must be smaller than outer diameter %s = %g m",
                  ng_params[d[0]].name, m->p[d[0]], ng_params[d[1]].name, m->p[d[1]]);
  }
  for (k = 0; k < NG_N_SEGMENTS; ++k) sum += m->p[ng_segments[k]];
  if (NG_N_SEGMENTS > 0 && !(sum < m->p[NG_L_INDEX]))
    return fail(m, NG_EINVAL, "the segment lengths len_k add up to %g m, which leaves no last segment within L = %g m",
                sum, m->p[NG_L_INDEX]);
  return NG_OK;
}

int ng_set_param(ng_model* m, int i, double value) {
  int rc;
  if (i < 0 || i >= NG_NP) return fail(m, NG_EINVAL, "parameter index %d outside 0 .. %d", i, NG_NP - 1);
  if ((rc = check_param(m, i, value)) != NG_OK) return rc;
  if (m->p[i] != value) {
    m->p[i] = value;
    m->ready = 0;
  }
  return NG_OK;
}

int ng_set_param_by_name(ng_model* m, const char* name, double value) {
  int i = ng_param_index(name);
  if (i < 0) return fail(m, NG_EINVAL, "model %s has no parameter %s", NG_MODEL_ID, name ? name : "(null)");
  return ng_set_param(m, i, value);
}

double ng_param(const ng_model* m, int i) { return i >= 0 && i < NG_NP ? m->p[i] : NAN; }

int ng_set_step(ng_model* m, double dt, double rho_inf) {
  if (!(isfinite(dt) && dt > 0.0)) return fail(m, NG_EINVAL, "time step dt must be a finite number > 0 s, got %g", dt);
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) return fail(m, NG_EINVAL, "rho_inf must lie in [0, 1], got %g", rho_inf);
  m->dt = dt;
  m->rho_inf = rho_inf;
  m->ready = 0;
  return NG_OK;
}

double ng_dt(const ng_model* m) { return m->dt; }

static int finite_all(const double* v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

int ng_set_base(ng_model* m, const double b[NG_B]) {
  if (!b || !finite_all(b, NG_B)) return fail(m, NG_EINVAL, "the base kinematics b must be %d finite numbers", NG_B);
  memcpy(m->b, b, sizeof m->b);
  return NG_OK;
}

int ng_set_tip_force(ng_model* m, const double u[3]) {
  if (!u || !finite_all(u, 3)) return fail(m, NG_EINVAL, "the tip force u must be 3 finite numbers [N]");
  memcpy(m->u, u, sizeof m->u);
  return NG_OK;
}

int ng_reset(ng_model* m, double t0, const double* q0, const double* qd0) {
  static const double zero[NG_NF > 0 ? NG_NF : 1];
  double F[6], tipv[3];
  int rc;
  if (!isfinite(t0)) return fail(m, NG_EINVAL, "the start time t0 must be a finite number of seconds, got %g", t0);
  if ((q0 && !finite_all(q0, NG_NF)) || (qd0 && !finite_all(qd0, NG_NF)))
    return fail(m, NG_EINVAL, "q0 and qd0 must be %d finite numbers each (or NULL)", NG_NF);
  if ((rc = check_params(m)) != NG_OK) return rc;
  m->t1 = t0;
  m->arg[0] = &m->t1, m->arg[1] = q0 ? q0 : zero, m->arg[2] = qd0 ? qd0 : zero;
  m->arg[3] = m->b, m->arg[4] = m->p, m->arg[5] = m->u;
  m->res[0] = m->x;
  if (init(m->arg, m->res, m->iw, m->w, 0) || !finite_all(m->x, NG_NX))
    return fail(m, NG_EDIVERGED, "the initial state at t0 = %g s is not finite: check the parameters and the base", t0);
  memset(m->y, 0, sizeof m->y);
  /* the outputs at the initial state: F, M, tip (and the loads'), the residual 0 */
  m->arg[0] = &m->t1, m->arg[1] = m->x, m->arg[2] = m->x + NG_NF, m->arg[3] = m->x + 2 * NG_NF;
  m->arg[4] = m->b, m->arg[5] = m->p, m->arg[6] = m->u;
#if NG_STATEFUL
  {
    double yo[NG_NY - 1];
    m->arg[7] = m->x + NG_Z_OFFSET, m->arg[8] = m->x + NG_M_OFFSET;
    m->res[0] = yo;
    outputs(m->arg, m->res, m->iw, m->w, 0);
    memcpy(m->y, yo, 9 * sizeof(double));
    memcpy(m->y + 10, yo + 9, (NG_NY - 10) * sizeof(double));
  }
#else
  m->res[0] = F, m->res[1] = F + 3;
  reaction(m->arg, m->res, m->iw, m->w, 0);
  m->arg[0] = m->x, m->arg[1] = m->b, m->arg[2] = m->p;
  m->res[0] = tipv;
  tip(m->arg, m->res, m->iw, m->w, 0);
  memcpy(m->y, F, sizeof F);
  memcpy(m->y + 6, tipv, sizeof tipv);
#endif
  /* the step's buffers: x, t1, integ, b1, p, u1 -> x1, y1 */
  m->integ[0] = m->dt, m->integ[1] = m->rho_inf;
  m->arg[0] = m->x, m->arg[1] = &m->t1, m->arg[2] = m->integ, m->arg[3] = m->bs, m->arg[4] = m->p;
  m->arg[5] = m->us;
  m->res[0] = m->x1, m->res[1] = m->y;
  memcpy(m->last, m->b, sizeof m->b);
  memcpy(m->last + NG_B, m->u, sizeof m->u);
  memset(&m->tick, 0, sizeof m->tick);
  m->tick.fn = step;
  m->tick.arg = m->arg, m->tick.res = m->res, m->tick.iw = m->iw, m->tick.w = m->w;
  m->tick.last = m->last, m->tick.b1 = m->b, m->tick.u1 = m->u;
  m->tick.nx = NG_NX, m->tick.t0 = t0, m->tick.h = m->dt;
  m->tick.tol = NG_RESIDUAL_TOL, m->tick.runaway = NG_RUNAWAY_LENGTHS * m->p[NG_L_INDEX];
  m->ready = 1;
  m->err[0] = '\0';
  return NG_OK;
}

int ng_tick(ng_model* m, int substeps, int interpolate) {
  int j;
  if (!m->ready)
    return fail(m, NG_ESTATE, "the parameters or the step changed since the last ng_reset: call ng_reset first");
  if (substeps < 1 || substeps > (1 << 30)) return fail(m, NG_EINVAL, "substeps must lie in 1 .. 2^30, got %d", substeps);
  m->tick.substeps = substeps;
  m->tick.interpolate = interpolate != 0;
  j = needlegen_tick(&m->tick);
  if (j != 0) {
    double t = m->tick.t0 + (double)(m->tick.steps + 1) * m->tick.h;
    if (isfinite(m->y[9]) && m->y[9] > NG_RESIDUAL_TOL && finite_all(m->y, 9))
      return fail(m, NG_EDIVERGED,
                  "step to t = %.9g s failed: the Newton updates left a relative residual of %.2g (> %g); "
                  "reduce dt or check the loads",
                  t, m->y[9], NG_RESIDUAL_TOL);
    return fail(m, NG_EDIVERGED, "step to t = %.9g s diverged (tip at %g, %g, %g m); reduce dt, lower rho_inf or check the loads",
                t, m->y[6], m->y[7], m->y[8]);
  }
  return NG_OK;
}

int ng_step(ng_model* m) { return ng_tick(m, 1, 1); }

double ng_time(const ng_model* m) { return m->tick.t0 + (double)m->tick.steps * m->tick.h; }
long long ng_steps(const ng_model* m) { return (long long)m->tick.steps; }
const double* ng_outputs(const ng_model* m) { return m->y; }
double ng_output(const ng_model* m, int i) { return i >= 0 && i < NG_NY ? m->y[i] : NAN; }
const double* ng_state(const ng_model* m) { return m->x; }
