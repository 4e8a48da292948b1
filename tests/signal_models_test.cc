// Method §9's robustness models against their formulas on hand-computed cases,
// their schema, and the rule that zero-size models change nothing.
#include "sim/signal_models.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "experiment/batch.h"
#include "io/scenario_file.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

// The shipped scenario `base` with `extra`, as the file models_test.toml.
Scenario With(const std::string& base, const std::string& extra,
              const std::string& from = "", const std::string& to = "") {
  return tu::ShippedScenarioWith(base, extra, "models_test", from, to);
}

std::string ErrorOf(const std::string& base, const std::string& extra) {
  return tu::ShippedScenarioErrorWith(base, extra, "models_test");
}

// Fd_n over the first `cycles` cycles of the scenario's disturbance model.
std::vector<AxisVector> Forces(const Scenario& s, long cycles) {
  auto model = MakeDisturbanceModel(s);
  EXPECT_NE(model, nullptr);
  std::vector<AxisVector> out;
  AxisVector f = AxisVector::Zero(s.plant->dof());
  const double h = s.plant->timestep();
  for (long n = 0; n < cycles; ++n) {
    model->Force(n, static_cast<double>(n) * h, f);
    out.push_back(f);
  }
  return out;
}

TEST(DisturbanceTerms, ImpulseDeliversItsIntegral) {
  const Scenario s = With("nominal", R"([[disturbance]]
type = "impulse"
axes = [2]
J = 5.0
t0 = 3.0
width = 0.01
)");
  const double h = s.plant->timestep();
  double integral = 0, on_axis_1 = 0;
  for (const AxisVector& f : Forces(s, 40000)) {
    integral += f(1) * h;
    on_axis_1 += std::abs(f(0));
  }
  EXPECT_NEAR(integral, 5.0, 1e-9);
  EXPECT_EQ(on_axis_1, 0.0);
}

TEST(DisturbanceTerms, StepAndSineInsideTheirWindows) {
  const Scenario s = With("nominal", R"([[disturbance]]
type = "step"
f = [2.0, -3.0]
start = 1.0
end = 2.0
[[disturbance]]
type = "sine"
a = 4.0
omega = 3.0
phase = 0.5
)");
  const std::vector<AxisVector> f = Forces(s, 25000);
  const auto at = [&](double t) { return f[std::lround(t * 1e4)]; };
  EXPECT_DOUBLE_EQ(at(0.5)(0), 4 * std::sin(3 * 0.5 + 0.5));
  EXPECT_DOUBLE_EQ(at(1.5)(0), 2 + 4 * std::sin(3 * 1.5 + 0.5));
  EXPECT_DOUBLE_EQ(at(1.5)(1), -3 + 4 * std::sin(3 * 1.5 + 0.5));
  EXPECT_DOUBLE_EQ(at(2.0)(1), 4 * std::sin(3 * 2.0 + 0.5));
}

TEST(DisturbanceTerms, OrnsteinUhlenbeckHasItsStationaryVariance) {
  // τ = 1 ms: 1e6 cycles of 0.1 ms span 5e4 correlation times.
  const Scenario s = With("nominal", R"([[disturbance]]
type = "ou"
axes = [1]
sigma = 10.0
tau = 0.001
)",
                          "duration = 20.0", "duration = 100.0");
  double sum = 0, sum2 = 0;
  const std::vector<AxisVector> f = Forces(s, 1000000);
  EXPECT_EQ(f[0](0), 0.0);  // x_0 = 0
  for (const AxisVector& v : f) {
    sum += v(0);
    sum2 += v(0) * v(0);
  }
  const double n = static_cast<double>(f.size());
  const double var = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(var, 100.0, 5.0);
}

