/* fmu.c: the FMI 2.0 Co-Simulation interface of an exported needlegen model (written by hand in
 * needlegen/embed/c/, built into the FMU by `needlegen export fmu` with the C folder's files).
 *
 * Variables (modelDescription.xml lists them with these value references):
 *   Real 0 dt [s], 1 rho_inf: the internal step and the generalised-alpha spectral radius;
 *   Real 2 .. 1 + np: the model's parameters, in needlegen's order (fixed: set before initialisation);
 *   then 24 inputs, the base kinematics b (R_x .. alpha_z, README "Frames and signs"), and 3 inputs,
 *   the tip force u_x, u_y, u_z [N] in F;
 *   then the outputs: the step's outputs but the residual (Fx .. Mz, tip_x .. tip_z, the loads').
 *   Boolean 0 case_base: true, the base follows the case the FMU was exported with (case.c, at
 *   every internal step); false (default), it follows the inputs.
 *
 * A communication step of h = k dt advances k internal steps. The inputs set before fmi2DoStep are
 * the values at the communication point (FMI 2.0, 4.2.1): they are held over the step, unless the
 * master gave their first derivatives (fmi2SetRealInputDerivatives, canInterpolateInputs): then
 * internal step j ends with the inputs value + (j dt) derivative (the rotation's entries
 * re-orthonormalised). Derivatives apply to the one step that follows. Outputs read during
 * initialisation are those of the parameters and inputs set so far (the instance is reset for
 * them when they changed).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_info.h"
#include "fmi2.h"
#include "fmu_info.h"
#include "needlegen_model.h"

#define NG_U 3
#define VR_PARAMS 2

typedef enum { INSTANTIATED, INITIALISING, STEPPING, TERMINATED, FAILED } fmu_state;

typedef struct {
  ng_model* m;
  fmi2CallbackFunctions cb;
  char name[128];
  fmu_state state;
  int logging;
  int case_base;
  double dt, rho_inf, t_start;
  double in[NG_B + NG_U];  /* the inputs at the communication point */
  double din[NG_B + NG_U]; /* their first derivatives (valid when has_din) */
  int has_din;
  int dirty; /* parameters or inputs changed in initialisation mode since the outputs were computed */
  double end[NG_B + NG_U];
} fmu_t;

static unsigned vr_inputs(void) { return VR_PARAMS + (unsigned)ng_n_params(); }
static unsigned vr_outputs(void) { return vr_inputs() + NG_B + NG_U; }
static unsigned n_out(void) { return (unsigned)ng_n_outputs() - 1; } /* without res (output 9) */
static int out_index(unsigned k) { return k < 9 ? (int)k : (int)k + 1; }

static fmi2Status report(fmu_t* c, fmi2Status status, const char* fmt, ...) {
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (c && c->cb.logger)
    c->cb.logger(c->cb.componentEnvironment, c->name, status, status >= fmi2Error ? "logStatusError" : "logAll", "%s", msg);
  return status;
}

static void identity_base(double* b) {
  memset(b, 0, NG_B * sizeof(double));
  b[3] = b[7] = b[11] = 1.0;
}

FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char* fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
  (void)n, (void)cats;
  ((fmu_t*)c)->logging = on;
  return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                                          const fmi2CallbackFunctions* cb, fmi2Boolean visible, fmi2Boolean logging) {
  fmu_t* c;
  (void)location, (void)visible;
  if (!cb || !cb->logger) return NULL;
  if (type != fmi2CoSimulation) {
    cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
               "%s is a Co-Simulation FMU only", NG_FMU_MODEL_NAME);
    return NULL;
  }
  if (!guid || strcmp(guid, NG_FMU_GUID) != 0) {
    cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
               "the GUID %s is not this FMU's (%s): the modelDescription.xml belongs to another model", guid ? guid : "",
               NG_FMU_GUID);
    return NULL;
  }
  c = (fmu_t*)calloc(1, sizeof *c);
  if (!c) return NULL;
  memcpy((void*)&c->cb, cb, sizeof c->cb);
  snprintf(c->name, sizeof c->name, "%s", name ? name : "needlegen");
  c->m = ng_new();
  if (!c->m) {
    free(c);
    cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "out of memory");
    return NULL;
  }
  c->logging = logging;
  c->dt = ng_dt(c->m);
  c->rho_inf = NG_FMU_RHO_INF;
  identity_base(c->in);
  c->state = INSTANTIATED;
  return c;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
  fmu_t* f = (fmu_t*)c;
  if (!f) return;
  ng_free(f->m);
  free(f);
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDefined, fmi2Real tol, fmi2Real t0,
                                           fmi2Boolean stopDefined, fmi2Real tstop) {
  fmu_t* f = (fmu_t*)c;
  (void)tolDefined, (void)tol, (void)stopDefined, (void)tstop;
  if (f->state != INSTANTIATED) return report(f, fmi2Error, "fmi2SetupExperiment is for an instantiated FMU");
  if (!isfinite(t0)) return report(f, fmi2Error, "the start time %g is not finite", t0);
  f->t_start = t0;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  fmu_t* f = (fmu_t*)c;
  if (f->state != INSTANTIATED) return report(f, fmi2Error, "fmi2EnterInitializationMode is for an instantiated FMU");
  f->state = INITIALISING;
  f->dirty = 1;
  return fmi2OK;
}

