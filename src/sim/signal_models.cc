// The disturbance, sensor and actuator models of method §9.
#include "sim/signal_models.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "sim/random.h"

namespace rfpt {
namespace {

using Type = DisturbanceTermSpec::Type;

// Method §9's disturbance terms, summed. Stateful terms (white, ou) advance
// once per call, i.e. once per cycle.
class DisturbanceLibrary final : public DisturbanceModel {
 public:
  DisturbanceLibrary(const Scenario& s, double h) : h_(h) {
    const int n = s.plant->dof();
    for (const DisturbanceTermSpec& spec : s.disturbance_terms) {
      terms_.push_back({&spec, RandomStream(s.seed, s.replicate, spec.name),
                        AxisVector::Zero(n), -1});
    }
  }

  void Force(long n, double t, AxisVector& force) override {
    force.setZero();
    for (Term& term : terms_) Add(term, n, t, force);
  }

 private:
  struct Term {
    const DisturbanceTermSpec* spec;
    RandomStream random;
    AxisVector state;  // white: the held sample; ou: x_n
    long held_index;   // white: which hold interval `state` belongs to
  };

  void Add(Term& term, long, double t, AxisVector& force) {
    const DisturbanceTermSpec& d = *term.spec;
    const int axes = static_cast<int>(force.size());
    // The random processes advance every cycle, inside the window or not.
    if (d.type == Type::kWhite) {
      const long k = static_cast<long>(std::floor(t / d.hold + 1e-9));
      if (k != term.held_index) {
        term.held_index = k;
        for (int i = 0; i < axes; ++i) {
          term.state(i) = d.on[i] ? d.value(i) * term.random.Gaussian() : 0.0;
        }
      }
    }
    if (d.type == Type::kEnveloped) {
      const AxisVector f = d.enveloped.At(t);  // zero outside its window
      for (int i = 0; i < axes; ++i) {
        if (d.on[i]) force(i) += f(i);
      }
    } else if (!d.windowed || (t >= d.start && t < d.end)) {
      for (int i = 0; i < axes; ++i) {
        if (d.on[i]) force(i) += Value(term, i, t);
      }
    }
    if (d.type == Type::kOu) {
      // x_{n+1} = x_n − (h/τ) x_n + σ √(2h/τ) ξ_n, x_0 = 0.
      const double a = h_ / d.tau, b = std::sqrt(2.0 * h_ / d.tau);
      for (int i = 0; i < axes; ++i) {
        if (!d.on[i]) continue;
        term.state(i) +=
            -a * term.state(i) + d.value(i) * b * term.random.Gaussian();
      }
    }
  }

  static double Value(const Term& term, int i, double t) {
    const DisturbanceTermSpec& d = *term.spec;
    switch (d.type) {
      case Type::kStep:
        return d.value(i);
      case Type::kImpulse:
        return t >= d.t0 && t < d.t0 + d.width ? d.value(i) / d.width : 0.0;
      case Type::kSine:
        return d.value(i) * std::sin(d.omega(i) * t + d.phase(i));
      case Type::kWhite:
      case Type::kOu:
        return term.state(i);
      case Type::kEnveloped:
        break;  // summed as a whole in Add
    }
    return 0.0;
  }

  double h_;
  std::vector<Term> terms_;
};

// Method §9's sensor: noise, then quantisation, then the delay line; the
// acceleration from the engine (delayed with its measurement) or from the
// measured velocities, differenced after the delay line and low-passed.
class MeasuredSensor final : public SensorModel {
 public:
  MeasuredSensor(const Scenario& s, double h)
      : c_(s.sensor),
        h_(h),
        noise_q_(s.seed, s.replicate, "sensor.noise_q"),
        noise_qd_(s.seed, s.replicate, "sensor.noise_qd"),
        slots_(static_cast<size_t>(c_.delay) + 2) {
    const int n = s.plant->dof();
    for (Slot& slot : slots_) {
      slot.q = slot.qd = slot.qdd_before = AxisVector::Zero(n);
    }
    filtered_ = AxisVector::Zero(n);
    const double cutoff = c_.qdd_cutoff_hz;
    alpha_ =
        cutoff > 0 ? h / (1.0 / (2.0 * std::numbers::pi * cutoff) + h) : 1.0;
  }