TEST(DisturbanceTerms, WhiteNoiseIsHeldAndSeeded) {
  const std::string term = R"([[disturbance]]
type = "white"
sigma = 2.0
hold = 0.01
)";
  const std::vector<AxisVector> a = Forces(With("nominal", term), 500);
  const std::vector<AxisVector> b = Forces(With("nominal", term), 500);
  const std::vector<AxisVector> c =
      Forces(With("nominal", term, "[nominal]", "seed = 7\n[nominal]"), 500);
  EXPECT_EQ(a[0], a[99]);  // one sample per 100 cycles
  EXPECT_NE(a[99], a[100]);
  EXPECT_NE(a[0](0), a[0](1));  // one stream, independent axes
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]);
  EXPECT_NE(a[0], c[0]);  // another seed, other noise
}

TEST(DisturbanceTerms, EnvelopedAsATermIsThePapersDisturbance) {
  const Scenario table = With("disturbed", "");
  const Scenario term = With("disturbed", "", "[disturbance]\n",
                             "[[disturbance]]\ntype = \"enveloped\"\n");
  ASSERT_EQ(term.disturbance_terms.size(), 1u);
  EXPECT_FALSE(term.disturbance.enabled);
  Episode a(table, MakeController(table, "rfpt-maidcr"));
  Episode b(term, MakeController(term, "rfpt-maidcr"));
  a.Run();
  b.Run();
  EXPECT_EQ(a.Result().metrics.rms_e, b.Result().metrics.rms_e);
  EXPECT_EQ(a.Result().metrics.theta, b.Result().metrics.theta);
  EXPECT_EQ(a.Result().metrics.rms_e_window, b.Result().metrics.rms_e_window);
}

// A sensor on its own, fed a known true state stream.
struct SensorRun {
  std::vector<Observation> seen;
};

SensorRun RunSensor(const Scenario& s, long cycles,
                    const std::function<void(long, AxisVector&, AxisVector&,
                                             AxisVector&)>& truth) {
  auto sensor = MakeSensorModel(s);
  EXPECT_NE(sensor, nullptr);
  SensorRun run;
  const int n = s.plant->dof();
  AxisVector q(n), qd(n), qdd_prev(n);
  for (long c = 0; c < cycles; ++c) {
    truth(c, q, qd, qdd_prev);
    Observation obs(n);
    sensor->Measure(c, q, qd, qdd_prev, obs);
    run.seen.push_back(obs);
  }
  return run;
}

TEST(Sensor, DelayShiftsTheObservationsByExactlyK) {
  const Scenario s = With("nominal", "[sensor]\ndelay = 3\n");
  const SensorRun r = RunSensor(
      s, 20, [](long c, AxisVector& q, AxisVector& qd, AxisVector& qdd) {
        q.setConstant(static_cast<double>(c));
        qd.setConstant(10.0 * static_cast<double>(c));
        qdd.setConstant(100.0 * static_cast<double>(c - 1));  // q̈_{c−1}
      });
  for (long c = 0; c < 20; ++c) {
    const long j = std::max(c - 3, 0L);
    EXPECT_EQ(r.seen[c].q(0), static_cast<double>(j)) << c;
    EXPECT_EQ(r.seen[c].qd(1), 10.0 * static_cast<double>(j)) << c;
    // The engine's q̈_{j−1} with its measurement, 0 for j = 0.
    EXPECT_EQ(r.seen[c].qdd_prev(0),
              j == 0 ? 0.0 : 100.0 * static_cast<double>(j - 1))
        << c;
  }
}

TEST(Sensor, DifferencedAccelerationFollowsTheFirstOrderFilter) {
  const double fc = 50.0, h = 1e-4;
  const Scenario s = With("nominal", R"([sensor]
qdd = "difference"
qdd_cutoff_hz = 50.0
)");
  // q̇ ramps at 2 m/s² from cycle 10 on: x_n = 2 for n ≥ 11.
  const SensorRun r = RunSensor(
      s, 200, [&](long c, AxisVector& q, AxisVector& qd, AxisVector& qdd) {
        q.setZero();
        qd.setConstant(c > 10 ? 2.0 * static_cast<double>(c - 10) * h : 0.0);
        qdd.setZero();
      });
  const double alpha = h / (1 / (2 * M_PI * fc) + h);
  for (long c = 0; c <= 10; ++c) EXPECT_EQ(r.seen[c].qdd_prev(0), 0.0) << c;
  for (long c = 11; c < 200; ++c) {
    const double expected = 2.0 * (1 - std::pow(1 - alpha, c - 10));
    EXPECT_NEAR(r.seen[c].qdd_prev(0), expected, 1e-9) << c;
  }
}

