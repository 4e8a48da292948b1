// Method §6's metrics, accumulated as the run goes.
#include "sim/metrics.h"

#include <algorithm>
#include <cmath>

namespace rfpt {

CycleRange CyclesIn(double a, double b, double h, long total_cycles) {
  // First n with n·h ≥ a; the tolerance absorbs the rounding of a/h (e.g.
  // 4/1e-4).
  auto first_at_or_after = [h](double x) {
    return static_cast<long>(std::ceil(x / h - 1e-7));
  };
  CycleRange r;
  r.begin = std::clamp(first_at_or_after(a), 0L, total_cycles);
  r.end = std::clamp(first_at_or_after(b), r.begin, total_cycles);
  return r;
}

double MetricsAccumulator::Rms::Value() const {
  return count == 0 ? kNaN : std::sqrt(sum_sq / static_cast<double>(count));
}

MetricsAccumulator::MetricsAccumulator(const MetricWindows& w, double h,
                                       long total)
    : early_(CyclesIn(0.0, w.early_end, h, total)),
      late_{total - std::lround(w.late_fraction * static_cast<double>(total)),
            total},
      window_(CyclesIn(w.window_start, w.window_end, h, total)),
      def_late_range_{std::max(0L, total - std::lround(w.def_late_span / h)),
                      total},
      h_(h) {}

void MetricsAccumulator::Add(long n, const AxisVector& e_true,
                             const CycleRecord& rec, const AxisVector& applied,
                             bool saturated) {
  // One pass over the axes for every sum (the cycle's hot path). Each sum runs
  // over i = 0, 1, … in order: for up to three axes that is the order Eigen's
  // reductions add in too, so no number moved when this loop replaced them.
  const bool has_previous = e_.count > 0;  // previous_force_ holds F_{n−1}
  double e_sq = 0, e_l1 = 0, e_max = 0, applied_sq = 0, force_sq = 0,
         force_change = 0, def_sq = 0;
  const int axes = static_cast<int>(e_true.size());
  if (!has_previous) previous_force_.resize(axes);
  for (int i = 0; i < axes; ++i) {
    const double e = e_true(i);
    const double f = rec.force(i);
    const double deformation = rec.r(i) - rec.r_desired(i);
    e_sq += e * e;
    e_l1 += std::abs(e);
    e_max = std::max(e_max, std::abs(e));
    applied_sq += applied(i) * applied(i);
    force_sq += f * f;
    if (has_previous) force_change += std::abs(f - previous_force_(i));
    previous_force_(i) = f;  // F_n, for cycle n + 1
    def_sq += deformation * deformation;
  }
  e_.Add(e_sq);
  max_e_ = std::max(max_e_, e_max);
  iae_ += e_l1 * h_;
  ise_ += e_sq * h_;
  itae_ += static_cast<double>(n) * h_ * e_l1 * h_;
  effort_ += applied_sq * h_;
  if (has_previous) tv_ += force_change;
  if (saturated) ++saturated_;
  force_.Add(force_sq);
  if (early_.Contains(n)) {
    e_early_.Add(e_sq);
    def_early_.Add(def_sq);
  }
  if (late_.Contains(n)) e_late_.Add(e_sq);
  if (window_.Contains(n)) e_window_.Add(e_sq);
  if (def_late_range_.Contains(n)) def_late_.Add(def_sq);
}

Metrics MetricsAccumulator::Finish(std::span<const double> theta_end,
                                   std::span<const double> theta_true) const {
  Metrics m;
  m.rms_e = e_.Value();
  m.max_e = e_.count == 0 ? kNaN : max_e_;
  m.rms_e_early = e_early_.Value();
  m.rms_e_late = e_late_.Value();
  m.rms_e_window = e_window_.Value();
  m.rms_def_early = def_early_.Value();
  m.rms_def_late = def_late_.Value();
  m.rms_F = force_.Value();
  if (e_.count > 0) {
    m.iae = iae_;
    m.ise = ise_;
    m.itae = itae_;
    m.effort = effort_;
    m.tv_F = tv_;
    m.sat_fraction =
        static_cast<double>(saturated_) / static_cast<double>(e_.count);
  }
  m.theta.assign(theta_end.begin(), theta_end.end());
  const Eigen::Map<const Eigen::VectorXd> end(
      theta_end.data(), static_cast<long>(theta_end.size()));
  const Eigen::Map<const Eigen::VectorXd> truth(
      theta_true.data(), static_cast<long>(theta_true.size()));
  m.theta_err = (end - truth).norm();
  return m;
}

ModelErrorAccumulator::ModelErrorAccumulator(const PlantEquations& plant,
                                             std::span<const double> theta_true)
    : plant_(plant),
      theta_true_(Eigen::Map<const Eigen::VectorXd>(
          theta_true.data(), static_cast<long>(theta_true.size()))),
      difference_(theta_true_.size()),
      y_(plant.axis_count(), plant.param_count()) {}

void ModelErrorAccumulator::Sample(const AxisVector& q, const AxisVector& qd,
                                   const AxisVector& qdd,
                                   std::span<const double> theta_hat) {
  plant_.EvalRegressor(q.data(), qd.data(), qd.data(), qdd.data(), y_.data());
  for (long k = 0; k < difference_.size(); ++k)
    difference_(k) = theta_hat[static_cast<size_t>(k)] - theta_true_(k);
  AxisVector f(q.size());
  f.noalias() = y_ * difference_;
  error_sq_ += f.squaredNorm();
  f.noalias() = y_ * theta_true_;
  true_sq_ += f.squaredNorm();
  ++samples_;
}

double ModelErrorAccumulator::Value() const {
  if (samples_ == 0) return kNaN;
  return std::sqrt(error_sq_) / std::sqrt(true_sq_);
}

}  // namespace rfpt
