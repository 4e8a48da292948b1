// Instruction counts of the measured loops (issue 16): one case per process,
// run under `valgrind --tool=callgrind --collect-atstart=no`; only the loop of
// `cycles` control cycles is collected (Callgrind's client requests toggle it),
// so start-up, model loading and warm-up stay outside. tools/bench_instr.py
// runs every case and divides by the cycles. Outside Valgrind the requests do
// nothing and the program just runs.
//
//   instr_bench CASE CYCLES
//   CASE: bare | bare_scene | plant | bare@<model file> | closed/<controller>
//         | trace/<controller> | trace_hdf5/<controller>, closed and the traces
//         with @<scenario> optional
//   (bare@arm6.xml: mj_step of models/arm6.xml, each motor driven by a sine)
//   (a plug-in's controller too, its library in $RFPTBENCH_PLUGINS)
#include <unistd.h>
#include <valgrind/callgrind.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "experiment/batch.h"
#include "experiment/load_scenario.h"
#include "io/trace.h"
#include "plant/hooks.h"
#include "plant/mujoco_errors.h"
#include "plant/plant_hooks.h"
#include "plants/registry.h"
#include "plugin/plugin_library.h"
#include "sim/episode.h"

namespace rfpt {
namespace {

constexpr long kWarmUp = 1000;  // cycles before collection starts

void DriveForce(const PlantModel& plant, mjData* d) {
  plant.SetControl(
      d, AxisValues(50 * std::sin(2 * d->time), -30 * std::cos(3 * d->time)));
}

// mj_step of the paper's plant (or its render scene), with no callbacks
// (bare) or the passive hook.
void EngineLoop(bool passive, long cycles, const char* model) {
  const auto plant = LoadPlant(DataDir() / "models" / model);
  MjDataPtr d = plant->MakeData();
  plant->SetState(d.get(), AxisValues(0.5, -0.3), AxisVector::Zero(2));
  PassiveOnlyHooks hooks(*plant);
  std::unique_ptr<HookBinding> bind;
  if (passive) {
    bind = std::make_unique<HookBinding>(d.get(), &hooks);
  } else {
    UninstallHooksForBenchmark();
  }
  for (long n = 0; n < kWarmUp; ++n) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  CALLGRIND_TOGGLE_COLLECT;
  for (long n = 0; n < cycles; ++n) {
    DriveForce(*plant, d.get());
    mj_step(plant->model(), d.get());
  }
  CALLGRIND_TOGGLE_COLLECT;
  if (!passive) RestoreHooksAfterBenchmark();
}

// mj_step of any model of models/ with no callbacks, each actuator driven by
// a sine (the generic models' floor).
void BareModelLoop(long cycles, const std::string& file) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML((DataDir() / "models" / file).c_str(), nullptr, error,
                          sizeof(error)));
  if (m == nullptr) throw std::runtime_error(file + ": " + error);
  MjDataPtr d(mj_makeData(m.get()));
  UninstallHooksForBenchmark();
  auto drive = [&] {
    for (int i = 0; i < m->nu; ++i)
      d->ctrl[i] = 5 * std::sin((1 + i) * d->time);
  };
  for (long n = 0; n < kWarmUp; ++n) {
    drive();
    mj_step(m.get(), d.get());
  }
  CALLGRIND_TOGGLE_COLLECT;
  for (long n = 0; n < cycles; ++n) {
    drive();
    mj_step(m.get(), d.get());
  }
  CALLGRIND_TOGGLE_COLLECT;
  RestoreHooksAfterBenchmark();
}

// Control cycles of an episode on `scenario` with a trace of `format`.
void EpisodeLoop(const std::string& controller, const std::string& scenario,
                 TraceFormat format, long cycles) {
  Scenario s = LoadScenarioFile(ResolveScenario(scenario));
  const double needed =
      static_cast<double>(cycles + kWarmUp + 1) * s.plant->timestep();
  s.duration = std::max(s.duration, needed);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("rfptbench_instr_" + std::to_string(::getpid()));
  if (format != TraceFormat::kNone) std::filesystem::create_directories(dir);
  const std::unique_ptr<TraceFile> writer = OpenTrace(format, dir, *s.plant);
  Episode episode(s, MakeController(s, controller), writer.get());
  for (long n = 0; n < kWarmUp; ++n) episode.Step();
  CALLGRIND_TOGGLE_COLLECT;
  for (long n = 0; n < cycles; ++n) episode.Step();
  CALLGRIND_TOGGLE_COLLECT;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);  // uncommitted: only the folder is left
}

}  // namespace
}  // namespace rfpt

int main(int argc, char** argv) {
  using namespace rfpt;
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: instr_bench bare|bare_scene|plant|bare@<model file>|"
                 "closed/<controller>[@<scenario>]|"
                 "trace/<controller>[@<scenario>]|"
                 "trace_hdf5/<controller>[@<scenario>] CYCLES\n");
    return 2;
  }
  // Plug-in controllers ($RFPTBENCH_PLUGINS) are cases like the built-ins.
  for (const std::filesystem::path& lib : PluginsFromEnvironment())
    LoadPlugin(lib);
  const std::string which = argv[1];
  const long cycles = std::atol(argv[2]);
  if (cycles < 1) {
    std::fprintf(stderr, "instr_bench: CYCLES must be a whole number ≥ 1\n");
    return 2;
  }
  InstallMujocoErrorHandlers();
  try {
    if (which == "bare" || which == "plant") {
      EngineLoop(which == "plant", cycles, "coupled_vdp.xml");
    } else if (which == "bare_scene") {
      EngineLoop(false, cycles, "coupled_vdp_scene.xml");
    } else if (which.rfind("bare@", 0) == 0) {
      BareModelLoop(cycles, which.substr(5));
    } else if (which.rfind("closed/", 0) == 0 ||
               which.rfind("trace/", 0) == 0 ||
               which.rfind("trace_hdf5/", 0) == 0) {
      // closed/<controller>[@<scenario>], default the paper's `disturbed`;
      // trace/ with trace.csv, trace_hdf5/ with trace.h5.
      const size_t slash = which.find('/');
      const std::string mode = which.substr(0, slash);
      const TraceFormat format = mode == "closed"  ? TraceFormat::kNone
                                 : mode == "trace" ? TraceFormat::kCsv
                                                   : TraceFormat::kHdf5;
      std::string controller = which.substr(slash + 1);
      std::string scenario = "disturbed";
      if (const size_t at = controller.find('@'); at != std::string::npos) {
        scenario = controller.substr(at + 1);
        controller.resize(at);
      }
      EpisodeLoop(controller, scenario, format, cycles);
    } else {
      std::fprintf(stderr, "instr_bench: unknown case \"%s\"\n", which.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "instr_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
