// MuJoCo's default error handler prints "Press Enter to exit" and waits on
// stdin, which hangs batch jobs. We replace it at start-up with one that
// throws.
#pragma once

#include <stdexcept>
#include <string>

namespace rfpt {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs mju_user_error (throws MujocoError) and mju_user_warning (prints to
// stderr). Idempotent and thread-safe; call it first thing in every program.
void InstallMujocoErrorHandlers();

// While one lives, MuJoCo's warnings on this thread are collected ("; "
// between them) instead of printed, so that a loader can put them into its one
// error line (or print them itself).
class MujocoWarningCapture {
 public:
  MujocoWarningCapture();
  ~MujocoWarningCapture();
  MujocoWarningCapture(const MujocoWarningCapture&) = delete;
  MujocoWarningCapture& operator=(const MujocoWarningCapture&) = delete;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string* outer_;
};

}  // namespace rfpt
