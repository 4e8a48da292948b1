// Scenario TOML files: the shipped ones, every error class, and --set
// overrides.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiment/load_scenario.h"
#include "test_util.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace tu = testing_util;

std::filesystem::path Shipped(const std::string& name) {
  return tu::DataDir() / "scenarios" / (name + ".toml");
}

void ExpectSameSines(const SineSum& a, const SineSum& b) {
  ASSERT_EQ(a.terms.size(), b.terms.size());
  for (size_t i = 0; i < a.terms.size(); ++i) {
    EXPECT_EQ(a.terms[i].amplitude, b.terms[i].amplitude);
    EXPECT_EQ(a.terms[i].omega, b.terms[i].omega);
    EXPECT_EQ(a.terms[i].phase, b.terms[i].phase);
    EXPECT_EQ(a.terms[i].cosine, b.terms[i].cosine);
  }
}

class ShippedScenario : public ::testing::TestWithParam<bool> {};

TEST_P(ShippedScenario, EqualsTheSpecDefaults) {
  const bool disturbed = GetParam();
  const Scenario file =
      LoadScenarioFile(Shipped(disturbed ? "disturbed" : "nominal"));
  const Scenario spec = BuiltinScenario(disturbed, file.plant);
  EXPECT_EQ(file.name, spec.name);
  EXPECT_EQ(file.plant->type_name(), "coupled_vdp");
  EXPECT_EQ(file.duration, 20.0);
  EXPECT_EQ(file.trace_every, 10);
  for (int i = 0; i < 2; ++i)
    ExpectSameSines(file.nominal.axis[i], spec.nominal.axis[i]);
  EXPECT_EQ(file.disturbance.enabled, disturbed);
  if (disturbed) {
    EXPECT_EQ(file.disturbance.start, 4.0);
    EXPECT_EQ(file.disturbance.end, 8.0);
    for (int i = 0; i < 2; ++i)
      ExpectSameSines(file.disturbance.force[i], spec.disturbance.force[i]);
  }
  EXPECT_EQ(file.theta0, spec.theta0);
  EXPECT_EQ(file.theta0, file.plant->theta_initial());
  EXPECT_TRUE(file.gains.empty());  // every gain at its declared default
  EXPECT_TRUE(file.controller_gains.empty());
  EXPECT_EQ(file.windows.window_start, 4.0);
  EXPECT_EQ(file.windows.window_end, 8.0);
  EXPECT_EQ(file.windows.late_fraction, 0.25);
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedScenario, ::testing::Bool());

TEST(Trajectory, MatchesSpecFormulaAndDerivatives) {
  const Scenario s = LoadScenarioFile(Shipped("disturbed"));
  for (double t : {0.0, 0.37, 5.5, 19.9}) {
    const NominalState n = s.nominal.At(t);
    EXPECT_NEAR(n.q(0), std::sin(t) + 0.3 * std::sin(2.3 * t), 1e-15);
    EXPECT_NEAR(n.q(1), 0.8 * std::cos(1.7 * t) + 0.2 * std::sin(3.1 * t),
                1e-15);
    // Derivatives against central differences.
    const double dt = 1e-5;
    const NominalState a = s.nominal.At(t - dt), b = s.nominal.At(t + dt);
    EXPECT_NEAR(n.qd(0), (b.q(0) - a.q(0)) / (2 * dt), 1e-8);
    EXPECT_NEAR(n.qdd(1), (b.qd(1) - a.qd(1)) / (2 * dt), 1e-7);
  }
  const double t = 5.5, w = std::sin(M_PI * (t - 4) / 4);
  EXPECT_NEAR(s.disturbance.At(t)(0), 30 * w * std::sin(3 * t), 1e-12);
  EXPECT_NEAR(s.disturbance.At(t)(1), -40 * w * std::cos(2 * t), 1e-12);
  EXPECT_EQ(s.disturbance.At(3.999)(0), 0);
  EXPECT_EQ(s.disturbance.At(8.0)(1), 0);
}

