// Run-time benchmarks (issue 5): the engine's own step, the plant's passive
// hook, a full control cycle per controller, each controller alone, and whole
// episodes. Names are BM_<what>/<plant>[/<controller>]: coupled_vdp is the
// paper's pair, vdp_chain3 the chain of §8.1, planar_arm2 the arm of §8.2.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "experiment/load_scenario.h"
#include "plant/hooks.h"
#include "plant/mujoco_errors.h"
#include "plant/plant.h"
#include "plant/plant_hooks.h"
#include "plants/registry.h"
#include "plants/rigid/rigid_regressor.h"
#include "plants/vdp/vdp_model.h"
#include "plants/vdp/vdp_plant.h"
#include "plugin/plugin_library.h"
#include "sim/episode.h"
#include "sim/metrics.h"

namespace rfpt {
namespace {

// The per-controller benchmarks run on every plant of the registry, each on
// its disturbed scenario (tools/bench_table.py divides each plant's rows by
// its own BM_BareStep/<plant>).
std::string DisturbedScenarioOf(const PlantType& p) {
  return std::string(p.scenario_prefix) + "disturbed";
}

// A shipped scenario (with its plant), loaded once on first use. Episodes keep
// a reference to it, so it lives until the process exits.
const Scenario& ShippedScenario(const std::string& name) {
  static std::map<std::string, Scenario, std::less<>> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) {
    it = loaded.emplace(name, LoadScenarioFile(ResolveScenario(name))).first;
  }
  return it->second;
}

// The paper's plant, the two coupled oscillators.
std::shared_ptr<const PlantModel> Plant() {
  static const auto plant = LoadPlant(DataDir() / "models/coupled_vdp.xml");
  return plant;
}

// Keeps the state on a bounded orbit: the two oscillators driven by a sine
// force.
void DriveForce(const PlantModel& plant, mjData* d) {
  plant.SetControl(
      d, AxisValues(50 * std::sin(2 * d->time), -30 * std::cos(3 * d->time)));
}

// mj_step with no callbacks installed: the floor every other number is a ratio
// to.
void BM_BareStep(benchmark::State& state) {
  auto plant = Plant();
  MjDataPtr d = plant->MakeData();
  plant->SetState(d.get(), AxisValues(0.5, -0.3), AxisVector::Zero(2));
  UninstallHooksForBenchmark();
  for (auto _ : state) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  RestoreHooksAfterBenchmark();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareStep)->Name("BM_BareStep/coupled_vdp");

// The same on another model file: the render scene (the physics file plus
// floor, rails, ghosts, blocks, light and camera: what every step cost when
// one file held both), or the chain's physics, the floor of its closed loops.
void BM_BareStepOf(benchmark::State& state, std::string file) {
  const auto plant = LoadPlant(DataDir() / "models" / file);
  const int n = plant->dof();
  MjDataPtr d = plant->MakeData();
  AxisVector q0 = AxisVector::Zero(n);
  q0(0) = 0.5;
  plant->SetState(d.get(), q0, AxisVector::Zero(n));
  AxisVector force = AxisVector::Zero(n);
  UninstallHooksForBenchmark();
  long steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) force(i) = 40 * std::sin((1 + i) * d->time + i);
    plant->SetControl(d.get(), force);
    mj_step(plant->model(), d.get());
    // Back to the start every simulated second: an uncontrolled arm would
    // otherwise wind its angles up to ~100 rad over the benchmark (measured:
    // its step then creeps from 775 to 816 ns), far from any working state.
    if (++steps == 10000) {
      steps = 0;
      plant->SetState(d.get(), q0, AxisVector::Zero(n));
      d->time = 0;
    }
  }
  RestoreHooksAfterBenchmark();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_BareStepOf, scene, std::string("coupled_vdp_scene.xml"))
    ->Name("BM_BareStep/coupled_vdp_scene");
BENCHMARK_CAPTURE(BM_BareStepOf, chain, std::string("vdp_chain3.xml"))
    ->Name("BM_BareStep/vdp_chain3");
BENCHMARK_CAPTURE(BM_BareStepOf, arm, std::string("planar_arm2.xml"))
    ->Name("BM_BareStep/planar_arm2");
BENCHMARK_CAPTURE(BM_BareStepOf, arm_scene,
                  std::string("planar_arm2_scene.xml"))
    ->Name("BM_BareStep/planar_arm2_scene");

// Method §13's generic models (no plant type of their own): their bare
// mj_step, the floor of BM_Regressor/<model> (one Y(q, q̇, v, a) from the
// engine's kinematics at a moving state) and of their
// BM_ClosedLoopStep/<model>/<controller>.
MjModelPtr RigidModel(const std::string& file) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML((DataDir() / "models" / file).c_str(), nullptr, error,
                          sizeof(error)));
  if (m == nullptr) throw ModelError(file + ": " + error);
  return m;
}

