/* A refusal test plug-in: a gain whose bounds are empty (min 10 > max 1; not
 * tunable, so min > max is its only problem besides the default that no value
 * could satisfy). */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {
    TEST_PD_KP_SPEC,
    {"test_kd", "N s/m", "test PD velocity gain", 5.0, 10.0, 1.0, 0, 0, 0.0,
     0.0, 0}};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "bad-gain-min-max-pd",
     "test plug-in: a fixed-gain PD", kGains, 2, TestPdCreate, TestPdDestroy,
     TestPdReset, TestPdCompute, TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