// A variant of nominal.toml with one text replaced, written next to the model
// reference.
std::filesystem::path Variant(const std::string& name, const std::string& from,
                              const std::string& to) {
  std::string text = tu::ReadFile(Shipped("nominal"));
  text = tu::ReplaceOnce(text, "\"../models/coupled_vdp.xml\"",
                         "\"" + tu::ShippedModel().string() + "\"");
  if (!from.empty()) text = tu::ReplaceOnce(text, from, to);
  return tu::WriteFile(tu::ScratchDir("scenario_" + name) / (name + ".toml"),
                       text);
}

std::string LoadError(const std::filesystem::path& file,
                      const std::vector<ScenarioOverride>& o = {}) {
  try {
    LoadScenarioFile(file, o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

// toml++ 3.3.0's parse_key precondition fails on these (fixed upstream later):
// an error, never an abort or an assumption (see the top of
// io/toml_parse.h), in the file and in --set.
TEST(ScenarioErrors, InputsThatBreakTheTomlParsersPreconditions) {
  const std::filesystem::path file = tu::ScratchDir("scenario_pre") / "p.toml";
  for (const char* text : {"[}", "[[[1]]]", "a = 1\n[}\n"}) {
    try {
      ParseScenarioText(text, file);
      ADD_FAILURE() << text << ": parsed";
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(),
                  AllOf(HasSubstr("p.toml"), HasSubstr("not valid TOML")))
          << text;
    }
  }
  try {
    LoadScenarioFile(Shipped("nominal"), {ParseOverride("gains.lambda=[}")});
    ADD_FAILURE() << "--set gains.lambda=[} loaded";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set gains.lambda"));
  }
}

std::string Utf8(char32_t c) {
  std::string out;
  if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
  }
  out += static_cast<char>(0x80 | (c & 0x3F));
  return out;
}

// toml++ 3.3.0's is_non_ascii_horizontal_whitespace() is undefined behaviour
// for most of U+00A1..U+FEFE (tests/fuzz/ubsan_ignore.txt). What the shipped
// build (Debian's GCC-built library) makes of every such code point where the
// parser asks: after a value, an error; after a line-ending backslash in a
// multi-line string, the character kept (or trimmed, for toml++'s non-ASCII
// whitespace), nothing else.
TEST(ScenarioErrors, NonAsciiWhereTomlWantsWhitespace) {
  const std::filesystem::path file = Shipped("nominal");
  const Scenario keep_plant_loaded = LoadScenarioFile(file);
  const std::string text = tu::ReadFile(file);
  const size_t at = text.find("description = ");
  const size_t end = text.find('\n', at);
  long errors = 0, kept = 0, trimmed = 0;
  for (char32_t c = 0xA1; c < 0xFEFF; ++c) {
    if (c >= 0xD800 && c <= 0xDFFF) continue;  // surrogates: not characters
    const std::string u = Utf8(c);
    try {
      ParseScenarioText("x = 1 " + u + "\n", file);
    } catch (const ScenarioError& e) {
      ++errors;
    }
    std::string variant = text;
    variant.replace(at, end - at, "description = \"\"\"a\\\n" + u + "b\"\"\"");
    const std::string d = ParseScenarioText(variant, file).description;
    if (d == "a" + u + "b") {
      ++kept;
    } else if (d == "ab") {
      ++trimmed;
    } else {
      ADD_FAILURE() << "U+" << std::hex << static_cast<long>(c) << ": \"" << d
                    << "\"";
    }
  }
  const long code_points = 0xFEFF - 0xA1 - 0x800;
  EXPECT_EQ(errors, code_points);
  EXPECT_EQ(kept + trimmed, code_points);
  EXPECT_LT(trimmed, 30);  // U+3000, U+2000..U+200B and a few more
}

// [initial_model] scale = f: Θ̂_0 = f Θ_true of the model file (not of a
// [plant] scale mismatch, which the controllers never see); keys then
// override single entries; a factor that is not a finite number > 0 is
// refused naming the key.
TEST(InitialModelScale, ShorthandForAFactorOnThetaTrue) {
  const Scenario plain = tu::ShippedScenario("arm-nominal");
  const ParamVector truth = plain.plant->theta_true();
  const Scenario half = tu::ShippedScenarioWith(
      "arm-nominal", "[initial_model]\nscale = 0.5\n", "half");
  ASSERT_EQ(half.theta0.size(), truth.size());
  for (long k = 0; k < truth.size(); ++k)
    EXPECT_EQ(half.theta0(k), 0.5 * truth(k));
  const Scenario one_key = tu::ShippedScenarioWith(
      "arm-nominal", "[initial_model]\nscale = 0.5\na4 = 80.0\n", "one_key");
  EXPECT_EQ(one_key.theta0(3), 80.0);
  EXPECT_EQ(one_key.theta0(0), 0.5 * truth(0));
  const Scenario mismatch = tu::ShippedScenarioWith(
      "arm-nominal",
      "[plant.scale]\nlink1 = { m = 1.5 }\n[initial_model]\nscale = 1.0\n",
      "mismatch");
  EXPECT_NE(mismatch.plant->theta_true()(0), truth(0));
  EXPECT_EQ(mismatch.theta0(0), truth(0));
  // The generic plant (method §13) by its own names.
  const Scenario arm6 = tu::ShippedScenarioWith(
      "arm6/nominal", "[initial_model]\nscale = 0.9\n", "arm6/scaled");
  EXPECT_EQ(arm6.theta0(0), 0.9 * arm6.plant->theta_true()(0));
  for (const char* bad : {"0.0", "-0.6", "inf", "\"x\""}) {
    EXPECT_THAT(
        tu::ShippedScenarioErrorWith(
            "arm-nominal",
            std::string("[initial_model]\nscale = ") + bad + "\n", "bad"),
        AllOf(HasSubstr("bad.toml"), HasSubstr("initial_model.scale")))
        << bad;
  }
}

TEST(ScenarioText, ParsesLikeTheFile) {
  const std::filesystem::path file = Shipped("disturbed");
  const Scenario a = LoadScenarioFile(file);
  const Scenario b = ParseScenarioText(tu::ReadFile(file), file);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.disturbance.At(5.0), b.disturbance.At(5.0));
  EXPECT_EQ(a.plant, b.plant);  // the shared, cached plant
}

