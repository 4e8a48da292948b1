// The MuJoCo callback bridge: once per step, thread-safe, deterministic.
#include <gtest/gtest.h>

#include <thread>

#include "control/registry.h"
#include "experiment/batch.h"
#include "plants/registry.h"
#include "sim/episode.h"
#include "sim/signal_models.h"
#include "test_util.h"

namespace rfpt {
namespace tu = testing_util;
namespace {

EpisodeResult RunOne(std::shared_ptr<const PlantModel> plant,
                     const std::string& controller, bool disturbed,
                     double duration) {
  Scenario s = BuiltinScenario(disturbed, plant);
  s.duration = duration;
  Episode ep(s, MakeController(s, controller));
  return ep.Run();
}

void ExpectSameNumbers(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.cycles_run, b.cycles_run);
  EXPECT_EQ(a.metrics.theta, b.metrics.theta);
  EXPECT_EQ(a.metrics.rms_e, b.metrics.rms_e);
  EXPECT_EQ(a.metrics.max_e, b.metrics.max_e);
  EXPECT_EQ(a.metrics.rms_F, b.metrics.rms_F);
  EXPECT_EQ(a.metrics.rms_def_early, b.metrics.rms_def_early);
}

TEST(Bridge, TwoThreadsGiveTheSameResultsAsOneAfterTheOther) {
  auto plant = LoadPlant(tu::ShippedModel());
  const EpisodeResult seq_a = RunOne(plant, "rfpt-maidcr", false, 2.0);
  const EpisodeResult seq_b = RunOne(plant, "aidcr", true, 2.0);
  EpisodeResult par_a, par_b;
  std::thread ta([&] { par_a = RunOne(plant, "rfpt-maidcr", false, 2.0); });
  std::thread tb([&] { par_b = RunOne(plant, "aidcr", true, 2.0); });
  ta.join();
  tb.join();
  ExpectSameNumbers(seq_a, par_a);
  ExpectSameNumbers(seq_b, par_b);
  EXPECT_NE(seq_a.metrics.rms_e, seq_b.metrics.rms_e);
}

TEST(Bridge, ControllerAdvancesOncePerStepUnderRk4) {
  const std::string xml =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel()), R"(integrator="Euler")",
                      R"(integrator="RK4")");
  auto plant = LoadPlant(tu::WriteFile(tu::ScratchDir("rk4") / "rk4.xml", xml));
  ASSERT_EQ(plant->model()->opt.integrator, mjINT_RK4);
  Scenario s = BuiltinScenario(false, plant);
  s.duration = 0.5;
  Episode ep(s, MakeController(s, "rfpt-maidcr"));
  const EpisodeResult r = ep.Run();
  EXPECT_EQ(r.cycles_run, 5000);
  EXPECT_EQ(ep.control_computations(), 5000);
  EXPECT_GE(ep.control_reapplications(),
            3 * 5000);  // the three further RK4 stages
  EXPECT_LT(r.metrics.rms_e, 5e-3);
}

// Under RK4 the realised q̈ handed to the controller (qdd = engine) is the
// step's mean acceleration of the *true* velocity, however noisy the sensor's
// q̇ is (method §5, §9).
struct QddSamples final : CycleSink {
  std::vector<double> qd_true, qdd_given;  // axis 1, one entry per cycle
  void Write(const CycleSample& s) override {
    qd_true.push_back((*s.qd)(0));
    qdd_given.push_back(s.observed->qdd_prev(0));
  }
};

TEST(Bridge, RealisedAccelerationUnderRk4IsTheTrueStepMean) {
  const std::string xml =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel()), R"(integrator="Euler")",
                      R"(integrator="RK4")");
  auto plant =
      LoadPlant(tu::WriteFile(tu::ScratchDir("rk4_qdd") / "rk4.xml", xml));
  Scenario s = BuiltinScenario(true, plant);
  s.duration = 0.05;
  s.trace_every = 1;
  s.sensor.present = true;
  s.sensor.noise_q = s.sensor.quantum_q = AxisVector::Zero(2);
  s.sensor.noise_qd = AxisVector::Constant(2, 1e-3);  // 10 m/s² over one h
  QddSamples samples;
  samples.qd_true.reserve(500);
  samples.qdd_given.reserve(500);
  Episode ep(s, MakeController(s, "pd"), &samples);
  ep.Run();
  ASSERT_EQ(samples.qd_true.size(), 500u);
  const double h = plant->timestep();
  EXPECT_EQ(samples.qdd_given[0], 0.0);  // no step before cycle 0
  for (size_t n = 1; n < 500; ++n) {
    const double mean = (samples.qd_true[n] - samples.qd_true[n - 1]) / h;
    EXPECT_NEAR(samples.qdd_given[n], mean, 1e-9 * (1 + std::abs(mean))) << n;
  }
}

