// rfptbench validate (P0, C1–C7 of method §7) and rfptbench plant-check (a
// plant's own P0 on any model file).
#include <algorithm>
#include <cstdio>
#include <thread>

#include "cli/commands.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "io/scenario_file.h"
#include "paper/validate.h"
#include "plants/registry.h"

namespace rfpt::cli {
namespace {

constexpr double kPlantCheckDuration = 20.0;

struct ValidateOptions {
  std::string plant = "coupled_vdp";
  std::string nominal;    // default: the plant's <prefix>nominal
  std::string disturbed;  // default: the plant's <prefix>disturbed
  int jobs =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "results";
};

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
  return {sub, [opt] { return Validate(*opt); }};
}

Command AddPlantCheckCommand(CLI::App& app) {
  auto model = std::make_shared<std::string>(
      (DataDir() / "models/coupled_vdp.xml").string());
  auto duration = std::make_shared<double>(kPlantCheckDuration);
  CLI::App* sub = app.add_subcommand(
      "plant-check",
      "Run a plant model's own independent check (P0, method §7 and §8)");
  sub->add_option("-m,--model", *model, "MJCF model file")
      ->capture_default_str();
  sub->add_option("--duration", *duration, "Simulated seconds")
      ->capture_default_str()
      ->check(PositiveSeconds());
  return {sub, [model, duration] {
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
            const bool pass = AllPass(parts);
            return static_cast<int>(pass ? kOk : kFailed);
          }};
}

}  // namespace rfpt::cli