// The first pass needs no plant: a model file that does not exist is not
// opened, and what the plant does not decide is checked; the second binds the
// plant it is given as loading the file does.
TEST(ScenarioPasses, FirstNeedsNoPlantSecondBindsTheGivenOne) {
  const std::filesystem::path file = Shipped("disturbed");
  std::string text = tu::ReadFile(file);
  const std::string model = "model = \"../models/coupled_vdp.xml\"";
  ASSERT_NE(text.find(model), std::string::npos);
  std::string elsewhere = text;
  elsewhere.replace(elsewhere.find(model), model.size(),
                    "model = \"no/such/model.xml\"");
  const ParsedScenario away = ReadScenarioText(elsewhere, file);
  EXPECT_EQ(away.model(),
            (file.parent_path() / "no/such/model.xml").lexically_normal());
  EXPECT_EQ(away.values().plant, nullptr);
  EXPECT_EQ(away.values().duration, 20.0);
  EXPECT_THROW(ReadScenarioText(elsewhere, file, {ParseOverride("seed=-1")}),
               ScenarioError);

  const ParsedScenario parsed = ReadScenarioFile(file);
  const Scenario loaded = LoadScenarioFile(file);
  const Scenario bound = BindPlant(parsed, loaded.plant);
  EXPECT_EQ(bound.plant, loaded.plant);
  EXPECT_EQ(bound.theta0, loaded.theta0);
  EXPECT_EQ(bound.disturbance.At(5.0), loaded.disturbance.At(5.0));
  EXPECT_EQ(bound.nominal.At(3.0).q, loaded.nominal.At(3.0).q);
  // A second-pass error names the file, line and key as a first-pass one.
  std::string extra_axis = text;
  extra_axis.replace(extra_axis.find("[nominal]\n"), 10,
                     "[nominal]\nx9 = []\n");
  const ParsedScenario unbound = ReadScenarioText(extra_axis, file);
  try {
    BindPlant(unbound, loaded.plant);
    ADD_FAILURE() << "nominal.x9 was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("disturbed.toml:14: nominal.x9: unknown "
                                    "key for plant coupled_vdp"));
  }
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  const auto f =
      Variant("unknown_top", "duration = 20.0", "duration = 20.0\nspeed = 3");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("unknown_top.toml:8"), HasSubstr("speed"),
                    HasSubstr("unknown key")));
}

