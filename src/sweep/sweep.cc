#include "sweep/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "control/registry.h"
#include "io/json.h"
#include "io/scenario_file.h"
#include "io/toml_parse.h"
#include "sim/stop.h"
#include "experiment/hash.h"

namespace rfpt {
namespace {

// Strict reading of a sweep file: every problem names file, line and key.
class SweepReader {
 public:
  explicit SweepReader(const std::filesystem::path& file) : file_(file) {}

  [[noreturn]] void Fail(const toml::node* node, const std::string& key,
                         const std::string& problem) const {
    FailAt(node != nullptr ? static_cast<int>(node->source().begin.line) : 0,
           key, problem);
  }
  [[noreturn]] void FailAt(int line, const std::string& key,
                           const std::string& problem) const {
    throw ScenarioError(Where(line, key) + ": " + problem);
  }
  // "file:line: key" (line 0: none).
  std::string Where(int line, const std::string& key) const {
    std::string where = file_.string();
    if (line > 0) where += ":" + std::to_string(line);
    if (!key.empty()) where += ": " + key;
    return where;
  }

  void OnlyKeys(const toml::table& t, const std::string& path,
                std::initializer_list<std::string_view> allowed) const {
    for (auto&& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (std::string_view a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(&v,
             path.empty() ? std::string(k.str())
                          : path + "." + std::string(k.str()),
             "unknown key (allowed here: " + list + ")");
      }
    }
  }

  double Number(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) Fail(&n, key, "expected a number");
    const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get())
                                    : n.as_floating_point()->get();
    if (!std::isfinite(v)) Fail(&n, key, "must be finite");
    return v;
  }

  int64_t Integer(const toml::node& n, const std::string& key, int64_t lo,
                  int64_t hi) const {
    if (!n.is_integer()) Fail(&n, key, "expected a whole number");
    const int64_t v = n.as_integer()->get();
    if (v < lo || v > hi) {
      Fail(&n, key,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], got " + std::to_string(v));
    }
    return v;
  }

  std::string String(const toml::node& n, const std::string& key) const {
    if (!n.is_string()) Fail(&n, key, "expected a string");
    return n.as_string()->get();
  }

 private:
  std::filesystem::path file_;
};

// A finite double as TOML text that reads back as the same float.
std::string FloatToml(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

SweepValue ValueOf(const SweepReader& r, const toml::node& n,
                   const std::string& key) {
  SweepValue v;
  if (n.is_integer()) {
    v.toml = std::to_string(n.as_integer()->get());
    v.number = static_cast<double>(n.as_integer()->get());
  } else if (n.is_floating_point()) {
    const double d = r.Number(n, key);
    v.toml = FloatToml(d);
    v.number = d;
  } else if (n.is_string() || n.is_boolean()) {
    std::ostringstream out;
    if (n.is_string()) {
      out << *n.as_string();
    } else {
      out << *n.as_boolean();
    }
    v.toml = out.str();
  } else {
    r.Fail(&n, key, "expected a number, a string or a boolean");
  }
  return v;
}

// Two values that give the same scenario: equal numbers (5 and 5.0 too),
// else the same TOML text. The pair of indices whose second comes first.
std::optional<std::pair<size_t, size_t>> RepeatedValue(
    const std::vector<SweepValue>& values) {
  const auto less = [&](size_t a, size_t b) {
    const SweepValue& x = values[a];
    const SweepValue& y = values[b];
    if (x.number.has_value() != y.number.has_value())
      return x.number < y.number;
    if (x.number) return *x.number < *y.number;
    return x.toml < y.toml;
  };
  std::vector<size_t> order(values.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), less);
  std::optional<std::pair<size_t, size_t>> first;
  for (size_t i = 1; i < order.size(); ++i) {
    if (less(order[i - 1], order[i])) continue;
    // Stable: the run of equal values is in file order, so its first two
    // members are the earliest repeat of it.
    if (i >= 2 && !less(order[i - 2], order[i - 1])) continue;
    if (!first || order[i] < first->second) first = {order[i - 1], order[i]};
  }
  return first;
}

