// rfptbench: the command-line front of the suite.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "plant/mujoco_plant.h"
#include "sim/mujoco_errors.h"
#include "sim/plant_check.h"

namespace {

std::string DefaultModelPath() {
  return std::string(RFPT_DEFAULT_DATA_DIR) + "/models/coupled_vdp.xml";
}

int PlantCheck(const std::string& model_path, double duration) {
  auto plant = rfpt::PlantModel::Load(model_path);
  const rfpt::PlantCheckResult r = rfpt::RunPlantCheck(*plant, duration);
  const bool pass = r.finite && r.max_abs_dq <= rfpt::kPlantCheckTolerance;
  std::printf(
      "P0  MuJoCo plant vs independent eq. 1 integration, %ld steps over %.1f "
      "s\n",
      r.steps, duration);
  std::printf("    max |dq| = %.3e m at t = %.4f s (threshold %.0e m): %s\n",
              r.max_abs_dq, r.at_time, rfpt::kPlantCheckTolerance,
              pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  CLI::App app{
      "rfptbench: RFPT/AIDCR control of coupled van der Pol oscillators on "
      "MuJoCo"};
  app.require_subcommand(1);

  std::string model_path = DefaultModelPath();
  double duration = 20.0;
  CLI::App* check = app.add_subcommand(
      "plant-check",
      "Check a plant model against an independent integration of eq. 1 (P0)");
  check->add_option("-m,--model", model_path, "MJCF model file")
      ->capture_default_str();
  check->add_option("--duration", duration, "Simulated seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*check) return PlantCheck(model_path, duration);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rfptbench: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
