/* A test plug-in: two of method §5's controllers, ct and rfpt-maidcr,
 * re-implemented in C99 through rfptbench/plugin.h alone (method §12) as
 * ref-ct and ref-rfpt-maidcr. It includes and links nothing of rfptbench:
 * its oracle is the built-in pair (src/control/controllers.h), whose summaries
 * it must reproduce to 1e-12 relative. To get there it mirrors the built-ins'
 * floating-point operations in their order, Eigen's included (see ReduceTerms),
 * and gives the same forces bit for bit (x86-64, SSE2, no FMA).
 *
 * With REF_PLUGIN_WRONG_TIMING defined it is deliberately wrong about when its
 * observations were made, so that the comparison test can be seen to fail:
 *   ref-rfpt-maidcr uses q̈_{n−2} (kept from the previous compute's
 *     qdd_prev; zero at n = 1) where method §5 says q̈_{n−1};
 *   ref-ct uses the measurement of cycle n−1 (q_{n−1}, q̇_{n−1}) at cycle n ≥
 * 1 (ct reads no q̈, so late measurements are its way of being late). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rfptbench/plugin.h"

/* ---- Sums in Eigen's order ---------------------------------------------
 * The built-ins compute every dot product, squared norm and row of Y Θ̂ with
 * Eigen 3.4 on fixed-size types, compiled for x86-64's SSE2: two doubles a
 * packet, no FMA. A reduction of n terms x_k (internal::redux_impl,
 * LinearVectorizedTraversal) runs in one of two orders:
 *  - completely unrolled while its cost n·c + (n − 1) ≤ 2·110
 *    (EIGEN_UNROLLING_LIMIT times the packet size), c = 3 for a dot product
 *    (n ≤ 55), 2 for a squared norm (n ≤ 73): the n/2 packets (x_{2j},
 *    x_{2j+1}) summed lane-wise as a binary tree that splits a run of L
 *    packets into L/2 and L − L/2, then the two lanes added, then (n odd) the
 *    last term;
 *  - else a loop with two packet accumulators, over packets 0, 2, 4, … and
 *    1, 3, 5, … of the whole pairs of packets, joined, then a last single
 *    packet, the two lanes, and (n odd) the last term.
 * Every plant so far (P ≤ 18) is in the first case. */

enum { kDotUnrollMax = 55, kSquaredNormUnrollMax = 73 };

/* Sums of n terms in that order, prepared once (create) for one n: the
 * unrolled packet tree as a list of in-place packet additions in post-order
 * (packet into[k] += packet from[k]; a subtree's sum lands in its first
 * packet), and room for the terms. */
typedef struct Reducer {
  int n, n_ops;
  int *into, *from;
  double* terms; /* n: filled by the caller of ReduceTerms */
} Reducer;

static int PlanTree(int start, int len, Reducer* r, int count) {
  const int half = len / 2;
  if (len == 1) return count;
  count = PlanTree(start, half, r, count);
  count = PlanTree(start + half, len - half, r, count);
  r->into[count] = start;
  r->from[count] = start + half;
  return count + 1;
}

/* 1, or 0 when out of memory. */
static int ReducerInit(Reducer* r, int n) {
  const int packets = n / 2, ops = packets > 1 ? packets - 1 : 1;
  r->n = n;
  r->into = (int*)calloc((size_t)ops, sizeof(int));
  r->from = (int*)calloc((size_t)ops, sizeof(int));
  r->terms = (double*)calloc((size_t)n, sizeof(double));
  if (r->into == NULL || r->from == NULL || r->terms == NULL) return 0;
  r->n_ops = packets > 0 ? PlanTree(0, packets, r, 0) : 0;
  return 1;
}

static void ReducerFree(Reducer* r) {
  free(r->into);
  free(r->from);
  free(r->terms);
}

/* Σ_k terms_k in Eigen's order (unrolled while n ≤ unroll_max); overwrites
 * the terms. */
