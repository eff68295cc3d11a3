
/* ------------------------------------------------------------------------------------------------
 * needlegen C prelude (needlegen/codegen/c/prelude.c, appended by the generator to model.c before
 * the drivers): what drivers.c and exponential.c share.
 *
 * The drivers are hand-written loops around the functions CasADi generated above, so that many
 * steps cost one call from the host: needlegen_tick (drivers.c) advances the generalised-alpha
 * `step` by k substeps (a haptic tick); needlegen_exp_steps (exponential.c) advances the
 * exponential step (matrices from the run's setup, needlegen/runtime/exponential.py) by k
 * substeps or over a whole run. Every buffer is the caller's (no allocation, no global state: any
 * number of instances in one process); errors are return codes. Matrices are row-major; vectors
 * and CasADi buffers as the generated code expects.
 * ---------------------------------------------------------------------------------------------- */

#include <string.h>

#define NG_B 24 /* size of the base kinematics b: R (3), A (9, row-major), Rd, omega, Rdd, alpha */

/* The generated functions are called through pointers the host passes (its own dlsym of the name):
 * a direct call of `step` from here binds, in a shared library, to the first `step` the dynamic
 * linker knows, which is glibc's legacy regexp step(3), not this file's. */
typedef int (*ng_function)(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);