void BM_BareStepRigid(benchmark::State& state, std::string file) {
  const MjModelPtr m = RigidModel(file);
  MjDataPtr d(mj_makeData(m.get()));
  UninstallHooksForBenchmark();
  long steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < m->nu; ++i)
      d->ctrl[i] = 5 * std::sin((1 + i) * d->time);
    mj_step(m.get(), d.get());
    if (++steps == 10000) {  // back to the start every simulated second
      steps = 0;
      mj_resetData(m.get(), d.get());
    }
  }
  RestoreHooksAfterBenchmark();
  state.SetItemsProcessed(state.iterations());
}

void BM_Regressor(benchmark::State& state, std::string file) {
  const MjModelPtr m = RigidModel(file);
  const RigidTree tree(m.get());
  RigidRegressor y(tree);
  const int n = m->nv;
  std::vector<double> q(n), qd(n), v(n), a(n);
  long k = 0;
  for (auto _ : state) {
    const double t = 1e-4 * static_cast<double>(k++);
    for (int i = 0; i < n; ++i) {
      q[i] = std::sin(t + i);
      qd[i] = std::cos(1.3 * t + i);
      v[i] = qd[i] + 0.1;
      a[i] = std::sin(2 * t - i);
    }
    benchmark::DoNotOptimize(
        y.Evaluate(q.data(), qd.data(), v.data(), a.data()).data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_BareStepRigid, arm3, std::string("spatial_arm3.xml"))
    ->Name("BM_BareStep/spatial_arm3");
BENCHMARK_CAPTURE(BM_BareStepRigid, arm6, std::string("arm6.xml"))
    ->Name("BM_BareStep/arm6");
BENCHMARK_CAPTURE(BM_BareStepRigid, tree, std::string("branched_tree.xml"))
    ->Name("BM_BareStep/branched_tree");
BENCHMARK_CAPTURE(BM_Regressor, arm2, std::string("planar_arm2.xml"))
    ->Name("BM_Regressor/planar_arm2");
BENCHMARK_CAPTURE(BM_Regressor, arm3, std::string("spatial_arm3.xml"))
    ->Name("BM_Regressor/spatial_arm3");
BENCHMARK_CAPTURE(BM_Regressor, arm6, std::string("arm6.xml"))
    ->Name("BM_Regressor/arm6");

// mj_step with only the van der Pol passive hook.
void BM_PlantStep(benchmark::State& state) {
  auto plant = Plant();
  MjDataPtr d = plant->MakeData();
  plant->SetState(d.get(), AxisValues(0.5, -0.3), AxisVector::Zero(2));
  PassiveOnlyHooks hooks(*plant);
  HookBinding bind(d.get(), &hooks);
  for (auto _ : state) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantStep)->Name("BM_PlantStep/coupled_vdp");

// One full control cycle on the engine: nominal state, disturbance, mj_step
// with the passive hook and the controller in mjcb_control, metrics. The
// episode restarts when it ends.
void BM_ClosedLoopStep(benchmark::State& state, std::string scenario,
                       std::string controller) {
  const Scenario& s = ShippedScenario(scenario);
  auto make = [&] {
    return std::make_unique<Episode>(s, MakeController(s, controller));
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

// The controller alone on a recorded stream of observations (no engine): one
// whole cycle, Compute then Advance, per iteration.
void BM_ControllerCompute(benchmark::State& state, std::string scenario,
                          std::string controller) {
  const Scenario& s = ShippedScenario(scenario);
  const int n = s.plant->dof();
  constexpr int kRecorded = 4096;
  std::vector<Observation> stream;
  stream.reserve(kRecorded);
  {
    Episode episode(s, MakeController(s, controller));
    for (int k = 0; k < kRecorded; ++k) {
      Observation o(n);
      o.cycle = k;
      o.t = k * episode.timestep();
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
  auto c = MakeController(s, controller);
  c->Reset();
  size_t i = 0;
  for (auto _ : state) {
    const double* force = c->Step(stream[i]).force.data();
    benchmark::DoNotOptimize(force);
    if (++i == stream.size()) {
      i = 0;
      c->Reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The same closed loop with no engine: eq. 1 stepped by hand (the semi-implicit
// Euler MuJoCo uses, on the van der Pol forces of the method's true table),
// with the nominal trajectory, the disturbance, the controller and the metrics
// as in an episode: what a hand-written C++ loop costs, so BM_ClosedLoopStep
// minus this is the price of the engine.
void BM_ClosedLoopStepNoEngine(benchmark::State& state,
                               std::string controller) {
  using Model = VdpModel<2>;
  const Scenario& s = ShippedScenario("disturbed");
  const VdpReference& ref = CoupledVdpReference();
  std::array<Model::Oscillator, 2> osc{};
  Model::Vec mass;
  for (int i = 0; i < 2; ++i) {
    const Eq1Oscillator& o = ref.truth[static_cast<size_t>(i)];
    osc[static_cast<size_t>(i)] = {o.mu, o.c, o.k, o.beta, o.lambda};
    mass(i) = o.m;
  }
  const double h = s.plant->timestep();
  const long cycles = s.cycles();
  auto c = MakeController(s, controller);
  auto metrics = std::make_unique<MetricsAccumulator>(s.windows, h, cycles);
  Observation o(2);
  Model::Vec q, qd, qdd = Model::Vec::Zero();
  auto restart = [&] {
    const NominalState start = s.nominal.At(0.0);
    q << start.q(0), start.q(1);
    qd << start.qd(0), start.qd(1);
    qdd.setZero();
    c->Reset();
  };
  restart();
  long n = 0;
  AxisVector force(2), e(2);
  for (auto _ : state) {
    const double t = static_cast<double>(n) * h;
    const NominalState nom = s.nominal.At(t);
    const AxisVector fd = s.disturbance.At(t);
    o.cycle = n;
    o.t = t;
    o.q << q(0), q(1);
    o.qd << qd(0), qd(1);
    o.qdd_prev << qdd(0), qdd(1);
    o.q_nominal = nom.q;
    o.qd_nominal = nom.qd;
    o.qdd_nominal = nom.qdd;
    force = c->Step(o).force;
    const Model::Vec passive = Model::NonInertialForce(osc, q, qd);
    for (int i = 0; i < 2; ++i) {
      qdd(i) = (force(i) + fd(i) - passive(i)) / mass(i);
      e(i) = nom.q(i) - q(i);
    }
    qd += h * qdd;
    q += h * qd;
    metrics->Add(n, e, c->last(), force, false);
    if (++n == cycles) {
      state.PauseTiming();
      n = 0;
      restart();
      metrics = std::make_unique<MetricsAccumulator>(s.windows, h, cycles);
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(q.data());
  state.SetItemsProcessed(state.iterations());
}

// A whole episode (20 s, 200 000 cycles) with metrics and the decimated trace.
// With `trace` false, as a sweep runs it: metrics only, no file.
void BM_Episode(benchmark::State& state, std::string controller,
                std::string scenario, bool trace) {
  const Scenario& s = ShippedScenario(scenario);
  const auto dir = std::filesystem::temp_directory_path() / "rfptbench_bench";
  std::filesystem::create_directories(dir);
  double steps = 0, wall = 0, simulated = 0;
  for (auto _ : state) {
    const EpisodeResult r =
        RunOne({controller, &s, trace ? dir : std::filesystem::path()});
    steps += static_cast<double>(r.cycles_run);
    wall += r.timing.wall_s;
    simulated += static_cast<double>(r.cycles_run) * s.plant->timestep();
  }
  state.counters["ns_per_step"] = wall * 1e9 / steps;
  state.counters["realtime_factor"] = simulated / wall;
  state.SetItemsProcessed(static_cast<int64_t>(steps));
  std::filesystem::remove_all(dir);
}

void RegisterPerController() {
  for (const PlantType& p : AllPlants()) {
    for (const ControllerDefinition* info : AllControllers()) {
      const std::string name(info->name);
      benchmark::RegisterBenchmark(
          ("BM_ClosedLoopStep/" + std::string(p.name) + "/" + name).c_str(),
          BM_ClosedLoopStep, DisturbedScenarioOf(p), name);
    }
  }
  // Method §13's generic models, each on its disturbed scenario: the
  // built-ins at run-time sizes (a plug-in may refuse their N and P, as the
  // bench plug-in does beyond 8 × 64).
  for (const char* model : {"spatial_arm3", "arm6", "branched_tree"}) {
    for (const ControllerDefinition* info : AllControllers()) {
      if (!info->builtin()) continue;
      const std::string name(info->name);
      benchmark::RegisterBenchmark(
          ("BM_ClosedLoopStep/" + std::string(model) + "/" + name).c_str(),
          BM_ClosedLoopStep, std::string(model) + "/disturbed", name);
    }
  }
  for (const PlantType& p : AllPlants()) {
    for (const ControllerDefinition* info : AllControllers()) {
      const std::string name(info->name);
      benchmark::RegisterBenchmark(
          ("BM_ControllerCompute/" + std::string(p.name) + "/" + name).c_str(),
          BM_ControllerCompute, DisturbedScenarioOf(p), name);
    }
  }
  for (const ControllerDefinition* info : AllControllers()) {
    const std::string name(info->name);
    benchmark::RegisterBenchmark(("BM_ClosedLoopStep_NoEngine/" + name).c_str(),
                                 BM_ClosedLoopStepNoEngine, name);
  }
  for (const ControllerDefinition* info : AllControllers()) {
    for (const char* scenario : {"nominal", "disturbed"}) {
      const std::string name(info->name);
      benchmark::RegisterBenchmark(
          ("BM_Episode/" + name + "/" + scenario).c_str(), BM_Episode, name,
          std::string(scenario), true)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(2);
    }
  }
  // A sweep's episode: the same without the trace.
  benchmark::RegisterBenchmark("BM_Episode_NoTrace/rfpt-maidcr/disturbed",
                               BM_Episode, std::string("rfpt-maidcr"),
                               std::string("disturbed"), false)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(2);
}

}  // namespace
}  // namespace rfpt

int main(int argc, char** argv) {
  rfpt::InstallMujocoErrorHandlers();
  // ct through the plug-in ABI, benchmarked beside the built-in ct.
  rfpt::LoadPlugin(RFPT_BENCH_PLUGIN);
  rfpt::RegisterPerController();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
