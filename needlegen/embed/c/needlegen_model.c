/* needlegen_model.c: the C runtime of a model exported by `needlegen export c` (written by hand in
 * needlegen/embed/c/, copied unchanged into every export). It keeps one instance's buffers, checks
 * what the host passes and calls the functions CasADi generated into model.c and model_aux.c: `init`
 * (the consistent initial state), the haptic tick `needlegen_tick` (drivers.c, appended to model.c)
 * around the time step `step`, and `reaction` and `tip` (or, for loads with states, `outputs`) for
 * the outputs at a reset. Models with the exponential step also get its setup (exp_setup, below:
 * needlegen/runtime/exponential.py in C, with needlegen_linalg.c) and its loop
 * `needlegen_exp_steps` (exponential.c, appended to model.c). model_info.h, written by the
 * export, holds the model's sizes and tables. The interface is documented in needlegen_model.h.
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
#if NG_HAS_EXP
#include "needlegen_linalg.h"
int ode_jac(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int ode_jac_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int exp_forcing(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int exp_forcing_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int elastic_matrices(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int elastic_matrices_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int exp_out(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int exp_out_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
int exp_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int exp_force_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/* needlegen_exp_t of exponential.c (every field 8 bytes, in this order) */
typedef struct {
  const casadi_int* dims;
  const casadi_real* S;
  casadi_real* st;
  const casadi_real* B;
  const casadi_real* U;
  casadi_int N, mode, every;
  casadi_real *Y, *Z;
  ng_function out;
  const casadi_real** arg;
  casadi_real** res;
  casadi_int* iw;
  casadi_real* w;
  ng_function force;
  const casadi_real** farg;
  casadi_real** fres;
  casadi_int* fiw;
  casadi_real* fw;
} needlegen_exp_t;
int needlegen_exp_steps(needlegen_exp_t* x);

#define NG_N2 (2 * NG_NF)
#define NG_MMAX 12 /* the candidate inputs of the tabulated forcing (exponential.py, _CANDIDATES) */
/* the setup's matrices (exponential.c's S) with at most NG_MMAX inputs, and the loop's state */
#define NG_S_SIZE \
  (NG_N2 * (NG_N2 + 2 * NG_MMAX) + 3 * NG_N2 + NG_NF * NG_N2 + NG_NF * NG_MMAX + 2 * NG_NF + 19 + NG_NF * NG_NF + \
   2 * NG_N2 * NG_NF)
#define NG_ST_SIZE (1 + NG_N2 + 2 * 27 + 27 + NG_N2 + NG_NF + 27 + 2 * NG_NF)
static const int ng_candidates[NG_MMAX] = {0, 1, 2, 12, 13, 14, 18, 19, 20, 24, 25, 26};

typedef struct {
  double S[NG_S_SIZE], st[NG_ST_SIZE], Y[NG_EXP_NY + 1];
  casadi_int dims[6 + 27];
  double ot, oq[NG_NF], oqd[NG_NF], oqdd[NG_NF], ob[NG_B], ou[3], oy[NG_EXP_NY]; /* exp_out's buffers */
  double ft, fq[NG_NF], fqd[NG_NF], fb[NG_B], fu[3], ff[NG_NF];                 /* exp_force's */
  const casadi_real *oarg[16], *farg[16];
  casadi_real *ores[8], *fres[8];
  needlegen_exp_t x;
} ng_exp;
#endif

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
  double x[NG_NX], x1[NG_NX], y[NG_NY], ys[NG_NY]; /* y: the last good step's outputs; ys: the step's own */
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
  int integrator, integrator_next; /* NG_GENERALISED_ALPHA or NG_EXPONENTIAL: the reset's, and the next reset's */
#if NG_HAS_EXP
  ng_exp* e;
#endif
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
#if NG_HAS_EXP
  grow(ode_jac_work, &sa, &sr, &si, &sw);
  grow(exp_forcing_work, &sa, &sr, &si, &sw);
  grow(elastic_matrices_work, &sa, &sr, &si, &sw);
  grow(exp_out_work, &sa, &sr, &si, &sw);
  grow(exp_force_work, &sa, &sr, &si, &sw);
  {
    casadi_int a = 0, r = 0, i = 0, w = 0; /* exp_out's and exp_force's own arg and res fit ng_exp's arrays */
    grow(exp_out_work, &a, &r, &i, &w);
    grow(exp_force_work, &a, &r, &i, &w);
    if (a > 16 || r > 8) return NULL;
  }