TEST(ShippedChain, HasThreeAxesAndTheThirdDisturbance) {
  const Scenario s = LoadScenarioFile(Shipped("chain3-disturbed"));
  EXPECT_EQ(s.plant->type_name(), "vdp_chain3");
  ASSERT_EQ(s.nominal.axis.size(), 3u);
  const double t = 5.5, w = std::sin(M_PI * (t - 4) / 4);
  EXPECT_NEAR(s.nominal.At(t).q(2),
              0.6 * std::sin(1.3 * t + 0.5) + 0.25 * std::cos(2.7 * t), 1e-15);
  EXPECT_NEAR(s.disturbance.At(t)(2), 10 * w * std::sin(1.9 * t), 1e-12);
  EXPECT_NEAR(s.disturbance.At(t)(0), 30 * w * std::sin(3 * t), 1e-12);
  EXPECT_EQ(s.theta0, s.plant->theta_initial());
  const Scenario hard = LoadScenarioFile(Shipped("chain3-hard"));
  EXPECT_NEAR(hard.disturbance.At(t)(2), 25 * w * std::sin(2.5 * t), 1e-12);
  // The pair's axis names do not fit the chain.
  EXPECT_THROW(LoadScenarioFile(Shipped("chain3-nominal"),
                                {ParseOverride("nominal.q4=[]")}),
               ScenarioError);
}

// The arm's scenarios (method §8.2): a constant term { const = a } and the
// arm's parameter keys a1 … a7.
TEST(Scenario, ArmScenariosLoad) {
  const Scenario s = LoadScenarioFile(Shipped("arm-disturbed"));
  EXPECT_EQ(s.plant->type_name(), "planar_arm2");
  const double t = 5.5, w = std::sin(M_PI * (t - 4) / 4);
  const NominalState n = s.nominal.At(t);
  EXPECT_NEAR(n.q(0), -0.6 + 0.5 * std::sin(1.1 * t) + 0.2 * std::sin(2.3 * t),
              1e-15);
  EXPECT_NEAR(n.q(1), 0.9 + 0.6 * std::sin(1.7 * t + 0.4), 1e-15);
  EXPECT_NEAR(n.qd(1), 0.6 * 1.7 * std::cos(1.7 * t + 0.4), 1e-14);
  EXPECT_NEAR(s.disturbance.At(t)(0), 20 * w * std::sin(3 * t), 1e-12);
  EXPECT_EQ(s.theta0, 0.6 * s.plant->theta_true());
  const Scenario moved = LoadScenarioFile(
      Shipped("arm-nominal"), {ParseOverride("initial_model.a4=80")});
  EXPECT_EQ(moved.theta0(3), 80);
  EXPECT_EQ(moved.theta0(0), s.theta0(0));
}

TEST(ScenarioErrors, ConstantTermTakesNoOtherKey) {
  const auto f = Variant("const_omega", "{ sin = 0.3, omega = 2.3 }",
                         "{ const = 0.3, omega = 2.3 }");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("nominal.q1[1]"),
                                  HasSubstr("takes no other key")));
}

