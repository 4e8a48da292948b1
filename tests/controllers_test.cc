// The named controllers, on every plant: the registry, their declared gains,
// Reset, and tracking bounds near the measured values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/builtins.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "plants/vdp/vdp_model.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;

TEST(Registry, HasTheSevenControllersOfTheMethod) {
  std::vector<std::string> names;
  for (const ControllerDefinition* c : AllControllers())
    names.push_back(c->name);
  EXPECT_THAT(names,
              ::testing::ElementsAre("pd", "ct", "aidcr", "maidcr", "rfpt",
                                     "rfpt-maidcr", "slotine-li"));
  const Scenario s = tu::ShippedScenario("nominal");
  for (const ControllerDefinition* c : AllControllers()) {
    EXPECT_EQ(MakeController(s, c->name)->name(), c->name);
    EXPECT_FALSE(c->description.empty());
    EXPECT_TRUE(c->Has("lambda")) << c->name;
    EXPECT_TRUE(c->builtin()) << c->name;
    EXPECT_TRUE(c->identity.empty()) << c->name;  // built-in run ids unchanged
  }
}

TEST(Registry, UnknownNameIsAnErrorListingTheKnownOnes) {
  const Scenario s = tu::ShippedScenario("nominal");
  try {
    MakeController(s, "pid");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown controller \"pid\""));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rfpt-maidcr"));
  }
}

TEST(Gains, EachIsDeclaredOnceWithItsDefaultAndBounds) {
  const GainValues defaults = ControllerNamed("rfpt-maidcr").Defaults();
  EXPECT_EQ(defaults["lambda"], 10.0);
  EXPECT_EQ(defaults["rfpt_Kc"], -1e6);
  EXPECT_EQ(defaults["maidcr_alpha"], 5.0);
  EXPECT_EQ(ControllerNamed("slotine-li").Defaults()["sl_KD"], 100.0);
  EXPECT_EQ(AllGainNames(),
            (std::vector<std::string>{"lambda", "aidcr_gamma", "maidcr_alpha",
                                      "maidcr_epsilon", "rfpt_Kc", "rfpt_Bc",
                                      "rfpt_Ac", "sl_KD", "sl_gamma"}));
  for (const ControllerDefinition* c : AllControllers()) {
    for (const GainSpec& g : c->gains) {
      EXPECT_EQ(GainSpecProblem(g), "") << c->name << " " << g.name;
      // A gain two built-ins share is one spec: [gains] means one thing.
      const GainSpec* first = FindAnyGain(g.name);
      ASSERT_NE(first, nullptr);
      EXPECT_EQ(first->unit, g.unit);
      EXPECT_EQ(first->default_value, g.default_value);
      EXPECT_EQ(first->tune_min, g.tune_min);
      EXPECT_EQ(first->tune_max, g.tune_max);
    }
  }
  // Which controller reads which gain is declared, not guessed.
  EXPECT_FALSE(ControllerNamed("pd").Has("rfpt_Kc"));
  EXPECT_TRUE(ControllerNamed("rfpt-maidcr").Has("maidcr_alpha"));
  EXPECT_FALSE(ControllerNamed("aidcr").Has("maidcr_alpha"));
  EXPECT_THROW(ControllerNamed("pd").Defaults()["sl_KD"],
               std::invalid_argument);
}

// Method §12's refusals of a gain spec (a plug-in's are checked with these).
TEST(Gains, UnsoundSpecsAreNamed) {
  GainSpec g{"k", "1", "a gain", 1.0, 0, true, 10, true, 0.5, 5, true};
  EXPECT_EQ(GainSpecProblem(g), "");
  GainSpec bad = g;
  bad.min = 20;
  EXPECT_THAT(GainSpecProblem(bad), ::testing::HasSubstr("min 20 > max 10"));
  bad = g;
  bad.default_value = 11;
  EXPECT_THAT(GainSpecProblem(bad), ::testing::HasSubstr("default 11"));
  bad = g;
  bad.default_value = 0;  // min is exclusive
  EXPECT_THAT(GainSpecProblem(bad), ::testing::HasSubstr("must be positive"));
  bad = g;
  bad.tune_max = 50;
  EXPECT_THAT(GainSpecProblem(bad),
              ::testing::HasSubstr("outside its valid range"));
  bad = g;
  bad.tune_min = 6;
  EXPECT_THAT(GainSpecProblem(bad), ::testing::HasSubstr("not increasing"));
  bad = g;
  bad.min = -10;
  bad.tune_min = -1;
  EXPECT_THAT(GainSpecProblem(bad), ::testing::HasSubstr("not of one sign"));
  bad.log_scale = false;
  EXPECT_EQ(GainSpecProblem(bad), "");
  bad = g;
  bad.tunable = false;
  bad.tune_min = 100;  // an interval that is not searched is not checked
  EXPECT_EQ(GainSpecProblem(bad), "");
}

