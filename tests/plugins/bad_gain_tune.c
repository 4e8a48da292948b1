/* A refusal test plug-in: a tunable gain whose tune interval [0.1, 1000] leaves
 * its valid range (0, 100]; the default (20) is valid. */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {
    TEST_PD_KP_SPEC,
    {"test_kd", "N s/m", "test PD velocity gain", 20.0, 0.0, 100.0, 1, 1, 0.1,
     1000.0, 1}};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "bad-gain-tune-pd",
     "test plug-in: a fixed-gain PD", kGains, 2, TestPdCreate, TestPdDestroy,
     TestPdReset, TestPdCompute, TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
