// The minimal closed loop: controller X on the MuJoCo plant for T seconds from
// SPEC §3's initial state, with or without SPEC §4's disturbance.
#pragma once

#include <string_view>
#include <vector>

#include "sim/episode.h"

namespace rfpt {

struct ClosedLoopRun {
  EpisodeResult result;
  Theta theta_end;
  std::vector<double> time;  // t_n of every `record_every`-th cycle [s]
  std::vector<Vec2> error;   // e_n at those cycles [m]
};

ClosedLoopRun RunClosedLoop(std::shared_ptr<const PlantModel> plant,
                            std::string_view controller, double duration,
                            bool disturbed, int record_every = 10,
                            const ControllerGains& gains = {});

}  // namespace rfpt
