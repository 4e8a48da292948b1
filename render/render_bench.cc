// Frames per second of the issue-6 video: three panels at 1920x720, rendered
// with llvmpipe and encoded with libx264, in draft and high quality, set-up
// included. Targets on the 2-core machine: draft >= 30 frames/s, high >= 12
// frames/s. The argument is the video's length in frames: 300 (10 s at 30 fps)
// amortises the render threads' set-up as the 20 s videos of `make run` do; 10
// is the smoke run for ctest.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "plant/mujoco_errors.h"
#include "plants/registry.h"
#include "render/error_range.h"
#include "render/render_video.h"
#include "render/scene.h"

namespace rfpt::render {
namespace {

std::vector<PanelTrack> ThreeTracks(int frames) {
  std::vector<PanelTrack> tracks;
  const double scales[] = {5e-2, 5e-3, 2e-4};
  const char* names[] = {"pd", "aidcr", "rfpt-maidcr"};
  for (int i = 0; i < 3; ++i) {
    PanelTrack track;
    track.label = names[i];
    for (int k = 0; k < frames; ++k) {
      // From the disturbance window on, so arrows and labels are drawn too.
      PanelSample s(2);
      s.t = 4.0 + k / 30.0;
      s.q_nominal =
          AxisValues(std::sin(s.t) + 0.3 * std::sin(2.3 * s.t),
                     0.8 * std::cos(1.7 * s.t) + 0.2 * std::sin(3.1 * s.t));
      s.e = scales[i] * AxisValues(std::sin(5 * s.t), std::cos(4 * s.t));
      s.q = s.q_nominal - s.e;
      if (s.t < 8.0)
        s.fd = AxisValues(30 * std::sin(3 * s.t), -40 * std::cos(2 * s.t));
      track.frames.push_back(s);
    }
    tracks.push_back(track);
  }
  ShareErrorScale(tracks);
  return tracks;
}

void BM_RenderVideo(benchmark::State& state, Quality quality) {
  InstallMujocoErrorHandlers();
  const auto plant = LoadScene(LoadPlant(
      std::filesystem::path(RFPT_DEFAULT_DATA_DIR) / "models/coupled_vdp.xml"));
  const std::vector<PanelTrack> tracks =
      ThreeTracks(static_cast<int>(state.range(0)));
  VideoOptions options;  // 1920x720 at 30 fps, as `make run` writes them
  options.quality = quality;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("rfpt_render_bench_" + std::to_string(getpid()) + ".mp4");
  long frames = 0;
  for (auto _ : state) {
    frames += RenderVideo(*plant, tracks, options, out).frames;
  }
  std::filesystem::remove(out);
  state.counters["frames_per_second"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsRate);
}

// Real time: the work runs on render threads and in x264, not on this thread.
BENCHMARK_CAPTURE(BM_RenderVideo, draft, Quality::kDraft)
    ->Arg(10)
    ->Arg(300)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderVideo, high, Quality::kHigh)
    ->Arg(300)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace rfpt::render

BENCHMARK_MAIN();