static double ReduceTerms(const Reducer* r, int unroll_max) {
  double* x = r->terms;
  const int n = r->n, whole = n / 2 * 2; /* terms in whole packets */
  double sum;
  int k;
  if (n < 2) return n == 1 ? x[0] : 0.0;
  if (n <= unroll_max) {
    for (k = 0; k < r->n_ops; ++k) {
      const int into = 2 * r->into[k], from = 2 * r->from[k];
      x[into] = x[into] + x[from];
      x[into + 1] = x[into + 1] + x[from + 1];
    }
  } else {
    const int pairs = n / 4 * 4; /* terms in whole pairs of packets */
    for (k = 4; k < pairs; k += 4) {
      x[0] = x[0] + x[k];
      x[1] = x[1] + x[k + 1];
      x[2] = x[2] + x[k + 2];
      x[3] = x[3] + x[k + 3];
    }
    x[0] = x[0] + x[2];
    x[1] = x[1] + x[3];
    if (whole > pairs) {
      x[0] = x[0] + x[pairs];
      x[1] = x[1] + x[pairs + 1];
    }
  }
  sum = x[0] + x[1];
  for (k = whole; k < n; ++k) sum = sum + x[k];
  return sum;
}

/* Σ_k a_k b_k over r's n terms, as Eigen's a.dot(b) or
 * (a.cwiseProduct(b)).sum(). */
static double EigenDot(const Reducer* r, const double* a, const double* b) {
  int k;
  for (k = 0; k < r->n; ++k) r->terms[k] = a[k] * b[k];
  return ReduceTerms(r, kDotUnrollMax);
}

/* Σ_k a_k², as Eigen's squaredNorm(). */
static double EigenSquaredNorm(const Reducer* r, const double* a) {
  int k;
  for (k = 0; k < r->n; ++k) r->terms[k] = a[k] * a[k];
  return ReduceTerms(r, kSquaredNormUnrollMax);
}

/* Σ_k a_k b_k, k < n, in the order of Eigen's scalar unroller (the same
 * binary tree, without packets), as it sums a row of a column-major matrix
 * times a vector. */
static double ScalarTree(const double* a, const double* b, int n) {
  const int half = n / 2;
  if (n == 1) return a[0] * b[0];
  return ScalarTree(a, b, half) + ScalarTree(a + half, b + half, n - half);
}

/* ---- The plant-generic pieces of method §5 and §8 ---------------------- */

/* F = Y Θ: each row as Eigen's coefficient-based product of a row-major N×P
 * matrix and a vector computes it, (Y.row(i)ᵀ ⊙ Θ).sum(). */
static void RegressorTimes(const Reducer* rows, const double* y,
                           const double* theta, int n_axes, double* out) {
  int i;
  for (i = 0; i < n_axes; ++i) out[i] = EigenDot(rows, y + i * rows->n, theta);
}

/* b = M̂ v with M̂ exactly as Θ̂ gives it (no clamp: nothing is inverted), as
 * src/control/inertia.h's ApplyInertia: element-wise when every off-diagonal
 * entry is an exact zero, else the product of the (column-major, in the
 * built-in) N×N matrix and v. Eigen evaluates that product two rows at a
 * time, each pair as Σ_k in order k = 0, 1, …; an odd last row by its scalar
 * tree. m is row-major here. */
static void ApplyInertia(const double* m, const double* v, int n, double* out) {
  int i, k, diagonal = 1;
  for (i = 0; i < n && diagonal; ++i) {
    for (k = 0; k < n; ++k) {
      if (i != k && m[i * n + k] != 0.0) {
        diagonal = 0;
        break;
      }
    }
  }
  if (diagonal) {
    for (i = 0; i < n; ++i) out[i] = m[i * n + i] * v[i];
    return;
  }
  for (i = 0; i + 1 < n; i += 2) {
    double s0 = m[i * n] * v[0], s1 = m[(i + 1) * n] * v[0];
    for (k = 1; k < n; ++k) {
      s0 = s0 + m[i * n + k] * v[k];
      s1 = s1 + m[(i + 1) * n + k] * v[k];
    }
    out[i] = s0;
    out[i + 1] = s1;
  }
  if (n % 2 != 0) out[n - 1] = ScalarTree(m + (n - 1) * n, v, n);
}

