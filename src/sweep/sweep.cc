// Sweep resolution: a SweepSpec's cells loaded and checked, expanded into
// runs in the canonical order with their ids (method §10), and sharded.
#include "sweep/sweep.h"

#include <charconv>
#include <map>

#include "experiment/load_scenario.h"
#include "experiment/run_id.h"
#include "io/json.h"
#include "io/toml_parse.h"
#include "sim/stop.h"
#include "util/format.h"

namespace rfpt {

std::vector<int> ResolvedSweep::CellValues(long cell) const {
  std::vector<int> index(spec_.axes.size());
  for (size_t a = spec_.axes.size(); a-- > 0;) {
    const long n = static_cast<long>(spec_.axes[a].values.size());
    index[a] = static_cast<int>(cell % n);
    cell /= n;
  }
  return index;
}

ResolvedSweep::ResolvedSweep(SweepSpec spec, long max_cycles)
    : spec_(std::move(spec)) {
  const long cells = spec_.cells();
  const int replicates = spec_.replicates;
  scenarios_.reserve(static_cast<size_t>(cells * replicates));
  runs_.reserve(static_cast<size_t>(spec_.runs()));
  Fnv128 sweep_hash;
  sweep_hash.Add("rfptbench sweep v1");
  // Read once: the cells of most sweeps share one model file.
  std::map<std::filesystem::path, std::string> models;
  for (long cell = 0; cell < cells; ++cell) {
    ThrowIfStopRequested();  // resolving many cells takes a while
    const std::vector<int> values = CellValues(cell);
    std::vector<ScenarioOverride> overrides = spec_.gain_overrides;
    std::string where;
    for (size_t a = 0; a < spec_.axes.size(); ++a) {
      const SweepValue& v =
          spec_.axes[a].values[static_cast<size_t>(values[a])];
      // The scenario axis chooses the file; the others override its keys.
      if (a > 0 || !spec_.scenario_axis)
        overrides.push_back({spec_.axes[a].key, v.toml});
      where += (where.empty() ? "" : ", ") + spec_.axes[a].key + " = " + v.toml;
    }
    const std::filesystem::path& scenario_file = spec_.ScenarioFileOf(values);
    Scenario base;
    std::string resolved_text;
    const std::string* model_bytes = nullptr;
    try {
      base = LoadScenarioFile(scenario_file, overrides);
      resolved_text = ResolvedScenarioText(scenario_file, overrides);
      ShortenRun(base, spec_.duration, max_cycles, [&] {
        return "duration " + FloatToml(spec_.duration) +
               " s is longer than the scenario's " + FloatToml(base.duration) +
               " s";
      });
      auto model = models.find(base.plant->path());
      if (model == models.end()) {
        model = models
                    .emplace(base.plant->path(),
                             ReadTextFile(base.plant->path(), "model"))
                    .first;
      }
      model_bytes = &model->second;
      for (const std::string& c : spec_.controllers) base.GainsFor(c);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      throw ScenarioError(
          spec_.file.string() + ": cell " + std::to_string(cell) +
          (where.empty() ? "" : " (" + where + ")") + ": " + e.what());
    }
    const uint64_t base_seed = spec_.seed.value_or(base.seed);
    // Method §10: the id hashes what determines the run's numbers
    // (experiment/run_id.h), the cell's part once.
    const RunIdHasher cell_id(resolved_text, *model_bytes);
    for (int r = 0; r < replicates; ++r) {
      ThrowIfStopRequested();
      Scenario& s = scenarios_.emplace_back(base);
      s.seed = base_seed + static_cast<uint64_t>(r);
      s.replicate = static_cast<uint64_t>(r);
      for (const std::string& c : spec_.controllers) {
        ThrowIfStopRequested();
        SweepRun run;
        run.index = static_cast<long>(runs_.size());
        run.cell = cell;
        run.controller = c;
        run.replicate = r;
        run.seed = s.seed;
        run.scenario = &s;
        run.id = cell_id.Id(s.duration, c, s.seed, s.replicate);
        sweep_hash.Add(run.id);
        runs_.push_back(std::move(run));
      }
    }
  }
  hash_ = sweep_hash.Hex();
}

std::vector<const SweepRun*> ResolvedSweep::Shard(int k, int n) const {
  std::vector<const SweepRun*> out;
  for (const SweepRun& r : runs_) {
    if (r.index % n == k) out.push_back(&r);
  }
  return out;
}

std::string ResolvedSweep::Json() const {
  JsonWriter w;
  w.BeginObject();
  w.Key("name").Value(spec_.name);
  w.Key("description").Value(spec_.description);
  w.Key("scenario").Value(spec_.scenario);
  if (spec_.scenario_axis) {  // the first axis's values
    w.Key("scenarios").BeginArray();
    for (const std::string& s : spec_.scenarios) w.Value(s);
    w.EndArray();
  }
  w.Key("controllers").BeginArray();
  for (const std::string& c : spec_.controllers) w.Value(c);
  w.EndArray();
  w.Key("replicates").Value(static_cast<long>(spec_.replicates));
  w.Key("seed");
  if (spec_.seed) {
    w.Value(static_cast<long>(*spec_.seed));
  } else {
    w.Null();
  }
  w.Key("duration_s").Value(runs_.empty() ? 0.0 : runs_[0].scenario->duration);
  w.Key("cells").Value(spec_.cells());
  w.Key("runs").Value(static_cast<long>(runs_.size()));
  w.Key("axes").BeginArray();
  for (const SweepAxis& a : spec_.axes) {
    w.BeginObject();
    w.Key("key").Value(a.key);
    w.Key("spacing").Value(a.log_spacing ? "log" : "lin");
    w.Key("values").BeginArray();
    for (const SweepValue& v : a.values) {
      if (v.number) {
        w.Value(*v.number);
      } else {
        w.Value(v.toml);
      }
    }
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.Key("hash").Value(hash_);
  w.EndObject();
  return w.str();
}

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  int k = -1, n = 0;
  const auto parse = [](std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (slash == std::string::npos ||
      !parse(std::string_view(text).substr(0, slash), k) ||
      !parse(std::string_view(text).substr(slash + 1), n) || n < 1 || k < 0 ||
      k >= n) {
    throw std::invalid_argument("--shard " + text +
                                ": expected K/N with 0 ≤ K < N, e.g. 0/4");
  }
  return {k, n};
}

}  // namespace rfpt
