/* A divergence test plug-in: the test PD until cycle 49, then a NaN force on
 * every axis from cycle 50 on (compute itself reports success). */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {TEST_PD_KP_SPEC, TEST_PD_KD_SPEC};

static int NanCompute(void* self, const rfpt_observation* obs,
                      rfpt_output* out) {
  const TestPd* c = (const TestPd*)self;
  int i;
  if (obs->cycle < 50) return TestPdCompute(self, obs, out);
  for (i = 0; i < c->n_axes; ++i) out->force[i] = NAN;
  return 0;
}

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "nan-force",
     "test plug-in: a fixed-gain PD whose force is NaN from cycle 50", kGains,
     2, TestPdCreate, TestPdDestroy, TestPdReset, NanCompute, TestPdAdvance,
     TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
