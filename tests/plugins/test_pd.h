/* The one valid, simple controller the loader's refusal plug-ins are built
 * around (each of them is otherwise broken in exactly one way):
 *   F = test_kp (qN − q) + test_kd (q̇N − q̇),
 * stateless, no acceleration command, no model (r, r_d, Θ̂ left NaN).
 * Included by those plug-ins only; plugin.h is all it needs. */
#ifndef RFPTBENCH_TESTS_PLUGINS_TEST_PD_H_
#define RFPTBENCH_TESTS_PLUGINS_TEST_PD_H_

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rfptbench/plugin.h"

typedef struct TestPd {
  int n_axes;
  double kp, kd;
} TestPd;

/* The specs of test_kp and test_kd, the gains TestPdCreate reads (in that
 * order): initializers for an rfpt_gain_spec array. */
#define TEST_PD_KP_SPEC                                                    \
  {                                                                        \
    "test_kp", "N/m", "test PD position gain", 100.0, 0.0, HUGE_VAL, 0, 1, \
        1.0, 1e4, 1                                                        \
  }
#define TEST_PD_KD_SPEC                                                     \
  {                                                                         \
    "test_kd", "N s/m", "test PD velocity gain", 20.0, 0.0, HUGE_VAL, 0, 1, \
        0.1, 1e3, 1                                                         \
  }

static inline void TestPdCopyMessage(const char* text, char* err, int err_len) {
  if (err != NULL && err_len > 0) snprintf(err, (size_t)err_len, "%s", text);
}

static inline void* TestPdCreate(const rfpt_plant_view* plant,
                                 const double* gains, char* err, int err_len) {
  TestPd* c = (TestPd*)calloc(1, sizeof *c);
  if (c == NULL) {
    TestPdCopyMessage("test-pd: out of memory", err, err_len);
    return NULL;
  }
  c->n_axes = plant->n_axes;
  c->kp = gains[0];
  c->kd = gains[1];
  return c;
}

static inline void TestPdDestroy(void* self) { free(self); }

static inline void TestPdReset(void* self) { (void)self; }

static inline int TestPdCompute(void* self, const rfpt_observation* obs,
                                rfpt_output* out) {
  const TestPd* c = (const TestPd*)self;
  int i;
  for (i = 0; i < c->n_axes; ++i) {
    out->force[i] = c->kp * (obs->q_nominal[i] - obs->q[i]) +
                    c->kd * (obs->qd_nominal[i] - obs->qd[i]);
  }
  return 0;
}

static inline void TestPdAdvance(void* self) { (void)self; }

static inline const char* TestPdLastError(void* self) {
  (void)self;
  return "";
}

#endif /* RFPTBENCH_TESTS_PLUGINS_TEST_PD_H_ */
