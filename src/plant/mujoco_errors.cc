#include "plant/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace rfpt {
namespace {

// MuJoCo is compiled with unwind tables, so throwing through its frames is
// safe.
void ThrowMujocoError(const char* msg) {
  throw MujocoError(std::string("MuJoCo: ") + msg);
}

void PrintMujocoWarning(const char* msg) {
  std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
}

}  // namespace

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowMujocoError;
    mju_user_warning = PrintMujocoWarning;
  });
}

}  // namespace rfpt