TEST(Bridge, AnExtraForwardBetweenStepsChangesNothing) {
  auto plant = LoadPlant(tu::ShippedModel());
  const EpisodeResult plain = RunOne(plant, "rfpt-maidcr", true, 1.0);
  Scenario s = BuiltinScenario(true, plant);
  s.duration = 1.0;
  Episode ep(s, MakeController(s, "rfpt-maidcr"));
  ep.Forward();  // before the first step, too
  while (ep.Step()) ep.Forward();
  EXPECT_EQ(ep.control_computations(), 10000);
  EXPECT_GE(ep.control_reapplications(), 10000);
  ExpectSameNumbers(plain, ep.Result());
}

TEST(Bridge, UnboundDataIsIgnoredWhileAnEpisodeRuns) {
  auto plant = LoadPlant(tu::ShippedModel());
  Scenario s = BuiltinScenario(false, plant);
  Episode ep(s, MakeController(s, "ct"));
  ep.Step();
  MjDataPtr stranger = plant->MakeData();
  stranger->qpos[0] = 1;
  mj_forward(plant->model(), stranger.get());
  EXPECT_EQ(stranger->ctrl[0], 0);
  EXPECT_EQ(stranger->qfrc_passive[0], 0);
  EXPECT_EQ(ep.control_computations(), 1);
}

TEST(Episode, DivergenceIsReportedNotCrashed) {
  auto plant = LoadPlant(tu::ShippedModel());
  Scenario s = BuiltinScenario(false, plant);
  s.duration = 2.0;
  s.gains["rfpt_Kc"] = 1e12;  // the wrong sign and a huge gain: RFPT blows up
  Episode ep(s, MakeController(s, "rfpt"));
  tu::ScopedAllowMujocoWarnings allow;  // MuJoCo may report the bad numbers
  const EpisodeResult r = ep.Run();
  ASSERT_TRUE(r.diverged_at.has_value());
  EXPECT_LT(*r.diverged_at, 2.0);
  EXPECT_LT(r.cycles_run, 20000);
  EXPECT_FALSE(r.diverged_reason.empty());
}

// The plug-in points of sim/signal_models.h: what each model returns is what
// the controller sees, the engine gets or the plant feels; the truth stays in
// the trace.
class OffsetSensor final : public SensorModel {
 public:
  void Measure(long, const AxisVector& q, const AxisVector& qd,
               const AxisVector& qdd_prev, Observation& obs) override {
    obs.q = q.array() + 0.01;
    obs.qd = qd;
    obs.qdd_prev = qdd_prev;
  }
};

class SaturatingActuator final : public ActuatorModel {
 public:
  bool Apply(long, const AxisVector& commanded, AxisVector& applied) override {
    applied = commanded.cwiseMax(-1.0).cwiseMin(1.0);
    return (applied.array() != commanded.array()).any();
  }
};

class ConstantDisturbance final : public DisturbanceModel {
 public:
  void Force(long, double, AxisVector& force) override { force.setConstant(5); }
};

struct LastSample final : CycleSink {
  AxisVector q, e;
  void Write(const CycleSample& s) override {
    q = *s.q;
    e = s.record->e;
  }
};

TEST(Episode, SignalModelsSitBetweenEngineAndController) {
  auto plant = LoadPlant(tu::ShippedModel());
  Scenario s = BuiltinScenario(false, plant);
  s.duration = 0.01;
  s.trace_every = 1;
  LastSample sample;
  SignalModels models;
  models.sensor = std::make_unique<OffsetSensor>();
  models.actuator = std::make_unique<SaturatingActuator>();
  models.disturbance = std::make_unique<ConstantDisturbance>();
  Episode ep(s, MakeController(s, "pd"), &sample, std::move(models));
  for (int n = 0; n < 5; ++n) ASSERT_TRUE(ep.Step());
  // The controller's error is against the sensor's q; the trace has the truth.
  const AxisVector qn = ep.last_nominal().q;
  EXPECT_NEAR(sample.e(0), qn(0) - (sample.q(0) + 0.01), 1e-15);
  EXPECT_NEAR(sample.e(1), qn(1) - (sample.q(1) + 0.01), 1e-15);
  // PD's commanded force is far beyond 1 N; the engine got the clamped one.
  const AxisVector& commanded = ep.controller().last().force;
  EXPECT_GT(commanded.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_EQ(ep.last_applied_force(), commanded.cwiseMax(-1.0).cwiseMin(1.0));
  EXPECT_EQ(ep.data()->ctrl[0], ep.last_applied_force()(0));
  EXPECT_EQ(ep.last_disturbance(), AxisVector::Constant(2, 5.0));
  EXPECT_EQ(ep.data()->qfrc_applied[0], 5.0);
}

}  // namespace
}  // namespace rfpt
