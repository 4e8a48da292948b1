// Method §13's refusals: each is one line naming the element and the
// attribute, and the model without the offending part is accepted.
#include "plants/rigid/rigid_model_checks.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "plants/rigid/rigid_regressor.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;

// A two-joint arm the generic plant takes; each case edits one piece of it.
constexpr const char* kBase = R"(<mujoco>
  <option gravity="0 0 -9.81"><flag contact="disable"/></option>
  <worldbody>
    <body name="link1">
      <joint name="shoulder" type="hinge" axis="0 1 0" damping="0.5"/>
      <geom name="g1" type="capsule" fromto="0 0 0 0.5 0 0" size="0.04"/>
      <body name="link2" pos="0.5 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom name="g2" type="capsule" fromto="0 0 0 0.4 0 0" size="0.03"/>
      </body>
    </body>
    <!--extra-->
  </worldbody>
  <!--tendon-->
  <actuator>
    <motor name="m1" joint="shoulder" gear="1"/>
    <motor name="m2" joint="elbow" gear="1"/>
  </actuator>
  <!--equality-->
</mujoco>)";

MjModelPtr Compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml.data(),
              xml.size());
  char error[1024] = "";
  MjModelPtr m(mj_loadXML("model.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error("does not compile: " + xml);
  return m;
}

// The refusal's message, or "(accepted)".
std::string Refusal(const std::string& xml) {
  const MjModelPtr m = Compile(xml);
  try {
    RefuseUnsupportedRigidModel(m.get());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

struct Case {
  const char* name;
  const char* from;  // replaced in kBase …
  const char* to;    // … by this
  const char* element;
  const char* attribute;
};

class Refused : public ::testing::TestWithParam<Case> {};

TEST_P(Refused, InOneLineNamingElementAndAttribute) {
  const Case& c = GetParam();
  const std::string message = Refusal(tu::ReplaceOnce(kBase, c.from, c.to));
  EXPECT_NE(message.find(c.element), std::string::npos) << message;
  EXPECT_NE(message.find(c.attribute), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

const Case kCases[] = {
    {"ball", R"(name="elbow" type="hinge")", R"(name="elbow" type="ball")",
     R"(joint "elbow")", R"(type="ball")"},
    {"free", "<!--extra-->",
     R"(<body name="box" pos="0 0 2"><freejoint name="float"/><geom size="0.1"/></body>)",
     R"(joint "float")", R"(type="free")"},
    {"limited", R"(name="elbow" type="hinge")",
     R"(name="elbow" type="hinge" limited="true" range="-1 1")",
     R"(joint "elbow")", R"(limited="true")"},
    {"frictionloss", R"(damping="0.5")", R"(damping="0.5" frictionloss="0.1")",
     R"(joint "shoulder")", R"(frictionloss="0.1")"},
    {"stiffness", R"(damping="0.5")", R"(damping="0.5" stiffness="3")",
     R"(joint "shoulder")", R"(stiffness="3")"},
    {"equality", "<!--equality-->",
     R"(<equality><joint name="couple" joint1="shoulder" joint2="elbow"/></equality>)",
     R"(equality "couple")", "equality constraints"},
    {"tendon", "<!--tendon-->",
     R"(<tendon><fixed name="sum"><joint joint="shoulder" coef="1"/></fixed></tendon>)",
     R"(tendon "sum")", "tendons"},
    {"gear", R"(joint="elbow" gear="1")", R"(joint="elbow" gear="2")",
     R"(actuator "m2")", R"(gear="2")"},
    {"ctrllimited", R"(joint="elbow" gear="1")",
     R"(joint="elbow" gear="1" ctrllimited="true" ctrlrange="-1 1")",
     R"(actuator "m2")", R"(ctrllimited="true")"},
    {"forcelimited", R"(joint="elbow" gear="1")",
     R"(joint="elbow" gear="1" forcelimited="true" forcerange="-1 1")",
     R"(actuator "m2")", R"(forcelimited="true")"},
    {"position_servo", R"(<motor name="m2" joint="elbow" gear="1"/>)",
     R"(<position name="m2" joint="elbow" kp="10"/>)", R"(actuator "m2")",
     R"(biastype="affine")"},
    {"gain", R"(<motor name="m2" joint="elbow" gear="1"/>)",
     R"(<general name="m2" joint="elbow" gainprm="2"/>)", R"(actuator "m2")",
     R"(gainprm="2")"},
    {"filter", R"(<motor name="m2" joint="elbow" gear="1"/>)",
     R"(<general name="m2" joint="elbow" dyntype="filter" dynprm="0.1"/>)",
     R"(actuator "m2")", R"(dyntype="filter")"},
    {"jointinparent", R"(<motor name="m2" joint="elbow" gear="1"/>)",
     R"(<motor name="m2" jointinparent="elbow" gear="1"/>)", R"(actuator "m2")",
     "must act on a joint"},
    {"two_motors", R"(<motor name="m2" joint="elbow" gear="1"/>)",
     R"(<motor name="m2" joint="shoulder" gear="1"/>)", R"(joint "shoulder")",
     R"(actuator "m2")"},
    {"unmotored_joint", R"(<motor name="m2" joint="elbow" gear="1"/>)", "",
     R"(joint "elbow")", "has no motor"},
    {"fluid", R"(gravity="0 0 -9.81")", R"(gravity="0 0 -9.81" density="1.2")",
     "option", R"(density="1.2")"},
    {"passive_off", R"(<flag contact="disable"/>)",
     R"(<flag contact="disable" passive="disable"/>)", "option",
     R"(passive="disable")"},
};

INSTANTIATE_TEST_SUITE_P(Rigid, Refused, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(RigidModelChecks, TheBaseModelIsAccepted) {
  EXPECT_EQ(Refusal(kBase), "(accepted)");
}

// What is allowed: no actuators at all (generalised forces), contacts on but
// impossible (contype/conaffinity 0, or only between a body and its parent).
TEST(RigidModelChecks, AcceptsWhatSection13Allows) {
  const std::string no_motors = tu::ReplaceOnce(
      tu::ReplaceOnce(kBase, R"(<motor name="m1" joint="shoulder" gear="1"/>)",
                      ""),
      R"(<motor name="m2" joint="elbow" gear="1"/>)", "");
  EXPECT_EQ(Refusal(no_motors), "(accepted)");
  const std::string no_contype = tu::ReplaceOnce(
      tu::ReplaceOnce(
          tu::ReplaceOnce(kBase, R"(<flag contact="disable"/>)", ""),
          R"(name="g1")", R"(name="g1" contype="0" conaffinity="0")"),
      R"(name="g2")", R"(name="g2" contype="0" conaffinity="0")");
  EXPECT_EQ(Refusal(no_contype), "(accepted)");
  // link1 and link2 are parent and child: the engine filters their contacts.
  EXPECT_EQ(Refusal(tu::ReplaceOnce(kBase, R"(<flag contact="disable"/>)", "")),
            "(accepted)")
      << "parent–child contacts are filtered";
}

// A body on the world that can touch the arm is a possible contact.
TEST(RigidModelChecks, RefusesAFloorTheArmCanTouch) {
  const std::string xml = tu::ReplaceOnce(
      tu::ReplaceOnce(kBase, R"(<flag contact="disable"/>)", ""),
      "<!--extra-->", R"(<geom name="floor" type="plane" size="1 1 0.1"/>)");
  const std::string message = Refusal(xml);
  EXPECT_NE(message.find(R"(geom "floor": contype="1" conaffinity="1")"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(R"(geom "g2")"), std::string::npos) << message;
}

// An explicit <pair> collides whatever the bodies (unless contacts are off).
TEST(RigidModelChecks, RefusesAContactPair) {
  const std::string pair = tu::ReplaceOnce(
      kBase, "<!--tendon-->",
      R"(<contact><pair name="touch" geom1="g1" geom2="g2"/></contact>)");
  EXPECT_EQ(Refusal(pair), "(accepted)") << "contacts are disabled";
  const std::string message =
      Refusal(tu::ReplaceOnce(pair, R"(<flag contact="disable"/>)", ""));
  EXPECT_NE(message.find(R"(contact pair "touch")"), std::string::npos)
      << message;
  EXPECT_NE(message.find(R"(contact="disable")"), std::string::npos) << message;
}

// The regressor refuses what the checks refuse.
TEST(RigidModelChecks, RigidTreeRefusesToo) {
  const MjModelPtr m = Compile(tu::ReplaceOnce(
      kBase, R"(name="elbow" type="hinge")", R"(name="elbow" type="ball")"));
  EXPECT_THROW(RigidTree{m.get()}, std::invalid_argument);
}

// Every shipped generic model passes the checks.
TEST(RigidModelChecks, ShippedGenericModelsAreAccepted) {
  for (const char* file : {"planar_arm2.xml", "spatial_arm3.xml", "arm6.xml",
                           "branched_tree.xml", "planar_arm2_rigid.xml"}) {
    EXPECT_EQ(Refusal(tu::ReadFile(tu::ShippedModel(file))), "(accepted)")
        << file;
  }
}

}  // namespace
}  // namespace rfpt
