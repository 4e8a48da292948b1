// Framing the model's camera to a panel so that the plant fills it.
#include "render/view_fit.h"

#include <algorithm>
#include <limits>

namespace rfpt::render {
namespace {

constexpr double kMargin = 0.05;  // of the window's size, on each side

struct Axes {
  double pos[3], right[3], up[3], forward[3];
  double near;
};

Axes AxesOf(const mjvGLCamera& cam) {
  Axes a{};
  for (int k = 0; k < 3; ++k) {
    a.pos[k] = cam.pos[k];
    a.forward[k] = cam.forward[k];
    a.up[k] = cam.up[k];
  }
  // OpenGL's camera convention: right = forward x up.
  a.right[0] = a.forward[1] * a.up[2] - a.forward[2] * a.up[1];
  a.right[1] = a.forward[2] * a.up[0] - a.forward[0] * a.up[2];
  a.right[2] = a.forward[0] * a.up[1] - a.forward[1] * a.up[0];
  a.near = cam.frustum_near;
  return a;
}

double Dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

class Extent {
 public:
  explicit Extent(const Axes& axes) : axes_(axes) {}

  // Adds a world point; points behind the near plane cannot be shown anyway.
  void Add(const double p[3], bool across) {
    const double v[3] = {p[0] - axes_.pos[0], p[1] - axes_.pos[1],
                         p[2] - axes_.pos[2]};
    const double depth = Dot(v, axes_.forward);
    if (depth <= axes_.near) return;
    const double y = Dot(v, axes_.up) / depth;
    w_.y_lo = std::min(w_.y_lo, y);
    w_.y_hi = std::max(w_.y_hi, y);
    if (!across) return;
    const double x = Dot(v, axes_.right) / depth;
    w_.x_lo = std::min(w_.x_lo, x);
    w_.x_hi = std::max(w_.x_hi, x);
  }

  // The corners of the geom's bounding box in its own frame.
  void AddGeom(const mjvGeom& g, bool across) {
    // mjvGeom sizes are the renderer's half-sizes along the geom's axes,
    // except that a plane's third is its grid spacing and a capsule's caps
    // reach one radius beyond its third.
    double h[3] = {g.size[0], g.size[1], g.size[2]};
    if (g.type == mjGEOM_PLANE) {
      if (h[0] <= 0 || h[1] <= 0) return;  // an infinite plane
      h[2] = 0;
    } else if (g.type == mjGEOM_CAPSULE) {
      h[2] += h[0];
    }
    for (int corner = 0; corner < 8; ++corner) {
      const double s[3] = {corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0,
                           corner & 4 ? 1.0 : -1.0};
      double p[3];
      for (int r = 0; r < 3; ++r) {
        p[r] = g.pos[r];
        for (int c = 0; c < 3; ++c) p[r] += g.mat[3 * r + c] * s[c] * h[c];
      }
      Add(p, across);
    }
  }

  ViewWindow window() const { return w_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Axes axes_;
  ViewWindow w_{kInf, -kInf, kInf, -kInf};
};

}  // namespace

ViewWindow MeasureView(const mjvScene& scn, const mjvGLCamera& cam,
                       const std::vector<std::array<double, 3>>& extra) {
  Extent extent(AxesOf(cam));
  bool any_track = false;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    const bool track = g.category == mjCAT_STATIC && g.type != mjGEOM_PLANE;
    any_track |= track;
    extent.AddGeom(g, track);
  }
  // A model without static geoms: frame everything but planes instead.
  if (!any_track) {
    for (int i = 0; i < scn.ngeom; ++i) {
      if (scn.geoms[i].type != mjGEOM_PLANE) extent.AddGeom(scn.geoms[i], true);
    }
  }
  for (const auto& p : extra) extent.Add(p.data(), false);

  ViewWindow w = extent.window();
  if (!w.valid()) return w;
  const double mx = kMargin * (w.x_hi - w.x_lo);
  const double my = kMargin * (w.y_hi - w.y_lo);
  return {w.x_lo - mx, w.x_hi + mx, w.y_lo - my, w.y_hi + my};
}

void FitFrustum(const ViewWindow& w, double aspect, mjvGLCamera* cam) {
  if (!w.valid() || !(aspect > 0)) return;
  const double cx = 0.5 * (w.x_lo + w.x_hi);
  const double cy = 0.5 * (w.y_lo + w.y_hi);
  // Vertical half-extent: the window's own, or more if the viewport is too
  // narrow for the window's width.
  const double half =
      std::max(0.5 * (w.y_hi - w.y_lo), 0.5 * (w.x_hi - w.x_lo) / aspect);
  const double n = cam->frustum_near;
  cam->frustum_center = static_cast<float>(n * cx);
  cam->frustum_bottom = static_cast<float>(n * (cy - half));
  cam->frustum_top = static_cast<float>(n * (cy + half));
}

}  // namespace rfpt::render
