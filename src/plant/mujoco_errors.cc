// MuJoCo's errors and warnings turned into exceptions and captured text.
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

thread_local std::string* t_captured_warnings = nullptr;

void PrintMujocoWarning(const char* msg) {
  if (t_captured_warnings != nullptr) {
    if (!t_captured_warnings->empty()) *t_captured_warnings += "; ";
    *t_captured_warnings += msg;
    return;
  }
  std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
}

}  // namespace

MujocoWarningCapture::MujocoWarningCapture() : outer_(t_captured_warnings) {
  t_captured_warnings = &text_;
}

MujocoWarningCapture::~MujocoWarningCapture() { t_captured_warnings = outer_; }

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowMujocoError;
    mju_user_warning = PrintMujocoWarning;
  });
}

}  // namespace rfpt
