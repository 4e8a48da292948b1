// rfptbench validate (P0, C1–C7 of method §7) and rfptbench plant-check (a
// plant's own P0 on any model file).
#include <algorithm>
#include <cstdio>
#include <optional>
#include <thread>

#include "cli/commands.h"
#include "cli/progress.h"
#include "experiment/load_scenario.h"
#include "experiment/parallel.h"
#include "io/atomic_file.h"
#include "paper/validate.h"
#include "plants/registry.h"

namespace rfpt::cli {
namespace {

constexpr double kPlantCheckDuration = 20.0;

struct ValidateOptions {
  std::string plant = "coupled_vdp";
  std::string nominal;    // default: the plant's <prefix>nominal
  std::string disturbed;  // default: the plant's <prefix>disturbed
  int jobs = DefaultJobs();
  std::string out = "results";
  // Tuned gains for the information-only second reading of the claims
  // (method §11): a file or folder, "none", or "" for the shipped
  // scenarios/tuned/ on the paper's plant.
  std::string tuned;
};

// The tuned gains validate reads the claims with as well, if any.
std::optional<std::filesystem::path> TunedGainsPath(const ValidateOptions& opt,
                                                    const std::string& plant) {
  if (opt.tuned == "none") return std::nullopt;
  if (!opt.tuned.empty()) return std::filesystem::path(opt.tuned);
  const std::filesystem::path shipped = DataDir() / "scenarios" / "tuned";
  std::error_code ec;
  if (plant == "coupled_vdp" && std::filesystem::is_directory(shipped, ec))
    return shipped;
  return std::nullopt;
}

int Validate(const ValidateOptions& opt) {
  const PlantType* type = &PlantNamed(opt.plant);
  const std::string prefix(type->scenario_prefix);
  const Scenario nominal = LoadScenarioFile(
      ResolveScenario(opt.nominal.empty() ? prefix + "nominal" : opt.nominal));
  const Scenario disturbed = LoadScenarioFile(ResolveScenario(
      opt.disturbed.empty() ? prefix + "disturbed" : opt.disturbed));
  for (const Scenario* s : {&nominal, &disturbed}) {
    if (s->plant->type_name() != type->name) {
      throw std::invalid_argument("scenario " + s->name + " is for plant " +
                                  s->plant->type_name() + ", not " + opt.plant);
    }
  }
  // The paper's claims are asserted on the paper's plant only; elsewhere they
  // are measured and reported.
  const bool assert_claims = type->name == "coupled_vdp";
  // The tuned gains are read before any run and before the output folder is
  // made: a bad file (or a plug-in's gains without --plugin) is refused
  // before anything is written, an empty folder included.
  const auto tuned_path = TunedGainsPath(opt, std::string(type->name));
  const std::optional<TunedGains> tuned =
      tuned_path ? std::optional<TunedGains>(LoadTunedGainsPath(*tuned_path))
                 : std::nullopt;
  const std::filesystem::path out(opt.out);
  EnsureWritableDirectory(out);
  const DirectoryLock lock(out);

  const std::vector<RunSpec> specs = ValidationRuns(nominal, disturbed);
  BatchProgress progress;
  std::vector<EpisodeResult> results;
  std::vector<PlantCheckResult> p0;
  {
    Progress bar("validate", progress);
    // P0 runs beside the episodes on its own thread (the pool takes the other
    // cores).
    std::exception_ptr p0_failure;
    std::thread p0_thread([&] {
      try {
        p0 = nominal.plant->SelfCheck(kPlantCheckDuration);
      } catch (...) {
        p0_failure = std::current_exception();
      }
    });
    try {
      results =
          RunBatch(specs, std::max(1, opt.jobs - 1), &progress,
                   [&](size_t, const EpisodeResult& r) { bar.RunDone(r); });
    } catch (...) {
      p0_thread.join();
      throw;
    }
    p0_thread.join();
    if (p0_failure) std::rethrow_exception(p0_failure);
  }
  const double initial_error =
      (nominal.theta0 - nominal.plant->theta_true()).norm();
  const std::vector<ClaimCheck> checks =
      EvaluateClaims(results, p0, kPlantCheckDuration, initial_error);
  std::fputs(ValidationTable(checks, false).c_str(), stdout);
  WriteFileAtomically(out / "validate.json", ValidationJson(checks));
  WriteFileAtomically(out / "validate.md", ValidationTable(checks, true));
  const long passed = std::count_if(checks.begin(), checks.end(),
                                    [](const ClaimCheck& c) { return c.pass; });
  std::printf("%ld of %zu checks pass; wrote %s and %s\n", passed,
              checks.size(), (out / "validate.json").c_str(),
              (out / "validate.md").c_str());
  // Information, not the exit status: the claims again with every controller
  // on its tuned gains (method §11), the same P0.
  if (tuned) {
    Scenario tuned_nominal = nominal, tuned_disturbed = disturbed;
    ApplyTunedGains(*tuned, tuned_nominal);
    ApplyTunedGains(*tuned, tuned_disturbed);
    const std::vector<EpisodeResult> tuned_results =
        RunBatch(ValidationRuns(tuned_nominal, tuned_disturbed), opt.jobs);
    const std::vector<ClaimCheck> tuned_checks =
        EvaluateClaims(tuned_results, p0, kPlantCheckDuration, initial_error);
    std::printf(
        "\nWith the tuned gains of %s (information, not part of the exit "
        "status):\n",
        tuned_path->c_str());
    std::fputs(ValidationTable(tuned_checks, false).c_str(), stdout);
    WriteFileAtomically(out / "validate-tuned.json",
                        ValidationJson(tuned_checks));
    WriteFileAtomically(out / "validate-tuned.md",
                        ValidationTable(tuned_checks, true));
    const long tuned_passed =
        std::count_if(tuned_checks.begin(), tuned_checks.end(),
                      [](const ClaimCheck& c) { return c.pass; });
    std::printf("with tuned gains %ld of %zu checks hold; wrote %s\n",
                tuned_passed, tuned_checks.size(),
                (out / "validate-tuned.md").c_str());
  }
  if (!assert_claims) {
    std::printf(
        "plant %s: the paper's claims C1-C7 are reported, not asserted; the "
        "exit status is P0's\n",
        opt.plant.c_str());
    return AllPass(p0) ? kOk : kFailed;
  }
  const bool diverged = std::any_of(
      results.begin(), results.end(),
      [](const EpisodeResult& r) { return r.diverged_at.has_value(); });
  if (diverged) return kDiverged;
  return passed == static_cast<long>(checks.size()) ? kOk : kFailed;
}

}  // namespace

Command AddValidateCommand(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Check the paper's claims (method §7: P0, C1-C7); exit 0 only when all "
      "pass. On another plant (--plant) the claims are reported and only its "
      "P0 decides the exit status");
  sub->add_option("--plant", opt->plant, "Plant type (see `rfptbench list`)")
      ->capture_default_str();
  sub->add_option("--nominal", opt->nominal,
                  "The undisturbed scenario [default: the plant's "
                  "<prefix>nominal, e.g. nominal, chain3-nominal]");
  sub->add_option("--disturbed", opt->disturbed,
                  "The disturbed scenario [default: the plant's "
                  "<prefix>disturbed]");
  sub->add_option("-j,--jobs", opt->jobs, "Episodes run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--out", opt->out, "Folder for validate.json and validate.md")
      ->capture_default_str();
  sub->add_option("--tuned", opt->tuned,
                  "Also read the claims with these tuned gains (a file or "
                  "folder; information only, written to validate-tuned.*): "
                  "default scenarios/tuned/ on the paper's plant, \"none\" "
                  "to skip");
  return {sub, [opt] { return Validate(*opt); }};
}