/* Step 1: e = qN − q, ė = q̇N − q̇, r_d = q̈N + K1 e + K2 ė, K1 = Λ², K2 =
 * 2Λ. */
static void KinematicRule(const rfpt_observation* obs, const double* q,
                          const double* qd, double lambda, int n, double* e,
                          double* ed, double* r_desired) {
  const double k1 = lambda * lambda, k2 = 2.0 * lambda;
  int i;
  for (i = 0; i < n; ++i) {
    e[i] = obs->q_nominal[i] - q[i];
    ed[i] = obs->qd_nominal[i] - qd[i];
    r_desired[i] = obs->qdd_nominal[i] + k1 * e[i] + k2 * ed[i];
  }
}

/* Step 2, RFPT (eq. 6), n ≥ 1: h = q̈_{n−1} − r_d,n; ‖h‖ = 0: r_n = r_{n−1};
 * else B = Bc σ(Ac ‖h‖), r_n = (1 + B) r_{n−1} + B Kc h/‖h‖. h is scratch. */
static void RfptNext(const Reducer* axes, double kc, double bc, double ac,
                     const double* r_prev, const double* qdd_prev,
                     const double* r_desired, double* h, double* r) {
  const int n = axes->n;
  double norm, x, big_b, scale;
  int i;
  for (i = 0; i < n; ++i) h[i] = qdd_prev[i] - r_desired[i];
  norm = sqrt(EigenSquaredNorm(axes, h));
  if (norm == 0.0) {
    for (i = 0; i < n; ++i) r[i] = r_prev[i];
    return;
  }
  x = ac * norm;
  big_b = bc * (x / (1.0 + fabs(x)));
  scale = big_b * kc / norm;
  for (i = 0; i < n; ++i) r[i] = (1.0 + big_b) * r_prev[i] + scale * h[i];
}

/* Step 3, the modified AIDCR (eqs. 5 and 7): the rows of y (N×P, row-major;
 * overwritten with the ỹ_i) orthogonalised in order by modified Gram–Schmidt,
 * b (overwritten with b̃) alike; then Θ̂ += hα Σ_i ỹ_i b̃_i/(‖ỹ_i‖² + ε). */
static void GramSchmidtUpdate(const Reducer* rows, double* y, double* b,
                              int n_axes, double h_alpha, double epsilon,
                              double* theta) {
  const int n_params = rows->n;
  int i, j, k;
  for (i = 1; i < n_axes; ++i) {
    double* yi = y + i * n_params;
    for (j = 0; j < i; ++j) {
      const double* yj = y + j * n_params;
      const double c =
          EigenDot(rows, yj, yi) / (EigenSquaredNorm(rows, yj) + epsilon);
      for (k = 0; k < n_params; ++k) yi[k] -= c * yj[k];
      b[i] -= c * b[j];
    }
  }
  for (i = 0; i < n_axes; ++i) {
    const double* yi = y + i * n_params;
    const double s = h_alpha * b[i] / (EigenSquaredNorm(rows, yi) + epsilon);
    for (k = 0; k < n_params; ++k) theta[k] += s * yi[k];
  }
}

static void CopyMessage(const char* text, char* err, int err_len) {
  if (err != NULL && err_len > 0) snprintf(err, (size_t)err_len, "%s", text);
}

/* 1 when the plant view can serve a controller, else 0 with the reason in
 * err. */
