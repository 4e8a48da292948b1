// Method §9's plant mismatch: [plant] scale makes the same plant as a model
// file with the scaled numbers written in, scale 1 changes nothing, the P0
// oracle follows the scale; initial_model_error draws Θ̂_0 per replicate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/batch.h"
#include "io/scenario_file.h"
#include "plants/registry.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

// The shipped scenario `base` with `extra`, as the file mismatch_test.toml.
Scenario With(const std::string& base, const std::string& extra) {
  return tu::ShippedScenarioWith(base, extra, "mismatch_test");
}

std::string ErrorOf(const std::string& base, const std::string& extra) {
  return tu::ShippedScenarioErrorWith(base, extra, "mismatch_test");
}

EpisodeResult RunScenario(const Scenario& s, const char* controller) {
  Episode e(s, MakeController(s, controller));
  return e.Run();
}

// The scaled numbers written into a copy of the model file give the very same
// runs, bit for bit: the scale is the file's truth, nothing else.
TEST(PlantMismatch, ScaledPlantIsTheEditedModelFile) {
  const std::string extra = R"([plant]
scale = { k = 1.2, mu = 0.5, osc1 = { m = 1.1 }, osc2 = { c = 1.3, lambda = 2.0 } }
)";
  Scenario scaled = With("disturbed", extra);
  scaled.duration = 6.0;

  std::string xml = tu::ReadFile(tu::ShippedModel());
  for (auto [from, to] :
       std::initializer_list<std::pair<const char*, const char*>>{
           {"osc1_damping_mu\" data=\"1\"", "osc1_damping_mu\" data=\"0.5\""},
           {"osc2_damping_mu\" data=\"2\"", "osc2_damping_mu\" data=\"1\""},
           {"osc1_stiffness_k\" data=\"100\"",
            "osc1_stiffness_k\" data=\"120\""},
           {"osc2_stiffness_k\" data=\"120\"",
            "osc2_stiffness_k\" data=\"144\""},
           {"osc2_limit_cycle_c\" data=\"3\"",
            "osc2_limit_cycle_c\" data=\"3.9\""},
           {"osc2_quintic_stiffness_lambda\" data=\"3\"",
            "osc2_quintic_stiffness_lambda\" data=\"6\""},
           {"mass=\"10\" diaginertia=\"0.1 0.1 0.1\"",
            "mass=\"11\" diaginertia=\"0.11 0.11 0.11\""}}) {
    xml = tu::ReplaceOnce(xml, from, to);
  }
  const auto dir = tu::ScratchDir("mismatch_model");
  const auto model = dir / "coupled_vdp.xml";
  tu::WriteFile(model, xml);
  Scenario edited = tu::ShippedScenario("disturbed");
  edited.plant = LoadPlant(model);
  edited.duration = 6.0;

  // 3.9 = 3 · 1.3 and 0.11 = 0.1 · 1.1 are not exact in binary; compare Θ to
  // the rounding, the runs exactly.
  ASSERT_EQ(scaled.plant->num_params(), edited.plant->num_params());
  for (int k = 0; k < scaled.plant->num_params(); ++k) {
    EXPECT_NEAR(scaled.plant->theta_true()(k), edited.plant->theta_true()(k),
                1e-12 * std::abs(edited.plant->theta_true()(k)))
        << k;
  }
  EXPECT_EQ(scaled.plant->theta_true()(0), 11.0);  // m1 · 1.1
  EXPECT_EQ(scaled.plant->theta_true()(3), 120.0);
  EXPECT_EQ(scaled.plant->theta_true()(9), 144.0);
  EXPECT_EQ(scaled.plant->theta_true()(1), 0.5);
  EXPECT_EQ(scaled.plant->theta_true()(2), 1.5);  // μ1 c1 = 0.5 · 3
  EXPECT_EQ(scaled.plant->scale().at("osc2.c"), 1.3);
  EXPECT_EQ(scaled.plant->scale().count("osc1.c"), 0u);
  EXPECT_TRUE(edited.plant->scale().empty());
  // The controllers' model is not the truth's business.
  EXPECT_EQ(scaled.theta0, edited.theta0);

  for (const char* c : {"pd", "rfpt-maidcr"}) {
    const EpisodeResult a = RunScenario(scaled, c);
    const EpisodeResult b = RunScenario(edited, c);
    EXPECT_NEAR(a.metrics.rms_e, b.metrics.rms_e, 1e-12 * b.metrics.rms_e) << c;
    EXPECT_NE(a.metrics.rms_e,
              RunScenario(tu::ShippedScenario("disturbed"), c).metrics.rms_e);
  }
}