Command AddPlantCheckCommand(CLI::App& app) {
  auto model = std::make_shared<std::string>(
      (DataDir() / "models/coupled_vdp.xml").string());
  auto duration = std::make_shared<double>(kPlantCheckDuration);
  CLI::App* sub = app.add_subcommand(
      "plant-check",
      "Run a plant model's own independent check (P0, method §7, §8 and §13)");
  sub->add_option("-m,--model", *model, "MJCF model file")
      ->capture_default_str();
  sub->add_option("--duration", *duration, "Simulated seconds")
      ->capture_default_str()
      ->check(PositiveSeconds());
  return {sub,
          [model, duration] {
            const auto plant = LoadPlant(*model);
            const std::vector<PlantCheckResult> parts =
                plant->SelfCheck(*duration);
            std::printf("P0  plant %s (%s), %.1f s runs\n",
                        plant->type_name().c_str(), model->c_str(), *duration);
            for (const PlantCheckResult& r : parts) {
              const std::string unit = r.unit.empty() ? "" : " " + r.unit;
              std::printf("    %s; %ld %s\n", r.check.c_str(), r.steps,
                          r.at_time > 0 ? "steps" : "samples");
              std::printf("    max error = %.3e%s", r.max_error, unit.c_str());
              if (r.at_time > 0) std::printf(" at t = %.4f s", r.at_time);
              std::printf(" (threshold %.0e%s)%s: %s\n", r.tolerance,
                          unit.c_str(), r.finite ? "" : ", non-finite",
                          r.pass() ? "PASS" : "FAIL");
            }
            for (const std::string& note : plant->Notes())
              std::printf("    %s\n", note.c_str());
            const bool pass = AllPass(parts);
            return static_cast<int>(pass ? kOk : kFailed);
          },
          /*polls_for_stop=*/false};
}

}  // namespace rfpt::cli