  void Measure(long n, const AxisVector& q, const AxisVector& qd,
               const AxisVector& qdd_prev, Observation& obs) override {
    // Cycle n's measurement into the ring; q̈_{n−1} belongs to it.
    Slot& now = SlotOf(n);
    const int axes = static_cast<int>(q.size());
    for (int i = 0; i < axes; ++i) {
      double qm = q(i) + c_.noise_q(i) * noise_q_.Gaussian();
      if (c_.quantum_q(i) > 0) {
        qm = c_.quantum_q(i) * std::round(qm / c_.quantum_q(i));
      }
      now.q(i) = qm;
      now.qd(i) = qd(i) + c_.noise_qd(i) * noise_qd_.Gaussian();
    }
    now.qdd_before = n == 0 ? AxisVector::Zero(axes) : qdd_prev;

    const long j = std::max(n - c_.delay, 0L);
    const Slot& seen = SlotOf(j);
    obs.q = seen.q;
    obs.qd = seen.qd;
    if (!c_.qdd_difference) {
      obs.qdd_prev = seen.qdd_before;  // q̈_{j−1}, 0 for j = 0
      return;
    }
    const long jp = std::max(n - 1 - c_.delay, 0L);
    const AxisVector x = (seen.qd - SlotOf(jp).qd) / h_;
    // y_n = y_{n−1} + α (x_n − y_{n−1}); the filter starts at n = 1, y_1 = x_1.
    filtered_ = n <= 1 ? x : AxisVector(filtered_ + alpha_ * (x - filtered_));
    obs.qdd_prev = filtered_;
  }

 private:
  struct Slot {
    AxisVector q, qd, qdd_before;
  };
  Slot& SlotOf(long n) {
    return slots_[static_cast<size_t>(n) % slots_.size()];
  }

  const SensorConfig& c_;
  double h_;
  RandomStream noise_q_, noise_qd_;
  std::vector<Slot> slots_;  // the last delay + 2 measurements
  AxisVector filtered_;
  double alpha_;
};

// Method §9's actuator: lag, then rate limit, then saturation; the previous
// applied force is always the output of all three.
class LimitedActuator final : public ActuatorModel {
 public:
  LimitedActuator(const Scenario& s, double h)
      : c_(s.actuator), h_(h), previous_(AxisVector::Zero(s.plant->dof())) {}

  bool Apply(long n, const AxisVector& commanded,
             AxisVector& applied) override {
    const int axes = static_cast<int>(commanded.size());
    bool saturated = false;
    const double a = c_.lag > 0 ? h_ / (c_.lag + h_) : 1.0;
    for (int i = 0; i < axes; ++i) {
      double f = commanded(i);
      if (n > 0) {
        if (c_.lag > 0) f = previous_(i) + a * (f - previous_(i));
        const double step = c_.rate_limit(i) * h_;
        f = std::clamp(f, previous_(i) - step, previous_(i) + step);
      }
      f = std::clamp(f, -c_.saturation(i), c_.saturation(i));
      saturated = saturated || std::abs(f) >= c_.saturation(i);
      applied(i) = f;
    }
    previous_ = applied;
    return saturated;
  }

 private:
  const ActuatorConfig& c_;
  double h_;
  AxisVector previous_;  // F_a,n−1
};

}  // namespace

std::unique_ptr<DisturbanceModel> MakeDisturbanceModel(const Scenario& s) {
  if (s.disturbance_terms.empty()) return nullptr;
  return std::make_unique<DisturbanceLibrary>(s, s.plant->timestep());
}

std::unique_ptr<SensorModel> MakeSensorModel(const Scenario& s) {
  if (!s.sensor.present) return nullptr;
  return std::make_unique<MeasuredSensor>(s, s.plant->timestep());
}

std::unique_ptr<ActuatorModel> MakeActuatorModel(const Scenario& s) {
  if (!s.actuator.present) return nullptr;
  return std::make_unique<LimitedActuator>(s, s.plant->timestep());
}

}  // namespace rfpt