TEST(Gains, InvalidValuesAreRejectedWhenTheControllerIsBuilt) {
  GainValues g = ControllerNamed("aidcr").Defaults();
  g.Set("lambda", 0);  // K1 = 0: the Lyapunov tuner would divide by it
  ControllerConfig config{1e-4, g, ParamVector::Ones(12)};
  EXPECT_THROW(MakeBuiltinFor<VdpModel<2>>("aidcr", config),
               std::invalid_argument);
  config.gains = ControllerNamed("slotine-li").Defaults();
  config.gains.Set("sl_gamma", -1);
  EXPECT_THROW(MakeBuiltinFor<VdpModel<2>>("slotine-li", config),
               std::invalid_argument);
  // Gains without the ones the controller reads.
  config.gains = GainValues();
  EXPECT_THROW(MakeBuiltinFor<VdpModel<2>>("pd", config),
               std::invalid_argument);
  config.gains = ControllerNamed("ct").Defaults();
  EXPECT_NO_THROW(MakeBuiltinFor<VdpModel<2>>("ct", config));
  config.theta0 = ParamVector::Ones(18);  // the chain's Θ on the pair
  EXPECT_THROW(MakeBuiltinFor<VdpModel<2>>("ct", config),
               std::invalid_argument);
  EXPECT_THROW(MakeBuiltinFor<VdpModel<2>>("pid", config),
               std::invalid_argument);
}

TEST(Gains, ScenarioOverridesResolvePerController) {
  const GainOverrides common = {{"lambda", 12.0}, {"maidcr_alpha", 8.0}};
  const GainOverrides own = {{"maidcr_alpha", 2.0}};
  const GainValues pd = ResolveGains(ControllerNamed("pd"), common, {});
  EXPECT_EQ(pd["lambda"], 12.0);
  const GainValues sym =
      ResolveGains(ControllerNamed("rfpt-maidcr"), common, own);
  EXPECT_EQ(sym["maidcr_alpha"], 2.0);
  EXPECT_THROW(ResolveGains(ControllerNamed("pd"), {}, own),
               std::invalid_argument);
}

// A synthetic observation stream (no engine): the nominal state and a plant
// response that lags the command. Enough to drive every state a controller
// has.
struct Stream {
  std::vector<Observation> obs;
};
Stream MakeStream(const Scenario& s, int cycles) {
  Stream st;
  const int n = s.plant->dof();
  for (int k = 0; k < cycles; ++k) {
    Observation o(n);
    o.cycle = k;
    o.t = 1e-4 * k;
    const NominalState nom = s.nominal.At(o.t);
    o.q_nominal = nom.q;
    o.qd_nominal = nom.qd;
    o.qdd_nominal = nom.qdd;
    o.q = 0.98 * nom.q;
    o.qd = 1.03 * nom.qd;
    o.qdd_prev = 0.9 * nom.qdd + AxisVector::Constant(n, 0.05);
    st.obs.push_back(o);
  }
  return st;
}

std::vector<AxisVector> Drive(Controller& c, const Stream& st) {
  std::vector<AxisVector> forces;
  for (const Observation& o : st.obs) forces.push_back(c.Step(o).force);
  return forces;
}

