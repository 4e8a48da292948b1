// The sweep machinery's cost and scaling (method §10): one small sweep (4 cells
// × 7 controllers × 2 replicates of 1.5 s on `noise`) into a fresh SQLite
// store, on 1 and on 2 threads. Counters: runs/s and control cycles/s of the
// whole sweep, and overhead = wall · threads / Σ episodes' own wall − 1 (what
// the store, the scheduling and the waiting add to the episodes).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "io/scenario_file.h"
#include "plant/mujoco_errors.h"
#include "sweep/run_sweep.h"

namespace rfpt {
namespace {

constexpr const char* kSweep = R"(
scenario = "noise"
controllers = "all"
replicates = 2
duration = 1.5
[[axis]]
key = "sensor.noise_qd"
values = [1e-5, 1e-4, 3e-4, 1e-3]
)";

void BM_Sweep(benchmark::State& state) {
  InstallMujocoErrorHandlers();
  const int jobs = static_cast<int>(state.range(0));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("rfptbench_sweep_bench." + std::to_string(::getpid()));  // its own
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "bench.toml";
  const ResolvedSweep sweep(ParseSweepText(kSweep, file), kDefaultMaxCycles);
  std::vector<const SweepRun*> all;
  for (const SweepRun& r : sweep.runs()) all.push_back(&r);
  EvaluationStats total;
  for (auto _ : state) {
    state.PauseTiming();
    const std::filesystem::path db = dir / "bench.sqlite";
    for (const char* suffix : {"", "-wal", "-shm"})
      std::filesystem::remove(db.string() + suffix);
    state.ResumeTiming();
    SweepStore store(db, StoreHeaderOf(sweep));
    const EvaluationStats s = RunSweepRuns(sweep, all, store, jobs);
    total.runs += s.runs;
    total.cycles += s.cycles;
    total.wall_s += s.wall_s;
    total.episode_s += s.episode_s;
  }
  state.counters["runs_per_s"] = static_cast<double>(total.runs) / total.wall_s;
  state.counters["cycles_per_s"] =
      static_cast<double>(total.cycles) / total.wall_s;
  state.counters["overhead"] = total.wall_s * jobs / total.episode_s - 1;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Sweep)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace rfpt

BENCHMARK_MAIN();