/* The base and tip force of the communication point (the case's, or the inputs). */
static int set_inputs(fmu_t* f, double t) {
  double b[NG_B];
  if (f->case_base) {
    ng_case_base(t, b);
    if (ng_set_base(f->m, b)) return 1;
  } else if (ng_set_base(f->m, f->in)) {
    return 1;
  }
  return ng_set_tip_force(f->m, f->in + NG_B) != NG_OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  fmu_t* f = (fmu_t*)c;
  if (f->state != INITIALISING) return report(f, fmi2Error, "fmi2ExitInitializationMode outside initialisation mode");
  if (ng_set_step(f->m, f->dt, f->rho_inf) || set_inputs(f, f->t_start) || ng_reset(f->m, f->t_start, NULL, NULL)) {
    f->state = FAILED;
    return report(f, fmi2Error, "initialisation failed: %s", ng_error(f->m));
  }
  f->state = STEPPING;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  ((fmu_t*)c)->state = TERMINATED;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  fmu_t* f = (fmu_t*)c;
  ng_model* fresh = ng_new();
  if (!fresh) return report(f, fmi2Fatal, "out of memory");
  ng_free(f->m);
  f->m = fresh;
  f->dt = ng_dt(fresh);
  f->rho_inf = NG_FMU_RHO_INF;
  f->case_base = 0;
  f->has_din = 0;
  f->t_start = 0.0;
  memset(f->in, 0, sizeof f->in);
  identity_base(f->in);
  f->state = INSTANTIATED;
  return fmi2OK;
}