// Method §5: the mass clamp applies only where M̂ is inverted. With an
// estimate gone negative, the modified AIDCR's b = M̂(r − q̈) and pd's
// diag(m̂_0)(K1 e + K2 ė) use it as it is; computed here from §2 and §5 by
// hand, not through the controllers' code.
TEST(MassClamp, OnlyWhereTheInertiaIsInverted) {
  const Scenario s = tu::ShippedScenario("nominal");
  const Stream st = MakeStream(s, 2);
  ParamVector theta0(12);
  theta0 << -2, 2, 7, 110, 0.9, 1.5, 5, 2, 7, 110, 3, 4;  // m̂1 < 0
  const ControllerConfig config{1e-4, ControllerNamed("maidcr").Defaults(),
                                theta0};
  const double lambda = 10, k1 = lambda * lambda, k2 = 2 * lambda;

  auto pd = MakeBuiltinFor<VdpModel<2>>("pd", config);
  const Observation& o0 = st.obs[0];
  const AxisVector e0 = o0.q_nominal - o0.q, ed0 = o0.qd_nominal - o0.qd;
  const AxisVector f = pd->Compute(o0).force;
  EXPECT_DOUBLE_EQ(f[0], -2 * (k1 * e0[0] + k2 * ed0[0]));
  EXPECT_DOUBLE_EQ(f[1], 5 * (k1 * e0[1] + k2 * ed0[1]));

  auto maidcr = MakeBuiltinFor<VdpModel<2>>("maidcr", config);
  maidcr->Step(o0);
  const Observation& o1 = st.obs[1];
  maidcr->Step(o1);
  // Cycle 1 tunes from cycle 0's record: r_0 = r_d,0, q̈_0 = o1.qdd_prev.
  const double alpha = 5, eps = 1e-6, h = 1e-4;
  const AxisVector r0 = o0.qdd_nominal + k1 * e0 + k2 * ed0;
  const AxisVector& q = o0.q;
  const AxisVector& qd = o0.qd;
  const AxisVector& qdd = o1.qdd_prev;
  const double sq = q[0] * q[0] + q[1] * q[1];
  const double m_hat[2] = {-2, 5};
  for (int i = 0; i < 2; ++i) {
    const double y[6] = {qdd[i], qd[i] * sq,         -qd[i],
                         q[i],   q[i] * q[i] * q[i], std::pow(q[i], 5)};
    double norm2 = 0;
    for (const double v : y) norm2 += v * v;
    const double b = m_hat[i] * (r0[i] - qdd[i]);  // no clamp at 1e-6
    for (int k = 0; k < 6; ++k) {
      const double expected =
          theta0[6 * i + k] + h * alpha * y[k] * b / (norm2 + eps);
      EXPECT_NEAR(maidcr->theta_hat()[6 * i + k], expected,
                  1e-12 * std::max(1.0, std::abs(expected)))
          << "axis " << i << ", entry " << k;
    }
  }
}

// Each plant of the registry has its expectations, with a band for every
// controller of the registry and none for a controller it does not have.
TEST(Registry, EveryPlantHasItsTestExpectations) {
  std::vector<std::string> controllers;
  for (const ControllerDefinition* c : AllControllers())
    controllers.push_back(c->name);
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    std::vector<std::string> banded;
    for (const auto& [name, measured] : tu::ExpectationsOf(p.plant).tracking)
      banded.push_back(name);
    EXPECT_THAT(banded, ::testing::UnorderedElementsAreArray(controllers))
        << p.plant;
  }
}

struct ControllerOnPlant {
  std::string controller;
  tu::PlantCase plant;
};

std::vector<ControllerOnPlant> AllPairs() {
  std::vector<ControllerOnPlant> pairs;
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    for (const ControllerDefinition* c : AllControllers()) {
      pairs.push_back({c->name, p});
    }
  }
  return pairs;
}

class EveryControllerOnEveryPlant
    : public ::testing::TestWithParam<ControllerOnPlant> {};

TEST_P(EveryControllerOnEveryPlant, ResetRestartsItExactly) {
  const Scenario s = tu::ShippedScenario(GetParam().plant.nominal);
  const Stream st = MakeStream(s, 2000);
  auto c = MakeController(s, GetParam().controller);
  const std::vector<AxisVector> first = Drive(*c, st);
  const std::vector<double> theta_first(c->theta_hat().begin(),
                                        c->theta_hat().end());
  // Without Reset, the same stream meets the state the first run left.
  const std::vector<AxisVector> continued = Drive(*c, st);
  c->Reset();
  std::vector<double> theta0(c->theta_hat().begin(), c->theta_hat().end());
  EXPECT_EQ(theta0, std::vector<double>(s.theta0.data(),
                                        s.theta0.data() + s.theta0.size()));
  const std::vector<AxisVector> again = Drive(*c, st);
  ASSERT_EQ(first.size(), again.size());
  for (size_t k = 0; k < first.size(); ++k) {
    ASSERT_EQ(first[k], again[k]) << "cycle " << k;
  }
  EXPECT_EQ(theta_first,
            std::vector<double>(c->theta_hat().begin(), c->theta_hat().end()));
  const bool stateful =
      GetParam().controller != "pd" && GetParam().controller != "ct";
  if (stateful) {
    EXPECT_NE(first.back(), continued.back())
        << "the stream cannot tell a reset from none";
  }
}

TEST_P(EveryControllerOnEveryPlant, ComputeIsRepeatableUntilAdvance) {
  const Scenario s = tu::ShippedScenario(GetParam().plant.nominal);
  const Stream st = MakeStream(s, 50);
  auto c = MakeController(s, GetParam().controller);
  for (const Observation& o : st.obs) {
    const AxisVector f1 = c->Compute(o).force;
    const AxisVector f2 = c->Compute(o).force;  // an RK4 stage, a re-render
    ASSERT_EQ(f1, f2);
    c->Advance();
  }
}