TEST(PlantMismatch, ScaleOneChangesNothing) {
  const Scenario plain = With("disturbed", "");
  const Scenario ones = With("disturbed", R"([plant]
scale = { m = 1.0, mu = 1.0, c = 1.0, k = 1.0, beta = 1.0, lambda = 1.0 }
initial_model_error = 0.0
)");
  EXPECT_EQ(ones.plant->scale().size(), 12u);
  EXPECT_NE(ones.plant.get(), plain.plant.get());  // a scaled copy was made
  EXPECT_EQ(ones.plant->theta_true(), plain.plant->theta_true());
  for (const char* c : {"ct", "rfpt-maidcr"}) {
    const EpisodeResult a = RunScenario(plain, c), b = RunScenario(ones, c);
    EXPECT_EQ(a.metrics.rms_e, b.metrics.rms_e) << c;
    EXPECT_EQ(a.metrics.theta, b.metrics.theta) << c;
  }
}

// The scaled plant's own check still passes: its oracle's table is scaled as
// its model, on every plant.
TEST(PlantMismatch, SelfCheckFollowsTheScale) {
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    const auto plant = LoadPlant(tu::ShippedModel(p.model));
    ParameterScale scale;
    for (const std::string& name : plant->PhysicalParameters())
      scale[name] = 1.25;
    const auto scaled = plant->Scaled(scale);
    for (const PlantCheckResult& r : scaled->SelfCheck(2.0))
      EXPECT_TRUE(r.pass()) << p.plant << ": " << r.check << r.max_error;
    // Scaling twice multiplies.
    const std::string first = plant->PhysicalParameters().front();
    EXPECT_EQ(scaled->Scaled({{first, 2.0}})->scale().at(first), 2.5);
    // The controllers' initial model is not the plant's truth: it stays.
    EXPECT_EQ(scaled->theta_initial(), plant->theta_initial()) << p.plant;
    // The plant's Θ layout says which entries scale how.
    const auto& entries = tu::ExpectationsOf(p.plant).scaled_entries;
    EXPECT_FALSE(entries.empty()) << p.plant;
    for (const tu::ScaledEntry& e : entries) {
      double expected = plant->theta_true()(e.index);
      for (int k = 0; k < e.degree; ++k) expected *= 1.25;
      EXPECT_NEAR(scaled->theta_true()(e.index), expected, e.tolerance)
          << p.plant << ": Θ entry " << e.index;
    }
  }
}

TEST(PlantMismatch, ShippedScenario) {
  const Scenario s = tu::ShippedScenario("mismatch");
  const Scenario d = tu::ShippedScenario("disturbed");
  const auto& truth = d.plant->theta_true();
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(s.plant->theta_true()(6 * i + 0), truth(6 * i + 0) * 1.1);
    EXPECT_EQ(s.plant->theta_true()(6 * i + 1), truth(6 * i + 1) * 0.5);
    EXPECT_EQ(s.plant->theta_true()(6 * i + 3), truth(6 * i + 3) * 1.2);
  }
  EXPECT_EQ(s.theta0, d.theta0);
  EXPECT_THAT(ScenarioSet("robustness"), ::testing::Contains("mismatch"));
}

