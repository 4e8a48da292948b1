// Method §13's generic plant through the loader: which files become it, its
// axes, Θ and names, its array interface (against the regressor and the
// engine), its P0 and rank, and what it refuses.
#include "plants/rigid/rigid_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cli_util.h"
#include "control/controller.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "plants/registry.h"
#include "plants/rigid/rigid_regressor.h"
#include "sim/episode.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string LoadError(const std::filesystem::path& path) {
  try {
    LoadPlant(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(RigidPlant, AnUntaggedTreeIsTheGenericPlant) {
  const auto plant = LoadPlant(tu::ShippedModel("spatial_arm3.xml"));
  EXPECT_EQ(plant->type_name(), "rigid");
  EXPECT_EQ(plant->dof(), 3);
  EXPECT_EQ(plant->num_params(), 36);
  EXPECT_EQ(plant->parameters()[0].key, "base_link.m");
  EXPECT_TRUE(plant->parameters()[0].positive);
  EXPECT_EQ(plant->parameters()[35].key, "elbow.armature");
  EXPECT_EQ(plant->parameters()[35].unit, "kg m²");
  EXPECT_EQ(plant->axes()[2].name, "q3");
  EXPECT_EQ(plant->axes()[2].force_unit, "N m");
  EXPECT_TRUE(plant->theta_initial() == ParamVector(0.6 * plant->theta_true()));
  const MjModelPtr m(mj_copyModel(nullptr, plant->model()));
  EXPECT_TRUE(Eigen::VectorXd(plant->theta_true()) ==
              RigidTree(m.get()).ThetaTrue());
}

TEST(RigidPlant, TaggedRigidToo) {
  const auto dir = tu::ScratchDir("rigid_tagged");
  const std::string text =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel("planar_arm2.xml")),
                      R"(data="planar_arm2")", R"(data="rigid")");
  const auto plant = LoadPlant(tu::WriteFile(dir / "arm.xml", text));
  EXPECT_EQ(plant->type_name(), "rigid");
  EXPECT_EQ(plant->num_params(), 24);
}

// The array interface is the regressor's, row-major; M̂ is ∂(YΘ)/∂a.
TEST(RigidPlant, ArrayInterfaceMatchesTheEngine) {
  const auto plant = LoadPlant(tu::ShippedModel("spatial_arm3.xml"));
  const int n = plant->dof(), p = plant->num_params();
  const Eigen::Vector3d q(0.3, -0.8, 1.2), qd(0.5, -1, 2), a(1, 2, -3);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> y(n,
                                                                           p);
  plant->EvalRegressor(q.data(), qd.data(), qd.data(), a.data(), y.data());
  MjDataPtr d = plant->MakeData();
  for (int i = 0; i < n; ++i) {
    d->qpos[plant->qpos_adr(i)] = q(i);
    d->qvel[plant->dof_adr(i)] = qd(i);
    d->qacc[plant->dof_adr(i)] = a(i);
  }
  mj_inverse(plant->model(), d.get());
  const Eigen::VectorXd theta = plant->theta_true();
  const Eigen::VectorXd tau = y * theta;
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(tau(i), d->qfrc_inverse[plant->dof_adr(i)], 1e-9);

  Eigen::Matrix3d mhat;
  plant->EvalInertia(q.data(), theta.data(), false, mhat.data());
  mj_forward(plant->model(), d.get());
  Eigen::Matrix3d full;
  mj_fullM(plant->model(), full.data(), d->qM);
  EXPECT_LE((mhat - full).cwiseAbs().maxCoeff(), 1e-12);
  // Clamped: a negative-definite model comes back with eigenvalues 1e-6.
  const Eigen::VectorXd negative = -theta;
  Eigen::Matrix3d clamped;
  plant->EvalInertia(q.data(), negative.data(), true, clamped.data());
  const Eigen::Vector3d values =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(clamped).eigenvalues();
  EXPECT_NEAR(values.maxCoeff(), 1e-6, 1e-12);
}