// rms_e and ‖Θ̂ − Θ‖ after 2 s on the nominal scenario near the values each
// plant's expectations hold (tests/plants/<plant>_expectations.h). The bands
// are tight enough that a controller with its adaptation, its RFPT
// deformation or its model terms switched off falls outside it.
TEST_P(EveryControllerOnEveryPlant, TracksAsMeasured) {
  Scenario s = tu::ShippedScenario(GetParam().plant.nominal);
  s.duration = 2.0;
  Episode ep(s, MakeController(s, GetParam().controller));
  const EpisodeResult r = ep.Run();
  ASSERT_FALSE(r.diverged_at.has_value());
  EXPECT_EQ(r.cycles_run, 20000);
  const tu::Measured m = tu::ExpectationsOf(GetParam().plant.plant)
                             .tracking.at(GetParam().controller);
  EXPECT_GT(r.metrics.rms_e, 0.8 * m.rms_e);
  EXPECT_LT(r.metrics.rms_e, 1.25 * m.rms_e);
  const double initial = (s.theta0 - s.plant->theta_true()).norm();
  if (m.theta_err > 0) {
    // What the adaptation learned, ‖Θ̂_0 − Θ‖ − ‖Θ̂ − Θ‖, within the band.
    const double learned = initial - r.metrics.theta_err;
    const double measured = initial - m.theta_err;
    EXPECT_GT(learned, 0.8 * measured);
    EXPECT_LT(learned, 1.25 * measured);
  } else {
    EXPECT_NEAR(r.metrics.theta_err, initial, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryControllerOnEveryPlant,
                         ::testing::ValuesIn(AllPairs()),
                         [](const auto& param_info) {
                           std::string n = param_info.param.plant.plant + "_" +
                                           param_info.param.controller;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(ComputedTorque, WithTheExactModelRealisesTheDesiredAcceleration) {
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    Scenario s = tu::ShippedScenario(p.nominal);
    s.duration = 1.0;
    s.theta0 = s.plant->theta_true();
    Episode ep(s, MakeController(s, "ct"));
    double worst = 0;
    while (ep.Step()) {
      worst = std::max(worst, (ep.last_realised_acceleration() -
                               ep.controller().last().r_desired)
                                  .cwiseAbs()
                                  .maxCoeff());
    }
    EXPECT_EQ(ep.cycle(), 10000) << p.plant;
    EXPECT_LE(worst, 1e-9) << p.plant;
  }
}

TEST(SlotineLi, LyapunovFunctionDecreasesOnTheUndisturbedPlant) {
  // V = ½ sᵀ M s + ½ Θ̃ᵀ Γ⁻¹ Θ̃ with the true M = diag(m1, m2). Method §5's
  // update is one cycle delayed (Θ̂_{n+1} absorbs s_n), so s_n is paired with
  // Θ̂_{n+1}: pairing it with Θ̂_n instead shows an O(h) lag artefact (a rise
  // of ~3e-6 relative over the first 30 cycles).
  Scenario s = tu::ShippedScenario("nominal");
  s.duration = 3.0;
  Episode ep(s, MakeController(s, "slotine-li"));
  const auto& sl =
      dynamic_cast<const SlotineLiController<VdpModel<2>>&>(ep.controller());
  const Eigen::Matrix<double, 12, 1> theta_true = s.plant->theta_true();
  const Eigen::Vector2d mass(theta_true(0), theta_true(6));
  const double gamma = s.GainsFor("slotine-li")["sl_gamma"];
  Eigen::Vector2d s_prev = Eigen::Vector2d::Zero();
  auto step_and_lyapunov = [&] {  // V(s_{n−1}, Θ̂_n) after cycle n
    ep.Step();
    const Eigen::Matrix<double, 12, 1> err = sl.state().theta_hat - theta_true;
    const double v = 0.5 * s_prev.dot(mass.cwiseProduct(s_prev)) +
                     0.5 * err.squaredNorm() / gamma;
    s_prev = sl.state().s;
    return v;
  };
  step_and_lyapunov();
  const double v0 = step_and_lyapunov();
  EXPECT_NEAR(v0, 0.5 * 18.581 * 18.581 / 300, 1e-3);
  double v_max = v0, v_end = v0;
  while (!ep.done()) {
    v_end = step_and_lyapunov();
    v_max = std::max(v_max, v_end);
  }
  EXPECT_EQ(ep.cycle(), 30000);
  EXPECT_LT(v_end, 0.9 * v0);
  EXPECT_LE(v_max, v0 * (1 + 1e-6));
}

}  // namespace
}  // namespace rfpt
