// The fair tuner's search: NLopt's CRS2 over a controller's tunable gains.
#include "tune/tuner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

namespace rfpt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What NLopt's callback needs: the problem, the budget left and the record.
struct SearchState {
  std::span<const TuneDimension> dims;
  const std::function<double(const std::vector<double>&)>* objective;
  int budget;
  TuneResult* result;
  std::exception_ptr failure;
};

double CubeObjective(const std::vector<double>& u, std::vector<double>& grad,
                     void* data) {
  (void)grad;  // derivative-free: NLopt asks for none
  auto& s = *static_cast<SearchState*>(data);
  // Never one evaluation beyond the budget or after a failure (NLopt notices
  // a forced stop only between its steps, e.g. after CRS2's whole initial
  // population).
  if (s.failure || static_cast<int>(s.result->evaluations.size()) >= s.budget) {
    throw nlopt::forced_stop();
  }
  TuneEvaluation e;
  e.gains.resize(s.dims.size());
  for (size_t i = 0; i < s.dims.size(); ++i)
    e.gains[i] = GainAt(s.dims[i], std::clamp(u[i], 0.0, 1.0));
  try {
    e.objective = (*s.objective)(e.gains);
  } catch (...) {
    s.failure = std::current_exception();
    throw nlopt::forced_stop();
  }
  if (!std::isfinite(e.objective)) e.objective = kInf;
  TuneResult& r = *s.result;
  r.evaluations.push_back(e);
  if (r.evaluations.size() == 1 ||
      e.objective < r.evaluations[r.best].objective) {
    r.best = r.evaluations.size() - 1;
  }
  r.best_so_far.push_back(r.evaluations[r.best].objective);
  return e.objective;
}

}  // namespace

double GainAt(const TuneDimension& dim, double u) {
  if (!dim.log_scale) return dim.lo + u * (dim.hi - dim.lo);
  const double sign = dim.lo < 0 ? -1.0 : 1.0;
  const double a = std::log(std::abs(dim.lo)), b = std::log(std::abs(dim.hi));
  const double v = sign * std::exp(a + u * (b - a));
  return std::clamp(v, dim.lo, dim.hi);  // exp∘log's last bit stays inside
}

double UnitOf(const TuneDimension& dim, double gain) {
  double u = 0;
  if (!dim.log_scale) {
    u = (gain - dim.lo) / (dim.hi - dim.lo);
  } else {
    const double a = std::log(std::abs(dim.lo)), b = std::log(std::abs(dim.hi));
    u = (std::log(std::abs(gain)) - a) / (b - a);
  }
  return std::clamp(u, 0.0, 1.0);
}

void CheckTuneProblem(std::span<const TuneDimension> dims,
                      const TuneSettings& settings) {
  if (settings.budget < 1) {
    throw TuneError("the budget must be at least 1 evaluation, got " +
                    std::to_string(settings.budget));
  }
  if (dims.empty()) throw TuneError("no gain to tune");
  for (const TuneDimension& d : dims) {
    const std::string what = "gain " + d.name + ": ";
    if (!std::isfinite(d.lo) || !std::isfinite(d.hi) || !(d.lo < d.hi)) {
      throw TuneError(what + "the interval [" + std::to_string(d.lo) + ", " +
                      std::to_string(d.hi) + "] must be finite with lo < hi");
    }
    if (d.log_scale && !(d.lo > 0 || d.hi < 0)) {
      throw TuneError(what +
                      "a log-scale interval must not contain 0 (both bounds "
                      "of one sign)");
    }
    if (!(d.start >= d.lo && d.start <= d.hi)) {
      throw TuneError(what + "the start " + std::to_string(d.start) +
                      " lies outside its interval");
    }
  }
}

TuneResult Tune(
    std::span<const TuneDimension> dims, const TuneSettings& settings,
    const std::function<double(const std::vector<double>&)>& objective) {
  CheckTuneProblem(dims, settings);
  TuneResult result;
  SearchState state{dims, &objective, settings.budget, &result, nullptr};
  const unsigned n = static_cast<unsigned>(dims.size());
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) u[i] = UnitOf(dims[i], dims[i].start);
  for (int round = 0;
       static_cast<int>(result.evaluations.size()) < settings.budget; ++round) {
    // The same seed gives the same search: NLopt's generator is reseeded
    // before each round, and CRS2 draws its population from it.
    nlopt::srand(static_cast<unsigned long>(settings.seed + round));
    nlopt::opt opt(nlopt::GN_CRS2_LM, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(CubeObjective, &state);
    opt.set_maxeval(settings.budget -
                    static_cast<int>(result.evaluations.size()));
    double value = 0;
    const size_t before = result.evaluations.size();
    std::string stopped;
    try {
      opt.optimize(u, value);
    } catch (const nlopt::forced_stop&) {
      // the budget or a failure of the objective
    } catch (const std::exception& e) {
      stopped = e.what();  // NLopt's own stop: the rest of the budget restarts
    }
    if (state.failure) std::rethrow_exception(state.failure);
    if (result.evaluations.size() == before) {
      throw std::runtime_error("NLopt made no evaluation in round " +
                               std::to_string(round) +
                               (stopped.empty() ? "" : ": " + stopped));
    }
    if (static_cast<int>(result.evaluations.size()) < settings.budget) {
      ++result.restarts;
      // From the best point so far, in the cube.
      if (!result.evaluations.empty()) {
        for (unsigned i = 0; i < n; ++i)
          u[i] = UnitOf(dims[i], result.evaluations[result.best].gains[i]);
      }
    }
  }
  return result;
}

}  // namespace rfpt
