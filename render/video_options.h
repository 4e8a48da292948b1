// Size, rate and quality of a rendered video.
#pragma once

#include <cstddef>

namespace rfpt::render {

// kDraft: no antialiasing or shadows (fast previews).
// kHigh: 4x offscreen multisampling and shadows. Reflections are off in both.
enum class Quality { kDraft, kHigh };

// A frame passes from the renderer to the encoder as 8-bit B, G, R, A per
// pixel, rows bottom-up: llvmpipe's own framebuffer layout, so glReadPixels is
// a plain copy (RGB would cost a conversion per pixel; BGRA took a draft
// video's CPU time down by about 8 %, and swscale reads either).
inline constexpr int kBytesPerPixel = 4;
inline std::size_t FrameBytes(int width, int height) {
  return static_cast<std::size_t>(kBytesPerPixel) *
         static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

struct VideoOptions {
  int width = 1920;  // pixels, even; split evenly into one panel per track
  int height = 720;  // pixels, even
  int fps = 30;      // frames per second of simulated time, 1..240
  Quality quality = Quality::kHigh;
};

}  // namespace rfpt::render
