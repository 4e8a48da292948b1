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
  // `label` names the job ("compare", "validate"). Piped, a line is printed
  // per run, or with `line_per_run` false (sweeps), one per tenth of the runs.
  Progress(std::string label, BatchProgress& state, bool line_per_run = true);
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
  const bool line_per_run_;
  std::atomic<int> diverged_{0};
  int next_line_ = 0;  // runs_done at which the next piped line is due
  const std::chrono::steady_clock::time_point start_;
  std::atomic<bool> stop_{false};
  std::thread painter_;
};

}  // namespace rfpt::cli
