// Draws one panel of a video frame: the MuJoCo scene of one controller's run,
// its label and numbers, a live tracking-error plot and the disturbance marker.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <memory>

#include "plant/plant.h"
#include "render/panel_track.h"
#include "render/video_options.h"
#include "render/view_fit.h"

namespace rfpt::render {

// Where the parts of a panel go, top to bottom, in offscreen-buffer pixels
// (origin bottom left).
struct PanelLayout {
  mjrRect title;  // controller name
  mjrRect info;   // time, |e1|, |e2|, the disturbance label
  mjrRect scene;  // the 3D view, as tall as the track needs
  mjrRect plot;   // the error plot
};

class PanelRenderer {
 public:
  // `render_model` is the RenderContext's model copy; `plant` supplies the
  // joint and ghost addresses. Both, and `track`, must outlive the renderer.
  PanelRenderer(const PlantModel& plant, const mjModel* render_model,
                const PanelTrack& track, Quality quality);
  ~PanelRenderer();
  PanelRenderer(const PanelRenderer&) = delete;
  PanelRenderer& operator=(const PanelRenderer&) = delete;

  // The layout of `panel`: the scene gets the height at which the track fills
  // its width, the title and text what they need, the plot the rest.
  PanelLayout Layout(mjrRect panel, const mjrContext* con) const;

  // Draws frame `frame` of the track into `panel` of the bound framebuffer, in
  // two passes: the 3D scene, then (after RenderContext::BindOverlay) the text
  // and plot.
  void DrawScene(std::size_t frame, mjrRect panel, const mjrContext* con);
  void DrawOverlay(std::size_t frame, mjrRect panel, const mjrContext* con);

 private:
  void Pose(const PanelSample& s);
  void MeasureTrack();
  void UpdateScene(const PanelSample& s, const mjrRect& viewport);
  void AddDisturbanceArrows(const PanelSample& s);
  void DrawText(const PanelSample& s, const PanelLayout& layout,
                const mjrContext* con);
  void DrawPlot(std::size_t frame, const mjrRect& plot, const mjrContext* con);

  const PlantModel& plant_;
  const mjModel* model_;
  const PanelTrack& track_;
  MjDataPtr data_;
  MjDataPtr ghost_data_;  // the plant posed on the nominal trajectory
  int dof_ = 0;
  std::array<int, kMaxAxes> joint_{};  // axis i's joint
  std::array<int, kMaxAxes> body_{};   // the bodies the joints move
  std::array<int, kMaxAxes>
      display_mocap_{};  // a scene's blocks for them (mocap ids), -1 if absent
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  ViewWindow track_view_;  // what the camera must show; the camera is fixed
  std::unique_ptr<mjvFigure> figure_;  // ~800 kB: heap, not stack
};

}  // namespace rfpt::render