/* In initialisation mode, the outputs of the parameters and inputs set so far. */
static fmi2Status refresh(fmu_t* f) {
  if (f->state != INITIALISING || !f->dirty) return fmi2OK;
  if (ng_set_step(f->m, f->dt, f->rho_inf) || set_inputs(f, f->t_start) || ng_reset(f->m, f->t_start, NULL, NULL))
    return report(f, fmi2Error, "the initial outputs cannot be computed: %s", ng_error(f->m));
  f->dirty = 0;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  fmu_t* f = (fmu_t*)c;
  size_t i;
  if (refresh(f) != fmi2OK) return fmi2Error;
  for (i = 0; i < n; ++i) {
    const unsigned r = vr[i];
    if (r == 0)
      value[i] = f->dt;
    else if (r == 1)
      value[i] = f->rho_inf;
    else if (r < vr_inputs())
      value[i] = ng_param(f->m, (int)(r - VR_PARAMS));
    else if (r < vr_outputs())
      value[i] = f->in[r - vr_inputs()];
    else if (r < vr_outputs() + n_out())
      value[i] = ng_output(f->m, out_index(r - vr_outputs()));
    else
      return report(f, fmi2Error, "no Real variable has the value reference %u", vr[i]);
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  fmu_t* f = (fmu_t*)c;
  size_t i;
  for (i = 0; i < n; ++i) {
    const unsigned r = vr[i];
    if (f->state == INITIALISING) f->dirty = 1;
    if (r < vr_inputs() && f->state != INSTANTIATED && f->state != INITIALISING)
      return report(f, fmi2Error, "value reference %u is a fixed parameter: set it before initialisation", vr[i]);
    if (r == 0) {
      if (!(isfinite(value[i]) && value[i] > 0.0)) return report(f, fmi2Error, "dt must be > 0 s, got %g", value[i]);
      f->dt = value[i];
    } else if (r == 1) {
      if (!(value[i] >= 0.0 && value[i] <= 1.0)) return report(f, fmi2Error, "rho_inf must lie in [0, 1], got %g", value[i]);
      f->rho_inf = value[i];
    } else if (r < vr_inputs()) {
      if (ng_set_param(f->m, (int)(r - VR_PARAMS), value[i])) return report(f, fmi2Error, "%s", ng_error(f->m));
    } else if (r < vr_outputs()) {
      if (!isfinite(value[i])) return report(f, fmi2Error, "input %u is not finite (%g)", vr[i], value[i]);
      f->in[r - vr_inputs()] = value[i];
    } else {
      return report(f, fmi2Error, "value reference %u is not a parameter or an input (outputs cannot be set)", vr[i]);
    }
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  fmu_t* f = (fmu_t*)c;
  size_t i;
  for (i = 0; i < n; ++i) {
    if (vr[i] != 0) return report(f, fmi2Error, "no Boolean variable has the value reference %u", vr[i]);
    value[i] = f->case_base;
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
  fmu_t* f = (fmu_t*)c;
  size_t i;
  for (i = 0; i < n; ++i) {
    if (vr[i] != 0) return report(f, fmi2Error, "no Boolean variable has the value reference %u", vr[i]);
    if (f->state != INSTANTIATED && f->state != INITIALISING)
      return report(f, fmi2Error, "case_base is a fixed parameter: set it before initialisation");
    f->case_base = value[i] != 0;
    f->dirty = 1;
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  (void)vr, (void)value;
  return n ? report((fmu_t*)c, fmi2Error, "the FMU has no Integer variables") : fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
  (void)vr, (void)value;
  return n ? report((fmu_t*)c, fmi2Error, "the FMU has no Integer variables") : fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  (void)vr, (void)value;
  return n ? report((fmu_t*)c, fmi2Error, "the FMU has no String variables") : fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  (void)vr, (void)value;
  return n ? report((fmu_t*)c, fmi2Error, "the FMU has no String variables") : fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                   const fmi2Integer order[], const fmi2Real value[]) {
  fmu_t* f = (fmu_t*)c;
  size_t i;
  for (i = 0; i < n; ++i) {
    const unsigned r = vr[i] - vr_inputs();
    if (vr[i] < vr_inputs() || r >= NG_B + NG_U) return report(f, fmi2Error, "value reference %u is not an input", vr[i]);
    if (order[i] != 1) { /* a higher derivative is not used (the ramp is linear) */
      report(f, fmi2Warning, "derivatives of order %d of the inputs are ignored (first derivatives are used)", order[i]);
      continue;
    }
    if (!isfinite(value[i])) return report(f, fmi2Error, "the derivative of input %u is not finite", vr[i]);
    if (!f->has_din) memset(f->din, 0, sizeof f->din);
    f->din[r] = value[i];
    f->has_din = 1;
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                    const fmi2Integer order[], fmi2Real value[]) {
  (void)vr, (void)order, (void)value;
  return n ? report((fmu_t*)c, fmi2Error, "output derivatives are not provided") : fmi2OK;
}

/* The rotation A (row-major, at b + 3) made orthonormal again (Gram-Schmidt on its columns, the
 * third their cross product): a ramp of its entries leaves it only to second order in the step. */
static void orthonormalise(double* b) {
  double* A = b + 3;
  double c0[3], c1[3], d = 0.0, e = 0.0;
  int i;
  for (i = 0; i < 3; ++i) c0[i] = A[3 * i], d += c0[i] * c0[i];
  d = sqrt(d);
  for (i = 0; i < 3; ++i) c0[i] /= d, e += c0[i] * A[3 * i + 1];
  d = 0.0;
  for (i = 0; i < 3; ++i) c1[i] = A[3 * i + 1] - e * c0[i], d += c1[i] * c1[i];
  d = sqrt(d);
  for (i = 0; i < 3; ++i) c1[i] /= d;
  for (i = 0; i < 3; ++i) A[3 * i] = c0[i], A[3 * i + 1] = c1[i];
  A[2] = c0[1] * c1[2] - c0[2] * c1[1];
  A[5] = c0[2] * c1[0] - c0[0] * c1[2];
  A[8] = c0[0] * c1[1] - c0[1] * c1[0];
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
  fmu_t* f = (fmu_t*)c;
  double k, now;
  long long j, substeps;
  int rc = NG_OK, i;
  (void)noSetPrior;
  if (f->state != STEPPING) return report(f, fmi2Error, "fmi2DoStep before initialisation, after a failure or after termination");
  now = ng_time(f->m);
  /* the same tolerance as the step count's below: a millionth of a step (and the time's rounding) */
  if (!(fabs(t - now) <= 1e-6 * f->dt + 1e-12 * fabs(now)))
    return report(f, fmi2Error, "the communication point t = %.12g s does not continue the last step (t = %.12g s)", t, now);
  k = h / f->dt;
  if (!(isfinite(k) && k > 0.5 && k < 1073741824.5))
    return report(f, fmi2Error, "the communication step %g s is not 1 .. 2^30 internal steps dt = %g s", h, f->dt);
  substeps = (long long)floor(k + 0.5);
  if (fabs(k - (double)substeps) > 1e-6)
    return report(f, fmi2Error, "the communication step %g s is not a whole number of internal steps dt = %g s", h, f->dt);
  if (f->case_base) { /* the case's base at every internal step, as needlegen simulate evaluates it */
    double b[NG_B];
    if (ng_set_tip_force(f->m, f->in + NG_B)) rc = NG_EINVAL;
    for (j = 0; j < substeps && rc == NG_OK; ++j) {
      ng_case_base(f->t_start + (double)(ng_steps(f->m) + 1) * f->dt, b);
      rc = ng_set_base(f->m, b);
      if (rc == NG_OK) rc = ng_step(f->m);
    }
  } else if (f->has_din) { /* from the communication point's values along their derivatives */
    for (j = 1; j <= substeps && rc == NG_OK; ++j) {
      const double s = (double)j * f->dt;
      for (i = 0; i < NG_B + NG_U; ++i) f->end[i] = f->in[i] + s * f->din[i];
      orthonormalise(f->end);
      rc = ng_set_base(f->m, f->end);
      if (rc == NG_OK) rc = ng_set_tip_force(f->m, f->end + NG_B);
      if (rc == NG_OK) rc = ng_step(f->m);
    }
  } else { /* held at the communication point's values */
    rc = set_inputs(f, t) ? NG_EINVAL : ng_tick(f->m, (int)substeps, 0);
  }
  f->has_din = 0;
  if (rc != NG_OK) {
    f->state = FAILED;
    return report(f, fmi2Error, "%s", ng_error(f->m));
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  return report((fmu_t*)c, fmi2Error, "fmi2DoStep completes before it returns: there is nothing to cancel");
}

static fmi2Status no_status(fmi2Component c) {
  return report((fmu_t*)c, fmi2Discard, "fmi2DoStep is synchronous: there is no pending status");
}
FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  (void)s, (void)value;
  return no_status(c);
}
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  fmu_t* f = (fmu_t*)c;
  if (s == fmi2LastSuccessfulTime) {
    *value = ng_time(f->m);
    return fmi2OK;
  }
  return no_status(c);
}
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  (void)s, (void)value;
  return no_status(c);
}
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  (void)s, (void)value;
  return no_status(c);
}
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  (void)s, (void)value;
  return no_status(c);
}

/* not offered (modelDescription.xml says so: canGetAndSetFMUstate, providesDirectionalDerivative false) */
static fmi2Status not_offered(fmi2Component c, const char* what) {
  return report((fmu_t*)c, fmi2Error, "%s is not offered by this FMU", what);
}
FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return not_offered(c, "fmi2GetFMUstate");
}
FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  (void)s;
  return not_offered(c, "fmi2SetFMUstate");
}
FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return not_offered(c, "fmi2FreeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  (void)s, (void)size;
  return not_offered(c, "fmi2SerializedFMUstateSize");
}
FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t size) {
  (void)s, (void)b, (void)size;
  return not_offered(c, "fmi2SerializeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t size, fmi2FMUstate* s) {
  (void)s, (void)b, (void)size;
  return not_offered(c, "fmi2DeSerializeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                                    const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                                    fmi2Real dz[]) {
  (void)u, (void)nu, (void)z, (void)nz, (void)dv, (void)dz;
  return not_offered(c, "fmi2GetDirectionalDerivative");
}
