// MuJoCo's default error handler prints "Press Enter to exit" and waits on
// stdin, which hangs batch jobs. We replace it at start-up with one that
// throws.
#pragma once

#include <stdexcept>

namespace rfpt {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs mju_user_error (throws MujocoError) and mju_user_warning (prints to
// stderr). Idempotent and thread-safe; call it first thing in every program.
void InstallMujocoErrorHandlers();

}  // namespace rfpt