std::vector<std::string> SplitDotted(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// A key as the override code (ApplyOverride, io/scenario_file.cc) reads it: a
// part of digits before the last picks an array element by its number, so
// disturbance.01.t0 is disturbance.1.t0.
std::string CanonicalKey(const std::string& key) {
  std::vector<std::string> parts = SplitDotted(key);
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    std::string& p = parts[i];
    if (i + 1 < parts.size() && !p.empty() &&
        p.find_first_not_of("0123456789") == std::string::npos) {
      p.erase(0, std::min(p.find_first_not_of('0'), p.size() - 1));
    }
    out += (i == 0 ? "" : ".") + p;
  }
  return out;
}

// Digits, or "3.1e+20" for a count too long to read (or to fit a long).
std::string Count(double n) {
  if (n < 1e9) return std::to_string(static_cast<long>(n));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2g", n);
  return buf;
}

SweepAxis ReadAxis(const SweepReader& r, const toml::node& node,
                   const std::string& path) {
  if (!node.is_table()) r.Fail(&node, path, "expected a table");
  const toml::table& t = *node.as_table();
  r.OnlyKeys(t, path, {"key", "values", "range"});
  SweepAxis axis;
  axis.line = node.source().begin.line;
  const toml::node* key = t.get("key");
  if (key == nullptr) r.Fail(&t, path + ".key", "missing (a scenario key)");
  axis.key = r.String(*key, path + ".key");
  if (axis.key.empty() || axis.key.front() == '.' || axis.key.back() == '.' ||
      axis.key.find("..") != std::string::npos) {
    r.Fail(key, path + ".key",
           "expected a dotted key path such as sensor.noise_q");
  }
  const toml::node* values = t.get("values");
  const toml::node* range = t.get("range");
  if ((values == nullptr) == (range == nullptr)) {
    r.Fail(&t, path, "give either values = [...] or range = { ... }");
  }
  if (values != nullptr) {
    if (!values->is_array() || values->as_array()->empty())
      r.Fail(values, path + ".values", "expected a non-empty array");
    const toml::array& a = *values->as_array();
    for (size_t i = 0; i < a.size(); ++i) {
      axis.values.push_back(
          ValueOf(r, *a.get(i), path + ".values[" + std::to_string(i) + "]"));
    }
    if (const auto twice = RepeatedValue(axis.values)) {
      r.Fail(values, path + ".values",
             axis.values[twice->first].toml + " is there twice (values[" +
                 std::to_string(twice->first) + "] and values[" +
                 std::to_string(twice->second) +
                 "]): two cells would be one run under one id");
    }
    return axis;
  }
  if (!range->is_table()) r.Fail(range, path + ".range", "expected a table");
  const toml::table& rt = *range->as_table();
  const std::string rp = path + ".range";
  r.OnlyKeys(rt, rp, {"from", "to", "count", "spacing"});
  for (const char* k : {"from", "to", "count"}) {
    if (!rt.contains(k)) r.Fail(&rt, rp + "." + k, "missing");
  }
  const double from = r.Number(*rt.get("from"), rp + ".from");
  const double to = r.Number(*rt.get("to"), rp + ".to");
  const auto count = r.Integer(*rt.get("count"), rp + ".count", 1, 100000);
  std::string spacing = "lin";
  if (const toml::node* s = rt.get("spacing")) {
    spacing = r.String(*s, rp + ".spacing");
    if (spacing != "lin" && spacing != "log")
      r.Fail(s, rp + ".spacing", "expected \"lin\" or \"log\"");
  }
  axis.log_spacing = spacing == "log";
  if (axis.log_spacing && !(from > 0 && to > 0)) {
    r.Fail(range, rp, "a log range needs from > 0 and to > 0");
  }
  for (int64_t i = 0; i < count; ++i) {
    const double f =
        count == 1 ? 0.0
                   : static_cast<double>(i) / static_cast<double>(count - 1);
    double v = axis.log_spacing
                   ? std::pow(10.0, std::log10(from) +
                                        f * (std::log10(to) - std::log10(from)))
                   : from + f * (to - from);
    if (i == 0) v = from;  // the ends exactly as written
    if (i == count - 1 && count > 1) v = to;
    axis.values.push_back({FloatToml(v), v});
  }
  if (const auto twice = RepeatedValue(axis.values)) {
    r.Fail(range, rp,
           "gives " + axis.values[twice->first].toml + " twice (values " +
               std::to_string(twice->first) + " and " +
               std::to_string(twice->second) + " of " + std::to_string(count) +
               "): two cells would be one run under one id; widen the range "
               "or lower count");
  }
  return axis;
}

}  // namespace

