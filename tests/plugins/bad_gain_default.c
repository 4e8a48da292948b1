/* A refusal test plug-in: a gain whose default (1000) lies outside its bounds
 * [0, 100] (not tunable). */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {
    TEST_PD_KP_SPEC,
    {"test_kd", "N s/m", "test PD velocity gain", 1000.0, 0.0, 100.0, 0, 0, 0.0,
     0.0, 0}};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "bad-gain-default-pd",
     "test plug-in: a fixed-gain PD", kGains, 2, TestPdCreate, TestPdDestroy,
     TestPdReset, TestPdCompute, TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
