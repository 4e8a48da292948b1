// Run-time benchmarks (issue 5): the engine's own step, the plant's passive
// hook, a full control cycle per controller, each controller alone, and whole
// episodes.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "control/registry.h"
#include "sim/batch.h"
#include "sim/episode.h"
#include "sim/hooks.h"
#include "sim/mujoco_errors.h"
#include "sim/plant_hooks.h"
#include "sim/scenario_file.h"

namespace rfpt {
namespace {

std::shared_ptr<const PlantModel> Plant() {
  static const auto plant =
      PlantModel::Load(DataDir() / "models/coupled_vdp.xml");
  return plant;
}

const Scenario& ShippedScenario(const std::string& name) {
  static const Scenario nominal = LoadScenarioFile(ResolveScenario("nominal"));
  static const Scenario disturbed =
      LoadScenarioFile(ResolveScenario("disturbed"));
  return name == "nominal" ? nominal : disturbed;
}

ControllerConfig Config(const Scenario& s, const std::string& controller) {
  return {Plant()->model()->opt.timestep, s.GainsFor(controller), s.theta0};
}

// Keeps the state on a bounded orbit: the oscillators driven by a sine force.
void DriveForce(const PlantModel& plant, mjData* d) {
  SetControl(plant, d,
             Vec2(50 * std::sin(2 * d->time), -30 * std::cos(3 * d->time)));
}

// mj_step with no callbacks installed: the floor every other number is a ratio
// to.
void BM_BareStep(benchmark::State& state) {
  auto plant = Plant();
  MjDataPtr d = plant->MakeData();
  SetJointState(*plant, d.get(), Vec2(0.5, -0.3), Vec2::Zero());
  UninstallHooksForBenchmark();
  for (auto _ : state) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  RestoreHooksAfterBenchmark();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareStep);

// mj_step with only the van der Pol passive hook.
void BM_PlantStep(benchmark::State& state) {
  auto plant = Plant();
  MjDataPtr d = plant->MakeData();
  SetJointState(*plant, d.get(), Vec2(0.5, -0.3), Vec2::Zero());
  PassivePlantHooks hooks(*plant);
  HookBinding bind(d.get(), &hooks);
  for (auto _ : state) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantStep);

// One full control cycle on the engine: nominal state, disturbance, mj_step
// with the passive hook and the controller in mjcb_control, metrics. The
// episode restarts when it ends.
void BM_ClosedLoopStep(benchmark::State& state, std::string controller) {
  const Scenario& s = ShippedScenario("disturbed");
  auto make = [&] {
    return std::make_unique<Episode>(
        Plant(), s, MakeController(controller, Config(s, controller)));
  };
  auto episode = make();
  for (auto _ : state) {
    if (!episode->Step()) {
      state.PauseTiming();
      episode = make();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The controller alone on a recorded stream of observations (no engine).
void BM_ControllerCompute(benchmark::State& state, std::string controller) {
  const Scenario& s = ShippedScenario("disturbed");
  constexpr int kRecorded = 4096;
  std::vector<Observation> stream;
  stream.reserve(kRecorded);
  {
    Episode episode(Plant(), s,
                    MakeController(controller, Config(s, controller)));
    for (int n = 0; n < kRecorded; ++n) {
      Observation o;
      o.cycle = n;
      o.t = n * episode.timestep();
      const NominalState nom = s.nominal.At(o.t);
      o.q = episode.q();
      o.qd = episode.qd();
      o.qdd_prev = episode.last_realised_acceleration();
      o.q_nominal = nom.q;
      o.qd_nominal = nom.qd;
      o.qdd_nominal = nom.qdd;
      stream.push_back(o);
      episode.Step();
    }
  }
  auto c = MakeController(controller, Config(s, controller));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->Compute(stream[i]));
    if (++i == stream.size()) {
      i = 0;
      c->Reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// A whole episode (20 s, 200 000 cycles) with metrics and the decimated trace.
void BM_Episode(benchmark::State& state, std::string controller,
                std::string scenario) {
  const Scenario& s = ShippedScenario(scenario);
  const auto dir = std::filesystem::temp_directory_path() / "rfptbench_bench";
  std::filesystem::create_directories(dir);
  double steps = 0, wall = 0, simulated = 0;
  for (auto _ : state) {
    const EpisodeResult r = RunOne({controller, &s, dir}, Plant());
    steps += static_cast<double>(r.cycles_run);
    wall += r.timing.wall_s;
    simulated +=
        static_cast<double>(r.cycles_run) * Plant()->model()->opt.timestep;
  }
  state.counters["ns_per_step"] = wall * 1e9 / steps;
  state.counters["realtime_factor"] = simulated / wall;
  state.SetItemsProcessed(static_cast<int64_t>(steps));
  std::filesystem::remove_all(dir);
}

void RegisterPerController() {
  for (const ControllerInfo& info : AllControllers()) {
    const std::string name(info.name);
    benchmark::RegisterBenchmark(("BM_ClosedLoopStep/" + name).c_str(),
                                 BM_ClosedLoopStep, name);
  }
  for (const ControllerInfo& info : AllControllers()) {
    const std::string name(info.name);
    benchmark::RegisterBenchmark(("BM_ControllerCompute/" + name).c_str(),
                                 BM_ControllerCompute, name);
  }
  for (const ControllerInfo& info : AllControllers()) {
    for (const char* scenario : {"nominal", "disturbed"}) {
      const std::string name(info.name);
      benchmark::RegisterBenchmark(
          ("BM_Episode/" + name + "/" + scenario).c_str(), BM_Episode, name,
          std::string(scenario))
          ->Unit(benchmark::kMillisecond)
          ->Iterations(2);
    }
  }
}

}  // namespace
}  // namespace rfpt

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  rfpt::RegisterPerController();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