TEST(Sensor, NoiseAndQuantisation) {
  const Scenario s = With("nominal", R"([sensor]
noise_q = [0.0, 1e-3]
quantum_q = 0.5
)");
  const SensorRun r = RunSensor(
      s, 2000, [](long, AxisVector& q, AxisVector& qd, AxisVector& qdd) {
        q.setConstant(0.3);
        qd.setZero();
        qdd.setZero();
      });
  for (const Observation& o : r.seen) {
    EXPECT_EQ(o.q(0), 0.5);  // 0.3 rounded to a multiple of 0.5
    EXPECT_EQ(o.q(1), 0.5);  // σ = 1e-3 noise never moves it to 0 or 1
  }
  const Scenario noisy = With("nominal", "[sensor]\nnoise_q = 0.01\n");
  const SensorRun n = RunSensor(
      noisy, 20000, [](long, AxisVector& q, AxisVector& qd, AxisVector& qdd) {
        q.setZero();
        qd.setZero();
        qdd.setZero();
      });
  double sum2 = 0;
  for (const Observation& o : n.seen) sum2 += o.q(0) * o.q(0);
  EXPECT_NEAR(std::sqrt(sum2 / 20000), 0.01, 0.0005);
}

std::vector<double> Actuate(const Scenario& s, int cycles) {
  auto actuator = MakeActuatorModel(s);
  EXPECT_NE(actuator, nullptr);
  std::vector<double> out;
  AxisVector applied = AxisVector::Zero(2);
  for (int n = 0; n < cycles; ++n) {
    const AxisVector commanded = AxisVector::Constant(2, n == 0 ? 0.0 : 100.0);
    actuator->Apply(n, commanded, applied);
    out.push_back(applied(0));
  }
  return out;
}

TEST(Actuator, LagRateLimitAndSaturationOnAStep) {
  const double h = 1e-4;
  const std::vector<double> lag =
      Actuate(With("nominal", "[actuator]\nlag = 0.002\n"), 100);
  const double a = h / (0.002 + h);
  for (int n = 0; n < 100; ++n) {
    EXPECT_NEAR(lag[n], 100 * (1 - std::pow(1 - a, n)), 1e-9) << n;
  }
  const std::vector<double> rate =
      Actuate(With("nominal", "[actuator]\nrate_limit = 1e5\n"), 30);
  for (int n = 0; n < 30; ++n) {
    EXPECT_NEAR(rate[n], std::min(100.0, 1e5 * h * n), 1e-9) << n;
  }
  const std::vector<double> sat =
      Actuate(With("nominal", "[actuator]\nsaturation = [50.0, 1e9]\n"), 5);
  EXPECT_EQ(sat[0], 0.0);
  EXPECT_EQ(sat[4], 50.0);
}

TEST(SignalModels, ZeroSizeModelsChangeNothing) {
  const Scenario plain = With("disturbed", "");
  const Scenario zero = With("disturbed", R"([sensor]
noise_q = 0.0
noise_qd = 0.0
quantum_q = 0.0
delay = 0
[actuator]
lag = 0.0
rate_limit = inf
saturation = [inf, inf]
[plant]
scale = { k = 1.0, m = 1.0 }
initial_model_error = 0.0
)");
  ASSERT_NE(MakeSensorModel(zero), nullptr);  // the models are on
  ASSERT_NE(MakeActuatorModel(zero), nullptr);
  for (const char* c : {"pd", "rfpt-maidcr", "slotine-li"}) {
    Episode a(plain, MakeController(plain, c));
    Episode b(zero, MakeController(zero, c));
    const EpisodeResult ra = a.Run(), rb = b.Run();
    EXPECT_EQ(ra.metrics.rms_e, rb.metrics.rms_e) << c;
    EXPECT_EQ(ra.metrics.rms_F, rb.metrics.rms_F) << c;
    EXPECT_EQ(ra.metrics.theta, rb.metrics.theta) << c;
  }
}

