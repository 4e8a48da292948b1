// One panel of a frame: the MuJoCo scene of one controller's run and its
// overlays.
#include "render/panel_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/render_error.h"

namespace rfpt::render {
namespace {

// Arrow length: 0.025 m/N for small forces, easing to at most 1.2 m (an
// impulse's 500 N would otherwise cross the scene; the text gives the value).
constexpr double kArrowMetresPerNewton = 0.025;
constexpr double kArrowMaxLength = 1.2;  // [m]
constexpr double kArrowWidth = 0.05;     // [m]
constexpr double kArrowLift = 0.2;       // [m] above the body's centre
constexpr double kPlotWindow = 5.0;  // [s] of history in the live error plot
constexpr double kMaxDrawnPosition = 1e3;  // [m] keeps diverged runs drawable
// Axis i's colour in the error plot: the six repeat from the seventh axis on.
constexpr int kErrorColours = 6;
constexpr float kErrorColour[kErrorColours][3] = {
    {0.35f, 0.62f, 1.0f}, {1.0f, 0.58f, 0.2f}, {0.45f, 0.85f, 0.4f},
    {0.9f, 0.4f, 0.8f},   {0.95f, 0.9f, 0.3f}, {0.5f, 0.9f, 0.9f}};
constexpr float kDisturbanceColour[4] = {0.88f, 0.12f, 0.10f, 1.0f};

double Drawable(double x) {
  return std::isfinite(x) ? std::clamp(x, -kMaxDrawnPosition, kMaxDrawnPosition)
                          : 0.0;
}

int TextWidth(const mjrContext* con, const std::string& text, bool big) {
  int width = 0;
  for (const char c : text) {
    const auto i = static_cast<unsigned char>(c);
    if (i < 127) width += big ? con->charWidthBig[i] : con->charWidth[i];
  }
  return width;
}

double ArrowLength(double force) {
  return kArrowMaxLength *
         std::tanh(kArrowMetresPerNewton * force / kArrowMaxLength);
}

bool Active(const AxisVector& fd) { return (fd.array() != 0).any(); }

}  // namespace

PanelRenderer::PanelRenderer(const PlantModel& plant,
                             const mjModel* render_model,
                             const PanelTrack& track, Quality quality)
    : plant_(plant),
      model_(render_model),
      track_(track),
      data_(plant.MakeData()),
      ghost_data_(plant.MakeData()),
      figure_(std::make_unique<mjvFigure>()) {
  const mjModel* m = model_;
  dof_ = plant.dof();
  // Every sample carries one entry per axis of the plant; checked once here so
  // that drawing need not.
  for (std::size_t k = 0; k < track.frames.size(); ++k) {
    const PanelSample& s = track.frames[k];
    for (const AxisVector* v : {&s.q, &s.q_nominal, &s.e, &s.fd}) {
      if (v->size() != dof_) {
        throw RenderError(
            "track '" + track.label + "' frame " + std::to_string(k) + " has " +
            std::to_string(v->size()) + "-entry vectors; the plant has " +
            std::to_string(dof_) + " axes");
      }
    }
  }
  for (int i = 0; i < dof_; ++i) {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_qposadr[j] == plant.qpos_adr(i)) {
        joint_[i] = j;
        body_[i] = m->jnt_bodyid[j];
      }
    }
    // A scene's block for axis i: the mocap body display<i+1>, put where the
    // physics body is (which has no geom of its own).
    const std::string display = "display" + std::to_string(i + 1);
    const int b = mj_name2id(m, mjOBJ_BODY, display.c_str());
    display_mocap_[i] = b >= 0 ? m->body_mocapid[b] : -1;
  }

  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, m->ngeom + 16);  // room for the arrows too
  scene_.flags[mjRND_SHADOW] = quality == Quality::kHigh ? 1 : 0;
  // Reflections stay off in both qualities: the issue asks high quality for
  // antialiasing and shadows, and reflections cost llvmpipe another pass.
  scene_.flags[mjRND_REFLECTION] = 0;

  mjv_defaultCamera(&camera_);
  const int side = mj_name2id(m, mjOBJ_CAMERA, "side");
  if (side >= 0) {
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = side;
  } else {
    // A model without the shipped camera still renders, from a default view.
    mjv_defaultFreeCamera(m, &camera_);
  }

  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  // Fixed ranges: a start-up transient must not rescale the plot.
  f.flg_extend = 0;
  f.flg_legend = 1;
  f.flg_ticklabel[0] = 1;
  f.flg_ticklabel[1] = 1;
  f.gridsize[0] = 6;
  f.gridsize[1] = 5;
  f.linewidth = 2.0f;
  f.gridwidth = 1.0f;
  const float figure_rgba[4] = {0.10f, 0.10f, 0.12f, 1.0f};
  const float pane_rgba[4] = {0.15f, 0.15f, 0.18f, 1.0f};
  const float legend_rgba[4] = {0.0f, 0.0f, 0.0f, 0.4f};
  std::copy(figure_rgba, figure_rgba + 4, f.figurergba);
  std::copy(pane_rgba, pane_rgba + 4, f.panergba);
  std::copy(legend_rgba, legend_rgba + 4, f.legendrgba);
  const float grid_rgb[3] = {0.32f, 0.32f, 0.36f};
  std::copy(grid_rgb, grid_rgb + 3, f.gridrgb);
  // |e| on a log scale that every panel shares (ShareErrorScale): errors that
  // differ by orders of magnitude between controllers stay comparable.
  std::snprintf(f.title, sizeof(f.title),
                "|e| = |qN - q| [%s], log scale, same in every panel",
                plant.axes()[0].unit.c_str());
  f.gridsize[1] = kErrorPlotDecades + 1;  // a line per decade
  std::snprintf(f.xformat, sizeof(f.xformat), "%%.1f");
  std::snprintf(f.yformat, sizeof(f.yformat), "1e%%.0f");
  std::snprintf(f.minwidth, sizeof(f.minwidth), "1e-00");
  for (int i = 0; i < dof_; ++i) {
    const float* rgb = kErrorColour[i % kErrorColours];
    std::copy(rgb, rgb + 3, f.linergb[i]);
    std::snprintf(f.linename[i], sizeof(f.linename[i]), "|e%d|", i + 1);
  }
  MeasureTrack();
}

