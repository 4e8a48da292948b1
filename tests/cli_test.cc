// rfptbench end to end, as a subprocess: list, run, compare, validate and the
// exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_util.h"
#include "control/registry.h"

namespace rfpt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace tu = testing_util;

// Every file under `dir`, recursively: a failed run must leave no temporary
// files behind.
std::vector<std::string> FilesUnder(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file())
      files.push_back(std::filesystem::relative(e.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The line of `text` that starts with `prefix` ("" when none does).
std::string LineStartingWith(const std::string& text,
                             const std::string& prefix) {
  const size_t at = text.find("\n" + prefix);
  if (at == std::string::npos) return "";
  const size_t end = text.find('\n', at + 1);
  return text.substr(at + 1, end == std::string::npos ? end : end - at - 1);
}

// The shipped scenario files, counted from the folder: scenarios/*.toml and
// scenarios/<model>/*.toml beside models/<model>.xml.
size_t ShippedScenarioFiles() {
  size_t count = 0;
  const std::filesystem::path dir = tu::DataDir() / "scenarios";
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".toml") ++count;
    const auto model =
        tu::DataDir() / "models" / (e.path().filename().string() + ".xml");
    if (!e.is_directory() || !std::filesystem::exists(model)) continue;
    for (const auto& f : std::filesystem::directory_iterator(e.path()))
      count += f.path().extension() == ".toml" ? 1 : 0;
  }
  return count;
}

