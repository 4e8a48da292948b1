// method §7: the paper's claims as numbers (C1–C7) and the plant check (P0).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "experiment/batch.h"
#include "plant/plant.h"

namespace rfpt {

struct ClaimCheck {
  std::string id;         // "P0", "C1", …
  std::string paper;      // the paper's figure or equation
  std::string check;      // what is checked, in words
  std::string measured;   // the measured values
  std::string threshold;  // the threshold they are held to
  bool pass = false;
};

// The episodes C1–C7 need: (controller, nominal or disturbed) pairs.
std::vector<RunSpec> ValidationRuns(const Scenario& nominal,
                                    const Scenario& disturbed);

// Evaluates C1–C7 on the results of ValidationRuns (in its order) and P0 on
// `plant_check`. `initial_theta_err` is ‖Θ̂_0 − Θ_true‖ (18.581 for the method's
// values).
std::vector<ClaimCheck> EvaluateClaims(
    const std::vector<EpisodeResult>& results,
    std::span<const PlantCheckResult> plant_check, double plant_check_duration,
    double initial_theta_err);

std::string ValidationJson(const std::vector<ClaimCheck>& checks);
std::string ValidationTable(const std::vector<ClaimCheck>& checks,
                            bool markdown);

}  // namespace rfpt
