// A plug-in's controller behind the Controller interface (method §12).
#include "plugin/plugin_controller.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <stdexcept>

#include "util/one_line.h"

namespace rfpt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void Regressor(void* ctx, const double* q, const double* qd, const double* v,
               const double* a, double* y) {
  static_cast<const PlantEquations*>(ctx)->EvalRegressor(q, qd, v, a, y);
}

void Inertia(void* ctx, const double* q, const double* theta, int clamp,
             double* m) {
  static_cast<const PlantEquations*>(ctx)->EvalInertia(q, theta, clamp != 0, m);
}

// What a C++ plug-in let escape from one of its functions (called in a catch
// block): rfptbench stops the run with it instead of ending the process or
// calling it an internal error.
std::string Escaped() {
  try {
    throw;
  } catch (const std::exception& e) {
    const std::string what = OneLine(e.what());
    return "threw an exception" + (what.empty() ? "" : ": " + what);
  } catch (...) {
    return "threw an exception that is not a std::exception";
  }
}

}  // namespace

PluginController::PluginController(const rfpt_controller_def& def,
                                   const PlantEquations& plant,
                                   const ControllerConfig& config)
    : def_(def),
      n_axes_(plant.axis_count()),
      n_params_(plant.param_count()),
      theta0_(config.theta0.data(),
              config.theta0.data() + config.theta0.size()),
      record_(n_axes_) {
  if (static_cast<int>(theta0_.size()) != n_params_) {
    throw std::invalid_argument(
        std::string(def.name) + ": the initial model has " +
        std::to_string(theta0_.size()) + " parameters, the plant " +
        std::to_string(n_params_));
  }
  for (int i = 0; i < n_axes_; ++i)
    axis_names_.emplace_back(plant.axis_name(i));
  for (int j = 0; j < n_params_; ++j)
    param_names_.emplace_back(plant.param_name(j));
  for (const std::string& n : axis_names_) axis_name_ptrs_.push_back(n.c_str());
  for (const std::string& n : param_names_)
    param_name_ptrs_.push_back(n.c_str());
  view_.n_axes = n_axes_;
  view_.n_params = n_params_;
  view_.timestep = config.timestep;
  view_.theta0 = theta0_.data();
  view_.axis_names = axis_name_ptrs_.data();
  view_.param_names = param_name_ptrs_.data();
  view_.ctx = const_cast<PlantEquations*>(&plant);
  view_.regressor = &Regressor;
  view_.inertia = &Inertia;
  for (std::vector<double>& t : theta_) t.assign(theta0_.size(), kNaN);
  // The record's storage is inline and sized once: its data never moves.
  out_.force = record_.force.data();
  out_.r = record_.r.data();
  out_.r_desired = record_.r_desired.data();

  char err[512] = "";
  const std::string who = std::string("controller \"") + def.name + "\"";
  try {
    self_ = def.create(&view_, config.gains.values().data(), err,
                       static_cast<int>(sizeof(err)));
  } catch (...) {
    throw std::invalid_argument(who + " refused to start: create " + Escaped());
  }
  err[sizeof(err) - 1] = '\0';  // a message that filled err without its NUL
  if (self_ == nullptr) {
    const std::string why = OneLine(err);
    throw std::invalid_argument(who + " refused to start" +
                                (why.empty() ? " (no message)" : ": " + why));
  }
  try {
    Reset();
  } catch (...) {
    Destroy();
    throw;
  }
}

PluginController::~PluginController() { Destroy(); }

void PluginController::Destroy() noexcept {
  if (self_ == nullptr) return;
  try {
    def_.destroy(self_);
  } catch (...) {  // nothing to stop any more
  }
  self_ = nullptr;
}

void PluginController::Reset() {
  try {
    def_.reset(self_);
  } catch (...) {
    throw ControllerFailure("controller \"" + std::string(def_.name) +
                            "\" failed in reset: " + Escaped());
  }
  for (std::vector<double>& t : theta_) std::fill(t.begin(), t.end(), kNaN);
  committed_ = 0;
  cycle_ = 0;
  record_.e.setZero();
  record_.ed.setZero();
  record_.force.setZero();
  record_.r.setZero();
  record_.r_desired.setZero();
  failure_.clear();
}

const CycleRecord& PluginController::Compute(const Observation& o) const {
  const rfpt_observation obs{o.cycle,
                             o.t,
                             o.q.data(),
                             o.qd.data(),
                             o.qdd_prev.data(),
                             o.q_nominal.data(),
                             o.qd_nominal.data(),
                             o.qdd_nominal.data()};
  const int n = n_axes_;
  double* const force = record_.force.data();
  double* const r = record_.r.data();
  double* const r_desired = record_.r_desired.data();
  double* const e = record_.e.data();
  double* const ed = record_.ed.data();
  for (int i = 0; i < n; ++i) {
    force[i] = r[i] = r_desired[i] = kNaN;
    e[i] = obs.q_nominal[i] - obs.q[i];
    ed[i] = obs.qd_nominal[i] - obs.qd[i];
  }
  // Θ̂ goes to the buffer that is not the committed one.
  std::vector<double>& staged = theta_[static_cast<size_t>(committed_ ^ 1)];
  std::fill(staged.begin(), staged.end(), kNaN);
  out_.theta_hat = staged.data();
  cycle_ = o.cycle;
  // Nothing may cross MuJoCo's C frames (the episode computes inside its
  // control callback): what a C++ plug-in throws becomes the failure.
  try {
    if (def_.compute(self_, &obs, &out_) != 0) {
      const std::string why = OneLine(def_.last_error(self_));
      failure_ = why.empty() ? "(no message)" : why;
    }
  } catch (...) {
    failure_ = "compute " + Escaped();
  }
  return record_;
}

void PluginController::Advance() {
  try {
    def_.advance(self_);
  } catch (...) {
    throw ControllerFailure("controller \"" + std::string(def_.name) +
                            "\" failed in advance at cycle " +
                            std::to_string(cycle_) + ": " + Escaped());
  }
  committed_ ^= 1;
}

std::span<const double> PluginController::theta_hat() const {
  return theta_[static_cast<size_t>(committed_)];
}

}  // namespace rfpt