TEST(SignalModels, NoiseChangesTheRunAndTheSeedChangesTheNoise) {
  const std::string noise = "[sensor]\nnoise_q = 1e-5\nnoise_qd = 1e-3\n";
  auto rms = [](const Scenario& s) {
    Episode e(s, MakeController(s, "rfpt-maidcr"));
    return e.Run().metrics.rms_e;
  };
  const double plain = rms(With("disturbed", ""));
  const double a = rms(With("disturbed", noise));
  const double again = rms(With("disturbed", noise));
  const double other =
      rms(With("disturbed", noise, "[nominal]", "seed = 3\n[nominal]"));
  EXPECT_NE(a, plain);
  EXPECT_EQ(a, again);
  EXPECT_NE(a, other);
}

// The models need nothing from a plant but its axes: on every plant, zero-size
// models change nothing and noise changes the run, the same way each time.
TEST(SignalModels, WorkOnEveryPlant) {
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    const std::string zero =
        "[sensor]\nnoise_q = 0.0\ndelay = 0\n[actuator]\nlag = 0.0\n"
        "saturation = inf\n[plant]\ninitial_model_error = 0.0\n";
    const std::string noisy =
        "[sensor]\nnoise_q = 1e-5\nqdd = \"difference\"\n"
        "[[disturbance]]\ntype = \"ou\"\nsigma = 2.0\ntau = 0.2\n";
    auto rms = [](Scenario s) {
      s.duration = 1.0;
      Episode e(s, MakeController(s, "rfpt-maidcr"));
      const EpisodeResult r = e.Run();
      EXPECT_FALSE(r.diverged_at.has_value()) << s.name;
      return r.metrics.rms_e;
    };
    const double plain = rms(With(p.nominal, ""));
    EXPECT_EQ(rms(With(p.nominal, zero)), plain) << p.plant;
    const double a = rms(With(p.nominal, noisy));
    EXPECT_NE(a, plain) << p.plant;
    EXPECT_EQ(rms(With(p.nominal, noisy)), a) << p.plant;
  }
}

// The trace keeps the truth in q, e and shows what the controller was given
// and what the engine got next to it.
TEST(SignalModels, TraceHasTruthMeasurementAndAppliedForce) {
  Scenario s = With("disturbed", R"([sensor]
noise_q = 1e-3
[actuator]
saturation = 20.0
)");
  s.duration = 0.5;
  s.trace_every = 1;
  const auto dir = tu::ScratchDir("models_trace");
  RunOne({"pd", &s, dir});
  std::istringstream csv(tu::ReadFile(dir / "trace.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) {
    header.push_back(line);
  }
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  const size_t q = col("q1_m"), qn = col("qN1_m"), e = col("e1_m"),
               qm = col("qm1_m"), f = col("F1_N"), fa = col("Fa1_N");
  int rows = 0, saturated = 0, noisy = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    for (std::istringstream r(line); std::getline(r, line, ',');) {
      v.push_back(std::stod(line));
    }
    ++rows;
    EXPECT_EQ(v[e], v[qn] - v[q]);  // the true error
    EXPECT_LE(std::abs(v[fa]), 20.0);
    if (std::abs(v[f]) > 20.0) ++saturated;
    if (v[qm] != v[q]) ++noisy;
  }
  EXPECT_EQ(rows, 5000);
  EXPECT_GT(saturated, 0);
  EXPECT_EQ(noisy, rows);
}

