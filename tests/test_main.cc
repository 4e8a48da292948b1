// Shared test main: MuJoCo errors throw instead of waiting for a key press.
#include <gtest/gtest.h>

#include "sim/mujoco_errors.h"

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