// The shipped files: the two-link arm's generic copy (planar_arm2.xml
// without its rfpt_plant tag) and the spatial arm.
TEST(RigidPlant, SelfCheckPassesWithItsRank) {
  for (const char* file : {"planar_arm2_rigid.xml", "spatial_arm3.xml"}) {
    const auto plant = LoadPlant(tu::ShippedModel(file));
    ASSERT_EQ(plant->type_name(), "rigid");
    const std::vector<PlantCheckResult> parts = plant->SelfCheck(2.0);
    ASSERT_EQ(parts.size(), 4u);
    for (const PlantCheckResult& r : parts) {
      EXPECT_TRUE(r.pass()) << file << ": " << r.check << " " << r.max_error;
      std::cout << file << ": " << r.claim << ": " << r.max_error << "\n";
    }
    EXPECT_EQ(parts[0].steps, kRigidCheckStates);
    const std::vector<std::string> notes = plant->Notes();
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_THAT(notes[0], HasSubstr(std::string(file) == "planar_arm2_rigid.xml"
                                        ? "identifiable: 9 of 24"
                                        : "identifiable: 19 of 36"));
  }
}

// The built-ins at the model's N and P (control/run_time_controllers.h).
TEST(RigidPlant, BuiltinControllersAreBuiltForIt) {
  const auto plant = LoadPlant(tu::ShippedModel("arm6.xml"));
  ASSERT_EQ(plant->num_params(), 72);
  ControllerConfig config;
  config.theta0 = plant->theta_initial();
  config.gains = ControllerNamed("rfpt-maidcr").Defaults();
  const auto c = plant->MakeBuiltin("rfpt-maidcr", config);
  EXPECT_EQ(c->name(), "rfpt-maidcr");
  EXPECT_EQ(c->theta_hat().size(), 72u);
  EXPECT_THROW(plant->MakeBuiltin("pid", config), std::invalid_argument);
}

// Without actuators the controller's force is a generalised force on each
// dof (method §13): the same run as through one gear-1 motor per joint.
TEST(RigidPlant, WithoutActuatorsTheForceIsGeneralised) {
  const auto dir = tu::ScratchDir("rigid_motorless");
  const std::string with_motors =
      tu::ReadFile(tu::ShippedModel("spatial_arm3.xml"));
  std::string without = with_motors;
  without.erase(without.find("<actuator>"),
                without.find("</actuator>") + 11 - without.find("<actuator>"));
  tu::WriteFile(dir / "motors.xml", with_motors);
  tu::WriteFile(dir / "bare.xml", without);
  const auto bare = LoadPlant(dir / "bare.xml");
  EXPECT_TRUE(bare->generalised_forces());
  EXPECT_EQ(bare->actuator(0), -1);
  EXPECT_TRUE(AllPass(bare->SelfCheck(1.0)));
  const std::string scenario =
      "duration = 1.0\n[nominal]\nq1 = [{ sin = 0.3, omega = 1.0 }]\n"
      "q2 = [{ const = 0.5 }, { sin = 0.2, omega = 1.5 }]\n"
      "q3 = [{ const = -0.8 }, { sin = 0.3, omega = 2.0 }]\n"
      "[gains]\nlambda = 20.0\n";
  for (const char* controller : {"ct", "slotine-li"}) {
    Metrics m[2];
    int k = 0;
    for (const char* file : {"motors.xml", "bare.xml"}) {
      const Scenario s = ParseScenarioText(
          "model = \"" + std::string(file) + "\"\n" + scenario, dir / "s.toml");
      Episode ep(s, MakeController(s, controller));
      m[k++] = ep.Run().metrics;
    }
    EXPECT_GT(m[0].rms_e, 0) << controller;
    EXPECT_NEAR(m[0].rms_e, m[1].rms_e, 1e-9 * m[0].rms_e) << controller;
    EXPECT_NEAR(m[0].rms_F, m[1].rms_F, 1e-9 * m[0].rms_F) << controller;
  }
}

