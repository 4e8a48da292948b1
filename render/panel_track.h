// What one panel of a video shows: a run, sampled once per video frame.
#pragma once

#include <string>
#include <vector>

#include "plant/types.h"

namespace rfpt::render {

// One video frame of one panel, in SI units.
struct PanelSample {
  double t = 0;           // simulated time [s]
  Vec2 q = Vec2::Zero();  // realised positions [m] (the oscillator bodies)
  Vec2 q_nominal = Vec2::Zero();  // nominal qN [m] (the ghost mocap bodies)
  Vec2 e = Vec2::Zero();          // tracking error qN - q [m]
  Vec2 fd = Vec2::Zero();  // disturbance force [N]; nonzero = window active
};

struct PanelTrack {
  std::string label;  // controller name shown in the panel
  std::vector<PanelSample>
      frames;                 // one per video frame, same count in every track
  double error_range = 1e-3;  // fixed y half-range of the live error plot [m]
};

}  // namespace rfpt::render