static int PlantUsable(const char* name, const rfpt_plant_view* plant,
                       int needs_inertia, char* err, int err_len) {
  char message[160];
  if (plant == NULL || plant->n_axes <= 0 || plant->n_params <= 0 ||
      plant->theta0 == NULL || plant->regressor == NULL ||
      (needs_inertia && plant->inertia == NULL) || !(plant->timestep > 0)) {
    snprintf(message, sizeof message,
             "%s: the plant view lacks sizes, theta0, the regressor%s or a "
             "positive timestep",
             name, needs_inertia ? ", the inertia" : "");
    CopyMessage(message, err, err_len);
    return 0;
  }
  return 1;
}

/* ---- ref-ct ------------------------------------------------------------
 * F_n = Y(q_n, q̇_n, q̇_n, r_d,n) Θ̂_0: computed torque with the fixed
 * initial model. */

typedef struct RefCt {
  const rfpt_plant_view* plant;
  double lambda;
  Reducer rows;                   /* sums over a row of Y */
  double *e, *ed, *r_desired, *y; /* scratch: N, N, N, N×P */
#ifdef REF_PLUGIN_WRONG_TIMING
  /* the measurement of the last committed cycle, and of the one compute
   * stages */
  int has_previous[2];
  double *q[2], *qd[2];
  int committed;
#endif
} RefCt;

static const rfpt_gain_spec kRefCtGains[] = {
    {"lambda", "1/s",
     "Λ of the kinematic rule r_d = q̈N + Λ² e + 2Λ ė (method §3)", 10.0, 0.0,
     HUGE_VAL, 1, 1, 1.0, 100.0, 1},
};

static void RefCtReset(void* self) {
#ifdef REF_PLUGIN_WRONG_TIMING
  RefCt* c = (RefCt*)self;
  c->has_previous[0] = c->has_previous[1] = 0;
  c->committed = 0;
#else
  (void)self; /* ct keeps nothing from cycle to cycle */
#endif
}

static void RefCtDestroy(void* self) {
  RefCt* c = (RefCt*)self;
  if (c == NULL) return;
  ReducerFree(&c->rows);
  free(c->e);
  free(c);
}

static void* RefCtCreate(const rfpt_plant_view* plant, const double* gains,
                         char* err, int err_len) {
  RefCt* c;
  double* block;
  int n, p, count;
  if (!PlantUsable("ref-ct", plant, 0, err, err_len)) return NULL;
  n = plant->n_axes;
  p = plant->n_params;
  count = 3 * n + n * p;
#ifdef REF_PLUGIN_WRONG_TIMING
  count += 4 * n;
#endif
  c = (RefCt*)calloc(1, sizeof *c);
  if (c == NULL) {
    CopyMessage("ref-ct: out of memory", err, err_len);
    return NULL;
  }
  block = (double*)calloc((size_t)count, sizeof *block);
  c->e = block;
  if (block == NULL || !ReducerInit(&c->rows, p)) {
    RefCtDestroy(c);
    CopyMessage("ref-ct: out of memory", err, err_len);
    return NULL;
  }
  c->plant = plant;
  c->lambda = gains[0];
  c->ed = c->e + n;
  c->r_desired = c->ed + n;
  c->y = c->r_desired + n;
#ifdef REF_PLUGIN_WRONG_TIMING
  c->q[0] = c->y + n * p;
  c->q[1] = c->q[0] + n;
  c->qd[0] = c->q[1] + n;
  c->qd[1] = c->qd[0] + n;
#endif
  RefCtReset(c);
  return c;
}