TEST(Cli, ListShowsControllersAndScenarios) {
  const tu::CliResult r = tu::RunCli("list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const ControllerDefinition* c : AllControllers())
    EXPECT_THAT(r.out, HasSubstr(std::string(c->name) + " "));
  EXPECT_THAT(r.out, HasSubstr("nominal"));
  EXPECT_THAT(r.out, HasSubstr("disturbed"));
}

TEST(Cli, ListShowsThePlants) {
  const tu::CliResult r = tu::RunCli("list");
  EXPECT_THAT(r.out, AllOf(HasSubstr("coupled_vdp"), HasSubstr("vdp_chain3"),
                           HasSubstr("chain3-hard")));
}

// Method §13's generic models: their scenarios (scenarios/<model>/) by the
// name -s takes, each with its plant and model; the plant "rigid" names the
// shipped models.
TEST(Cli, ListShowsTheGenericModelsScenariosWithTheirPlant) {
  const tu::CliResult r = tu::RunCli("list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\n  rigid "));
  EXPECT_THAT(r.out, HasSubstr("models/arm6.xml, branched_tree.xml, "
                               "planar_arm2_rigid.xml, spatial_arm3.xml)"));
  for (const char* model :
       {"arm6", "branched_tree", "planar_arm2_rigid", "spatial_arm3"}) {
    for (const char* name : {"nominal", "disturbed"}) {
      const std::string line =
          LineStartingWith(r.out, "  " + std::string(model) + "/" + name + " ");
      EXPECT_THAT(line,
                  AllOf(HasSubstr("rigid (" + std::string(model) + ".xml)"),
                        HasSubstr("generic rigid-body plant")))
          << model << "/" << name << "\n"
          << r.out;
    }
  }
  // The paper's scenarios keep their plant too, and nothing is INVALID.
  EXPECT_THAT(LineStartingWith(r.out, "  nominal "), HasSubstr("coupled_vdp"));
  EXPECT_THAT(LineStartingWith(r.out, "  arm-nominal "),
              HasSubstr("planar_arm2"));
  EXPECT_EQ(r.out.find("INVALID"), std::string::npos) << r.out;
  // What list shows, -s takes.
  const auto dir = tu::ScratchDir("cli_list_generic");
  const tu::CliResult run = tu::RunCli(
      "run -c ct -s planar_arm2_rigid/disturbed --duration 0.01 "
      "--out " +
      dir.string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(Cli, DescribeShowsEveryShippedScenarioWithItsPlant) {
  const tu::CliResult text = tu::RunCli("describe");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(LineStartingWith(text.out, "  arm6/nominal "),
              AllOf(HasSubstr("rigid"), HasSubstr("models/arm6.xml"),
                    HasSubstr("N = 6, P = 72")));
  EXPECT_THAT(
      LineStartingWith(text.out, "  planar_arm2_rigid/disturbed "),
      AllOf(HasSubstr("rigid"), HasSubstr("models/planar_arm2_rigid.xml"),
            HasSubstr("N = 2, P = 24")));
  EXPECT_THAT(LineStartingWith(text.out, "  arm-disturbed "),
              AllOf(HasSubstr("planar_arm2"), HasSubstr("N = 2, P = 7")));
  const tu::CliResult json = tu::RunCli("describe --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_THAT(json.out,
              AllOf(HasSubstr("\"name\": \"branched_tree/disturbed\""),
                    HasSubstr("\"name\": \"nominal\""),
                    HasSubstr("\"plant\": \"rigid\"")));
  // One entry per shipped scenario, the generic ones among them (a key only
  // a scenario's entry has).
  size_t entries = 0;
  for (size_t at = json.out.find("\"def_late_span_s\"");
       at != std::string::npos;
       at = json.out.find("\"def_late_span_s\"", at + 1))
    ++entries;
  EXPECT_EQ(entries, ShippedScenarioFiles());
  EXPECT_GE(entries, 14u + 8u);  // the 14 of the fixed plants, 4 models × 2
}

TEST(Cli, DescribeExportsTheNamesAsJson) {
  const tu::CliResult r = tu::RunCli("describe --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Names the tools read, from the binary's own tables.
  EXPECT_THAT(
      r.out,
      AllOf(HasSubstr("\"name\": \"vdp_chain3\""),
            HasSubstr("\"theta_lambda3\""), HasSubstr("\"symbol\": \"muc2\""),
            HasSubstr("\"name\": \"maidcr_alpha\""),
            HasSubstr("\"tune_min\": 0.1"), HasSubstr("\"rms_e_window\""),
            HasSubstr("\"plant\": \"vdp_chain3\""),
            HasSubstr("\"section\": \"disturbance.ou\""),
            HasSubstr("\"key\": \"qdd_cutoff_hz\"")));
  const tu::CliResult text = tu::RunCli("describe");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_THAT(text.out, AllOf(HasSubstr("osc3.lambda"),
                              HasSubstr("rfpt-maidcr: lambda, rfpt_Kc")));
}

// A robustness key's unit is the plant's: metres and newtons on the
// oscillators' slides, radians and newton metres on the arm's hinges.
TEST(Cli, DescribeGivesTheRobustnessKeysEachPlantsUnits) {
  const tu::CliResult r = tu::RunCli("describe --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("\"unit\": \"{q}/s\""),
                           HasSubstr("\"coupled_vdp\": \"m/s\""),
                           HasSubstr("\"planar_arm2\": \"rad/s\""),
                           HasSubstr("\"planar_arm2\": \"N m s\"")));
  const tu::CliResult text = tu::RunCli("describe");
  EXPECT_THAT(text.out,
              AllOf(HasSubstr("units on coupled_vdp, vdp_chain3 | planar_arm2"),
                    HasSubstr("m/s | rad/s"), HasSubstr("N | N m ")));
}

TEST(Cli, CompareRunsOnTheChain) {
  const std::string out = tu::ScratchDir("cli_chain").string();
  const tu::CliResult r = tu::RunCli(
      "compare -s chain3-nominal,chain3-disturbed -c rfpt-maidcr,ct "
      "--duration 0.5 --out " +
      out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out,
              AllOf(HasSubstr("chain3-nominal"), HasSubstr("chain3-disturbed"),
                    HasSubstr("rfpt-maidcr")));
  const std::string header =
      tu::ReadFile(out + "/runs/chain3-disturbed/ct/trace.csv");
  ASSERT_NE(header.find('\n'), std::string::npos);
  EXPECT_THAT(
      header.substr(0, header.find('\n')),
      AllOf(HasSubstr("q3_m"), HasSubstr("Fd3_N"), HasSubstr("theta_lambda3")));
  const tu::CliResult v =
      tu::RunCli("validate --plant vdp_chain3 --out " + out);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_THAT(v.out, HasSubstr("reported, not asserted"));
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "list", "run", "compare", "validate",
                          "plant-check", "render", "describe"}) {
    const tu::CliResult r = tu::RunCli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_THAT(r.out, HasSubstr("Usage")) << sub;
  }
}

