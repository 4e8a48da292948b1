// Every way a plant model can be unusable fails with a message naming the file
// and problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "plants/registry.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

std::string LoadError(const std::filesystem::path& path) {
  tu::ScopedAllowMujocoWarnings allow;  // e.g. a NaN in the XML
  try {
    LoadPlant(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

std::filesystem::path Variant(const std::string& name, const std::string& from,
                              const std::string& to,
                              const std::string& model = "coupled_vdp.xml") {
  const std::string xml =
      tu::ReplaceOnce(tu::ReadFile(tu::ShippedModel(model)), from, to);
  return tu::WriteFile(tu::ScratchDir("model_" + name) / (name + ".xml"), xml);
}

TEST(ModelLoading, ShippedModelLoads) {
  auto plant = LoadPlant(tu::ShippedModel());
  EXPECT_EQ(plant->type_name(), "coupled_vdp");
  EXPECT_EQ(plant->dof(), 2);
  EXPECT_EQ(plant->num_params(), 12);
  const mjModel* m = plant->model();
  EXPECT_EQ(m->opt.timestep, 1e-4);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_EQ(m->nv, 2);
  EXPECT_EQ(m->dof_damping[0], 0);
  EXPECT_EQ(m->dof_armature[1], 0);
  // Physics only: no geom, light, camera or ghost costs a step (issue 16).
  EXPECT_EQ(m->ngeom, 0);
  EXPECT_EQ(m->nlight, 0);
  EXPECT_EQ(m->ncam, 0);
  EXPECT_EQ(m->nmocap, 0);
  EXPECT_EQ(plant->ghost_mocap(0), -1);
}

// The render scene includes the physics file: the same plant, its truth read
// from the included numerics, plus ghosts and display blocks.
TEST(ModelLoading, SceneIncludesThePhysics) {
  for (const tu::PlantCase& p : tu::AllPlantCases()) {
    const auto physics = LoadPlant(tu::ShippedModel(p.model));
    const std::string stem = p.model.substr(0, p.model.size() - 4);
    const auto scene = LoadPlant(tu::ShippedModel(stem + "_scene.xml"));
    EXPECT_EQ(scene->type_name(), physics->type_name());
    EXPECT_EQ(scene->theta_true(), physics->theta_true());
    const mjModel* m = scene->model();
    EXPECT_EQ(m->nmocap, 2 * physics->dof()) << p.plant;  // ghosts, blocks
    EXPECT_GT(m->ngeom, 0);
    EXPECT_EQ(m->ncam, 1);
    for (int i = 0; i < physics->dof(); ++i) {
      EXPECT_GE(scene->ghost_mocap(i), 0);
      const std::string display = "display" + std::to_string(i + 1);
      EXPECT_GE(mj_name2id(m, mjOBJ_BODY, display.c_str()), 0) << display;
      EXPECT_EQ(scene->qpos_adr(i), physics->qpos_adr(i));
    }
    EXPECT_TRUE(AllPass(scene->SelfCheck(1.0))) << p.plant;
  }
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

TEST(ModelLoading, ChainLoadsAsThreeOscillators) {
  auto plant = LoadPlant(tu::ShippedModel("vdp_chain3.xml"));
  EXPECT_EQ(plant->type_name(), "vdp_chain3");
  EXPECT_EQ(plant->dof(), 3);
  EXPECT_EQ(plant->num_params(), 18);
  EXPECT_EQ(plant->parameters()[12].key, "osc3.m");
  EXPECT_EQ(plant->theta_true()(14), 1.5 * 3);  // μ3·c
  EXPECT_EQ(plant->model()->ngeom, 0);
}

TEST(ModelLoading, PlantTypeIsNamedByTheFile) {
  // Without the tag a file is method §13's generic rigid-body plant: here
  // two bodies on slides, without the van der Pol forces.
  const auto untagged = LoadPlant(Variant(
      "no_type", R"(<text name="rfpt_plant" data="coupled_vdp"/>)", ""));
  EXPECT_EQ(untagged->type_name(), "rigid");
  EXPECT_EQ(untagged->num_params(), 2 * 10 + 2 * 2);
  EXPECT_THAT(
      LoadError(Variant("bad_type", R"(data="coupled_vdp")",
                        R"(data="coupled_vdq")")),
      AllOf(HasSubstr("bad_type.xml"),
            HasSubstr("unknown plant type \"coupled_vdq\""),
            HasSubstr("known: coupled_vdp, vdp_chain3"), HasSubstr("rigid")));
}

TEST(ModelLoading, UnusableTimestepsAreRejected) {
  for (const char* h : {"0", "-1e-4", "nan", "1e-300", "5"}) {
    const std::string name =
        std::string("timestep_") + (h[0] == '-' ? "neg" : h);
    EXPECT_THAT(LoadError(Variant(name, R"(timestep="1e-4")",
                                  std::string("timestep=\"") + h + "\"")),
                AllOf(HasSubstr(name + ".xml"), HasSubstr("timestep")))
        << h;
  }
}

TEST(ModelLoading, TermsEq1DoesNotModelAreRejected) {
  struct Case {
    const char* name;
    const char* from;
    const char* to;
    const char* says;
  };
  const Case cases[] = {
      {"damping", R"(name="slide1" type="slide" axis="1 0 0" damping="0")",
       R"(name="slide1" type="slide" axis="1 0 0" damping="0.5")", "damping"},
      {"armature", R"(damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="15")",
       R"(damping="0" armature="0.1" limited="false"/>
      <inertial pos="0 0 0" mass="15")",
       "armature"},
      {"limited", R"(armature="0" limited="false")",
       R"(armature="0" limited="true" range="-1 1")", "limited"},
      {"gear", R"(joint="slide1" gear="1")", R"(joint="slide1" gear="2")",
       "gear 1"},
      {"ctrlrange", R"(joint="slide2" gear="1" ctrllimited="false")",
       R"(joint="slide2" gear="1" ctrllimited="true" ctrlrange="-5 5")",
       "ctrllimited"},
      {"gravity", R"(gravity="0 0 0")", R"(gravity="-9.81 0 0")", "gravity"},
  };
  for (const Case& c : cases) {
    EXPECT_THAT(
        LoadError(Variant(c.name, c.from, c.to)),
        AllOf(HasSubstr(std::string(c.name) + ".xml"), HasSubstr(c.says)))
        << c.name;
  }
}

// MuJoCo compiles "nan" and "inf" (with a warning): every plant refuses a
// model number that is not finite, in one line naming element and attribute,
// instead of a run that diverges at t = 0.
TEST(ModelLoading, NonFiniteNumbersAreRefusedByElementAndAttribute) {
  struct Case {
    const char* name;
    const char* model;
    const char* from;
    const char* to;
    const char* element;
    const char* attribute;
  };
  const Case cases[] = {
      {"nan_damping", "spatial_arm3.xml", R"(damping="0.5")",
       R"(damping="nan")", R"(joint "shoulder")", "damping"},
      {"nan_armature", "spatial_arm3.xml", R"(armature="0.02")",
       R"(armature="nan")", R"(joint "shoulder")", "armature"},
      {"nan_axis", "spatial_arm3.xml", R"(axis="0 1 0" damping="0.3")",
       R"(axis="0 nan 0" damping="0.3")", R"(joint "elbow")", "axis"},
      {"inf_pos", "spatial_arm3.xml", R"(body name="forearm" pos="0.6 0 0.1")",
       R"(body name="forearm" pos="0.6 inf 0.1")", R"(body "forearm")", "pos"},
      {"inf_gravity", "spatial_arm3.xml", R"(gravity="0 0 -9.81")",
       R"(gravity="0 0 -inf")", "option", "gravity"},
      {"nan_gravity_arm", "planar_arm2.xml", R"(gravity="0 0 -9.81")",
       R"(gravity="nan 0 -9.81")", "option", "gravity"},
  };
  for (const Case& c : cases) {
    const std::string error = LoadError(Variant(c.name, c.from, c.to, c.model));
    EXPECT_THAT(error, AllOf(HasSubstr(std::string(c.name) + ".xml"),
                             HasSubstr(c.element), HasSubstr(c.attribute),
                             HasSubstr("not a finite number")))
        << c.name;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// Flags that silently take away what a plant's equations say: the
// controller's force (actuation, with motors), the plant's passive forces,
// the arm's gravity (its Θ holds it). The generic plant follows a model
// without gravity, so it keeps that flag.
TEST(ModelLoading, FlagsThatSilenceThePlantsEquationsAreRefused) {
  const std::string contact = R"(<flag contact="disable"/>)";
  auto with_flag = [&](const std::string& name, const std::string& flag,
                       const std::string& model) {
    return Variant(name, contact,
                   R"(<flag contact="disable" )" + flag + R"(="disable"/>)",
                   model);
  };
  for (const char* model :
       {"coupled_vdp.xml", "planar_arm2.xml", "spatial_arm3.xml"}) {
    const std::string stem(model, std::strlen(model) - 4);
    EXPECT_THAT(LoadError(with_flag("actuation_" + stem, "actuation", model)),
                AllOf(HasSubstr("actuation_" + stem + ".xml"),
                      HasSubstr(R"(<flag actuation="disable"/>)")));
    EXPECT_THAT(LoadError(with_flag("passive_" + stem, "passive", model)),
                AllOf(HasSubstr("passive_" + stem + ".xml"),
                      HasSubstr(R"(<flag passive="disable"/>)")));
  }
  EXPECT_THAT(LoadError(with_flag("gravity_arm", "gravity", "planar_arm2.xml")),
              AllOf(HasSubstr("gravity_arm.xml"),
                    HasSubstr(R"(<flag gravity="disable"/>)")));
  EXPECT_EQ(
      LoadError(with_flag("gravity_rigid", "gravity", "spatial_arm3.xml")),
      "(loaded without error)");
}

}  // namespace
}  // namespace rfpt
