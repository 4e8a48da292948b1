// Renders whole video frames: one panel per track, side by side, read back as
// BGRA.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "plant/plant.h"
#include "render/panel_renderer.h"
#include "render/panel_track.h"
#include "render/render_context.h"
#include "render/video_options.h"

namespace rfpt::render {

class FrameRenderer {
 public:
  // Creates the GL context (on the calling thread, which must also call Render)
  // and one panel per track. Panel i spans columns [i w/n, (i+1) w/n) of the n
  // panels, so the widths differ by at most one pixel. `plant` and `tracks`
  // must outlive it. Throws RenderError.
  FrameRenderer(const PlantModel& plant, const std::vector<PanelTrack>& tracks,
                int width, int height, Quality quality);

  // Draws frame `frame` of every track and reads it into `bgra`
  // (FrameBytes(width, height) bytes, video_options.h), rows bottom-up as
  // OpenGL stores them.
  void Render(std::size_t frame, unsigned char* bgra);

  int width() const { return width_; }
  int height() const { return height_; }
  // Where panel `i`'s parts are drawn, rows counted from the bottom.
  PanelLayout layout(int i) const;

 private:
  mjrRect PanelRect(int i) const;

  int width_;
  int height_;
  RenderContext context_;
  std::vector<std::unique_ptr<PanelRenderer>> panels_;
};

}  // namespace rfpt::render
