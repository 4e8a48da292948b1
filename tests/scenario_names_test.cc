// Scenario names (README "Scenario names"): a shipped scenario by the name -s
// takes, a user file by its stem or, when two of one command share it, by as
// many trailing folders as tell them apart; the same file twice refused; the
// names in results folders, summaries and tune reports; run ids as before.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "cli_util.h"
#include "experiment/load_scenario.h"
#include "io/data_dir.h"
#include "sweep/store.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
namespace tu = testing_util;
using tu::Arg;

// The paper's nominal scenario as a user's file at `file`, its model given by
// an absolute path.
std::filesystem::path UserNominal(const std::filesystem::path& file) {
  return tu::WriteFile(
      file, tu::ReplaceOnce(
                tu::ReadFile(tu::DataDir() / "scenarios" / "nominal.toml"),
                "model = \"../models/coupled_vdp.xml\"",
                "model = \"" + tu::ShippedModel().string() + "\""));
}

// The folders directly under `dir`.
std::set<std::string> FoldersIn(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_directory()) names.insert(e.path().filename().string());
  return names;
}

TEST(ScenarioNames, ShippedOnesByTheNameDashSTakes) {
  // The paper's pair, the arm's and the chain's keep their names.
  for (const char* name :
       {"nominal", "disturbed", "arm-nominal", "chain3-hard", "noise"}) {
    EXPECT_EQ(tu::ShippedScenario(name).name, name);
  }
  const std::filesystem::path shipped = tu::DataDir() / "scenarios";
  EXPECT_EQ(LoadScenarioFile(shipped / "arm6" / "nominal.toml").name,
            "arm6/nominal");
  EXPECT_EQ(LoadScenarioFile(shipped / "spatial_arm3" / "disturbed.toml").name,
            "spatial_arm3/disturbed");
  // By a path spelt otherwise, too.
  EXPECT_EQ(ScenarioNameOf(shipped / "arm6" / ".." / "arm6" / "nominal.toml"),
            "arm6/nominal");
  EXPECT_EQ(ScenarioNameOf(shipped / "nominal.toml"), "nominal");
}

TEST(ScenarioNames, UserFilesByStemThenByTheirFolders) {
  const auto dir = tu::ScratchDir("names_user");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  const auto b = UserNominal(dir / "b" / "nominal.toml");
  const auto xa = UserNominal(dir / "x" / "a" / "nominal.toml");
  const auto other = UserNominal(dir / "b" / "other.toml");
  EXPECT_EQ(ScenarioNameOf(a), "nominal");
  EXPECT_THAT(DistinctScenarioNames({a}), ElementsAre("nominal"));
  EXPECT_THAT(DistinctScenarioNames({a, b, other}),
              ElementsAre("a/nominal", "b/nominal", "other"));
  // One more folder where one is not enough, for those that need it only.
  EXPECT_THAT(DistinctScenarioNames({a, xa, b}),
              ElementsAre("names_user/a/nominal", "x/a/nominal", "b/nominal"));
  // A shipped one keeps its name; the user's file moves aside.
  const auto shipped = tu::DataDir() / "scenarios" / "nominal.toml";
  EXPECT_THAT(DistinctScenarioNames({shipped, a}),
              ElementsAre("nominal", "a/nominal"));
  // A name that is a folder of another's moves aside too: runs/arm6/ would
  // hold runs/arm6/nominal/.
  EXPECT_THAT(DistinctScenarioNames(
                  {tu::DataDir() / "scenarios" / "arm6" / "nominal.toml",
                   dir / "arm6.toml", b}),
              ElementsAre("arm6/nominal", "names_user/arm6", "nominal"));
  // A relative path is named by its absolute path's folders.
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir / "a");
  const std::vector<std::string> relative =
      DistinctScenarioNames({"nominal.toml", b});
  std::filesystem::current_path(cwd);
  EXPECT_THAT(relative, ElementsAre("a/nominal", "b/nominal"));
}

TEST(ScenarioNames, TheSameFileTwiceIsRefused) {
  const auto dir = tu::ScratchDir("names_twice");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  const auto shipped = tu::DataDir() / "scenarios" / "nominal.toml";
  for (const std::vector<std::filesystem::path>& files :
       std::vector<std::vector<std::filesystem::path>>{
           {a, dir / "a" / ".." / "a" / "nominal.toml"},
           {shipped, shipped},
           {shipped, tu::DataDir() / "scenarios" / "." / "nominal.toml"}}) {
    try {
      DistinctScenarioNames(files);
      ADD_FAILURE() << files[0] << " twice was not refused";
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("two scenarios are named "
                                            "\"nominal\""),
                                  HasSubstr("given twice")));
    }
  }
  // A user's file that cannot move aside from a shipped name: at the root
  // (the file need not exist to be named), as the same name or a folder of it.
  const auto arm6 = tu::DataDir() / "scenarios" / "arm6" / "nominal.toml";
  for (const auto& [files, message] :
       std::vector<std::pair<std::vector<std::filesystem::path>, std::string>>{
           {{shipped, "/nominal.toml"}, "two scenarios are named \"nominal\""},
           {{arm6, "/arm6.toml"}, "would nest one's results folder"}}) {
    try {
      DistinctScenarioNames(files);
      ADD_FAILURE() << files[1] << " beside " << files[0] << " was not refused";
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  }
  // A stem that names no folder.
  EXPECT_THROW(ScenarioNameOf(dir / "...toml"), ScenarioError);
}

