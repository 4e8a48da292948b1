/* A refusal test plug-in: a valid controller, but the library exports no
 * rfpt_plugin_controllers (the author misspelled it). */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {TEST_PD_KP_SPEC, TEST_PD_KD_SPEC};

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "no-symbol-pd", "test plug-in: a fixed-gain PD",
     kGains, 2, TestPdCreate, TestPdDestroy, TestPdReset, TestPdCompute,
     TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controller(int* count);
const rfpt_controller_def* rfpt_plugin_controller(int* count) {
  *count = 1;
  return kDefinitions;
}
