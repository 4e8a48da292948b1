// sliding-mode: a sliding-mode controller with a boundary layer, built outside
// rfptbench against its plug-in ABI alone (rfptbench/plugin.hpp over
// rfptbench/plugin.h, method §12). It is not one of the seven built-ins.
//
// The law, per cycle n, from what the observation holds (method §5):
//
//   e = qN − q,   ė = q̇N − q̇          tracking error and its rate
//   s = ė + Λ e                         the sliding variable; s = 0 is the
//                                       surface on which e decays as e^(−Λt)
//   a = q̈N + Λ ė                        the acceleration that keeps s = 0
//   w = k sat(s/φ)                      the switching term, saturated inside a
//                                       boundary layer |s| < φ (no chattering)
//   r = a + w                           the acceleration commanded
//   F = Y(q, q̇, q̇, a) Θ̂_0 + M̂(q; Θ̂_0) w
//
// With a perfect model the realised q̈ is r, so ṡ = −k sat(s/φ): s reaches the
// layer at rate k and then decays at rate k/φ, and e follows s/Λ. A model
// error or a disturbance that shifts the acceleration by d leaves |s| ≲ φ d/k
// inside the layer; a larger k or a thinner φ trades effort and tv_F for
// tracking. Since Y is affine in its acceleration argument, F equals
// Y(q, q̇, q̇, r) Θ̂_0; the model part and the switching part are computed
// separately here to show both of the plant view's functions.
//
// Gains (resolved by rfptbench, each checked against the spec below before
// create): lambda (shared with the built-ins: a scenario's [gains] lambda sets
// it), sm_k and sm_phi ([gains] sm_k = … or [gains.sliding-mode]). The model is
// the fixed Θ̂_0 (nothing is learned: theta_hat stays NaN); r and r_desired
// both report r, the acceleration commanded (there is no RFPT deformation).
// The controller has no state across cycles, so Reset and Advance have nothing
// to do; every buffer is allocated once, in the constructor.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rfptbench/plugin.hpp"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// In the order `gains` reaches the constructor.
enum GainIndex { kLambda = 0, kSwitching = 1, kLayer = 2 };

constexpr rfpt_gain_spec kGains[] = {
    // name, unit, meaning,
    // default, min, max, min_exclusive, tunable, tune_min, tune_max, log_scale
    {"lambda", "1/s",
     "Λ of the sliding variable s = ė + Λe (the kinematic rule's Λ, method "
     "§3)",
     10.0, 0.0, kInf, 1, 1, 1.0, 100.0, 1},
    {"sm_k", "m/s² (rad/s² on hinges)",
     "switching gain k: the correcting acceleration outside the boundary layer",
     50.0, 0.0, kInf, 0, 1, 1.0, 1e3, 1},
    {"sm_phi", "m/s (rad/s on hinges)",
     "boundary layer width φ: sat(s/φ) is linear for |s| < φ", 0.01, 0.0, kInf,
     1, 1, 1e-4, 1.0, 1},
};

class SlidingMode final : public rfptbench::Controller {
 public:
  SlidingMode(const rfpt_plant_view& plant, const double* gains)
      : plant_(plant),
        n_(plant.n_axes),
        p_(plant.n_params),
        lambda_(gains[kLambda]),
        k_(gains[kSwitching]),
        phi_(gains[kLayer]) {
    if (n_ < 1 || p_ < 1 || plant.theta0 == nullptr ||
        plant.regressor == nullptr || plant.inertia == nullptr) {
      throw std::invalid_argument(
          "sliding-mode needs a plant with axes, parameters, theta0, a "
          "regressor and an inertia");
    }
    const auto n = static_cast<std::size_t>(n_);
    const auto p = static_cast<std::size_t>(p_);
    a_.resize(n);
    w_.resize(n);
    y_.resize(n * p);
    m_.resize(n * n);
  }

  void Reset() override {}

  int Compute(const rfpt_observation& obs, rfpt_output& out) override {
    for (int i = 0; i < n_; ++i) {
      const double e = obs.q_nominal[i] - obs.q[i];
      const double ed = obs.qd_nominal[i] - obs.qd[i];
      const double s = ed + lambda_ * e;
      a_[Idx(i)] = obs.qdd_nominal[i] + lambda_ * ed;
      w_[Idx(i)] = k_ * std::clamp(s / phi_, -1.0, 1.0);
    }
    // Model part: Y(q, q̇, q̇, a) Θ̂_0 (row-major n × P).
    plant_.regressor(plant_.ctx, obs.q, obs.qd, obs.qd, a_.data(), y_.data());
    // Switching part: M̂(q; Θ̂_0) w, unclamped (M̂ multiplies, it is not
    // inverted).
    plant_.inertia(plant_.ctx, obs.q, plant_.theta0, 0, m_.data());
    for (int i = 0; i < n_; ++i) {
      double f = 0;
      for (int j = 0; j < p_; ++j) f += y_[Idx(i * p_ + j)] * plant_.theta0[j];
      for (int j = 0; j < n_; ++j) f += m_[Idx(i * n_ + j)] * w_[Idx(j)];
      out.force[i] = f;
      const double r = a_[Idx(i)] + w_[Idx(i)];
      out.r[i] = r;
      out.r_desired[i] = r;
    }
    return 0;
  }

  void Advance() override {}

 private:
  static std::size_t Idx(int i) { return static_cast<std::size_t>(i); }

  const rfpt_plant_view plant_;
  const int n_, p_;
  const double lambda_, k_, phi_;
  std::vector<double> a_, w_;  // n: the two accelerations of the law
  std::vector<double> y_;      // n × P: the regressor
  std::vector<double> m_;      // n × n: the model inertia
};

}  // namespace

RFPT_PLUGIN_CONTROLLERS(rfptbench::Define<SlidingMode>(
    "sliding-mode",
    "sliding-mode control with a boundary layer on the fixed initial model: "
    "s = ė + Λe, F = Y(q, q̇, q̇, q̈N + Λė) Θ̂_0 + M̂(q; Θ̂_0) k sat(s/φ)",
    kGains))
