/* A refusal test plug-in: create refuses every plant, returning NULL with the
 * message "refused: test plant not supported". */
#include "test_pd.h"

static const rfpt_gain_spec kGains[] = {TEST_PD_KP_SPEC, TEST_PD_KD_SPEC};

static void* RefusingCreate(const rfpt_plant_view* plant, const double* gains,
                            char* err, int err_len) {
  (void)plant;
  (void)gains;
  TestPdCopyMessage("refused: test plant not supported", err, err_len);
  return NULL;
}

static const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "create-null", "test plug-in: create refuses",
     kGains, 2, RefusingCreate, TestPdDestroy, TestPdReset, TestPdCompute,
     TestPdAdvance, TestPdLastError},
};

const rfpt_controller_def* rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
