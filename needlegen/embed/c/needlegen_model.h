/* needlegen_model.h: the C interface of one model exported by `needlegen export c`.
 *
 * The model: a needle whose handle (the clamp A) follows base kinematics the host sets, and whose
 * shaft is stepped by the compiled steps `needlegen simulate` and the Python Stepper use: the
 * exponential step where the model has it (the default then, as simulate's "auto"), else the
 * generalised-alpha step (ng_set_integrator). Frames, signs and units are the README's ("Frames
 * and signs"): F the fixed frame, f the handle's frame; SI units throughout.
 *
 *   b (24): the base kinematics at the end of the next step, NG_B entries in this order:
 *           R (3, m, the clamp's position in F), A (9, the rotation f -> F, row-major),
 *           Rd (3, m/s, in F), omega (3, rad/s, components in f), Rdd (3, m/s^2, in F),
 *           alpha (3, rad/s^2, components in f).
 *   u (3):  the tip force input [N], in F.
 *   y:      the outputs of the last step, ng_n_outputs() of them, named by ng_output_name():
 *           Fx, Fy, Fz [N] and Mx, My, Mz [N m] (the reaction on the handle, in F), tip_x, tip_y,
 *           tip_z [m] (the tip's deflection in f), res (the step's relative residual: its health),
 *           then the loads' outputs (for insertion: depth, friction, cutting, layer, ...).
 *
 * Use: ng_new, set parameters, ng_set_base (and ng_set_tip_force) at the start time, ng_reset,
 * then per step or haptic tick ng_set_base + ng_step or ng_tick and read ng_outputs. Every call
 * that can fail returns NG_OK (0) or an error code, with the reason in ng_error(m); a failed step
 * or tick leaves the state and time of the last good step and the outputs of the last call that
 * succeeded; after a failed reset steps are refused until one succeeds (the state and outputs are
 * then not meaningful); nothing here calls exit() or prints. ng_step and ng_tick allocate nothing and take no lock. Instances share
 * nothing (no global state): any number may be used in one process, each by one thread at a time.
 */
#ifndef NEEDLEGEN_MODEL_H
#define NEEDLEGEN_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* The interface's visibility: exported from the libraries; a wrapper that exports its own interface
 * (the FMU) builds with -DNG_API= so that only its functions leave the binary. */
#ifndef NG_API
#if defined(_WIN32) && defined(NG_BUILD_SHARED)
#define NG_API __declspec(dllexport)
#elif defined(__GNUC__)
#define NG_API __attribute__((visibility("default")))
#else
#define NG_API
#endif
#endif

#define NG_B 24 /* entries of the base kinematics b */

/* return codes */
#define NG_OK 0
#define NG_EINVAL 1    /* a bad argument (an index, a name, a non-finite or non-physical value) */
#define NG_ENOMEM 2    /* out of memory (ng_new only) */
#define NG_EDIVERGED 3 /* a step failed (its residual or tip ran away); the state is the last good one */
#define NG_ESTATE 4    /* called in the wrong state (a step before ng_reset) */

/* the fixed-step schemes (ng_set_integrator) */
#define NG_GENERALISED_ALPHA 0 /* every model: the implicit generalised-alpha step with Newton updates */
#define NG_EXPONENTIAL 1       /* linear models whose loads have no states (README "Integration") */

typedef struct ng_model ng_model; /* an instance: its state, parameters, inputs and buffers */

/* ---- the model (the same for every instance) ---- */
NG_API const char* ng_model_id(void);          /* e.g. "ritz-n04" */
NG_API const char* ng_identity(void);          /* JSON: model id, metadata and C sources digests */
NG_API const char* ng_generator_version(void); /* needlegen's version and generator hash */
NG_API int ng_n_elastic(void);                 /* elastic coordinates q */
NG_API int ng_n_state(void);                   /* entries of the generalised-alpha state x */