TEST(ScenarioErrors, UnknownNestedKey) {
  const auto f = Variant("unknown_gain", "[metrics]",
                         "[gains]\nsl_gama = 300.0\n\n[metrics]");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("unknown_gain.toml:"), HasSubstr("gains.sl_gama"),
                    HasSubstr("unknown gain")));
}

TEST(ScenarioErrors, UnknownKeyInATerm) {
  const auto f = Variant("unknown_term", "{ sin = 0.3, omega = 2.3 }",
                         "{ sin = 0.3, omgea = 2.3 }");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("unknown_term.toml:"),
                                  HasSubstr("nominal.q1[1].omgea")));
}

TEST(ScenarioErrors, WrongType) {
  const auto f =
      Variant("wrong_type", "duration = 20.0", "duration = \"long\"");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("wrong_type.toml:7"), HasSubstr("duration"),
                    HasSubstr("expected a number, got a string")));
}

TEST(ScenarioErrors, NonFiniteNumber) {
  const auto f =
      Variant("nan_gain", "[metrics]", "[gains]\nlambda = nan\n\n[metrics]");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("nan_gain.toml:"), HasSubstr("gains.lambda"),
                    HasSubstr("must be finite")));
  const auto g = Variant("inf_amp", "{ cos = 0.8, omega = 1.7 }",
                         "{ cos = inf, omega = 1.7 }");
  EXPECT_THAT(LoadError(g), AllOf(HasSubstr("nominal.q2[0].cos"),
                                  HasSubstr("must be finite")));
}

TEST(ScenarioErrors, NonPositiveMass) {
  const auto f = Variant("neg_mass", "osc2 = { m = 5.0", "osc2 = { m = -5.0");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("neg_mass.toml:"),
                                  HasSubstr("initial_model.osc2.m"),
                                  HasSubstr("mass must be positive")));
}

TEST(ScenarioErrors, NonPositiveDuration) {
  const auto f = Variant("zero_duration", "duration = 20.0", "duration = 0");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("zero_duration.toml:7"),
                                  HasSubstr("must be positive")));
}

TEST(ScenarioErrors, DisturbanceWindowOutsideTheRun) {
  const auto f =
      Variant("late_window", "[initial_model]",
              "[disturbance]\nstart = 15.0\nend = 25.0\n\n[initial_model]");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("late_window.toml:"), HasSubstr("disturbance"),
                    HasSubstr("[15, 25) s must lie inside the run [0, 20] s")));
}

TEST(ScenarioErrors, MalformedTomlNamesTheLine) {
  const auto f = Variant("malformed", "trace_every = 10", "trace_every = = 10");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("malformed.toml:8"),
                                  HasSubstr("not valid TOML")));
}

TEST(ScenarioErrors, UnknownControllerInGains) {
  const auto f = Variant("bad_ctrl", "[metrics]",
                         "[gains.pid]\nlambda = 3.0\n\n[metrics]");
  EXPECT_THAT(LoadError(f),
              AllOf(HasSubstr("gains.pid"), HasSubstr("unknown controller")));
}

TEST(ScenarioErrors, AGainTheControllerDoesNotHave) {
  const auto f =
      Variant("pd_kc", "[metrics]", "[gains.pd]\nrfpt_Kc = -2e6\n\n[metrics]");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("gains.pd.rfpt_Kc"),
                                  HasSubstr("pd has no such gain"),
                                  HasSubstr("its gains: lambda")));
}

TEST(ScenarioErrors, TablesNestedUnderAControllersGains) {
  const auto f =
      Variant("nested", "[metrics]", "[gains.pd.x]\nlambda = 3.0\n\n[metrics]");
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("gains.pd.x"),
                                  HasSubstr("a table is not allowed here")));
  EXPECT_THAT(
      LoadError(Shipped("nominal"), {ParseOverride("gains.pd.x.lambda=3")}),
      HasSubstr("a table is not allowed here"));
}

TEST(ScenarioErrors, AGainOutsideItsBounds) {
  EXPECT_THAT(LoadError(Shipped("nominal"), {ParseOverride("gains.lambda=0")}),
              AllOf(HasSubstr("--set gains.lambda"), HasSubstr("positive")));
}

