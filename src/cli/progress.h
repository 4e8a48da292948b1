// Progress of compare / validate on stderr: a redrawn bar on a terminal, plain
// lines when piped.
#pragma once

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "experiment/batch.h"

namespace rfpt::cli {

class Progress {
 public:
  // `label` names the job ("compare", "validate").
  Progress(std::string label, BatchProgress& state);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Called (serialised) as each run finishes.
  void RunDone(const EpisodeResult& r);
  // Clears the bar; idempotent.
  void Finish();

 private:
  void Draw();

  std::string label_;
  BatchProgress& state_;
  const bool tty_;
  const std::chrono::steady_clock::time_point start_;
  std::atomic<bool> stop_{false};
  std::thread painter_;
};

}  // namespace rfpt::cli