TEST(RigidPlant, RefusalsNameFileElementAndAttribute) {
  const auto dir = tu::ScratchDir("rigid_refused");
  const std::string limited = tu::ReplaceOnce(
      tu::ReadFile(tu::ShippedModel("spatial_arm3.xml")),
      R"(name="elbow" type="hinge")",
      R"(name="elbow" type="hinge" limited="true" range="-1 1")");
  EXPECT_THAT(LoadError(tu::WriteFile(dir / "limited.xml", limited)),
              AllOf(HasSubstr("limited.xml: joint \"elbow\""),
                    HasSubstr(R"(limited="true")")));
  // More joints than a run takes (kMaxAxes = 32): refused, naming the cap.
  std::string chain = "<mujoco><worldbody>";
  for (int i = 0; i <= kMaxAxes; ++i) {
    chain +=
        "<body pos=\"0.1 0 0\"><joint type=\"hinge\" axis=\"0 1 0\"/>"
        "<geom size=\"0.01\" mass=\"0.1\" contype=\"0\" "
        "conaffinity=\"0\"/>";
  }
  for (int i = 0; i <= kMaxAxes; ++i) chain += "</body>";
  chain += "</worldbody></mujoco>";
  EXPECT_THAT(LoadError(tu::WriteFile(dir / "chain33.xml", chain)),
              AllOf(HasSubstr("chain33.xml"), HasSubstr("N = 33"),
                    HasSubstr("kMaxAxes")));
}

// compare runs all seven built-ins on each shipped generic model's scenarios,
// named as <model>/<scenario>.
TEST(RigidPlant, CompareRunsEveryBuiltinOnTheShippedModels) {
  const auto dir = tu::ScratchDir("rigid_compare");
  for (const char* model :
       {"spatial_arm3", "arm6", "branched_tree", "planar_arm2_rigid"}) {
    const std::string m(model);
    const tu::CliResult r = tu::RunCli("compare -s " + m + "/nominal," + m +
                                       "/disturbed --duration 0.05 " +
                                       "--jobs 2 --out " + (dir / m).string());
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    for (const char* c :
         {"pd", "ct", "aidcr", "maidcr", "rfpt", "rfpt-maidcr", "slotine-li"}) {
      EXPECT_THAT(r.out, HasSubstr(std::string("\n") + c + " ")) << m;
    }
    EXPECT_EQ(r.out.find("DIVERGED"), std::string::npos) << r.out;
  }
}

// plant-check on a model it has never seen: P0 (i)–(iv) and the rank; a
// refused file is one line and exit 2.
TEST(RigidPlant, PlantCheckCommand) {
  const tu::CliResult ok =
      tu::RunCli("plant-check --duration 1 -m " +
                 tu::ShippedModel("spatial_arm3.xml").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_THAT(ok.out, AllOf(HasSubstr("plant rigid"), HasSubstr("mj_inverse"),
                            HasSubstr("mj_fullM"), HasSubstr("P0 iii"),
                            HasSubstr("identifiable: 19 of 36")));
  EXPECT_EQ(ok.out.find("FAIL"), std::string::npos) << ok.out;
  // Every shipped generic model passes, with its rank.
  for (const auto& [file, rank] :
       std::vector<std::pair<std::string, std::string>>{
           {"arm6.xml", "46 of 72"},
           {"branched_tree.xml", "35 of 62"},
           {"planar_arm2_rigid.xml", "9 of 24"}}) {
    const tu::CliResult r = tu::RunCli("plant-check --duration 1 -m " +
                                       tu::ShippedModel(file).string());
    EXPECT_EQ(r.exit_code, 0) << file << r.out << r.err;
    EXPECT_THAT(r.out, AllOf(HasSubstr("plant rigid"),
                             HasSubstr("identifiable: " + rank)))
        << file;
    EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  }
  const auto dir = tu::ScratchDir("rigid_cli");
  const std::string frictional = tu::ReplaceOnce(
      tu::ReadFile(tu::ShippedModel("spatial_arm3.xml")), R"(damping="0.5")",
      R"(damping="0.5" frictionloss="0.2")");
  const tu::CliResult refused = tu::RunCli(
      "plant-check -m " + tu::WriteFile(dir / "dry.xml", frictional).string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err,
              AllOf(HasSubstr("dry.xml"), HasSubstr("joint \"shoulder\""),
                    HasSubstr(R"(frictionloss="0.2")")));
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1)
      << refused.err;
}

}  // namespace
}  // namespace rfpt
