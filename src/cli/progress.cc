// Progress on stderr: a redrawn bar on a terminal, plain lines when piped.
#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace rfpt::cli {

Progress::Progress(std::string label, BatchProgress& state, bool line_per_run)
    : label_(std::move(label)),
      state_(state),
      tty_(::isatty(STDERR_FILENO) == 1),
      line_per_run_(line_per_run),
      start_(std::chrono::steady_clock::now()) {
  if (tty_) {
    painter_ = std::thread([this] {
      while (!stop_.load()) {
        Draw();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
}

Progress::~Progress() { Finish(); }

void Progress::Draw() {
  const double total = static_cast<double>(std::max(state_.cycles_total, 1L));
  const double fraction =
      std::min(1.0, static_cast<double>(state_.cycles_done.load()) / total);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '-');
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  std::string eta = "";
  if (fraction > 0.01 && fraction < 1) {
    char buf[48];
    std::snprintf(buf, sizeof(buf), ", ETA %.0f s",
                  elapsed * (1 - fraction) / fraction);
    eta = buf;
  }
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %d/%d runs, %d diverged  %.1f s%s ",
               label_.c_str(), bar.c_str(), 100 * fraction,
               state_.runs_done.load(), state_.runs_total, diverged_.load(),
               elapsed, eta.c_str());
  std::fflush(stderr);
}

void Progress::RunDone(const EpisodeResult& r) {
  if (r.diverged_at) ++diverged_;
  if (tty_) return;
  if (!line_per_run_) {
    const int done = state_.runs_done.load();
    if (done < next_line_ && done < state_.runs_total) return;
    next_line_ = done + std::max(1, state_.runs_total / 10);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    std::fprintf(stderr, "%s: %d/%d runs, %d diverged, %.1f s\n",
                 label_.c_str(), done, state_.runs_total, diverged_.load(),
                 elapsed);
    return;
  }
  std::fprintf(stderr, "%s: [%2d/%d] %s on %s: %s (%.2f s)\n", label_.c_str(),
               state_.runs_done.load(), state_.runs_total, r.controller.c_str(),
               r.scenario.c_str(), r.diverged_at ? "DIVERGED" : "done",
               r.timing.wall_s);
}

void Progress::Finish() {
  if (!tty_ || stop_.exchange(true)) return;
  painter_.join();
  std::fprintf(stderr, "\r%*s\r", 80, "");
  std::fflush(stderr);
}

}  // namespace rfpt::cli