TEST(ScenarioErrors, ABadModelIsNamed) {
  const auto f = Variant("bad_model", "", "");
  const std::string text = tu::ReplaceOnce(
      tu::ReadFile(f), tu::ShippedModel().string(), "/nonexistent/m.xml");
  tu::WriteFile(f, text);
  EXPECT_THAT(LoadError(f), AllOf(HasSubstr("bad_model.toml:"),
                                  HasSubstr("/nonexistent/m.xml"),
                                  HasSubstr("no such file")));
}

TEST(ScenarioErrors, MissingFile) {
  EXPECT_THAT(
      LoadError(tu::ScratchDir("nofile") / "gone.toml"),
      AllOf(HasSubstr("gone.toml"), HasSubstr("no such scenario file")));
}

TEST(ScenarioResolve, UnknownNameListsTheShippedOnes) {
  try {
    ResolveScenario("windy");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("unknown scenario \"windy\""),
                      HasSubstr("disturbed, impulse, mismatch, noise, nominal"),
                      HasSubstr("arm6/disturbed, arm6/nominal")));
  }
  EXPECT_EQ(ResolveScenario("nominal"), Shipped("nominal"));
}

// A name with a '/' that is neither shipped nor a file ("arm7/nominal", a
// typo of a generic model's) is an unknown name, listed like any other; with
// .toml it is a path, and a missing one says so.
TEST(ScenarioResolve, AnUnknownNameWithAFolderListsTheShippedOnes) {
  for (const char* name : {"arm7/nominal", "arm6/nominal7"}) {
    try {
      ResolveScenario(name);
      FAIL() << name;
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown scenario \"" +
                                            std::string(name) + "\""),
                                  HasSubstr("arm6/disturbed, arm6/nominal")));
    }
  }
  EXPECT_EQ(ResolveScenario("arm6/nominal"), Shipped("arm6/nominal"));
  try {
    ResolveScenario("arm7/nominal.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("arm7/nominal.toml: no such scenario file"));
  }
}

TEST(ScenarioOverrides, SetGlobalAndPerControllerGains) {
  const Scenario s = LoadScenarioFile(
      Shipped("nominal"), {ParseOverride("gains.lambda=12"),
                           ParseOverride("gains.rfpt-maidcr.maidcr_alpha=8"),
                           ParseOverride("duration=5")});
  EXPECT_EQ(s.duration, 5.0);
  EXPECT_EQ(s.gains.at("lambda"), 12.0);
  EXPECT_EQ(s.GainsFor("ct")["lambda"], 12.0);
  EXPECT_EQ(s.GainsFor("maidcr")["maidcr_alpha"], 5.0);
  EXPECT_EQ(s.GainsFor("rfpt-maidcr")["maidcr_alpha"], 8.0);
  EXPECT_EQ(s.GainsFor("rfpt-maidcr")["lambda"],
            12.0);  // the global override underneath
}

TEST(ScenarioOverrides, InvalidSetIsAnErrorNamingIt) {
  EXPECT_THROW(ParseOverride("gains.lambda"), ScenarioError);
  EXPECT_THROW(ParseOverride("=3"), ScenarioError);
  EXPECT_THROW(ParseOverride("gains..lambda=3"), ScenarioError);
  EXPECT_THAT(LoadError(Shipped("nominal"), {ParseOverride("gains.lamda=3")}),
              AllOf(HasSubstr("--set gains.lamda"), HasSubstr("unknown gain")));
  EXPECT_THAT(
      LoadError(Shipped("nominal"), {ParseOverride("duration=soon")}),
      AllOf(HasSubstr("--set duration"), HasSubstr("expected a number")));
  EXPECT_THAT(LoadError(Shipped("nominal"), {ParseOverride("duration.x=1")}),
              HasSubstr("duration is not a table"));
}

}  // namespace
}  // namespace rfpt