std::vector<std::string> ShippedSweepNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e :
       std::filesystem::directory_iterator(DataDir() / "sweeps", ec)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path ResolveSweepFile(const std::string& name_or_path) {
  const std::filesystem::path p(name_or_path);
  std::error_code ec;
  if (p.extension() == ".toml" || name_or_path.find('/') != std::string::npos) {
    if (!std::filesystem::is_regular_file(p, ec))
      throw ScenarioError(name_or_path + ": no such sweep file");
    return p;
  }
  const std::filesystem::path shipped =
      DataDir() / "sweeps" / (name_or_path + ".toml");
  if (std::filesystem::is_regular_file(shipped, ec)) return shipped;
  std::string known;
  for (const std::string& n : ShippedSweepNames())
    known += (known.empty() ? "" : ", ") + n;
  throw ScenarioError("unknown sweep \"" + name_or_path + "\" (shipped: " +
                      known + "; or give a path to a .toml file)");
}

long SweepSpec::cells() const {
  long n = 1;
  for (const SweepAxis& a : axes) {
    if (__builtin_mul_overflow(n, static_cast<long>(a.values.size()), &n))
      return std::numeric_limits<long>::max();
  }
  return n;
}

long SweepSpec::runs() const {
  long n = cells();
  if (__builtin_mul_overflow(n, static_cast<long>(replicates), &n) ||
      __builtin_mul_overflow(n, static_cast<long>(controllers.size()), &n)) {
    return std::numeric_limits<long>::max();
  }
  return n;
}

