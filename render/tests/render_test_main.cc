// The render tests' main: MuJoCo errors throw instead of waiting for a key
// press. (The shared tests/test_main.cc is built in tests/, which CMake
// configures after render/.)
#include <gtest/gtest.h>

#include "plant/mujoco_errors.h"

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  testing::InitGoogleTest(&argc, argv);
  // Death tests fork; "threadsafe" re-executes the binary, so the child does
  // not inherit llvmpipe's and x264's worker threads mid-flight.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  return RUN_ALL_TESTS();
}
