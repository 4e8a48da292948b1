/* A refusal test plug-in: a gain named "test.kd", which no --set key
 * (gains.<controller>.<gain>) or TOML key of a tuned-gains file can reach. */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {
    TEST_PD_KP_SPEC,
    {"test.kd", "N s/m", "test PD velocity gain", 20.0, 0.0, 100.0, 0, 0, 0.0,
     0.0, 0}};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "bad-gain-name-pd",
     "test plug-in: a fixed-gain PD", kGains, 2, TestPdCreate, TestPdDestroy,
     TestPdReset, TestPdCompute, TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