namespace {

// Refuses a sweep too large to enumerate or to resolve before its first run,
// naming its size (as a double: the exact count may not fit a long).
void CheckSize(const SweepReader& r, const toml::table& root,
               const SweepSpec& s) {
  double cells = 1;
  for (const SweepAxis& a : s.axes)
    cells *= static_cast<double>(a.values.size());
  const double runs =
      cells * s.replicates * static_cast<double>(s.controllers.size());
  const std::string size =
      Count(cells) + " cells × " + std::to_string(s.replicates) +
      " replicates × " + std::to_string(s.controllers.size()) + " controllers";
  if (s.runs() > kMaxSweepRuns) {
    r.Fail(&root, "",
           Count(runs) + " runs (" + size + "), more than the " +
               Count(kMaxSweepRuns) + " a sweep may have; split it");
  }
  if (cells > kMaxSweepCells) {
    r.Fail(&root, "",
           Count(cells) +
               " cells, each loaded and checked before the first run, more "
               "than the " +
               Count(kMaxSweepCells) + " a sweep may have; split it");
  }
  const double scenarios = cells * s.replicates;
  if (scenarios > kMaxSweepScenarios) {
    r.Fail(&root, "",
           Count(scenarios) + " scenarios (" + size +
               ") held in memory from the start, more than the " +
               Count(kMaxSweepScenarios) +
               " a sweep may have; split it or use fewer replicates");
  }
}

// The [gains.<controller>] gains the scenario file sets itself, as
// "gains.<controller>.<gain>" (empty when it does not parse: resolving the
// cells names that problem).
std::set<std::string> OwnControllerGains(const std::filesystem::path& file) {
  std::set<std::string> keys;
  try {
    const toml::table root = ParseToml(ReadTextFile(file, "scenario"), file);
    if (const toml::table* gains = root["gains"].as_table()) {
      for (auto&& [c, table] : *gains) {
        if (!table.is_table()) continue;
        for (auto&& [g, v] : *table.as_table())
          keys.insert("gains." + std::string(c.str()) + "." +
                      std::string(g.str()));
      }
    }
  } catch (const ScenarioError&) {
  }
  return keys;
}

// Refuses an axis that changes no run (every cell would repeat the same
// numbers under another id); warns of one that changes nothing for some of
// the controllers only (the others' cells are a fair sweep, and splitting it
// would lose the paired replicates of one store).
void CheckAxesChangeRuns(const SweepReader& r, SweepSpec& s) {
  std::vector<std::string> keys;
  for (const SweepAxis& a : s.axes) keys.push_back(CanonicalKey(a.key));
  std::set<std::string> tuned;
  for (const ScenarioOverride& o : s.gain_overrides) tuned.insert(o.key);
  std::optional<std::set<std::string>> own;  // read when needed
  for (size_t i = 0; i < s.axes.size(); ++i) {
    const std::string& key = keys[i];
    const std::string where = "axis[" + std::to_string(i) + "].key";
    const int line = s.axes[i].line;
    const std::string quoted = "\"" + s.axes[i].key + "\"";
    if (key == "seed" && s.seed) {
      r.FailAt(line, where,
               quoted + " changes no run: the sweep's seed = " +
                   std::to_string(*s.seed) +
                   " sets every run's seed; remove one of them");
    }
    if (key == "duration" && s.duration > 0) {
      r.FailAt(line, where,
               quoted + " changes no run: the sweep's duration = " +
                   FloatToml(s.duration) +
                   " sets every run's; remove one of them");
    }
    if (key == "description") {
      r.FailAt(line, where, quoted + " changes no run");
    }
    const std::vector<std::string> parts = SplitDotted(key);
    if (parts.size() == 3 && parts[0] == "gains" &&
        FindController(parts[1]) != nullptr &&
        std::find(s.controllers.begin(), s.controllers.end(), parts[1]) ==
            s.controllers.end()) {
      r.FailAt(line, where,
               quoted + " changes no run: " + parts[1] +
                   " is not one of the sweep's controllers");
    }
    if (parts.size() != 2 || parts[0] != "gains") continue;
    const GainSpec* gain = FindGain(parts[1]);
    if (gain == nullptr) continue;  // resolving the cells names it
    // A controller's own value of the gain wins over the shared one.
    std::string unchanged;
    size_t changed = 0;
    for (const std::string& c : s.controllers) {
      const std::string per = "gains." + c + "." + parts[1];
      std::string why;
      if (!FindController(c)->Has(gain->id)) {
        why = "it has no " + parts[1];
      } else if (tuned.count(per) != 0) {
        why = "the tuned gains set " + per;
      } else if (const auto it = std::find(keys.begin(), keys.end(), per);
                 it != keys.end()) {
        why = "axis[" + std::to_string(it - keys.begin()) + "] sets " + per;
      } else {
        if (!own) own = OwnControllerGains(s.scenario_file);
        if (own->count(per) != 0) why = "the scenario sets " + per;
      }
      if (why.empty()) {
        ++changed;
      } else {
        unchanged += (unchanged.empty() ? "" : "; ") + c + ": " + why;
      }
    }
    if (changed == 0) {
      r.FailAt(line, where, quoted + " changes no run (" + unchanged + ")");
    }
    if (!unchanged.empty()) {
      s.warnings.push_back(r.Where(line, where) + ": " + quoted +
                           " changes nothing for some controllers (" +
                           unchanged +
                           "): their cells repeat one run under other ids");
    }
  }
}

}  // namespace

SweepSpec LoadSweepFile(const std::filesystem::path& file) {
  return ParseSweepText(ReadTextFile(file, "sweep"), file);
}