// The camera never moves, so what it must show is measured once, at the
// model's reference pose, with room above each body for its arrow.
void PanelRenderer::MeasureTrack() {
  Pose(PanelSample(dof_));
  mjv_updateScene(model_, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  std::vector<std::array<double, 3>> arrows;
  for (int i = 0; i < dof_; ++i) {
    const mjtNum* p = data_->xpos + 3 * body_[i];
    for (const double dz : {-2 * kArrowWidth, 2 * kArrowWidth}) {
      arrows.push_back({p[0], p[1], p[2] + kArrowLift + dz});
    }
  }
  track_view_ = MeasureView(
      scene_, mjv_averageCamera(scene_.camera, scene_.camera + 1), arrows);
}

PanelLayout PanelRenderer::Layout(mjrRect panel, const mjrContext* con) const {
  const int h = panel.height;
  const int pad = std::max(2, con->charHeight / 4);
  const int title_h = std::min(con->charHeightBig + 2 * pad, h / 6);
  // The scene as tall as the track needs at this width (at most 45 %).
  const double aspect = track_view_.valid() ? track_view_.aspect() : 2.0;
  const int scene_h =
      std::clamp(static_cast<int>(std::lround(panel.width / aspect)), 1,
                 std::max(1, h * 45 / 100));
  // t, one line per axis and Fd in mjr_overlay text (5 pixels apart), if
  // the plot keeps 30 %.
  const int text_h = (dof_ + 2) * (con->charHeight + 5) + 5 + pad;
  const int info_h =
      std::clamp(text_h, 0, std::max(0, h - title_h - scene_h - h * 30 / 100));
  const int plot_h = std::max(1, h - title_h - info_h - scene_h);
  const int top = panel.bottom + h;
  PanelLayout l;
  l.title = {panel.left, top - title_h, panel.width, title_h};
  l.info = {panel.left, top - title_h - info_h, panel.width, info_h};
  l.scene = {panel.left, top - title_h - info_h - scene_h, panel.width,
             scene_h};
  l.plot = {panel.left, panel.bottom, panel.width, plot_h};
  return l;
}

PanelRenderer::~PanelRenderer() { mjv_freeScene(&scene_); }

void PanelRenderer::Pose(const PanelSample& s) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  mjData* ghost = ghost_data_.get();
  bool any_ghost = false;
  for (int i = 0; i < dof_; ++i) {
    d->qpos[plant_.qpos_adr(i)] = Drawable(s.q(i));
    ghost->qpos[plant_.qpos_adr(i)] = Drawable(s.q_nominal(i));
    any_ghost |= plant_.ghost_mocap(i) >= 0;
  }
  // Positions only: no dynamics, so no callbacks. mj_camlight places the fixed
  // camera and the lights, which mj_kinematics alone leaves unset.
  mj_kinematics(m, d);
  // Each ghost<i> goes where axis i's body is when the plant stands on the
  // nominal trajectory: a block beside its rail, a link of an arm.
  if (any_ghost) mj_kinematics(m, ghost);
  bool moved = false;
  for (int i = 0; i < dof_; ++i) {
    const int b = body_[i];
    if (const int mocap = plant_.ghost_mocap(i); mocap >= 0) {
      std::copy(ghost->xpos + 3 * b, ghost->xpos + 3 * b + 3,
                d->mocap_pos + 3 * mocap);
      std::copy(ghost->xquat + 4 * b, ghost->xquat + 4 * b + 4,
                d->mocap_quat + 4 * mocap);
      moved = true;
    }
    if (const int mocap = display_mocap_[i]; mocap >= 0) {
      std::copy(d->xpos + 3 * b, d->xpos + 3 * b + 3, d->mocap_pos + 3 * mocap);
      std::copy(d->xquat + 4 * b, d->xquat + 4 * b + 4,
                d->mocap_quat + 4 * mocap);
      moved = true;
    }
  }
  if (moved) mj_kinematics(m, d);  // the mocap bodies where they now are
  mj_camlight(m, d);
}

