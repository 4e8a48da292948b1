// Size, rate and quality of a rendered video.
#pragma once

namespace rfpt::render {

// kDraft: no antialiasing, shadows or reflections (fast previews).
// kHigh: 4x offscreen multisampling, shadows and reflections.
enum class Quality { kDraft, kHigh };

struct VideoOptions {
  int width = 1920;  // pixels, even; split evenly into one panel per track
  int height = 720;  // pixels, even
  int fps = 30;      // frames per second of simulated time, 1..240
  Quality quality = Quality::kHigh;
};

}  // namespace rfpt::render