// Without a sensor or actuator model the trace's measured columns repeat the
// truth and Fa repeats F, character for character; Θ̂ stays put for a
// controller that does not adapt and moves for one that does.
TEST(SignalModels, TraceWithoutModelsRepeatsTheTruthAndFollowsTheta) {
  Scenario s = With("disturbed", "");
  s.duration = 0.05;
  s.trace_every = 1;
  for (const std::string controller : {"pd", "rfpt-maidcr"}) {
    const auto dir = tu::ScratchDir("models_trace_plain_" + controller);
    RunOne({controller, &s, dir});
    std::istringstream csv(tu::ReadFile(dir / "trace.csv"));
    std::vector<std::vector<std::string>> table;
    for (std::string line; std::getline(csv, line);) {
      std::vector<std::string> fields;
      for (std::istringstream r(line); std::getline(r, line, ',');) {
        fields.push_back(line);
      }
      table.push_back(fields);
    }
    ASSERT_EQ(table.size(), 501u) << controller;
    const std::vector<std::string>& header = table[0];
    auto col = [&](const std::string& name) {
      const auto it = std::find(header.begin(), header.end(), name);
      EXPECT_NE(it, header.end()) << name;
      return static_cast<size_t>(it - header.begin());
    };
    const std::pair<std::string, std::string> same[] = {
        {"q1_m", "qm1_m"},       {"q2_m", "qm2_m"}, {"qd1_mps", "qdm1_mps"},
        {"qd2_mps", "qdm2_mps"}, {"F1_N", "Fa1_N"}, {"F2_N", "Fa2_N"}};
    const size_t theta = col("theta_m1");
    int theta_changes = 0;
    for (size_t row = 1; row < table.size(); ++row) {
      for (const auto& [truth, copy] : same) {
        EXPECT_EQ(table[row][col(copy)], table[row][col(truth)])
            << controller << " row " << row << " " << copy;
      }
      if (row > 1 && table[row][theta] != table[row - 1][theta]) {
        ++theta_changes;
      }
    }
    if (controller == "pd") {
      EXPECT_EQ(theta_changes, 0);
      EXPECT_EQ(std::stod(table[1][theta]), 5.0);  // the initial model's m1
    } else {
      EXPECT_GT(theta_changes, 400) << "Θ̂ adapts every cycle";
    }
  }
}

TEST(SignalModels, BadValuesNameFileLineAndKey) {
  struct Case {
    std::string extra, message;
  } cases[] = {
      {"[sensor]\nnoise_q = -1.0\n", "sensor.noise_q: must be ≥ 0"},
      {"[sensor]\ndelay = 1.5\n", "sensor.delay: expected a whole number"},
      {"[sensor]\nnoise_qd = [1.0, 2.0, 3.0]\n",
       "sensor.noise_qd: expected 2 values"},
      {"[sensor]\nqdd = \"guess\"\n", "sensor.qdd: expected \"engine\""},
      {"[actuator]\nsaturation = 0.0\n", "actuator.saturation: must be > 0"},
      {"[actuator]\nsaturation = -inf\n",
       "actuator.saturation: must be finite or inf"},
      {"[actuator]\nrate_limit = nan\n",
       "actuator.rate_limit: must be finite or inf"},
      {"[sensor]\nnoise_q = inf\n", "sensor.noise_q: must be finite"},
      {"[[disturbance]]\ntype = \"step\"\nf = 1.0\nstart = 5.0\nend = 50.0\n",
       "disturbance[0]: window [5, 50) s must lie inside the run"},
      {"[[disturbance]]\ntype = \"gust\"\n",
       "disturbance[0].type: expected one of"},
      {"[[disturbance]]\ntype = \"ou\"\nsigma = 1.0\n",
       "disturbance[0].tau: missing"},
      {"[[disturbance]]\ntype = \"step\"\naxes = [3]\n",
       "disturbance[0].axes: axis numbers are 1..2"},
      {"[[disturbance]]\ntype = \"sine\"\nJ = 1.0\n",
       "unknown key for a sine term"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf("nominal", c.extra);
    EXPECT_THAT(e, AllOf(HasSubstr("models_test.toml:"), HasSubstr(c.message)))
        << c.extra;
  }
}

}  // namespace
}  // namespace rfpt
