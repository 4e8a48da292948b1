// Test oracle: what an MP4 file holds, read back with libavformat and
// libavcodec.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rfpt::render::testing {

struct VideoProbe {
  std::string codec;    // e.g. "h264"
  std::string pix_fmt;  // e.g. "yuv420p"
  int width = 0;
  int height = 0;
  long decoded_frames = 0;        // frames the decoder produced
  long stream_frames = 0;         // the stream's own frame count (nb_frames)
  double duration = 0;            // container duration [s]
  double fps = 0;                 // average frame rate of the stream
  bool moov_before_mdat = false;  // +faststart: index before the media data
  std::vector<std::uint8_t>
      luma;  // Y plane of frame `luma_frame`, width*height, top-down
  // Its chroma planes (yuv420p: (width/2)*(height/2) each, top-down): Cb and
  // Cr, 128 for grey.
  std::vector<std::uint8_t> cb, cr;
};

// Decodes every frame of `file`; keeps the planes of frame `luma_frame`.
// Throws std::runtime_error naming the file when it cannot be read.
VideoProbe ProbeVideo(const std::filesystem::path& file, long luma_frame = 0);

}  // namespace rfpt::render::testing
