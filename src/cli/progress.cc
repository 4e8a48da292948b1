#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace rfpt::cli {

Progress::Progress(std::string label, BatchProgress& state)
    : label_(std::move(label)),
      state_(state),
      tty_(::isatty(STDERR_FILENO) == 1),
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
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %d/%d runs  %.1f s ", label_.c_str(),
               bar.c_str(), 100 * fraction, state_.runs_done.load(),
               state_.runs_total, elapsed);
  std::fflush(stderr);
}

void Progress::RunDone(const EpisodeResult& r) {
  if (tty_) return;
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
