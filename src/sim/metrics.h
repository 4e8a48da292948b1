// method §6's metrics, accumulated streaming: no full-rate history is kept.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "control/controller.h"
#include "control/plant_equations.h"
#include "sim/scenario.h"

namespace rfpt {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Metrics {
  double rms_e = kNaN;          // RMS ‖e‖ over the run [m]
  double max_e = kNaN;          // max over the run of max_i |e_i| [m]
  double rms_e_early = kNaN;    // t < 2 s
  double rms_e_late = kNaN;     // the last 25 % of the run
  double rms_e_window = kNaN;   // 4 ≤ t < 8 s
  double rms_def_early = kNaN;  // RMS ‖r − r_d‖, t < 2 s [m/s²]
  double rms_def_late = kNaN;   // RMS ‖r − r_d‖, the last 2 s [m/s²]
  double rms_F = kNaN;          // RMS ‖F‖ [N]
  double theta_err = kNaN;      // ‖Θ̂_end − Θ_true‖
  // Method §9 (h-weighted sums over the run; e is the true error).
  double iae = kNaN;     // Σ ‖e‖₁ h [m s]
  double ise = kNaN;     // Σ ‖e‖² h [m² s]
  double itae = kNaN;    // Σ t ‖e‖₁ h [m s²]
  double effort = kNaN;  // Σ ‖F_a‖² h, the applied force [N² s]
  double tv_F = kNaN;  // Σ ‖F_n − F_{n−1}‖₁, the commanded force [N]
  double sat_fraction = kNaN;  // share of cycles with an axis saturated
  // Method §13 (every plant): RMS ‖Y(q, q̇, q̈)(Θ̂ − Θ_true)‖ / RMS
  // ‖Y(q, q̇, q̈) Θ_true‖ along the run (ModelErrorAccumulator).
  double model_err = kNaN;
  std::vector<double> theta;  // Θ̂_end
};

// A half-open range of cycles [begin, end).
struct CycleRange {
  long begin = 0;
  long end = 0;
  bool Contains(long n) const { return n >= begin && n < end; }
};

// The cycles n with a ≤ n·h < b, computed on indices so that no boundary cycle
// is lost to rounding of n·h.
CycleRange CyclesIn(double a, double b, double h, long total_cycles);

class MetricsAccumulator {
 public:
  MetricsAccumulator(const MetricWindows& windows, double timestep,
                     long total_cycles);

  // Cycle n: the true error e_n = qN(t_n) − q_n, what the controller
  // produced (its commanded force, r and r_d), the applied force and whether
  // the actuator saturated.
  void Add(long n, const AxisVector& e_true, const CycleRecord& rec,
           const AxisVector& applied, bool saturated);
  // The metrics of the cycles added so far, with Θ̂_end = theta_end.
  Metrics Finish(std::span<const double> theta_end,
                 std::span<const double> theta_true) const;

 private:
  struct Rms {
    double sum_sq = 0;
    long count = 0;
    void Add(double sq) {
      sum_sq += sq;
      ++count;
    }
    double Value() const;
  };

  CycleRange early_, late_, window_, def_late_range_;
  Rms e_, e_early_, e_late_, e_window_, def_early_, def_late_, force_;
  double max_e_ = 0;
  double h_;
  double iae_ = 0, ise_ = 0, itae_ = 0, effort_ = 0, tv_ = 0;
  long saturated_ = 0;
  AxisVector previous_force_;
};

// Method §13's model_err, sampled every kModelErrorEvery cycles (n ≡ 0):
// how wrong the learned model's forces are along the run, whatever the
// parameterisation. Sample n: the true q_n, q̇_n, the acceleration q̈_n the
// engine realised in step n and Θ̂_n; with Y_n = Y(q_n, q̇_n, q̈_n) the value
// is sqrt(Σ ‖Y_n (Θ̂_n − Θ_true)‖²) / sqrt(Σ ‖Y_n Θ_true‖²), the ratio of the
// two RMS over the same samples. Y from the plant's
// equations, into a buffer sized here: a sample allocates nothing. NaN when a
// Θ̂ entry is (a plug-in that reports none) or no sample was taken.
inline constexpr long kModelErrorEvery = 10;

class ModelErrorAccumulator {
 public:
  // `plant` outlives the accumulator.
  ModelErrorAccumulator(const PlantEquations& plant,
                        std::span<const double> theta_true);
  // After cycle n, n = 0, 1, 2, … in order (it samples the ones it takes);
  // Θ̂_n is the controller's committed theta_hat().
  void Add(long n, const AxisVector& q, const AxisVector& qd,
           const AxisVector& qdd, const Controller& controller) {
    if (n != next_) return;
    next_ += kModelErrorEvery;
    Sample(q, qd, qdd, controller.theta_hat());
  }
  double Value() const;

 private:
  void Sample(const AxisVector& q, const AxisVector& qd, const AxisVector& qdd,
              std::span<const double> theta_hat);

  const PlantEquations& plant_;
  Eigen::VectorXd theta_true_, difference_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> y_;
  double error_sq_ = 0, true_sq_ = 0;
  long samples_ = 0;
  long next_ = 0;  // the next cycle sampled
};

}  // namespace rfpt
