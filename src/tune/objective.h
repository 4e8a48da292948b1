// A tuning's objective (method §10.2): a scalar per run, averaged over the
// training replicates of every training scenario. `rms_e` is method §11's
// (a diverged run counts as 1 m); `lqr` weighs tracking against effort,
// ise/T + ρ · effort/T, and counts a diverged run as 1e3 × the objective of
// the scenario's default gains on the same replicate, so that diverging is
// always worse than any finished run.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/evaluate.h"

namespace rfpt {

// Method §11: under `rms_e`, a diverged run counts as this rms_e (m).
inline constexpr double kDivergedObjective = 1.0;
// Method §10.2: under `lqr`, a diverged run counts as this multiple of the
// default gains' objective on the same replicate.
inline constexpr double kDivergedFactor = 1e3;

class ObjectiveError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Objective {
  enum class Kind { kRmsE, kLqr };
  Kind kind = Kind::kRmsE;
  double rho = 0;  // m²/N², lqr only

  // "rms_e" or "lqr"; "lqr": ρ must be finite and ≥ 0 (ObjectiveError).
  static Objective Named(const std::string& name, double rho);

  bool needs_defaults() const { return kind == Kind::kLqr; }
  std::string name() const;
  // The formula, in words a report can print, ρ included.
  std::string Formula() const;
  // How a diverged run counts, for the reports.
  std::string DivergedRule() const;

  // The objective of one finished run of `duration` seconds (outcome not
  // diverged): rms_e, or ise/T + ρ · effort/T.
  double OfFinishedRun(const RunOutcome& outcome, double duration) const;
};

// The objective of each run of `outcomes` (runs of `duration` seconds), in
// their order. `defaults` are the outcomes of the same runs with the
// scenario's default gains (one per run, same order; only read for lqr, may
// be empty for rms_e). A diverged run counts as Objective::DivergedRule says;
// under lqr, when the default run of that replicate diverged too, the base
// is the mean default objective of `defaults`' finished runs, and when none
// finished the penalty is undefined: ObjectiveError naming `what`.
std::vector<double> ObjectiveValues(const Objective& objective,
                                    std::span<const RunOutcome> outcomes,
                                    std::span<const RunOutcome> defaults,
                                    double duration, const std::string& what);

}  // namespace rfpt