TEST(InitialModelError, DrawnPerReplicateTheSameForEveryController) {
  Scenario s = With("disturbed", "[plant]\ninitial_model_error = 0.2\n");
  const ParamVector a = s.InitialModel();
  EXPECT_EQ(a, s.InitialModel());  // a pure function of the scenario
  EXPECT_NE(a, s.theta0);
  s.replicate = 1;
  const ParamVector b = s.InitialModel();
  EXPECT_NE(a, b);
  s.replicate = 0;
  s.seed = 7;
  EXPECT_NE(a, s.InitialModel());
  s.seed = 0;
  // ξ_k = (Θ̂_0,k / Θ̂_0,nominal,k − 1) / σ are standard normal: over 100
  // replicates' 1200 draws the mean is within 0.1 and the variance 15 %.
  double sum = 0, sum2 = 0;
  int count = 0;
  for (uint64_t r = 0; r < 100; ++r) {
    s.replicate = r;
    const ParamVector t = s.InitialModel();
    for (long k = 0; k < t.size(); ++k) {
      const double xi = (t(k) / s.theta0(k) - 1.0) / 0.2;
      sum += xi;
      sum2 += xi * xi;
      ++count;
    }
  }
  const double mean = sum / count;
  EXPECT_NEAR(mean, 0.0, 0.1);
  EXPECT_NEAR(sum2 / count - mean * mean, 1.0, 0.15);
  s.replicate = 0;
  // The controllers get it: Θ̂ at cycle 0 of a controller that does not learn
  // is the draw.
  const EpisodeResult ct = RunScenario(s, "ct");
  EXPECT_EQ(ct.metrics.theta,
            std::vector<double>(a.data(), a.data() + a.size()));
}

TEST(InitialModelError, MassesStayPositive) {
  Scenario s = With("disturbed", "[plant]\ninitial_model_error = 5.0\n");
  int clamped = 0;
  for (uint64_t r = 0; r < 50; ++r) {
    s.replicate = r;
    const ParamVector t = s.InitialModel();
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(t(6 * i), kMinModelMass);
      if (t(6 * i) == kMinModelMass) ++clamped;
    }
  }
  EXPECT_GT(clamped, 0);  // σ = 5 sends some below zero
}

TEST(PlantMismatch, BadValuesNameFileLineAndKey) {
  struct Case {
    std::string extra, message;
  } cases[] = {
      {"[plant]\nscale = { q = 1.2 }\n",
       "plant.scale.q: unknown parameter of plant coupled_vdp"},
      {"[plant]\nscale = { osc3 = { k = 1.2 } }\n",
       "plant.scale.osc3: unknown"},
      {"[plant]\nscale = { osc1 = { mu_c = 1.2 } }\n",
       "plant.scale.osc1.mu_c: unknown parameter"},
      {"[plant]\nscale = { k = -1.0 }\n", "plant.scale.k: a scale must be > 0"},
      {"[plant]\nscale = { k = 0.0 }\n", "plant.scale.k: a scale must be > 0"},
      {"[plant]\nscale = { k = \"big\" }\n",
       "plant.scale.k: expected a number"},
      {"[plant]\nscale = { k = 1.2, osc1 = { k = 1.1 } }\n",
       "osc1.k is scaled twice"},
      {"[plant]\nscale = { osc1 = 1.2 }\n",
       "plant.scale.osc1: expected a table"},
      {"[plant]\nscale = 1.2\n", "plant.scale: expected a table"},
      {"[plant]\ninitial_model_error = -0.1\n",
       "plant.initial_model_error: must be ≥ 0"},
      {"[plant]\nmass = 3.0\n", "plant.mass: unknown key"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf("nominal", c.extra);
    EXPECT_THAT(e,
                AllOf(HasSubstr("mismatch_test.toml:"), HasSubstr(c.message)))
        << c.extra;
  }
}

}  // namespace
}  // namespace rfpt