TEST(ScenarioNames, CompareTakesTwoGenericModelsAndWritesBoth) {
  const auto dir = tu::ScratchDir("names_generic");
  const tu::CliResult r = tu::RunCli(
      "compare -s arm6/nominal,spatial_arm3/nominal,arm6/disturbed -c pd,ct "
      "--duration 0.05 "
      "--jobs 2 --out " +
      Arg(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FoldersIn(dir / "runs"),
            (std::set<std::string>{"arm6", "spatial_arm3"}));
  for (const char* s :
       {"arm6/nominal", "spatial_arm3/nominal", "arm6/disturbed"}) {
    for (const char* c : {"pd", "ct"}) {
      const auto run = dir / "runs" / s / c / "summary.json";
      ASSERT_TRUE(std::filesystem::exists(run)) << run;
      EXPECT_THAT(tu::ReadFile(run),
                  HasSubstr("\"scenario\": \"" + std::string(s) + "\""));
    }
  }
  const std::string summary = tu::ReadFile(dir / "summary.json");
  EXPECT_THAT(summary, AllOf(HasSubstr("\"name\": \"arm6/nominal\""),
                             HasSubstr("\"name\": \"spatial_arm3/nominal\""),
                             HasSubstr("\"name\": \"arm6/disturbed\"")));
  EXPECT_THAT(tu::ReadFile(dir / "summary.csv"),
              AllOf(HasSubstr("\npd,arm6/nominal,"),
                    HasSubstr("\nct,spatial_arm3/nominal,")));
}

TEST(ScenarioNames, CompareNamesTwoUserFilesOfOneStemByTheirFolders) {
  const auto dir = tu::ScratchDir("names_two_users");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  const auto b = UserNominal(dir / "b" / "nominal.toml");
  const tu::CliResult r =
      tu::RunCli("compare -s " + Arg(a.string() + "," + b.string()) +
                 " -c pd --duration 0.05 --jobs 2 --out " + Arg(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FoldersIn(dir / "out" / "runs"), (std::set<std::string>{"a", "b"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "runs" / "a" / "nominal" /
                                      "pd" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "runs" / "b" / "nominal" /
                                      "pd" / "summary.json"));
  EXPECT_THAT(tu::ReadFile(dir / "out" / "summary.json"),
              AllOf(HasSubstr("\"name\": \"a/nominal\""),
                    HasSubstr("\"name\": \"b/nominal\"")));
  // Alone, a user's file is named by its stem.
  const tu::CliResult one =
      tu::RunCli("compare -s " + Arg(a) + " -c pd --duration 0.05 --out " +
                 Arg(dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(FoldersIn(dir / "one" / "runs"),
            (std::set<std::string>{"nominal"}));
}

TEST(ScenarioNames, ThePapersScenariosKeepTheirNamesAndFolders) {
  const auto dir = tu::ScratchDir("names_paper");
  const tu::CliResult r = tu::RunCli(
      "compare -s nominal,disturbed,arm-nominal -c pd --duration 0.05 --out " +
      Arg(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FoldersIn(dir / "runs"),
            (std::set<std::string>{"nominal", "disturbed", "arm-nominal"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "runs" / "nominal" / "pd" /
                                      "summary.json"));
  EXPECT_THAT(tu::ReadFile(dir / "summary.json"),
              AllOf(HasSubstr("\"name\": \"nominal\""),
                    HasSubstr("\"name\": \"disturbed\""),
                    HasSubstr("\"name\": \"arm-nominal\"")));
  // run's default folder: results/runs/<scenario>/<controller>, relative to
  // where it runs.
  const tu::CliResult run = tu::RunCli(
      "run -s arm6/nominal -c pd --duration 0.05", "cd " + Arg(dir) + " &&");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "results" / "runs" / "arm6" /
                                      "nominal" / "pd" / "summary.json"));
}

TEST(ScenarioNames, TheSameFileTwiceIsOneLineExitTwoAndNothingWritten) {
  const auto dir = tu::ScratchDir("names_twice_cli");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  for (const std::string& list :
       {std::string("nominal,nominal"),
        a.string() + "," + (dir / "a" / ".." / "a" / "nominal.toml").string(),
        std::string("arm6/nominal,") +
            (tu::DataDir() / "scenarios" / "arm6" / "nominal.toml").string()}) {
    const auto out = dir / "out";
    const tu::CliResult r = tu::RunCli(
        "compare -s " + Arg(list) + " -c pd --duration 0.05 --out " + Arg(out));
    EXPECT_EQ(r.exit_code, 2) << list;
    EXPECT_THAT(r.err, HasSubstr("rfptbench: error: two scenarios are named"))
        << list;
    EXPECT_EQ(tu::CountLines(r.err), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << list;
  }
}

// A sweep's scenario axis holds the names and paths as given: two user files
// of one stem are two cells, one file by two spellings is refused before a run.
TEST(ScenarioNames, SweepTakesTwoFilesOfOneStemNotOneFileTwice) {
  const auto dir = tu::ScratchDir("names_sweep");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  // Another text (the same text is the same run, whichever file holds it).
  const auto b =
      tu::WriteFile(dir / "b" / "nominal.toml",
                    tu::ReplaceOnce(tu::ReadFile(a), "description = \"",
                                    "description = \"b's "));
  const auto sweep = [&](const std::string& name, const std::string& list) {
    return tu::WriteFile(dir / (name + ".toml"),
                         "scenario = [" + list +
                             "]\ncontrollers = [\"pd\"]\nreplicates = 1\n"
                             "duration = 0.05\n");
  };
  const auto two =
      sweep("two", "\"" + a.string() + "\", \"" + b.string() + "\"");
  const tu::CliResult ok =
      tu::RunCli("sweep " + Arg(two) + " --db " + Arg(dir / "two.sqlite"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(SweepStore(dir / "two.sqlite").Runs().size(), 2u);
  const auto twice =
      sweep("twice",
            "\"nominal\", \"" +
                (tu::DataDir() / "scenarios" / "nominal.toml").string() + "\"");
  const tu::CliResult refused =
      tu::RunCli("sweep " + Arg(twice) + " --db " + Arg(dir / "twice.sqlite"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err,
              AllOf(HasSubstr("twice.toml:1: scenario: two scenarios are named "
                              "\"nominal\""),
                    HasSubstr("is given twice")));
  EXPECT_EQ(tu::CountLines(refused.err), 1) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "twice.sqlite"));
}

TEST(ScenarioNames, TuneNamesItsScenariosAsCompareDoes) {
  const auto dir = tu::ScratchDir("names_tune");
  const auto a = UserNominal(dir / "a" / "nominal.toml");
  const auto b = UserNominal(dir / "b" / "nominal.toml");
  const tu::CliResult r = tu::RunCli(
      "tune -c pd -s " + Arg(a) + " --evaluate " + Arg(b) +
      " --budget 2 --replicates 1 --held-out 1 --duration 0.05 --jobs 2 "
      "--out " +
      Arg(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(tu::ReadFile(dir / "out" / "report.json"),
              AllOf(HasSubstr("\"a/nominal\""), HasSubstr("\"b/nominal\""),
                    Not(HasSubstr("\"nominal\""))));
}

// A store written before scenario names had folders resumes: its run ids are
// those the binary of commit 0ab94e1 wrote for this sweep (recorded with it),
// and a tune store whose axis:scenario column still says "nominal" reads
// every run back.
TEST(ScenarioNames, StoresWrittenBeforeResume) {
  const auto dir = tu::ScratchDir("names_stores");
  const auto sweep = tu::WriteFile(dir / "names.toml", R"(
description = "generic models' scenarios by name"
scenario = ["arm6/nominal", "spatial_arm3/nominal"]
controllers = ["pd"]
replicates = 1
duration = 0.05
)");
  ASSERT_EQ(tu::RunCli("sweep " + Arg(sweep) + " --jobs 1 --db " +
                       Arg(dir / "names.sqlite"))
                .exit_code,
            0);
  const std::vector<StoreRun> runs = SweepStore(dir / "names.sqlite").Runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].run_id, "2906d501a685f653bf12addc8eb10dc3");
  EXPECT_EQ(runs[1].run_id, "3bc6d985570197dd16862dbf3fd975ac");

  const std::string tune =
      "tune -c pd -s arm6/nominal --budget 2 --replicates 1 --held-out 1 "
      "--duration 0.05 --evaluate shipped --jobs 2 --out " +
      Arg(dir / "tune");
  ASSERT_EQ(tu::RunCli(tune).exit_code, 0);
  const std::string old_names =
      "/usr/bin/python3 -c 'import sqlite3, sys; c = "
      "sqlite3.connect(sys.argv[1]); c.execute(\"UPDATE runs SET "
      "\\\"axis:scenario\\\" = substr(\\\"axis:scenario\\\", 6)\"); "
      "c.commit()' " +
      Arg(dir / "tune" / "tune.sqlite");
  ASSERT_EQ(std::system(old_names.c_str()), 0) << old_names;
  const tu::CliResult again = tu::RunCli(tune);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("(6 runs read back from tune.sqlite)"));
  EXPECT_THAT(tu::ReadFile(dir / "tune" / "report.json"),
              HasSubstr("\"arm6/disturbed\""));
}

}  // namespace
}  // namespace rfpt
