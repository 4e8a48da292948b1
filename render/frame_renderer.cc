// Whole video frames: one panel per track side by side, read back from GL.
#include "render/frame_renderer.h"

#include <string>

#include "plant/mujoco_errors.h"
#include "render/render_error.h"

namespace rfpt::render {

FrameRenderer::FrameRenderer(const PlantModel& plant,
                             const std::vector<PanelTrack>& tracks, int width,
                             int height, Quality quality)
    : width_(width),
      height_(height),
      context_(plant.model(), width, height, quality) {
  try {
    for (const PanelTrack& track : tracks) {
      panels_.push_back(std::make_unique<PanelRenderer>(plant, context_.model(),
                                                        track, quality));
    }
  } catch (const MujocoError& e) {
    throw RenderError(std::string("cannot set up the scene: ") + e.what());
  } catch (const ModelError& e) {
    throw RenderError(std::string("cannot set up the scene: ") + e.what());
  }
}

mjrRect FrameRenderer::PanelRect(int i) const {
  const int n = static_cast<int>(panels_.size());
  const int left = i * width_ / n;
  return mjrRect{left, 0, (i + 1) * width_ / n - left, height_};
}

PanelLayout FrameRenderer::layout(int i) const {
  return panels_[i]->Layout(PanelRect(i), context_.con());
}

void FrameRenderer::Render(std::size_t frame, unsigned char* bgra) {
  try {
    const int n = static_cast<int>(panels_.size());
    std::vector<mjrRect> scenes(n);
    for (int i = 0; i < n; ++i) scenes[i] = layout(i).scene;
    context_.BindScene();
    for (int i = 0; i < n; ++i) {
      panels_[i]->DrawScene(frame, PanelRect(i), context_.con());
    }
    context_.BindOverlay(scenes);
    for (int i = 0; i < n; ++i) {
      panels_[i]->DrawOverlay(frame, PanelRect(i), context_.con());
    }
    context_.ReadPixels(bgra);
  } catch (const MujocoError& e) {
    throw RenderError(std::string("cannot render frame ") +
                      std::to_string(frame) + ": " + e.what());
  }
}

}  // namespace rfpt::render
