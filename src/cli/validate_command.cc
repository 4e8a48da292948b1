// rfptbench validate (P0, C1–C7 of SPEC §7) and rfptbench plant-check (P0 on
// any model).
#include <algorithm>
#include <cstdio>
#include <thread>

#include "cli/commands.h"
#include "cli/progress.h"
#include "plant/mujoco_plant.h"
#include "sim/atomic_file.h"
#include "sim/scenario_file.h"
#include "sim/validate.h"

namespace rfpt::cli {
namespace {

constexpr double kPlantCheckDuration = 20.0;

struct ValidateOptions {
  std::string nominal = "nominal";
  std::string disturbed = "disturbed";
  int jobs =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "results";
};

int Validate(const ValidateOptions& opt) {
  const Scenario nominal = LoadScenarioFile(ResolveScenario(opt.nominal));
  const Scenario disturbed = LoadScenarioFile(ResolveScenario(opt.disturbed));
  const std::filesystem::path out(opt.out);
  EnsureWritableDirectory(out);

  const std::vector<RunSpec> specs = ValidationRuns(nominal, disturbed);
  BatchProgress progress;
  std::vector<EpisodeResult> results;
  PlantCheckResult p0;
  {
    Progress bar("validate", progress);
    // P0 runs beside the episodes on its own thread (the pool takes the other
    // cores).
    std::exception_ptr p0_failure;
    std::thread p0_thread([&] {
      try {
        p0 = RunPlantCheck(*PlantModel::Load(nominal.model),
                           kPlantCheckDuration);
      } catch (...) {
        p0_failure = std::current_exception();
      }
    });
    try {
      results = RunBatch(specs, std::max(1, opt.jobs - 1), &progress,
                         [&](const EpisodeResult& r) { bar.RunDone(r); });
    } catch (...) {
      p0_thread.join();
      throw;
    }
    p0_thread.join();
    if (p0_failure) std::rethrow_exception(p0_failure);
  }
  const Theta initial_error =
      nominal.theta0 - PlantModel::Load(nominal.model)->params().theta();
  const std::vector<ClaimCheck> checks =
      EvaluateClaims(results, p0, kPlantCheckDuration, initial_error.norm());
  std::fputs(ValidationTable(checks, false).c_str(), stdout);
  WriteFileAtomically(out / "validate.json", ValidationJson(checks));
  WriteFileAtomically(out / "validate.md", ValidationTable(checks, true));
  const long passed = std::count_if(checks.begin(), checks.end(),
                                    [](const ClaimCheck& c) { return c.pass; });
  std::printf("%ld of %zu checks pass; wrote %s and %s\n", passed,
              checks.size(), (out / "validate.json").c_str(),
              (out / "validate.md").c_str());
  const bool diverged = std::any_of(
      results.begin(), results.end(),
      [](const EpisodeResult& r) { return r.diverged_at.has_value(); });
  if (diverged) return kDiverged;
  return passed == static_cast<long>(checks.size()) ? kOk : kFailed;
}

}  // namespace

Command AddValidateCommand(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate",
                                     "Check the paper's claims (SPEC §7: P0, "
                                     "C1-C7); exit 0 only when all pass");
  sub->add_option("--nominal", opt->nominal, "The undisturbed scenario")
      ->capture_default_str();
  sub->add_option("--disturbed", opt->disturbed, "The disturbed scenario")
      ->capture_default_str();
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
      "Check a plant model against an independent integration of eq. 1 (P0)");
  sub->add_option("-m,--model", *model, "MJCF model file")
      ->capture_default_str();
  sub->add_option("--duration", *duration, "Simulated seconds")
      ->capture_default_str()
      ->check(PositiveSeconds());
  return {sub, [model, duration] {
            const PlantCheckResult r =
                RunPlantCheck(*PlantModel::Load(*model), *duration);
            const bool pass = r.finite && r.max_abs_dq <= kPlantCheckTolerance;
            std::printf(
                "P0  MuJoCo plant vs independent eq. 1 integration, %ld steps "
                "over %.1f s\n",
                r.steps, *duration);
            std::printf(
                "    max |dq| = %.3e m at t = %.4f s (threshold %.0e m): %s\n",
                r.max_abs_dq, r.at_time, kPlantCheckTolerance,
                pass ? "PASS" : "FAIL");
            return static_cast<int>(pass ? kOk : kFailed);
          }};
}

}  // namespace rfpt::cli
