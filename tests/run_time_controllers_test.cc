// The built-in controllers at run-time sizes (control/run_time_controllers.h):
// on the shipped plants they give what the fixed-size templates give (a
// separate implementation: the two check each other), and on a generic
// twelve-joint tree (P = 144) they run, and computed torque with the true
// model makes the engine realise its acceleration command to rounding.
#include "control/run_time_controllers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "control/registry.h"
#include "experiment/batch.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;

double RelativeDifference(double a, double b) {
  if (a == b) return 0;  // both 0, or the same infinity
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

EpisodeResult RunFor(const Scenario& s, std::unique_ptr<Controller> c) {
  Episode episode(s, std::move(c));
  return episode.Run();
}

ControllerConfig ConfigFor(const Scenario& s, const std::string& name) {
  return {s.plant->timestep(), s.GainsFor(name), s.InitialModel()};
}

// Relative agreement of the run-time controllers' summaries with the
// fixed-size ones': the two sum in different orders (M̂ by differences of Y,
// b from the last force, Eigen's reductions over inline vs fixed storage), so
// rounding differs, and adaptation carries it along the run.
constexpr double kAgreement = 1e-7;

class OnShippedPlants : public ::testing::TestWithParam<tu::PlantCase> {};

TEST_P(OnShippedPlants, RunTimeControllersEqualTheFixedSizeOnes) {
  for (const std::string& which : {GetParam().nominal, GetParam().disturbed}) {
    Scenario s = tu::ShippedScenario(which);
    s.duration = 3.0;
    for (const ControllerDefinition* def : AllControllers()) {
      const std::string& name = def->name;
      const EpisodeResult fixed = RunFor(s, MakeController(s, name));
      const EpisodeResult run_time =
          RunFor(s, MakeRunTimeBuiltin(name, ConfigFor(s, name), *s.plant));
      const std::string what = which + " " + name;
      ASSERT_EQ(fixed.cycles_run, run_time.cycles_run) << what;
      EXPECT_EQ(fixed.diverged_at.has_value(), run_time.diverged_at.has_value())
          << what;
      const Metrics& a = fixed.metrics;
      const Metrics& b = run_time.metrics;
      for (const auto& [metric, x, y] :
           {std::tuple{"rms_e", a.rms_e, b.rms_e},
            std::tuple{"max_e", a.max_e, b.max_e},
            std::tuple{"rms_F", a.rms_F, b.rms_F},
            std::tuple{"rms_def_early", a.rms_def_early, b.rms_def_early},
            std::tuple{"theta_err", a.theta_err, b.theta_err},
            std::tuple{"tv_F", a.tv_F, b.tv_F}}) {
        EXPECT_LE(RelativeDifference(x, y), kAgreement)
            << what << " " << metric << ": " << x << " vs " << y;
      }
      ASSERT_EQ(a.theta.size(), b.theta.size()) << what;
      const double scale =
          std::max(1.0, Eigen::Map<const Eigen::VectorXd>(
                            a.theta.data(), static_cast<long>(a.theta.size()))
                            .cwiseAbs()
                            .maxCoeff());
      for (size_t k = 0; k < a.theta.size(); ++k) {
        EXPECT_LE(std::abs(a.theta[k] - b.theta[k]), kAgreement * scale)
            << what << " theta[" << k << "]";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Plants, OnShippedPlants,
                         ::testing::ValuesIn(tu::AllPlantCases()),
                         [](const auto& param_info) {
                           return param_info.param.plant;
                         });

// A chain of twelve bodies on alternating hinges (z, y, x) with a slide joint
// fourth and ninth, gravity, armature, no damping (MuJoCo's Euler step then
// solves M q̈ = F − bias exactly, with no implicit damping term), no actuators
// (the controller's force is a generalised force, method §13).
std::string TwelveJointChain() {
  std::ostringstream xml;
  xml << R"(<mujoco model="chain12">
  <compiler angle="radian"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
)";
  const char* axes[] = {"0 0 1", "0 1 0", "1 0 0"};
  for (int i = 0; i < 12; ++i) {
    const bool slide = i == 3 || i == 8;
    xml << "<body name=\"b" << i << "\" pos=\"" << (i == 0 ? 0.0 : 0.2)
        << " 0 0\">\n"
        << "  <joint name=\"j" << i << "\" type=\""
        << (slide ? "slide" : "hinge") << "\" axis=\"" << axes[i % 3]
        << "\" armature=\"" << 0.01 * (i + 1) << "\"/>\n"
        << "  <geom type=\"capsule\" fromto=\"0 0 0 0.2 0.01 0\" size=\"0.02\" "
           "mass=\""
        << 1.0 - 0.05 * i << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  for (int i = 0; i < 12; ++i) xml << "</body>\n";
  xml << "  </worldbody>\n</mujoco>\n";
  return xml.str();
}

std::string TwelveJointScenario() {
  std::ostringstream toml;
  toml << "model = \"chain12.xml\"\nduration = 0.5\n[nominal]\n";
  for (int i = 0; i < 12; ++i) {
    toml << "q" << i + 1 << " = [{ sin = " << 0.05 + 0.01 * i
         << ", omega = " << 1.0 + 0.1 * i << " }]\n";
  }
  // The arm's gains (scenarios/arm-nominal.toml), but aidcr's γ = 1: at the
  // arm's 100 aidcr diverges on this chain within 7 ms.
  toml << "[gains]\nlambda = 20.0\nmaidcr_alpha = 0.02\naidcr_gamma = 1.0\n";
  return toml.str();
}

TEST(RunTimeControllers, AllSevenRunOnTwelveJoints) {
  const auto dir = tu::ScratchDir("run_time_chain12");
  tu::WriteFile(dir / "chain12.xml", TwelveJointChain());
  const Scenario s =
      ParseScenarioText(TwelveJointScenario(), dir / "chain12.toml");
  ASSERT_EQ(s.plant->dof(), 12);
  ASSERT_TRUE(s.plant->generalised_forces());
  ASSERT_EQ(s.plant->num_params(), 12 * 10 + 2 * 12);  // P = 144
  for (const ControllerDefinition* def : AllControllers()) {
    const EpisodeResult r = RunFor(s, MakeController(s, def->name));
    EXPECT_FALSE(r.diverged_at.has_value()) << def->name;
    EXPECT_EQ(r.cycles_run, 5000) << def->name;
    EXPECT_TRUE(std::isfinite(r.metrics.rms_e)) << def->name;
    EXPECT_EQ(r.metrics.theta.size(), 144u) << def->name;
  }
  // Computed torque with the true model: F = Y(q, q̇, r) Θ_true = M r + bias,
  // so the acceleration the engine realises in each step is the command r,
  // to rounding; with the 0.6 model it is not.
  auto worst_mismatch = [&](const ParamVector& theta0) {
    ControllerConfig config = ConfigFor(s, "ct");
    config.theta0 = theta0;
    Episode ep(s, MakeRunTimeBuiltin("ct", config, *s.plant));
    double worst = 0, scale = 0;
    for (long k = 0; k < ep.total_cycles(); ++k) {
      ep.Step();
      const AxisVector& r = ep.controller().last().r;
      worst = std::max(
          worst, (ep.last_realised_acceleration() - r).cwiseAbs().maxCoeff());
      scale = std::max(scale, r.cwiseAbs().maxCoeff());
    }
    return worst / scale;
  };
  EXPECT_LT(worst_mismatch(s.plant->theta_true()), 1e-9);
  EXPECT_GT(worst_mismatch(s.plant->theta_initial()), 1e-2);
}

TEST(RunTimeControllers, Refusals) {
  const Scenario s = tu::ShippedScenario("nominal");
  ControllerConfig config = ConfigFor(s, "ct");
  EXPECT_THROW(MakeRunTimeBuiltin("pid", config, *s.plant),
               std::invalid_argument);
  config.theta0 = ParamVector::Ones(18);
  EXPECT_THROW(MakeRunTimeBuiltin("ct", config, *s.plant),
               std::invalid_argument);
  config = ConfigFor(s, "ct");
  config.timestep = 0;
  EXPECT_THROW(MakeRunTimeBuiltin("ct", config, *s.plant),
               std::invalid_argument);
}

}  // namespace
}  // namespace rfpt
