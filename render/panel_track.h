// What one panel of a video shows: a run, sampled once per video frame.
#pragma once

#include <string>
#include <vector>

#include "core/axes.h"

namespace rfpt::render {

// One video frame of one panel, in SI units.
struct PanelSample {
  PanelSample() = default;
  // All vectors at zero for a plant of `axes` axes.
  explicit PanelSample(int axes)
      : q(AxisVector::Zero(axes)),
        q_nominal(AxisVector::Zero(axes)),
        e(AxisVector::Zero(axes)),
        fd(AxisVector::Zero(axes)) {}

  double t = 0;  // simulated time [s]
  // One entry per axis of the plant (the same count in every sample).
  AxisVector q;          // realised positions (the plant's bodies)
  AxisVector q_nominal;  // nominal qN (the ghost mocap bodies)
  AxisVector e;          // tracking error qN - q
  AxisVector fd;         // disturbance force; nonzero = window active
};

// Decades of |e| the live error plot shows below PanelTrack::error_top.
inline constexpr int kErrorPlotDecades = 6;

struct PanelTrack {
  std::string label;  // controller name shown in the panel
  std::vector<PanelSample>
      frames;  // one per video frame, same count in every track
  // The top of the live log |e| plot [m], a power of ten; the plot spans
  // kErrorPlotDecades below it. ShareErrorScale gives every panel the same.
  double error_top = 1e-2;
};

}  // namespace rfpt::render
