// method §6's metrics, accumulated streaming: no full-rate history is kept.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "control/controller.h"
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
  std::vector<double> theta;   // Θ̂_end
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

}  // namespace rfpt
