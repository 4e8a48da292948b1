// The benchmark's plug-in: the built-in `ct` (method §5) written through the
// plug-in ABI alone (rfptbench/plugin.hpp), so that the rows of `ct` and
// `plugin-ct` differ only by what the plug-in path costs (the call into the
// library, the observation and output arrays, the regressor through
// rfpt_plant_view). Like the built-in, it does its arithmetic at the plant's
// N and P fixed at compile time (the shipped plants' sizes; any other size
// takes the same loops with run-time bounds). Every buffer is sized in the
// constructor.
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "rfptbench/plugin.hpp"

namespace {

constexpr int kMaxAxes = 8, kMaxParams = 64;

// r_d = q̈N + K1 e + K2 ė; F = Y(q, q̇, q̇, r_d) Θ̂_0. N, P > 0: fixed; 0: from
// the plant view.
template <int N, int P>
void ComputeCt(const rfpt_plant_view& plant, double k1, double k2,
               const rfpt_observation& obs, double* y, rfpt_output& out) {
  const int n = N > 0 ? N : plant.n_axes;
  const int p = P > 0 ? P : plant.n_params;
  double r_desired[kMaxAxes] = {};
  for (int i = 0; i < n; ++i) {
    const double e = obs.q_nominal[i] - obs.q[i];
    const double ed = obs.qd_nominal[i] - obs.qd[i];
    r_desired[i] = obs.qdd_nominal[i] + k1 * e + k2 * ed;
  }
  plant.regressor(plant.ctx, obs.q, obs.qd, obs.qd, r_desired, y);
  const double* theta = plant.theta0;
  for (int i = 0; i < n; ++i) {
    const double* row = y + i * p;
    double f = 0;
    for (int j = 0; j < p; ++j) f += row[j] * theta[j];
    out.force[i] = f;
    out.r[i] = out.r_desired[i] = r_desired[i];
  }
  for (int j = 0; j < p; ++j) out.theta_hat[j] = theta[j];
}

using Kernel = void (*)(const rfpt_plant_view&, double, double,
                        const rfpt_observation&, double*, rfpt_output&);

Kernel KernelFor(int n, int p) {
  if (n == 2 && p == 12) return &ComputeCt<2, 12>;  // coupled_vdp
  if (n == 3 && p == 18) return &ComputeCt<3, 18>;  // vdp_chain3
  if (n == 2 && p == 7) return &ComputeCt<2, 7>;    // planar_arm2
  return &ComputeCt<0, 0>;
}

class PluginCt final : public rfptbench::Controller {
 public:
  PluginCt(const rfpt_plant_view& plant, const double* gains)
      : plant_(plant),
        k1_(gains[0] * gains[0]),
        k2_(2.0 * gains[0]),
        kernel_(KernelFor(plant.n_axes, plant.n_params)) {
    if (plant.n_axes > kMaxAxes || plant.n_params > kMaxParams) {
      throw std::invalid_argument(
          "plugin-ct handles at most 8 axes and 64 "
          "parameters");
    }
  }

  void Reset() override {}
  int Compute(const rfpt_observation& obs, rfpt_output& out) override {
    kernel_(plant_, k1_, k2_, obs, y_.data(), out);
    return 0;
  }
  void Advance() override {}

 private:
  const rfpt_plant_view& plant_;
  double k1_, k2_;
  Kernel kernel_;
  std::array<double, kMaxAxes * kMaxParams> y_{};
};

const rfpt_gain_spec kGains[] = {{"lambda", "1/s",
                                  "Λ of the kinematic rule: K1 = Λ², K2 = 2Λ",
                                  10.0, 0, HUGE_VAL, 1, 1, 1, 100, 1}};

}  // namespace

RFPT_PLUGIN_CONTROLLERS(rfptbench::Define<PluginCt>(
    "plugin-ct", "ct through the plug-in ABI (the benchmark's)", kGains))