SweepSpec ParseSweepText(std::string_view text,
                         const std::filesystem::path& file) {
  const toml::table root = ParseToml(text, file);
  const SweepReader r(file);
  r.OnlyKeys(root, "",
             {"description", "scenario", "controllers", "replicates", "seed",
              "duration", "gains", "axis"});
  SweepSpec s;
  s.name = file.stem().string();
  s.file = file;
  s.text = std::string(text);
  if (const toml::node* d = root.get("description"))
    s.description = r.String(*d, "description");

  const toml::node* scenario = root.get("scenario");
  if (scenario == nullptr)
    r.Fail(&root, "scenario", "missing (a scenario name or .toml path)");
  s.scenario = r.String(*scenario, "scenario");
  const std::filesystem::path as_path(s.scenario);
  const bool is_path = as_path.extension() == ".toml" ||
                       s.scenario.find('/') != std::string::npos;
  try {
    s.scenario_file = ResolveScenario(
        is_path && as_path.is_relative()
            ? (file.parent_path() / as_path).lexically_normal().string()
            : s.scenario);
  } catch (const ScenarioError& e) {
    r.Fail(scenario, "scenario", e.what());
  }

  const toml::node* controllers = root.get("controllers");
  if (controllers == nullptr)
    r.Fail(&root, "controllers", "missing (\"all\" or a list of names)");
  if (controllers->is_string() && controllers->as_string()->get() == "all") {
    for (const ControllerInfo& c : AllControllers())
      s.controllers.emplace_back(c.name);
  } else if (controllers->is_array() && !controllers->as_array()->empty()) {
    for (const toml::node& c : *controllers->as_array()) {
      const std::string name = r.String(c, "controllers");
      if (FindController(name) == nullptr)
        r.Fail(&c, "controllers",
               "unknown controller \"" + name + "\" (see `rfptbench list`)");
      if (std::find(s.controllers.begin(), s.controllers.end(), name) !=
          s.controllers.end())
        r.Fail(&c, "controllers", "\"" + name + "\" is listed twice");
      s.controllers.push_back(name);
    }
  } else {
    r.Fail(controllers, "controllers",
           "expected \"all\" or a non-empty array of controller names");
  }

  if (const toml::node* n = root.get("replicates"))
    s.replicates = static_cast<int>(r.Integer(*n, "replicates", 1, 1000000));
  if (const toml::node* n = root.get("seed")) {
    s.seed = static_cast<uint64_t>(
        r.Integer(*n, "seed", 0, std::numeric_limits<int64_t>::max() / 2));
  }
  if (const toml::node* n = root.get("duration")) {
    s.duration = r.Number(*n, "duration");
    if (!(s.duration > 0)) r.Fail(n, "duration", "must be > 0");
  }
  if (const toml::node* g = root.get("gains")) {
    s.gains = r.String(*g, "gains");
    const std::filesystem::path p(s.gains);
    try {
      const TunedGains tuned = LoadTunedGainsPath(
          p.is_relative() ? (file.parent_path() / p).lexically_normal() : p);
      for (const auto& [controller, gains] : tuned) {
        for (const auto& [name, value] : gains) {
          s.gain_overrides.push_back(
              {"gains." + controller + "." + name, FloatToml(value)});
        }
      }
    } catch (const ScenarioError& e) {
      r.Fail(g, "gains", e.what());
    }
  }
  if (const toml::node* axes = root.get("axis")) {
    if (!axes->is_array_of_tables())
      r.Fail(axes, "axis", "expected [[axis]] tables");
    const toml::array& a = *axes->as_array();
    for (size_t i = 0; i < a.size(); ++i) {
      s.axes.push_back(
          ReadAxis(r, *a.get(i), "axis[" + std::to_string(i) + "]"));
      const std::string key = CanonicalKey(s.axes.back().key);
      for (size_t j = 0; j + 1 < s.axes.size(); ++j) {
        if (CanonicalKey(s.axes[j].key) != key) continue;
        r.Fail(a.get(i), "axis[" + std::to_string(i) + "].key",
               "\"" + s.axes.back().key + "\" is already an axis (axis[" +
                   std::to_string(j) + "]" +
                   (s.axes[j].key == s.axes.back().key
                        ? ""
                        : ", spelled \"" + s.axes[j].key + "\"") +
                   ")");
      }
    }
  }
  CheckSize(r, root, s);
  CheckAxesChangeRuns(r, s);
  return s;
}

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
      overrides.push_back({spec_.axes[a].key, v.toml});
      where += (where.empty() ? "" : ", ") + spec_.axes[a].key + " = " + v.toml;
    }
    Scenario base;
    std::string resolved_text;
    const std::string* model_bytes = nullptr;
    try {
      base = LoadScenarioFile(spec_.scenario_file, overrides);
      resolved_text = ResolvedScenarioText(spec_.scenario_file, overrides);
      if (spec_.duration > 0) {
        if (spec_.duration > base.duration * (1 + 1e-12)) {
          throw ScenarioError("duration " + FloatToml(spec_.duration) +
                              " s is longer than the scenario's " +
                              FloatToml(base.duration) + " s");
        }
        base.duration = spec_.duration;
      }
      CheckRunLength(base, max_cycles);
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
    Fnv128 cell_id;
    cell_id.Add("rfptbench run v1").Add(resolved_text).Add(*model_bytes);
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
        // Method §10: the id hashes what determines the run's numbers.
        Fnv128 id = cell_id;  // the same stream as hashing it all per run
        id.Add(FloatToml(s.duration))
            .Add(c)
            .Add(std::to_string(s.seed))
            .Add(std::to_string(s.replicate));
        run.id = id.Hex();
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