static int RefCtCompute(void* self, const rfpt_observation* obs,
                        rfpt_output* out) {
  RefCt* c = (RefCt*)self;
  const rfpt_plant_view* plant = c->plant;
  const int n = plant->n_axes, p = plant->n_params;
  const double *q = obs->q, *qd = obs->qd;
  int i;
#ifdef REF_PLUGIN_WRONG_TIMING
  const int prev = c->committed, next = c->committed ^ 1;
  if (c->has_previous[prev]) { /* deliberately one cycle late */
    q = c->q[prev];
    qd = c->qd[prev];
  }
  memcpy(c->q[next], obs->q, (size_t)n * sizeof(double));
  memcpy(c->qd[next], obs->qd, (size_t)n * sizeof(double));
  c->has_previous[next] = 1;
#endif
  KinematicRule(obs, q, qd, c->lambda, n, c->e, c->ed, c->r_desired);
  plant->regressor(plant->ctx, q, qd, qd, c->r_desired, c->y);
  RegressorTimes(&c->rows, c->y, plant->theta0, n, out->force);
  for (i = 0; i < n; ++i) {
    if (out->r != NULL) out->r[i] = c->r_desired[i];
    if (out->r_desired != NULL) out->r_desired[i] = c->r_desired[i];
  }
  if (out->theta_hat != NULL) {
    memcpy(out->theta_hat, plant->theta0, (size_t)p * sizeof(double));
  }
  return 0;
}

static void RefCtAdvance(void* self) {
#ifdef REF_PLUGIN_WRONG_TIMING
  RefCt* c = (RefCt*)self;
  c->committed ^= 1;
#else
  (void)self;
#endif
}

static const char* RefLastError(void* self) {
  (void)self; /* neither controller fails a cycle */
  return "";
}

/* ---- ref-rfpt-maidcr ---------------------------------------------------
 * Method §5 at cycle n, from the committed state of cycle n−1 (q_{n−1},
 * q̇_{n−1}, r_{n−1}, Θ̂_{n−1}) and the realised q̈_{n−1}:
 *   1. e, ė, r_d,n;
 *   2. r_0 = r_d,0, else RFPT (eq. 6) from r_{n−1}, q̈_{n−1}, r_d,n;
 *   3. n ≥ 1: Y = Y(q_{n−1}, q̇_{n−1}, q̇_{n−1}, q̈_{n−1}),
 *      b = M̂(q_{n−1}; Θ̂_{n−1})(r_{n−1} − q̈_{n−1}), Gram–Schmidt → Θ̂_n;
 *   4. F_n = Y(q_n, q̇_n, q̇_n, r_n) Θ̂_n. */

typedef struct RefRfptState {
  int has_previous; /* 0 before cycle 0 */
  double *q, *qd, *r, *theta_hat;
#ifdef REF_PLUGIN_WRONG_TIMING
  double* qdd_late; /* the qdd_prev the last committed compute was given */
#endif
} RefRfptState;

enum {
  kGainLambda,
  kGainKc,
  kGainBc,
  kGainAc,
  kGainAlpha,
  kGainEpsilon,
  kRefRfptGainCount
};

typedef struct RefRfpt {
  const rfpt_plant_view* plant;
  double gains[kRefRfptGainCount];
  RefRfptState states[2]; /* committed (cycle n−1) and staged (cycle n) */
  int committed;
  Reducer rows, axes; /* sums over a row of Y, over the axes */
  /* scratch: N each, then M̂ (N×N) and Y (N×P) */
  double *e, *ed, *r_desired, *h, *v, *b, *m, *y;
  double* block;
} RefRfpt;

/* As the built-in rfpt-maidcr declares them (src/control/gains.cc). */
static const rfpt_gain_spec kRefRfptGains[kRefRfptGainCount] = {
    {"lambda", "1/s", "Λ of the kinematic rule: K1 = Λ², K2 = 2Λ (method §3)",
     10.0, 0.0, HUGE_VAL, 1, 1, 1.0, 100.0, 1},
    {"rfpt_Kc", "m/s²", "RFPT Kc (eq. 6)", -1e6, -HUGE_VAL, HUGE_VAL, 0, 1,
     -1e8, -1e3, 1},
    {"rfpt_Bc", "1", "RFPT Bc (eq. 6)", 1.0, -HUGE_VAL, HUGE_VAL, 0, 0, 0.0,
     0.0, 0},
    {"rfpt_Ac", "s²/m", "RFPT Ac (eq. 6)", 1e-8, -HUGE_VAL, HUGE_VAL, 0, 1,
     1e-10, 1e-6, 1},
    {"maidcr_alpha", "1/s", "modified AIDCR learning rate α (eq. 7)", 5.0, 0.0,
     HUGE_VAL, 0, 1, 0.1, 100.0, 1},
    {"maidcr_epsilon", "1",
     "modified AIDCR ε: keeps the Gram-Schmidt divisions regular", 1e-6, 0.0,
     HUGE_VAL, 0, 0, 0.0, 0.0, 0},
};

