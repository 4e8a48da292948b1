/* rfptbench's plug-in ABI (method §12): a controller built outside the project,
 * in a shared library that exports one symbol, rfpt_plugin_controllers.
 *
 * The contract, in the order rfptbench uses it for one run:
 *   create(plant, gains, err, err_len): once, the gains resolved and checked;
 *   reset(self): back to the state before cycle 0;
 *   for n = 0, 1, 2, ...:
 *     compute(self, obs_n, out): one or more times (RK4 stages, a renderer's
 *       mj_forward), each giving cycle n from the state after cycle n-1 and
 *       changing nothing a later compute reads;
 *     advance(self): exactly once, committing cycle n;
 *   destroy(self).
 * Instances of one definition may run at once on different threads; rfptbench
 * never calls one instance from two threads. C99 and C++ both compile this
 * header; it depends on nothing else. A change to anything below raises
 * RFPT_PLUGIN_ABI_VERSION. */
#ifndef RFPTBENCH_PLUGIN_H_
#define RFPTBENCH_PLUGIN_H_

#ifdef __cplusplus
extern "C" {
#endif

#define RFPT_PLUGIN_ABI_VERSION 1

/* One gain, declared as the built-in gains declare theirs (method §5, §11).
 * Valid values: min < v (min_exclusive != 0) or min <= v, and v <= max. The
 * tuner searches [tune_min, tune_max] (on a log scale of |v| when log_scale)
 * when tunable != 0; that interval must lie within the valid range. */
typedef struct rfpt_gain_spec {
  const char* name;
  const char* unit;
  const char* meaning;
  double default_value, min, max;
  int min_exclusive;
  int tunable;
  double tune_min, tune_max;
  int log_scale;
} rfpt_gain_spec;

/* The plant as a controller may know it. Owned by rfptbench, valid for the
 * instance's life. */
typedef struct rfpt_plant_view {
  int n_axes, n_params;
  double timestep;      /* h [s]: one control cycle per MuJoCo step */
  const double* theta0; /* the initial model, n_params entries */
  const char* const* axis_names;
  const char* const* param_names;
  void* ctx; /* pass to the two functions below */
  /* Y(q, qd, v, a) of method §8, row-major n_axes x n_params:
   * Y(q, qd, v, a) Theta = M(q) a + C(q, qd) v + (the rest of the plant's
   * equations) */
  void (*regressor)(void* ctx, const double* q, const double* qd,
                    const double* v, const double* a, double* Y);
  /* M(q; theta) = d(Y theta)/da, row-major n_axes x n_axes; with clamp != 0
   * its eigenvalues are clamped at >= 1e-6 (method §8). */
  void (*inertia)(void* ctx, const double* q, const double* theta, int clamp,
                  double* M);
} rfpt_plant_view;

/* What cycle n sees (method §5); every array has n_axes entries. qdd_prev is
 * the acceleration realised in cycle n-1 and meaningless at n = 0. */
typedef struct rfpt_observation {
  long cycle;
  double t;
  const double *q, *qd, *qdd_prev, *q_nominal, *qd_nominal, *qdd_nominal;
} rfpt_observation;

/* Preset by rfptbench before each compute. force is required; r, r_desired
 * (n_axes) and theta_hat (n_params) are preset to NaN: a controller without an
 * acceleration command or a learned model leaves them, and the metrics that
 * need them are reported as null. */
typedef struct rfpt_output {
  double* force;
  double* r;
  double* r_desired;
  double* theta_hat;
} rfpt_output;

typedef struct rfpt_controller_def {
  int abi; /* RFPT_PLUGIN_ABI_VERSION */
  const char* name;
  const char* description;
  const rfpt_gain_spec* gains;
  int n_gains;
  /* gains: the resolved values in the order of `gains`. On refusal: NULL, and
   * a message in err (err_len bytes, NUL-terminated). */
  void* (*create)(const rfpt_plant_view* plant, const double* gains, char* err,
                  int err_len);
  void (*destroy)(void* self);
  void (*reset)(void* self);
  /* 0 = ok; else the run stops with last_error's message. */
  int (*compute)(void* self, const rfpt_observation* obs, rfpt_output* out);
  void (*advance)(void* self);
  const char* (*last_error)(void* self);
} rfpt_controller_def;

/* The one symbol a plug-in library exports: its definitions, *count of them. */
const rfpt_controller_def* rfpt_plugin_controllers(int* count);

#ifdef __cplusplus
}
#endif

#endif /* RFPTBENCH_PLUGIN_H_ */
