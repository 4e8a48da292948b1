// The MuJoCo plant of eq. 1 for N oscillators: `coupled_vdp` (the paper's
// pair, method §1) and `vdp_chain3` (method §8.1). One slide joint and one
// motor per oscillator; the masses are the bodies' inertial masses and the
// other parameters <custom><numeric> entries osc<i>_damping_mu, …, so the
// model file states each true value once.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plant/plant.h"
#include "plants/vdp/eq1_oracle.h"

namespace rfpt {

// What a named van der Pol plant is, independently of its model file: the
// method's table of true values (the P0 oracle's parameters), the initial
// model, and the open-loop force of its P0 run.
struct VdpReference {
  std::vector<Eq1Oscillator> truth;    // method §1 / §8.1, true
  std::vector<Eq1Oscillator> initial;  // the initial model Θ̂_0
  std::vector<double> check_q0;        // P0's initial positions [m]
  // P0's force on axis i: amplitude · sin(omega t) or · cos(omega t).
  struct Force {
    double amplitude, omega;
    bool cosine;
  };
  std::vector<Force> check_force;
};

const VdpReference& CoupledVdpReference();
const VdpReference& VdpChain3Reference();

// Builds the plant of `n` oscillators from a compiled model; throws
// ModelError naming `path` and the problem.
std::shared_ptr<const PlantModel> LoadVdpPlant(
    std::string type_name, int n, const VdpReference& reference,
    MjModelPtr model, const std::filesystem::path& path);

inline constexpr double kVdpPlantCheckTolerance = 1e-9;  // [m], P0

}  // namespace rfpt