static void CopyState(const RefRfpt* c, const RefRfptState* from,
                      RefRfptState* to) {
  const size_t n = (size_t)c->plant->n_axes, p = (size_t)c->plant->n_params;
  to->has_previous = from->has_previous;
  memcpy(to->q, from->q, n * sizeof(double));
  memcpy(to->qd, from->qd, n * sizeof(double));
  memcpy(to->r, from->r, n * sizeof(double));
  memcpy(to->theta_hat, from->theta_hat, p * sizeof(double));
#ifdef REF_PLUGIN_WRONG_TIMING
  memcpy(to->qdd_late, from->qdd_late, n * sizeof(double));
#endif
}

static void RefRfptReset(void* self) {
  RefRfpt* c = (RefRfpt*)self;
  const int n = c->plant->n_axes, p = c->plant->n_params;
  int s, i;
  for (s = 0; s < 2; ++s) {
    RefRfptState* st = &c->states[s];
    st->has_previous = 0;
    for (i = 0; i < n; ++i) st->q[i] = st->qd[i] = st->r[i] = 0.0;
#ifdef REF_PLUGIN_WRONG_TIMING
    for (i = 0; i < n; ++i) st->qdd_late[i] = 0.0;
#endif
    memcpy(st->theta_hat, c->plant->theta0, (size_t)p * sizeof(double));
  }
  c->committed = 0;
}

static void RefRfptDestroy(void* self) {
  RefRfpt* c = (RefRfpt*)self;
  if (c == NULL) return;
  ReducerFree(&c->rows);
  ReducerFree(&c->axes);
  free(c->block);
  free(c);
}

static void* RefRfptCreate(const rfpt_plant_view* plant, const double* gains,
                           char* err, int err_len) {
  RefRfpt* c;
  double* at;
  int n, p, per_state, count, s, g;
  if (!PlantUsable("ref-rfpt-maidcr", plant, 1, err, err_len)) return NULL;
  n = plant->n_axes;
  p = plant->n_params;
  per_state = 3 * n + p;
#ifdef REF_PLUGIN_WRONG_TIMING
  per_state += n;
#endif
  count = 2 * per_state + 6 * n + n * n + n * p;
  c = (RefRfpt*)calloc(1, sizeof *c);
  if (c == NULL) {
    CopyMessage("ref-rfpt-maidcr: out of memory", err, err_len);
    return NULL;
  }
  at = (double*)calloc((size_t)count, sizeof *at);
  c->block = at;
  if (at == NULL || !ReducerInit(&c->rows, p) || !ReducerInit(&c->axes, n)) {
    RefRfptDestroy(c);
    CopyMessage("ref-rfpt-maidcr: out of memory", err, err_len);
    return NULL;
  }
  c->plant = plant;
  for (g = 0; g < kRefRfptGainCount; ++g) c->gains[g] = gains[g];
  for (s = 0; s < 2; ++s) {
    RefRfptState* st = &c->states[s];
    st->q = at;
    st->qd = at + n;
    st->r = at + 2 * n;
    st->theta_hat = at + 3 * n;
    at += 3 * n + p;
#ifdef REF_PLUGIN_WRONG_TIMING
    st->qdd_late = at;
    at += n;
#endif
  }
  c->e = at;
  c->ed = at + n;
  c->r_desired = at + 2 * n;
  c->h = at + 3 * n;
  c->v = at + 4 * n;
  c->b = at + 5 * n;
  c->m = at + 6 * n;
  c->y = c->m + n * n;
  RefRfptReset(c);
  return c;
}

