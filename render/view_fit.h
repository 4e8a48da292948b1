// Framing the model's camera to a panel: which part of the camera's view holds
// the track, and a frustum that shows just that part in a given viewport.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace rfpt::render {

// A region of a camera's view as slopes (offset / depth) along the camera's
// right and up axes: the tangents of the angles off its axis.
struct ViewWindow {
  double x_lo = 0, x_hi = 0;
  double y_lo = 0, y_hi = 0;
  bool valid() const { return x_lo < x_hi && y_lo < y_hi; }
  double aspect() const { return (x_hi - x_lo) / (y_hi - y_lo); }
};

// What `cam` must show of `scn`: across, the static geoms other than planes
// (the rails and the wall: the track); up and down, every geom and the
// `extra` world points (room for the disturbance arrows). Geoms count by the
// corners of their bounding boxes. A small margin is included.
ViewWindow MeasureView(const mjvScene& scn, const mjvGLCamera& cam,
                       const std::vector<std::array<double, 3>>& extra);

// Sets the frustum of `cam` (not its pose) so that `window` fills a viewport
// of `aspect` (width / height) in one direction and is centred in the other.
void FitFrustum(const ViewWindow& window, double aspect, mjvGLCamera* cam);

}  // namespace rfpt::render
