// The fair tuner's search (method §11): a derivative-free global optimiser
// from NLopt over a controller's tunable gains, each within its declared
// interval and on its declared scale, with a fixed seed and exactly the budget
// of objective evaluations it is given.
//
// The objective is any function of the gains, so that the search can be
// checked on functions with a known optimum; the tuning of a controller plugs
// in the mean rms_e of its training runs (src/cli/tune_command.cc).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfpt {

// One searched gain: lo < hi, both finite; on a log scale both nonzero and of
// one sign (the search runs over log|v| with that sign kept).
struct TuneDimension {
  std::string name;
  double lo = 0;
  double hi = 0;
  bool log_scale = false;
  double start =
      0;  // the first point tried (e.g. the default), within [lo, hi]
};

struct TuneSettings {
  int budget = 60;         // objective evaluations, exactly
  std::uint64_t seed = 0;  // of NLopt's random numbers
};

struct TuneEvaluation {
  std::vector<double> gains;  // in the dimensions' order and units
  double objective = 0;
};

struct TuneResult {
  std::vector<TuneEvaluation> evaluations;  // in the order they were made
  std::vector<double> best_so_far;          // after each evaluation
  size_t best = 0;                          // index of the best evaluation
  int restarts = 0;  // times the optimiser stopped early and was restarted
};

// A bad dimension or budget; the message names it.
class TuneError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws TuneError when a dimension or the budget is invalid.
void CheckTuneProblem(std::span<const TuneDimension> dims,
                      const TuneSettings& settings);

// Minimises `objective` over the box with NLopt's CRS2 (controlled random
// search with local mutation, GN_CRS2_LM) in the unit cube that maps to the
// dimensions. `objective` is called exactly settings.budget times, always
// with gains inside their intervals; a non-finite value counts as +inf. When
// CRS2 stops before the budget is spent, it is restarted from the best point
// with the next seed. An exception from `objective` stops the search and is
// rethrown.
TuneResult Tune(
    std::span<const TuneDimension> dims, const TuneSettings& settings,
    const std::function<double(const std::vector<double>&)>& objective);

// The gain at unit-cube coordinate u ∈ [0, 1] of `dim`, and back.
double GainAt(const TuneDimension& dim, double u);
double UnitOf(const TuneDimension& dim, double gain);

}  // namespace rfpt
