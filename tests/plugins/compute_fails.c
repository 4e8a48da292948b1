/* A refusal test plug-in: the test PD until cycle 100, whose compute returns
 * 1 with last_error "test failure at cycle 100". */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {TEST_PD_KP_SPEC, TEST_PD_KD_SPEC};

static int FailingCompute(void* self, const rfpt_observation* obs,
                          rfpt_output* out) {
  if (obs->cycle == 100) return 1;
  return TestPdCompute(self, obs, out);
}

static const char* FailingLastError(void* self) {
  (void)self;
  return "test failure at cycle 100";
}

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "compute-fails",
     "test plug-in: a fixed-gain PD whose compute fails at cycle 100", kGains,
     2, TestPdCreate, TestPdDestroy, TestPdReset, FailingCompute, TestPdAdvance,
     FailingLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
