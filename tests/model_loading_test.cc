// Every way a plant model can be unusable fails with a message naming the file
// and problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/mujoco_plant.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

std::string LoadError(const std::filesystem::path& path) {
  try {
    PlantModel::Load(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

std::filesystem::path Variant(const std::string& name, const std::string& from,
                              const std::string& to) {
  const std::string xml =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel()), from, to);
  return tu::WriteFile(tu::ScratchDir("model_" + name) / (name + ".xml"), xml);
}

TEST(ModelLoading, ShippedModelLoads) {
  auto plant = PlantModel::Load(tu::ShippedModel());
  const mjModel* m = plant->model();
  EXPECT_EQ(m->opt.timestep, 1e-4);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_EQ(m->nv, 2);
  EXPECT_EQ(m->nmocap, 2);
  EXPECT_GE(plant->ghost_mocap(0), 0);
  EXPECT_GE(plant->ghost_mocap(1), 0);
  EXPECT_EQ(m->dof_damping[0], 0);
  EXPECT_EQ(m->dof_armature[1], 0);
}

TEST(ModelLoading, MissingFile) {
  const auto path = tu::ScratchDir("missing") / "nope.xml";
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("nope.xml"), HasSubstr("no such file")));
}

TEST(ModelLoading, MalformedXml) {
  const auto path = tu::WriteFile(tu::ScratchDir("malformed") / "bad.xml",
                                  "<mujoco><worldbody>");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("bad.xml"), HasSubstr("not a valid MJCF")));
}

TEST(ModelLoading, MissingNumeric) {
  const auto path =
      Variant("no_beta2",
              R"(<numeric name="osc2_cubic_stiffness_beta" data="2"/>)", "");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("no_beta2.xml"), HasSubstr("missing"),
                    HasSubstr("osc2_cubic_stiffness_beta")));
}

TEST(ModelLoading, NonFiniteNumeric) {
  const auto path = Variant("nan_k1", R"(name="osc1_stiffness_k" data="100")",
                            R"(name="osc1_stiffness_k" data="nan")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("nan_k1.xml"), HasSubstr("osc1_stiffness_k"),
                    HasSubstr("not finite")));
}

TEST(ModelLoading, NumericWithTwoValues) {
  const auto path = Variant("two_mu", R"(name="osc1_damping_mu" data="1")",
                            R"(name="osc1_damping_mu" data="1 2")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("two_mu.xml"), HasSubstr("exactly one value")));
}

TEST(ModelLoading, NegativeMass) {
  const auto path = Variant("neg_mass", R"(mass="15")", R"(mass="-15")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("neg_mass.xml"), HasSubstr("mass")));
}

TEST(ModelLoading, NonFiniteMass) {
  const auto path = Variant("nan_mass", R"(mass="10")", R"(mass="nan")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("nan_mass.xml"), HasSubstr("mass")));
}

TEST(ModelLoading, WrongNumberOfJoints) {
  const auto path = Variant(
      "three_joints", R"(<inertial pos="0 0 0" mass="15")",
      R"(<joint name="extra" type="slide" axis="0 1 0"/><inertial pos="0 0 0" mass="15")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("three_joints.xml"), HasSubstr("2 slide joints"),
                    HasSubstr("found 3 joints")));
}

TEST(ModelLoading, HingeInsteadOfSlide) {
  const auto path = Variant("hinge", R"(name="slide2" type="slide")",
                            R"(name="slide2" type="hinge")");
  EXPECT_THAT(LoadError(path),
              AllOf(HasSubstr("hinge.xml"), HasSubstr("not a slide joint")));
}

TEST(ModelLoading, MissingMotor) {
  const auto path = Variant(
      "one_motor",
      R"(<motor name="motor2" joint="slide2" gear="1" ctrllimited="false"/>)",
      "");
  EXPECT_THAT(LoadError(path), AllOf(HasSubstr("one_motor.xml"),
                                     HasSubstr("expected 2 motors")));
}

}  // namespace
}  // namespace rfpt
