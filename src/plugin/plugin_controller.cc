// A plug-in's controller behind the Controller interface (method §12).
#include "plugin/plugin_controller.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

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

}  // namespace

PluginController::PluginController(const rfpt_controller_def& def,
                                   const PlantEquations& plant,
                                   const ControllerConfig& config)
    : def_(def),
      n_axes_(plant.axis_count()),
      n_params_(plant.param_count()),
      theta0_(config.theta0.data(),
              config.theta0.data() + config.theta0.size()),
      force_(static_cast<size_t>(n_axes_)),
      r_(static_cast<size_t>(n_axes_)),
      r_desired_(static_cast<size_t>(n_axes_)),
      theta_staged_(static_cast<size_t>(n_params_)),
      record_(n_axes_),
      theta_committed_(static_cast<size_t>(n_params_), kNaN) {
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
  out_.force = force_.data();
  out_.r = r_.data();
  out_.r_desired = r_desired_.data();
  out_.theta_hat = theta_staged_.data();

  char err[512] = "";
  self_ = def.create(&view_, config.gains.values().data(), err,
                     static_cast<int>(sizeof(err)));
  if (self_ == nullptr) {
    throw std::invalid_argument(
        std::string("controller \"") + def.name + "\" refused to start" +
        (err[0] != '\0' ? ": " + std::string(err) : " (no message)"));
  }
  Reset();
}

PluginController::~PluginController() {
  if (self_ != nullptr) def_.destroy(self_);
}

void PluginController::Reset() {
  def_.reset(self_);
  std::fill(theta_committed_.begin(), theta_committed_.end(), kNaN);
  record_ = CycleRecord(n_axes_);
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
  std::fill(force_.begin(), force_.end(), kNaN);
  std::fill(r_.begin(), r_.end(), kNaN);
  std::fill(r_desired_.begin(), r_desired_.end(), kNaN);
  std::fill(theta_staged_.begin(), theta_staged_.end(), kNaN);
  if (def_.compute(self_, &obs, &out_) != 0) {
    const char* why = def_.last_error(self_);
    failure_ = (why != nullptr && why[0] != '\0') ? why : "(no message)";
  }
  record_.e = o.q_nominal - o.q;
  record_.ed = o.qd_nominal - o.qd;
  for (int i = 0; i < n_axes_; ++i) {
    record_.force(i) = force_[i];
    record_.r(i) = r_[i];
    record_.r_desired(i) = r_desired_[i];
  }
  return record_;
}

void PluginController::Advance() {
  def_.advance(self_);
  std::copy(theta_staged_.begin(), theta_staged_.end(),
            theta_committed_.begin());
}

std::span<const double> PluginController::theta_hat() const {
  return theta_committed_;
}

}  // namespace rfpt