#endif
  m = (ng_model*)calloc(1, sizeof *m);
  if (!m) return NULL;
#if NG_HAS_EXP
  m->e = (ng_exp*)calloc(1, sizeof *m->e);
  if (!m->e) {
    free(m);
    return NULL;
  }
#endif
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
  m->integrator = m->integrator_next = NG_DEFAULT_INTEGRATOR;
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
#if NG_HAS_EXP
  free(m->e);
#endif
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
  if (!m) return NG_EINVAL;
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
  if (!m) return NG_EINVAL;
  int i = ng_param_index(name);
  if (i < 0) return fail(m, NG_EINVAL, "model %s has no parameter %s", NG_MODEL_ID, name ? name : "(null)");
  return ng_set_param(m, i, value);
}

double ng_param(const ng_model* m, int i) { return m && i >= 0 && i < NG_NP ? m->p[i] : NAN; }

int ng_set_step(ng_model* m, double dt, double rho_inf) {
  if (!m) return NG_EINVAL;
  if (!(isfinite(dt) && dt > 0.0)) return fail(m, NG_EINVAL, "time step dt must be a finite number > 0 s, got %g", dt);
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) return fail(m, NG_EINVAL, "rho_inf must lie in [0, 1], got %g", rho_inf);
  m->dt = dt;
  m->rho_inf = rho_inf;
  m->ready = 0;
  return NG_OK;
}

double ng_dt(const ng_model* m) { return m ? m->dt : NAN; }