static int RefRfptCompute(void* self, const rfpt_observation* obs,
                          rfpt_output* out) {
  RefRfpt* c = (RefRfpt*)self;
  const rfpt_plant_view* plant = c->plant;
  const int n = plant->n_axes, p = plant->n_params;
  const RefRfptState* prev = &c->states[c->committed];
  RefRfptState* next = &c->states[c->committed ^ 1];
  const double* qdd_prev = obs->qdd_prev; /* q̈_{n−1} */
  double* r = next->r;
  int i;
  CopyState(c, prev, next);
#ifdef REF_PLUGIN_WRONG_TIMING
  qdd_prev = prev->qdd_late; /* deliberately q̈_{n−2} */
  if (prev->has_previous) {
    memcpy(next->qdd_late, obs->qdd_prev, (size_t)n * sizeof(double));
  }
#endif
  /* 1. e, ė, r_d. */
  KinematicRule(obs, obs->q, obs->qd, c->gains[kGainLambda], n, c->e, c->ed,
                c->r_desired);
  /* 2. r_n: r_0 = r_d,0, then eq. 6. */
  if (prev->has_previous) {
    RfptNext(&c->axes, c->gains[kGainKc], c->gains[kGainBc], c->gains[kGainAc],
             prev->r, qdd_prev, c->r_desired, c->h, r);
  } else {
    for (i = 0; i < n; ++i) r[i] = c->r_desired[i];
  }
  /* 3. Θ̂_n from cycle n−1's record (Θ̂_0 kept at n = 0). */
  if (prev->has_previous) {
    plant->regressor(plant->ctx, prev->q, prev->qd, prev->qd, qdd_prev, c->y);
    plant->inertia(plant->ctx, prev->q, prev->theta_hat, 0, c->m);
    for (i = 0; i < n; ++i) c->v[i] = prev->r[i] - qdd_prev[i];
    ApplyInertia(c->m, c->v, n, c->b);
    GramSchmidtUpdate(&c->rows, c->y, c->b, n,
                      plant->timestep * c->gains[kGainAlpha],
                      c->gains[kGainEpsilon], next->theta_hat);
  }
  /* 4. F_n = Y(q_n, q̇_n, q̇_n, r_n) Θ̂_n. */
  plant->regressor(plant->ctx, obs->q, obs->qd, obs->qd, r, c->y);
  RegressorTimes(&c->rows, c->y, next->theta_hat, n, out->force);

  next->has_previous = 1;
  memcpy(next->q, obs->q, (size_t)n * sizeof(double));
  memcpy(next->qd, obs->qd, (size_t)n * sizeof(double));
  for (i = 0; i < n; ++i) {
    if (out->r != NULL) out->r[i] = r[i];
    if (out->r_desired != NULL) out->r_desired[i] = c->r_desired[i];
  }
  if (out->theta_hat != NULL) {
    memcpy(out->theta_hat, next->theta_hat, (size_t)p * sizeof(double));
  }
  return 0;
}

static void RefRfptAdvance(void* self) {
  RefRfpt* c = (RefRfpt*)self;
  c->committed ^= 1;
}

/* ---- The export --------------------------------------------------------- */

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "ref-ct",
     "test plug-in: the built-in ct re-implemented through the plug-in ABI",
     kRefCtGains, (int)(sizeof kRefCtGains / sizeof kRefCtGains[0]),
     RefCtCreate, RefCtDestroy, RefCtReset, RefCtCompute, RefCtAdvance,
     RefLastError},
    {RFPT_PLUGIN_ABI_VERSION, "ref-rfpt-maidcr",
     "test plug-in: the built-in rfpt-maidcr re-implemented through the "
     "plug-in ABI",
     kRefRfptGains, kRefRfptGainCount, RefRfptCreate, RefRfptDestroy,
     RefRfptReset, RefRfptCompute, RefRfptAdvance, RefLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = (int)(sizeof kDefinitions / sizeof kDefinitions[0]);
  return kDefinitions;
}