TEST(Cli, RunWritesSummaryAndTrace) {
  const auto dir = tu::ScratchDir("cli_run");
  const tu::CliResult r = tu::RunCli(
      "run -c rfpt-maidcr -s disturbed --duration 0.5 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("rfpt-maidcr on disturbed"),
                           HasSubstr("rms_e"), HasSubstr("theta_err")));
  const std::string json = tu::ReadFile(dir / "summary.json");
  for (const char* key :
       {"\"rms_e\"", "\"max_e\"", "\"rms_e_early\"", "\"rms_e_late\"",
        "\"rms_e_window\"", "\"rms_def_early\"", "\"rms_def_late\"",
        "\"rms_F\"", "\"theta\"", "\"theta_err\"", "\"diverged_at\": null",
        "\"wall_s\"", "\"ns_per_step\"", "\"realtime_factor\""}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
  const std::string trace = tu::ReadFile(dir / "trace.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')).rfind("t_s,qN1_m,qN2_m,", 0), 0u);
  EXPECT_EQ(tu::CountLines(trace), 1 + 5000 / 10);
  EXPECT_EQ(FilesUnder(dir),
            (std::vector<std::string>{"summary.json", "trace.csv"}));
}

// run's printed summary in the plant's units: the arms' hinges in rad and
// N m (they were printed in m and N), the oscillators' slides in m and N.
TEST(Cli, RunPrintsThePlantsUnits) {
  const auto dir = tu::ScratchDir("cli_run_units");
  struct Case {
    std::string scenario, position, force;
  } cases[] = {{"arm-nominal", "rad", "N m"},
               {"spatial_arm3/nominal", "rad", "N m"},
               {"nominal", "m", "N"}};
  for (const Case& c : cases) {
    const tu::CliResult r =
        tu::RunCli("run -c pd --duration 0.01 -s " + c.scenario + " --out " +
                   tu::Arg(dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto line = [&r](const std::string& metric) {
      const size_t at = r.out.find("  " + metric + " ");
      return at == std::string::npos
                 ? std::string()
                 : r.out.substr(at, r.out.find('\n', at) - at);
    };
    EXPECT_THAT(line("rms_e"), testing::EndsWith(" " + c.position))
        << c.scenario;
    EXPECT_THAT(line("rms_e_early"), HasSubstr(" " + c.position + " "))
        << c.scenario;
    EXPECT_THAT(line("rms_def_late"), HasSubstr(" " + c.position + "/s² "))
        << c.scenario;
    EXPECT_THAT(line("rms_F"), testing::EndsWith(" " + c.force)) << c.scenario;
  }
}

// The metrics' windows labelled as the scenario sets them (run printed
// method §6's defaults, compare's window column "4–8 s", whatever the
// scenario said).
TEST(Cli, RunAndCompareLabelTheScenariosWindows) {
  const auto dir = tu::ScratchDir("cli_windows");
  const std::string sets =
      " --duration 3 --set metrics.window=[1.0,2.0] --set "
      "metrics.early_end=0.5 --set metrics.late_fraction=0.5 --set "
      "metrics.def_late_span=1 --out ";
  tu::CliResult r =
      tu::RunCli("run -c pd -s nominal" + sets + tu::Arg(dir / "run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(
      r.out, AllOf(HasSubstr("m    (t < 0.5 s)"), HasSubstr("m    (last 50 %)"),
                   HasSubstr("m    (1 ≤ t < 2 s)"),
                   HasSubstr("(RMS ‖r − r_d‖, t < 0.5 s)"),
                   HasSubstr("m/s² (last 1 s)")));
  EXPECT_THAT(r.out, Not(HasSubstr("4 ≤ t < 8 s")));
  r = tu::RunCli("compare -c pd -s nominal" + sets + tu::Arg(dir / "cmp"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("RMS‖e‖ 1–2 s [m]"));
  EXPECT_THAT(tu::ReadFile(dir / "cmp" / "summary.md"),
              HasSubstr("RMS‖e‖ 1–2 s [m]"));
  // The defaults as before.
  r = tu::RunCli("compare -c pd -s nominal --duration 0.1 --out " +
                 tu::Arg(dir / "cmp0"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("RMS‖e‖ 4–8 s [m]"));
}

TEST(Cli, RunAcceptsAScenarioPathAndSet) {
  const auto dir = tu::ScratchDir("cli_run_path");
  const std::string scenario =
      (tu::DataDir() / "scenarios/nominal.toml").string();
  const tu::CliResult a =
      tu::RunCli("run -c ct -s " + scenario + " --duration 0.2 --out " +
                 (dir / "a").string() + " --set gains.lambda=20");
  const tu::CliResult b = tu::RunCli(
      "run -c ct -s nominal --duration 0.2 --out " + (dir / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(tu::ReadFile(dir / "a/trace.csv"),
            tu::ReadFile(dir / "b/trace.csv"));
}

TEST(Cli, FindsItsDataFromAnyDirectoryAndHonoursTheEnvironment) {
  const auto dir = tu::ScratchDir("cli_cwd");
  const tu::CliResult r = tu::RunCli("list", "cd " + dir.string() + " &&");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("nominal"));
  const tu::CliResult e =
      tu::RunCli("run -c pd -s nominal --out " + dir.string(),
                 "RFPTBENCH_DATA_DIR=" + dir.string());
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_THAT(e.err, HasSubstr("unknown scenario \"nominal\""));
}

TEST(Cli, CompareIsDeterministicAcrossJobs) {
  const auto dir = tu::ScratchDir("cli_compare");
  const tu::CliResult one = tu::RunCli("compare --duration 2 --jobs 1 --out " +
                                       (dir / "j1").string());
  const tu::CliResult two = tu::RunCli("compare --duration 2 --jobs 2 --out " +
                                       (dir / "j2").string());
  const tu::CliResult again = tu::RunCli(
      "compare --duration 2 --jobs 2 --out " + (dir / "j2b").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const ControllerDefinition* c : AllControllers())
    EXPECT_THAT(one.out, HasSubstr(std::string(c->name)));
  // Progress goes to stderr as plain lines when piped.
  EXPECT_THAT(one.err, HasSubstr("compare: [14/14]"));
  const auto files = FilesUnder(dir / "j1");
  EXPECT_EQ(files.size(),
            3u + 2u * 14u);  // summary.{json,csv,md}, per run trace + summary
  EXPECT_EQ(files, FilesUnder(dir / "j2"));
  // The metrics, without the timing fields, and the traces are identical.
  auto without_timing = [](std::string json) {
    std::string out;
    size_t pos = 0;
    while (true) {
      const size_t t = json.find("\"timing\"", pos);
      out += json.substr(pos, t - pos);
      if (t == std::string::npos) break;
      pos = json.find('}', t) + 1;
    }
    return out;
  };
  EXPECT_EQ(without_timing(tu::ReadFile(dir / "j1/summary.json")),
            without_timing(tu::ReadFile(dir / "j2/summary.json")));
  for (const char* run : {"runs/nominal/rfpt-maidcr/trace.csv",
                          "runs/disturbed/aidcr/trace.csv"}) {
    EXPECT_EQ(tu::ReadFile(dir / "j1" / run), tu::ReadFile(dir / "j2" / run))
        << run;
    EXPECT_EQ(tu::ReadFile(dir / "j2" / run), tu::ReadFile(dir / "j2b" / run))
        << run;
  }
  EXPECT_THAT(tu::ReadFile(dir / "j1/summary.md"),
              HasSubstr("| rfpt-maidcr |"));
}

TEST(Cli, ValidatePassesOnTheDefaults) {
  const auto dir = tu::ScratchDir("cli_validate");
  const tu::CliResult r = tu::RunCli("validate --jobs 2 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* id : {"P0", "C1", "C2", "C3", "C4", "C5", "C6", "C7"}) {
    EXPECT_THAT(r.out, HasSubstr(std::string(id) + "  pass"));
  }
  EXPECT_THAT(r.out, HasSubstr("8 of 8 checks pass"));
  EXPECT_THAT(tu::ReadFile(dir / "validate.json"),
              HasSubstr("\"all_pass\": true"));
  // The claims read again with the shipped tuned gains: information only,
  // in their own files (most do not hold there, the exit status is still 0).
  EXPECT_THAT(r.out, HasSubstr("With the tuned gains of"));
  EXPECT_THAT(r.out, HasSubstr("(information, not part of the exit status)"));
  EXPECT_THAT(tu::ReadFile(dir / "validate-tuned.md"), HasSubstr("| P0 |"));
  const auto none = tu::ScratchDir("cli_validate_none");
  const tu::CliResult n =
      tu::RunCli("validate --jobs 2 --tuned none --out " + none.string());
  EXPECT_EQ(n.exit_code, 0) << n.err;
  EXPECT_FALSE(std::filesystem::exists(none / "validate-tuned.md"));
  // A bad --tuned is refused before the output folder is made.
  const auto bad = tu::ScratchDir("cli_validate_bad") / "out";
  const tu::CliResult b =
      tu::RunCli("validate --tuned " + (bad.parent_path() / "nosuch").string() +
                 " --out " + bad.string());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("no such gains file"));
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(Cli, BadInputExitsTwoWithOneLine) {
  const auto dir = tu::ScratchDir("cli_bad");
  const std::string out = " --out " + (dir / "out").string();
  const auto bad_toml = tu::WriteFile(dir / "broken.toml", "duration = = 3\n");
  struct Case {
    std::string args, message;
  } cases[] = {
      {"run -c pid -s nominal" + out, "unknown controller \"pid\""},
      {"run -c pd -s windy" + out, "unknown scenario \"windy\""},
      {"run -c pd -s " + bad_toml.string() + out,
       "broken.toml:1: not valid TOML"},
      {"run -c pd -s nominal --set gains.lamda=3" + out, "--set gains.lamda"},
      {"run -c pd -s nominal --set oops" + out, "expected key=value"},
      {"compare -c pd,xyz --duration 0.1" + out, "unknown controller \"xyz\""},
      {"run -c pd -s nominal --duration 0.1 --out /proc/rfptbench",
       "cannot write to /proc/rfptbench"},
      {"compare -c pd --duration 0.1 --out " + bad_toml.string() + "/sub",
       "cannot write to"},
      {"run -c pd -s nominal --duration -1" + out, "--duration"},
      {"run -s nominal" + out, "--controller is required"},
      // CLI11 read these as INT64_MAX: another seed, the same run
      {"run -c pd -s nominal --duration 0.1 --seed 9223372036854775808" + out,
       "--seed: expected an integer of at most 9223372036854775807"},
      {"run -c pd -s nominal --duration 0.1 --replicate 1" +
           std::string(20, '0') + out,
       "--replicate: expected an integer"},
      {"compare -c pd --duration 0.1 --max-cycles 1" + std::string(20, '0') +
           out,
       "--max-cycles: expected an integer"},
      {"tune -c pd --budget 1 --seed 1" + std::string(20, '0') + out,
       "--seed: expected an integer"},
      {"frobnicate", "unknown subcommand \"frobnicate\""},
      {"", "A subcommand is required"},
  };
  for (const Case& c : cases) {
    const tu::CliResult r = tu::RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
    EXPECT_TRUE(tu::OneLine(r.err)) << c.args << ": " << r.err;
  }
  EXPECT_TRUE(FilesUnder(dir / "out").empty());
}

TEST(Cli, RobustnessSetIsDeterministicAcrossJobs) {
  const auto dir = tu::ScratchDir("cli_robust");
  const std::string base =
      "compare -c rfpt,slotine-li -s robustness --duration 0.3";
  const tu::CliResult one =
      tu::RunCli(base + " --jobs 1 --out " + (dir / "j1").string());
  const tu::CliResult two =
      tu::RunCli(base + " --jobs 2 --out " + (dir / "j2").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  ASSERT_EQ(ScenarioSet("robustness").size(), 7u);
  for (const std::string& s : ScenarioSet("robustness")) {
    const auto trace = std::filesystem::path("runs") / s / "rfpt" / "trace.csv";
    const std::string a = tu::ReadFile(dir / "j1" / trace);
    EXPECT_FALSE(a.empty()) << s;
    EXPECT_EQ(a, tu::ReadFile(dir / "j2" / trace)) << s;
  }
  EXPECT_THAT(tu::ReadFile(dir / "j1/summary.json"),
              AllOf(HasSubstr("\"sat_fraction\""), HasSubstr("\"tv_F\""),
                    HasSubstr("\"seed\": 0")));
  // Another seed or replicate draws other noise; the same one, the same.
  const std::string noise = "/runs/noise/rfpt/trace.csv";
  const std::string run = "run -c rfpt -s noise --duration 0.3 --out ";
  ASSERT_EQ(tu::RunCli(run + (dir / "s5").string() + " --seed 5").exit_code, 0);
  ASSERT_EQ(tu::RunCli(run + (dir / "s5b").string() + " --seed 5").exit_code,
            0);
  ASSERT_EQ(
      tu::RunCli(run + (dir / "r1").string() + " --replicate 1").exit_code, 0);
  const std::string s5 = tu::ReadFile(dir / "s5/trace.csv");
  EXPECT_EQ(s5, tu::ReadFile(dir / "s5b/trace.csv"));
  EXPECT_NE(s5, tu::ReadFile(dir / "j1" / ("." + noise)));
  EXPECT_NE(tu::ReadFile(dir / "r1/trace.csv"),
            tu::ReadFile(dir / "j1" / ("." + noise)));
  EXPECT_THAT(tu::ReadFile(dir / "r1/summary.json"),
              HasSubstr("\"replicate\": 1"));
}

// render simulates its panels on threads of their own: a panel whose run
// diverges is reported by name and stops there, the others run on, the video
// is written, and the exit code says so.
TEST(Cli, RenderReportsADivergedPanelAndStillWritesTheVideo) {
  const auto dir = tu::ScratchDir("cli_render_diverge");
  const auto video = dir / "v.mp4";
  const tu::CliResult r = tu::RunCli(
      "render -c pd,rfpt,aidcr -s nominal --duration 0.5 --width 192 "
      "--height 64 --quality draft --jobs 2 --set gains.rfpt.rfpt_Kc=1e12 -o " +
      video.string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rfpt on nominal diverged at t = "));
  EXPECT_THAT(r.err, HasSubstr("its panel stops there"));
  EXPECT_THAT(r.err, Not(HasSubstr("pd on nominal")));
  EXPECT_THAT(r.err, Not(HasSubstr("aidcr on nominal")));
  EXPECT_THAT(r.out, HasSubstr("15 frames"));
  EXPECT_TRUE(std::filesystem::exists(video));
}

TEST(Cli, DivergedRunExitsThreeAndCompareStillFinishes) {
  const auto dir = tu::ScratchDir("cli_diverge");
  const std::string blow_up = " --set gains.rfpt.rfpt_Kc=1e12";
  const tu::CliResult run =
      tu::RunCli("run -c rfpt -s nominal --duration 1 --out " +
                 (dir / "run").string() + blow_up);
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_THAT(run.err, HasSubstr("diverged at t = "));
  EXPECT_THAT(tu::ReadFile(dir / "run/summary.json"),
              HasSubstr("\"diverged_at\": 0.000"));

  const tu::CliResult cmp =
      tu::RunCli("compare -c ct,rfpt,rfpt-maidcr --duration 1 --jobs 2 --out " +
                 (dir / "cmp").string() + blow_up);
  EXPECT_EQ(cmp.exit_code, 3) << cmp.err;
  EXPECT_THAT(cmp.out, HasSubstr("DIVERGED at t = "));
  EXPECT_THAT(cmp.err, HasSubstr("rfpt on nominal diverged"));
  const std::string json = tu::ReadFile(dir / "cmp/summary.json");
  size_t runs = 0;  // 3 controllers × 2 scenarios, each with its cycles_run
  for (size_t at = json.find("\"cycles_run\""); at != std::string::npos;
       at = json.find("\"cycles_run\"", at + 1)) {
    ++runs;
  }
  EXPECT_EQ(runs, 6u);
  EXPECT_THAT(json, HasSubstr("\"theta_true\": [10, 1, 3, 100"));
  EXPECT_THAT(json, HasSubstr("\"start_s\": 4"));
  EXPECT_TRUE(std::filesystem::exists(
      dir / "cmp/runs/disturbed/rfpt-maidcr/trace.csv"));
}

}  // namespace
}  // namespace rfpt