void PanelRenderer::UpdateScene(const PanelSample& s, const mjrRect& viewport) {
  mjv_updateScene(model_, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);

  // The model's camera, from where it stands, but with the frustum narrowed to
  // the track: no empty sky above it or floor below, which would cost llvmpipe
  // fill (four samples per pixel in high quality) for nothing.
  const double aspect = static_cast<double>(viewport.width) / viewport.height;
  for (mjvGLCamera& cam : scene_.camera) FitFrustum(track_view_, aspect, &cam);
  AddDisturbanceArrows(s);
}

void PanelRenderer::AddDisturbanceArrows(const PanelSample& s) {
  const mjModel* m = model_;
  const mjData* d = data_.get();
  for (int i = 0; i < dof_; ++i) {
    const double fd = s.fd(i);
    if (fd == 0 || !std::isfinite(fd) || scene_.ngeom >= scene_.maxgeom)
      continue;
    const int b = body_[i];
    double from[3], dir[3];
    if (m->jnt_type[joint_[i]] == mjJNT_HINGE) {
      // A torque: an arrow at the link's centre of mass, along the way the
      // torque turns it (the hinge axis × the lever from the joint).
      const mjtNum* axis = d->xaxis + 3 * joint_[i];
      const mjtNum* anchor = d->xanchor + 3 * joint_[i];
      const mjtNum* com = d->xipos + 3 * b;
      mjtNum lever[3];
      mju_sub3(lever, com, anchor);
      mju_cross(dir, axis, lever);
      if (mju_normalize3(dir) < mjMINVAL) continue;
      mju_copy3(from, com);
    } else {
      // A force along the rail, above the body.
      mju_copy3(dir, d->xaxis + 3 * joint_[i]);
      mju_copy3(from, d->xpos + 3 * b);
      from[2] += kArrowLift;
    }
    const double length = ArrowLength(fd);
    mjvGeom* g = scene_.geoms + scene_.ngeom++;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr,
                 kDisturbanceColour);
    mjv_makeConnector(g, mjGEOM_ARROW, kArrowWidth, from[0], from[1], from[2],
                      from[0] + length * dir[0], from[1] + length * dir[1],
                      from[2] + length * dir[2]);
    g->category = mjCAT_DECOR;
  }
}

