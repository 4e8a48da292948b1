/* A refusal test plug-in: a valid controller named dup-ctrl, as is dup_a.c's:
 * loading both is refused. */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {TEST_PD_KP_SPEC, TEST_PD_KD_SPEC};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "dup-ctrl", "test plug-in: a fixed-gain PD",
     kGains, 2, TestPdCreate, TestPdDestroy, TestPdReset, TestPdCompute,
     TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