NG_API int ng_n_params(void);
NG_API const char* ng_param_name(int i); /* NULL outside 0 .. ng_n_params() - 1 */
NG_API const char* ng_param_unit(int i);
NG_API const char* ng_param_doc(int i);
NG_API double ng_param_default(int i);  /* the value the export was made with */
NG_API int ng_param_index(const char* name); /* -1 when the model has no such parameter */

NG_API int ng_n_outputs(void);
NG_API const char* ng_output_name(int i); /* NULL outside 0 .. ng_n_outputs() - 1 */
NG_API const char* ng_output_unit(int i);
NG_API int ng_output_index(const char* name); /* -1 when the model has no such output */

/* ---- instances ---- */
/* A new instance with the export's parameters, dt and rho_inf, the base at rest at the origin
 * (f = F), no tip force, reset at t = 0. NULL when out of memory (or for generated functions
 * with more arguments than this runtime passes: not the case for needlegen's models). */
NG_API ng_model* ng_new(void);
NG_API void ng_free(ng_model* m); /* NULL is allowed */
NG_API const char* ng_error(const ng_model* m); /* the last failure's reason ("" when none) */

NG_API int ng_set_param(ng_model* m, int i, double value); /* refused: not finite or out of range */
NG_API int ng_set_param_by_name(ng_model* m, const char* name, double value);
NG_API double ng_param(const ng_model* m, int i); /* NaN outside the range */
/* The step dt [s] > 0 and the generalised-alpha spectral radius rho_inf in [0, 1]; takes effect
 * at the next ng_reset. */
NG_API int ng_set_step(ng_model* m, double dt, double rho_inf);
NG_API double ng_dt(const ng_model* m);
/* The scheme (NG_GENERALISED_ALPHA or NG_EXPONENTIAL; the default is the export's, as `needlegen
 * simulate` picks it: exponential where the model has it), from the next ng_reset (a change
 * refuses steps until then). The exponential step (README "Integration") is set up at the reset:
 * its matrices for the parameters, dt and the base's orientation and rates then (the reset
 * allocates and frees its scratch); for a base that does not rotate, with inputs linear over each
 * step, it is exact for models without stiffening, and a base that turns later is taken to
 * second order. */
NG_API int ng_set_integrator(ng_model* m, int integrator);
NG_API int ng_integrator(const ng_model* m); /* the scheme of the last successful reset (-1: no instance) */

NG_API int ng_set_base(ng_model* m, const double b[NG_B]); /* at the end of the next step or tick */
NG_API int ng_set_tip_force(ng_model* m, const double u[3]); /* [N] in F, likewise */

/* Start at time t0 [s] from elastic coordinates q0 and rates qd0 (ng_n_elastic() each; NULL: zero)
 * with the base and tip force set now: the consistent initial accelerations and load states.
 * Checks the parameters together (for example Di < Do). */
NG_API int ng_reset(ng_model* m, double t0, const double* q0, const double* qd0);

/* One step of dt to the base and tip force set. */
NG_API int ng_step(ng_model* m);
/* A haptic tick: `substeps` steps of dt (1 .. 2^30) to the base and tip force set, the substeps'
 * inputs interpolated from the last step's (interpolate != 0: R, Rd, omega, Rdd, alpha and u
 * linearly, the orientation along the geodesic) or held. The same numbers as that many ng_step
 * calls with those inputs. On NG_EDIVERGED the steps before the failed one are kept. */
NG_API int ng_tick(ng_model* m, int substeps, int interpolate);

NG_API double ng_time(const ng_model* m);           /* the time of the state [s]: t0 + ng_steps(m) dt */
NG_API long long ng_steps(const ng_model* m);       /* steps taken since the last ng_reset */
NG_API const double* ng_outputs(const ng_model* m); /* y of the last step (or of the reset) */
NG_API double ng_output(const ng_model* m, int i);  /* NaN outside the range */
NG_API const double* ng_state(const ng_model* m);   /* the state; its first ng_n_elastic() entries are q */
NG_API int ng_n_state_of(const ng_model* m);        /* its size: ng_n_state() (generalised-alpha) or 2 nf [q, qd] */

#ifdef __cplusplus
}
#endif
#endif /* NEEDLEGEN_MODEL_H */