void PanelRenderer::DrawText(const PanelSample& s, const PanelLayout& layout,
                             const mjrContext* con) {
  mjr_label(layout.title, mjFONT_BIG, track_.label.c_str(), 0.07f, 0.07f, 0.09f,
            1.0f, 1.0f, 1.0f, 1.0f, con);

  const auto axes = plant_.axes();
  std::string names = "t";
  char values[64];
  std::snprintf(values, sizeof(values), "%.2f s", s.t);
  std::string value_text = values;
  for (int i = 0; i < dof_; ++i) {
    names += "\n|e" + std::to_string(i + 1) + "|";
    std::snprintf(values, sizeof(values), "\n%.2e %s", std::fabs(s.e(i)),
                  axes[i].unit.c_str());
    value_text += values;
  }
  if (Active(s.fd)) {
    names += "\nFd";
    value_text += "\n";
    for (int i = 0; i < dof_; ++i) {
      std::snprintf(values, sizeof(values), "%s%.1f", i > 0 ? ", " : "",
                    s.fd(i));
      value_text += values;
    }
    value_text += " " + axes[0].force_unit;
  }
  // The text starts in the info band and, in a small frame, runs on over the
  // scene's top.
  mjr_rectangle(layout.info, 0.05f, 0.05f, 0.06f, 1.0f);
  const mjrRect text_area = {layout.scene.left, layout.scene.bottom,
                             layout.scene.width,
                             layout.scene.height + layout.info.height};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, text_area, names.c_str(),
              value_text.c_str(), con);

  if (Active(s.fd)) {
    const std::string text = "DISTURBANCE";
    const int pad = con->charHeight / 2;
    const int w = TextWidth(con, text, false) + 2 * pad;
    const int h = con->charHeight + pad;
    const mjrRect box = {text_area.left + text_area.width - w - pad,
                         text_area.bottom + text_area.height - h - pad, w, h};
    mjr_label(box, mjFONT_NORMAL, text.c_str(), kDisturbanceColour[0],
              kDisturbanceColour[1], kDisturbanceColour[2], 0.9f, 1.0f, 1.0f,
              1.0f, con);
  }
}

void PanelRenderer::DrawPlot(std::size_t frame, const mjrRect& plot,
                             const mjrContext* con) {
  mjvFigure& f = *figure_;
  const std::vector<PanelSample>& frames = track_.frames;
  const double t0 = frames.front().t;
  const double now = frames[frame].t;
  const double lo = std::max(t0, now - kPlotWindow);
  const double top = std::round(std::log10(track_.error_top));
  const double bottom = top - kErrorPlotDecades;
  f.range[0][0] = static_cast<float>(lo);
  f.range[0][1] = static_cast<float>(lo + kPlotWindow);
  f.range[1][0] = static_cast<float>(bottom);
  f.range[1][1] = static_cast<float>(top);

  // The frames inside the window, thinned to MuJoCo's per-line point limit.
  std::size_t first = frame;
  while (first > 0 && frames[first - 1].t >= lo) --first;
  const std::size_t count = frame - first + 1;
  const std::size_t stride = (count + mjMAXLINEPNT - 1) / mjMAXLINEPNT;
  for (int i = 0; i < dof_; ++i) {
    int n = 0;
    for (std::size_t k = first; k <= frame; k += stride) {
      // log10 |e|, clamped: an error beyond the range (a diverged run's
      // included) runs along the top edge, zero along the bottom.
      const double e = std::fabs(frames[k].e(i));
      const double y =
          std::isfinite(e) ? std::clamp(std::log10(e), bottom, top) : top;
      f.linedata[i][2 * n] = static_cast<float>(frames[k].t);
      f.linedata[i][2 * n + 1] = static_cast<float>(y);
      ++n;
    }
    f.linepnt[i] = n;
  }
  mjr_figure(plot, &f, con);
}

void PanelRenderer::DrawScene(std::size_t frame, mjrRect panel,
                              const mjrContext* con) {
  const PanelSample& s = track_.frames[frame];
  const PanelLayout layout = Layout(panel, con);
  Pose(s);
  UpdateScene(s, layout.scene);
  mjr_render(layout.scene, &scene_, con);
}

void PanelRenderer::DrawOverlay(std::size_t frame, mjrRect panel,
                                const mjrContext* con) {
  const PanelLayout layout = Layout(panel, con);
  DrawText(track_.frames[frame], layout, con);
  DrawPlot(frame, layout.plot, con);
  if (panel.left > 0) {
    const mjrRect divider = {panel.left, panel.bottom, 2, panel.height};
    mjr_rectangle(divider, 0.0f, 0.0f, 0.0f, 1.0f);
  }
}

}  // namespace rfpt::render
