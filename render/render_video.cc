// A headless video of episodes: simulate the panels, render the frames, encode.
#include "render/render_video.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>

#include "render/frame_pipeline.h"
#include "render/temp_output.h"
#include "render/video_writer.h"
#include "sim/stop.h"

namespace rfpt::render {
namespace {

constexpr int kMaxFps = 240;
// [pixels] the largest framebuffer side llvmpipe allocates.
constexpr int kMaxSide = 16384;
constexpr int kMinPanelWidth = 32;  // [pixels] narrower panels lose their text

std::string Size(const VideoOptions& o) {
  return std::to_string(o.width) + "x" + std::to_string(o.height);
}

void ValidateTracks(const std::vector<PanelTrack>& tracks,
                    const VideoOptions& options) {
  if (tracks.empty()) throw RenderError("no tracks to render");
  const std::size_t frames = tracks.front().frames.size();
  if (frames == 0)
    throw RenderError("track '" + tracks.front().label +
                      "' has no frames (duration × fps / speed < 1)");
  for (const PanelTrack& t : tracks) {
    if (t.frames.size() != frames) {
      throw RenderError("tracks differ in length: '" + tracks.front().label +
                        "' has " + std::to_string(frames) + " frames, '" +
                        t.label + "' has " + std::to_string(t.frames.size()));
    }
    if (!(std::isfinite(t.error_top) && t.error_top > 0)) {
      throw RenderError("track '" + t.label +
                        "': error_top must be positive and finite, is " +
                        std::to_string(t.error_top));
    }
  }
  const auto n = static_cast<int>(tracks.size());
  if (options.width / n < kMinPanelWidth) {
    throw RenderError("width " + std::to_string(options.width) +
                      " is too small for " + std::to_string(n) +
                      " panels (at least " + std::to_string(kMinPanelWidth) +
                      " pixels each)");
  }
}

// x264 settings per quality, chosen so that encoding keeps pace with llvmpipe
// on two cores (see render_bench.cc); crf 23 is x264's own default quality.
EncoderSettings Encoder(const VideoOptions& o) {
  EncoderSettings s;
  s.width = o.width;
  s.height = o.height;
  s.fps = o.fps;
  s.preset = o.quality == Quality::kHigh ? "faster" : "veryfast";
  s.crf = 23;
  return s;
}

// Mesa's upload buffers and llvmpipe's scene bins are allocated and freed many
// times per frame. glibc returns freed memory at the top of the heap to the
// kernel above 128 kB by default, so every frame pays page faults to get it
// back; rendering then takes 1.5x as long. Keeping up to 256 MB of free heap
// (and never mmap-ing blocks below 32 MB) avoids that. A process-wide setting,
// made once, and harmless for the rest of it.
void KeepFreedMemory() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
}

}  // namespace

void ValidateOptions(const VideoOptions& o) {
  if (o.width <= 0 || o.height <= 0) {
    throw RenderError("width and height must be positive, got " + Size(o));
  }
  if (o.width > kMaxSide || o.height > kMaxSide) {
    throw RenderError("width and height must be at most " +
                      std::to_string(kMaxSide) + ", got " + Size(o));
  }
  if (o.width % 2 != 0 || o.height % 2 != 0) {
    throw RenderError("width and height must be even (yuv420p), got " +
                      Size(o));
  }
  if (o.fps < 1 || o.fps > kMaxFps) {
    throw RenderError("fps must be in 1.." + std::to_string(kMaxFps) +
                      ", got " + std::to_string(o.fps));
  }
}

void CheckOutputWritable(const std::filesystem::path& out) {
  TempOutput probe(out);
}

VideoStats RenderVideo(const PlantModel& plant,
                       const std::vector<PanelTrack>& tracks,
                       const VideoOptions& options,
                       const std::filesystem::path& out) {
  ValidateOptions(options);
  ValidateTracks(tracks, options);
  const auto start = std::chrono::steady_clock::now();

  KeepFreedMemory();
  // First: an unwritable folder fails before any rendering.
  TempOutput temp(out);
  VideoWriter writer(temp.temp_path(), out.string(), Encoder(options));
  PipelineSettings pipeline;
  pipeline.width = options.width;
  pipeline.height = options.height;
  pipeline.quality = options.quality;
  RenderFramesInOrder(
      plant, tracks, pipeline, [&](std::size_t, const unsigned char* bgra) {
        ThrowIfStopRequested();  // the temporary file goes with `temp`
        writer.WriteFrame(bgra);
      });
  writer.Finish();
  temp.Commit();

  VideoStats stats;
  stats.frames = writer.frames_written();
  stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  stats.encode_fps =
      stats.seconds > 0 ? static_cast<double>(stats.frames) / stats.seconds : 0;
  return stats;
}

}  // namespace rfpt::render
