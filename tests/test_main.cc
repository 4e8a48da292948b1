// Shared test main: MuJoCo errors throw instead of waiting for a key press, and
// a MuJoCo warning fails the test that caused it (unless the test allows it).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "plant/mujoco_errors.h"
#include "test_util.h"

namespace rfpt::testing_util {
int& AllowedMujocoWarnings() {
  static thread_local int allowed = 0;
  return allowed;
}
}  // namespace rfpt::testing_util

namespace {
void FailOnMujocoWarning(const char* msg) {
  if (rfpt::testing_util::AllowedMujocoWarnings() > 0) return;
  ADD_FAILURE() << "MuJoCo warning: " << msg;
}
}  // namespace

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  mju_user_warning = FailOnMujocoWarning;
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