static int finite_all(const double* v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

int ng_set_base(ng_model* m, const double b[NG_B]) {
  if (!m) return NG_EINVAL;
  if (!b || !finite_all(b, NG_B)) return fail(m, NG_EINVAL, "the base kinematics b must be %d finite numbers", NG_B);
  memcpy(m->b, b, sizeof m->b);
  return NG_OK;
}

int ng_set_tip_force(ng_model* m, const double u[3]) {
  if (!m) return NG_EINVAL;
  if (!u || !finite_all(u, 3)) return fail(m, NG_EINVAL, "the tip force u must be 3 finite numbers [N]");
  memcpy(m->u, u, sizeof m->u);
  return NG_OK;
}

#if NG_HAS_EXP
/* The exponential step's setup (needlegen/runtime/exponential.py, exponential_setup and
 * ExponentialStep, with the remainder: a base may rotate): the linear part at the reset's base and
 * tip force, the forcing tabulated at rest, Van Loan's integrals, the tip step's place, and the
 * loop's state, into m->e; 0, or a failure's code with its message. CasADi's matrices are
 * column-major, the loop's row-major. Allocates its scratch here (not in a step) and frees it. */
static int exp_setup(ng_model* m, double t0, const double* q0, const double* qd0) {
  enum { nf = NG_NF, n = NG_N2 };
  ng_exp* e = m->e;
  const double tB = m->p[NG_TB_INDEX], h = m->dt;
  const int rem = NG_EXP_EVERY ? 2 : 1;
  double *A, *jq, *jv, *fb, *fa, *fs, *Jbs, *Jbu, *Js, *Mff, *Cff, *Kff, *g, *Bv, *Phi, *G0B, *G1B, *G0F, *G1F;
  double *work, *Fj, *wtau, *Mi, *Mc, *Jd, fk[NG_NF], fB[NG_NF], bu[NG_B + 3], zero3[3] = {0, 0, 0}, within[NG_N2];
  double tb_before = nextafter(tB, -INFINITY), tb_after = nextafter(tB, INFINITY), H0, steps, tau;
  long long kj;
  int live[NG_MMAX], nl = 0, i, j, l, mw, rc = NG_OK, *piv;
  const long nvl = ng_la_van_loan_work(n, nf) > ng_la_van_loan_work(n, 1) ? ng_la_van_loan_work(n, nf)
                                                                          : ng_la_van_loan_work(n, 1);
  double* buf;
  if (isnan(tB)) return fail(m, NG_EINVAL, "t_B (the time of the tip step) is not a number; give a time in s");
  buf = (double*)calloc((size_t)(6 * n * n + 8 * nf * nf + 3 * nf + 3 * (24 + 3) * nf + 6 * n * nf + 2 * n * (NG_MMAX + 2) +
                                 nf * (NG_MMAX + 2) + nvl + 2 * n),
                        sizeof(double));
  piv = (int*)calloc((size_t)(4 * n + 4), sizeof(int));
  if (!buf || !piv) {
    free(buf), free(piv);
    return fail(m, NG_ENOMEM, "out of memory in the exponential step's setup");
  }
  A = buf, jq = A + n * n, jv = jq + nf * nf, fb = jv + nf * nf, fa = fb + nf, fs = fa + nf;
  Jbs = fs + nf, Jbu = Jbs + 24 * nf, Js = Jbu + 3 * nf, Mff = Js + 27 * nf, Cff = Mff + nf * nf, Kff = Cff + nf * nf;
  g = Kff + nf * nf, Bv = g + nf * (NG_MMAX + 2), Phi = Bv + n * nf, G0B = Phi + n * n, G1B = G0B + n * nf;
  G0F = G1B + n * nf, G1F = G0F + n * (NG_MMAX + 2), Fj = G1F + n * (NG_MMAX + 2), wtau = Fj + n;
  Mi = wtau + n, Mc = Mi + nf * nf, Jd = Mc + nf * nf, work = Jd + 27 * nf;
  memcpy(bu, m->b, sizeof m->b), memcpy(bu + NG_B, m->u, sizeof m->u);
  /* the linear part: ode_jac(t0, 0, 0, b0, p, u0) */
  m->t1 = t0;
  m->arg[0] = &m->t1;
  {
    static const double z[NG_NF];
    m->arg[1] = z, m->arg[2] = z;
    m->arg[3] = m->b, m->arg[4] = m->p, m->arg[5] = m->u;
    m->res[0] = jq, m->res[1] = jv;
    if (ode_jac(m->arg, m->res, m->iw, m->w, 0)) rc = NG_EDIVERGED;
    /* the elastic mass matrix at q = 0 */
    m->arg[0] = z, m->arg[1] = m->p;
    m->res[0] = Mff, m->res[1] = Cff, m->res[2] = Kff;
    if (rc == NG_OK && elastic_matrices(m->arg, m->res, m->iw, m->w, 0)) rc = NG_EDIVERGED;
  }
  for (i = 0; i < nf; ++i) {
    A[i * n + nf + i] = 1.0;
    for (j = 0; j < nf; ++j) A[(nf + i) * n + j] = jq[i + j * nf], A[(nf + i) * n + nf + j] = jv[i + j * nf];
  }
  /* the forcing at rest: just before and just after t_B, and at t0 (before t_B without forcing in time: the same) */
  m->arg[1] = m->b, m->arg[2] = m->p, m->arg[3] = zero3;
  m->arg[0] = &tb_before, m->res[0] = fb, m->res[1] = Jbs, m->res[2] = Jbu;
  if (rc == NG_OK && exp_forcing(m->arg, m->res, m->iw, m->w, 0)) rc = NG_EDIVERGED;
  m->arg[0] = &tb_after, m->res[0] = fa, m->res[1] = Jd, m->res[2] = Jd + 24 * nf; /* its Jacobians unused */
  if (rc == NG_OK && exp_forcing(m->arg, m->res, m->iw, m->w, 0)) rc = NG_EDIVERGED;
  if (!(rem < 2 && t0 < tB)) {
    m->arg[0] = &m->t1, m->res[0] = fs, m->res[1] = Jbs, m->res[2] = Jbu;
    if (rc == NG_OK && exp_forcing(m->arg, m->res, m->iw, m->w, 0)) rc = NG_EDIVERGED;
  } else {
    memcpy(fs, fb, nf * sizeof(double));
  }
  for (i = 0; i < nf; ++i) fB[i] = fa[i] - fb[i];
  if (rem == 2 && !finite_all(fB, nf)) memset(fB, 0, sizeof fB);
  for (j = 0; j < 27; ++j) /* J = [df_db, df_du] (nf x 27, column-major) */
    for (i = 0; i < nf; ++i) Js[i + j * nf] = j < 24 ? Jbs[i + j * nf] : Jbu[i + (j - 24) * nf];
  for (l = 0; l < NG_MMAX; ++l) {
    for (i = 0; i < nf && Js[i + ng_candidates[l] * nf] == 0.0; ++i) {
    }
    if (i < nf) live[nl++] = ng_candidates[l];
  }
  H0 = t0 > tB ? 1.0 : (t0 < tB ? 0.0 : 0.5);
  for (i = 0; i < nf; ++i) {
    double s = 0.0;
    for (l = 0; l < nl; ++l) s += Js[i + live[l] * nf] * (live[l] < NG_B ? m->b[live[l]] : 0.0);
    fk[i] = fs[i] - H0 * fB[i] - s;
  }
  if (rc != NG_OK || !finite_all(A, n * n) || !finite_all(Js, 27 * nf) || !finite_all(fk, nf) || !finite_all(fB, nf) ||
      !finite_all(Mff, nf * nf)) {
    free(buf), free(piv);
    return fail(m, NG_EINVAL,
                "the exponential step's setup at t0 = %g s is not finite (the equations or the forcing at rest overflow, "
                "or a parameter is not a number): check the parameters and loads",
                t0);
  }
  /* g = Mff^-1 [Gw-directions, fk, fB] (nf x (nl + 2), row-major); Minv */
  mw = nl + 2;
  for (i = 0; i < nf; ++i) {
    for (l = 0; l < nl; ++l) g[i * mw + l] = Js[i + live[l] * nf];
    g[i * mw + nl] = fk[i], g[i * mw + nl + 1] = fB[i];
    for (j = 0; j < nf; ++j) Mc[i * nf + j] = Mff[i + j * nf], Mi[i * nf + j] = i == j ? 1.0 : 0.0;
  }
  if (ng_la_solve(nf, mw, Mc, g, piv)) rc = NG_EINVAL;
  for (i = 0; i < nf; ++i)
    for (j = 0; j < nf; ++j) Mc[i * nf + j] = Mff[i + j * nf];
  if (rc == NG_OK && ng_la_solve(nf, nf, Mc, Mi, piv)) rc = NG_EINVAL;
  /* Van Loan on every direction of B = [0; I] (the remainder takes any acceleration), then on g */
  for (i = 0; i < nf; ++i) Bv[(nf + i) * nf + i] = 1.0;
  if (rc == NG_OK && ng_la_van_loan(n, nf, A, Bv, h, Phi, G0B, G1B, work, piv)) rc = NG_EINVAL;
  if (rc != NG_OK) {
    free(buf), free(piv);
    return fail(m, NG_EINVAL, "the exponential step's setup failed (a singular mass matrix or an exponential that "
                              "overflows): check the parameters, or use the generalised-alpha step");
  }
  ng_la_matmul(n, nf, mw, G0B, g, G0F);
  ng_la_matmul(n, nf, mw, G1B, g, G1F);
  /* the step (t_{k-1}, t_k] that holds t_B, and the tip step's share of it */
  steps = (tB - t0) / h;
  if (steps >= 4503599627370496.0) {
    kj = (long long)1 << 62, tau = h;
  } else if (steps < -1.0) {
    kj = 0, tau = h;
  } else {
    kj = (long long)floor(steps) + 1;
    while (t0 + (double)(kj - 1) * h > tB) --kj;
    while (t0 + (double)kj * h <= tB) ++kj;
    tau = t0 + (double)kj * h - tB;
  }
  if (tau > 0.0 && tau < h) {
    for (i = 0; i < n; ++i) Fj[i] = i < nf ? 0.0 : g[(i - nf) * mw + nl + 1];
    if (ng_la_van_loan(n, 1, A, Fj, tau, NULL, wtau, NULL, work, piv)) {
      free(buf), free(piv);
      return fail(m, NG_EINVAL, "the exponential step's setup failed at the tip step's time t_B = %g s", tB);
    }
    memcpy(within, wtau, sizeof within);
  } else {
    for (i = 0; i < n; ++i) within[i] = tau >= h ? G0F[i * mw + nl + 1] : 0.0;
  }
  /* S (exponential.c): [Phi | W0 | W1] | c | c + Jfull | c + Jtau | A2 | Gw | gk | gB | A0 | omega0 | alpha0 |
   * t0 h t_B runaway | Minv | G0 | G1 */
  {
    double* S = e->S;
    const int w = n + 2 * nl;
    for (i = 0; i < n; ++i) {
      for (j = 0; j < n; ++j) S[i * w + j] = Phi[i * n + j];
      for (l = 0; l < nl; ++l) {
        S[i * w + n + l] = G0F[i * mw + l] - G1F[i * mw + l];
        S[i * w + n + nl + l] = G1F[i * mw + l];
      }
    }
    S += n * w;
    for (i = 0; i < n; ++i) S[i] = G0F[i * mw + nl], S[n + i] = S[i] + G0F[i * mw + nl + 1], S[2 * n + i] = S[i] + within[i];
    S += 3 * n;
    memcpy(S, A + nf * n, nf * n * sizeof(double));
    S += nf * n;
    for (i = 0; i < nf; ++i)
      for (l = 0; l < nl; ++l) S[i * nl + l] = g[i * mw + l];
    S += nf * nl;
    for (i = 0; i < nf; ++i) S[i] = g[i * mw + nl], S[nf + i] = g[i * mw + nl + 1];
    S += 2 * nf;
    memcpy(S, m->b + 3, 9 * sizeof(double)), memcpy(S + 9, m->b + 15, 3 * sizeof(double));
    memcpy(S + 12, m->b + 21, 3 * sizeof(double));
    S[15] = t0, S[16] = h, S[17] = tB, S[18] = NG_RUNAWAY_LENGTHS * m->p[NG_L_INDEX];
    S += 19;
    memcpy(S, Mi, nf * nf * sizeof(double));
    memcpy(S + nf * nf, G0B, n * nf * sizeof(double));
    memcpy(S + nf * nf + n * nf, G1B, n * nf * sizeof(double));
  }
  e->dims[0] = n, e->dims[1] = nf, e->dims[2] = nl, e->dims[3] = NG_EXP_NY, e->dims[4] = (casadi_int)kj;
  e->dims[5] = rem;
  for (l = 0; l < nl; ++l) e->dims[6 + l] = live[l];
  /* the loop's state: k | z | w of the last step | scratch w_k | [b, u] of the last step | scratch */
  memset(e->st, 0, sizeof e->st);
  for (i = 0; i < nf; ++i) e->st[1 + i] = q0 ? q0[i] : 0.0, e->st[1 + nf + i] = qd0 ? qd0[i] : 0.0;
  for (l = 0; l < nl; ++l) e->st[1 + n + l] = bu[live[l]];
  memcpy(e->st + 1 + n + 2 * nl, bu, sizeof bu);
  /* exp_out and exp_force with their own buffers, p bound */
  e->oarg[0] = &e->ot, e->oarg[1] = e->oq, e->oarg[2] = e->oqd, e->oarg[3] = e->oqdd, e->oarg[4] = e->ob;
  e->oarg[5] = m->p, e->oarg[6] = e->ou, e->ores[0] = e->oy;
  e->farg[0] = &e->ft, e->farg[1] = e->fq, e->farg[2] = e->fqd, e->farg[3] = e->fb, e->farg[4] = m->p;
  e->farg[5] = e->fu, e->fres[0] = e->ff;
  memset(&e->x, 0, sizeof e->x);
  e->x.dims = e->dims, e->x.S = e->S, e->x.st = e->st, e->x.B = m->b, e->x.U = m->u, e->x.Y = e->Y;
  e->x.out = exp_out, e->x.arg = e->oarg, e->x.res = e->ores, e->x.iw = m->iw, e->x.w = m->w;
  e->x.force = exp_force, e->x.farg = e->farg, e->x.fres = e->fres, e->x.fiw = m->iw, e->x.fw = m->w;
  free(buf), free(piv);
  return NG_OK;
}
#endif

int ng_reset(ng_model* m, double t0, const double* q0, const double* qd0) {
  static const double zero[NG_NF > 0 ? NG_NF : 1];
  double F[6], tipv[3];
  int rc;
  if (!m) return NG_EINVAL;
  m->ready = 0; /* until this reset succeeds, steps are refused */
  if (!isfinite(t0)) return fail(m, NG_EINVAL, "the start time t0 must be a finite number of seconds, got %g", t0);
  if ((q0 && !finite_all(q0, NG_NF)) || (qd0 && !finite_all(qd0, NG_NF)))
    return fail(m, NG_EINVAL, "q0 and qd0 must be %d finite numbers each (or NULL)", NG_NF);
  if ((rc = check_params(m)) != NG_OK) return rc;
#if NG_HAS_EXP
  /* first: its calls leave m->arg and m->res pointing at its own buffers, set below for the step */
  if (m->integrator_next == NG_EXPONENTIAL && (rc = exp_setup(m, t0, q0, qd0)) != NG_OK) return rc;
#endif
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
  m->res[0] = m->x1, m->res[1] = m->ys;
  memcpy(m->last, m->b, sizeof m->b);
  memcpy(m->last + NG_B, m->u, sizeof m->u);
  memset(&m->tick, 0, sizeof m->tick);
  m->tick.fn = step;
  m->tick.arg = m->arg, m->tick.res = m->res, m->tick.iw = m->iw, m->tick.w = m->w;
  m->tick.last = m->last, m->tick.b1 = m->b, m->tick.u1 = m->u;
  m->tick.nx = NG_NX, m->tick.t0 = t0, m->tick.h = m->dt;
  m->tick.tol = NG_RESIDUAL_TOL, m->tick.runaway = NG_RUNAWAY_LENGTHS * m->p[NG_L_INDEX];
  m->integrator = m->integrator_next;
  m->ready = 1;
  m->err[0] = '\0';
  return NG_OK;
}

int ng_tick(ng_model* m, int substeps, int interpolate) {
  if (!m) return NG_EINVAL;
  int j;
  if (!m->ready)
    return fail(m, NG_ESTATE,
                "the parameters, the step or the scheme changed since the last ng_reset, or it failed: call ng_reset "
                "first");
  if (substeps < 1 || substeps > (1 << 30)) return fail(m, NG_EINVAL, "substeps must lie in 1 .. 2^30, got %d", substeps);
#if NG_HAS_EXP
  if (m->integrator == NG_EXPONENTIAL) {
    ng_exp* e = m->e;
    e->x.N = substeps, e->x.every = substeps, e->x.mode = interpolate ? 1 : 2;
    j = needlegen_exp_steps(&e->x);
    if (j == 0) {
      memcpy(m->y, e->Y, (NG_EXP_NY + 1) * sizeof(double));
      return NG_OK;
    }
    return fail(m, NG_EDIVERGED,
                "the exponential step to t = %.9g s diverged (a value is not finite or the tip ran beyond %g free "
                "lengths); check the inputs, parameters and loads (on a base turning fast, reduce dt)",
                ng_time(m) + m->dt, NG_RUNAWAY_LENGTHS);
  }
#endif
  m->tick.substeps = substeps;
  m->tick.interpolate = interpolate != 0;
  j = needlegen_tick(&m->tick);
  if (j != 0) { /* the state, time and outputs stay those of the last good step */
    const double* y = m->ys;
    double t = m->tick.t0 + (double)(m->tick.steps + 1) * m->tick.h;
    if (isfinite(y[9]) && y[9] > NG_RESIDUAL_TOL && finite_all(y, 9))
      return fail(m, NG_EDIVERGED,
                  "step to t = %.9g s failed: the Newton updates left a relative residual of %.2g (> %g); "
                  "reduce dt or check the loads",
                  t, y[9], NG_RESIDUAL_TOL);
    return fail(m, NG_EDIVERGED,
                "step to t = %.9g s diverged (tip at %g, %g, %g m); reduce dt, lower rho_inf or check the loads", t, y[6],
                y[7], y[8]);
  }
  memcpy(m->y, m->ys, sizeof m->y);
  return NG_OK;
}

int ng_step(ng_model* m) { return ng_tick(m, 1, 1); }

long long ng_steps(const ng_model* m) {
  if (!m) return -1;
#if NG_HAS_EXP
  if (m->integrator == NG_EXPONENTIAL) return (long long)m->e->st[0];
#endif
  return (long long)m->tick.steps;
}
double ng_time(const ng_model* m) { return m ? m->tick.t0 + (double)ng_steps(m) * m->tick.h : NAN; }
const double* ng_outputs(const ng_model* m) { return m ? m->y : NULL; }
double ng_output(const ng_model* m, int i) { return m && i >= 0 && i < NG_NY ? m->y[i] : NAN; }
const double* ng_state(const ng_model* m) {
  if (!m) return NULL;
#if NG_HAS_EXP
  if (m->integrator == NG_EXPONENTIAL) return m->e->st + 1; /* [q, qd] */
#endif
  return m->x;
}

int ng_n_state_of(const ng_model* m) { return !m ? 0 : m->integrator == NG_EXPONENTIAL ? 2 * NG_NF : NG_NX; }

int ng_set_integrator(ng_model* m, int integrator) {
  if (!m) return NG_EINVAL;
  if (integrator != NG_GENERALISED_ALPHA && integrator != NG_EXPONENTIAL)
    return fail(m, NG_EINVAL, "integrator must be NG_GENERALISED_ALPHA (%d) or NG_EXPONENTIAL (%d), got %d",
                NG_GENERALISED_ALPHA, NG_EXPONENTIAL, integrator);
  if (integrator == NG_EXPONENTIAL && !NG_HAS_EXP)
    return fail(m, NG_EINVAL, "model %s has no exponential step (its equations are nonlinear or its loads have "
                              "states): use NG_GENERALISED_ALPHA", NG_MODEL_ID);
  if (integrator != m->integrator_next) m->ready = 0;
  m->integrator_next = integrator;
  return NG_OK;
}

int ng_integrator(const ng_model* m) { return m ? m->integrator : -1; }
