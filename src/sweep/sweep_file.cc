// The sweep-file parser: a sweep file (sweeps/*.toml) read strictly into a
// SweepSpec, with its size caps and the checks that every axis changes a run.
#include "sweep/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "control/registry.h"
#include "io/data_dir.h"
#include "io/schema_reader.h"
#include "io/toml_parse.h"
#include "io/tuned_gains.h"
#include "plugin/plugin_library.h"
#include "util/format.h"

namespace rfpt {
namespace {

SweepValue ValueOf(const SchemaReader& r, const toml::node& n,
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

// Digits, or "3.1e+20" for a count too long to read (or to fit a long).
std::string Count(double n) {
  if (n < 1e9) return std::to_string(static_cast<long>(n));
  return Short(n, 2);
}

SweepAxis ReadAxis(const SchemaReader& r, const toml::node& node,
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

// Refuses a sweep too large to enumerate or to resolve before its first run,
// naming its size (as a double: the exact count may not fit a long).
void CheckSize(const SchemaReader& r, const toml::table& root,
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
void CheckAxesChangeRuns(const SchemaReader& r, SweepSpec& s) {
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
    const std::vector<std::string> parts = SplitKey(key);
    if (parts.size() == 3 && parts[0] == "gains" &&
        FindController(parts[1]) != nullptr &&
        std::find(s.controllers.begin(), s.controllers.end(), parts[1]) ==
            s.controllers.end()) {
      r.FailAt(line, where,
               quoted + " changes no run: " + parts[1] +
                   " is not one of the sweep's controllers");
    }
    if (parts.size() != 2 || parts[0] != "gains") continue;
    if (FindAnyGain(parts[1]) == nullptr)
      continue;  // resolving the cells names it
    // A controller's own value of the gain wins over the shared one.
    std::string unchanged;
    size_t changed = 0;
    for (const std::string& c : s.controllers) {
      const std::string per = "gains." + c + "." + parts[1];
      std::string why;
      if (!FindController(c)->Has(parts[1])) {
        why = "it has no " + parts[1];
      } else if (tuned.count(per) != 0) {
        why = "the tuned gains set " + per;
      } else if (const auto it = std::find(keys.begin(), keys.end(), per);
                 it != keys.end()) {
        why = "axis[" + std::to_string(it - keys.begin()) + "] sets " + per;
      } else {
        if (!own) {
          // Set by every scenario of the sweep: in one only, the other
          // scenarios' cells still change.
          own = OwnControllerGains(s.scenario_files.front());
          for (size_t f = 1; f < s.scenario_files.size(); ++f) {
            const std::set<std::string> other =
                OwnControllerGains(s.scenario_files[f]);
            std::erase_if(*own, [&](const std::string& k) {
              return other.count(k) == 0;
            });
          }
        }
        if (own->count(per) != 0)
          why = (s.scenarios.size() > 1 ? "every scenario sets "
                                        : "the scenario sets ") +
                per;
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

// The scenarios of a named set (ScenarioSet) when `name` is one (a path never
// is), else none.
std::vector<std::string> SetMembers(const std::string& name) {
  if (name.ends_with(".toml") || name.find('/') != std::string::npos) return {};
  return ScenarioSet(name);
}

// `scenario = "name"` (one scenario, no axis), or a list / a named set (the
// scenario axis); each name resolved (relative to the sweep file), none twice.
void ReadScenarios(const SchemaReader& r, const toml::node& node,
                   const std::filesystem::path& file, SweepSpec& s) {
  // (name, the node it came from, the set it came through or "").
  struct Entry {
    std::string name;
    const toml::node* node;
    std::string set;
  };
  std::vector<Entry> entries;
  const auto add = [&](const toml::node& n, const std::string& where) {
    const std::string name = r.String(n, where);
    const std::vector<std::string> members = SetMembers(name);
    if (members.empty()) {
      entries.push_back({name, &n, ""});
    } else {
      for (const std::string& m : members) entries.push_back({m, &n, name});
    }
    return !members.empty();
  };
  if (node.is_string()) {
    s.scenario_axis = add(node, "scenario");
  } else if (node.is_array() && !node.as_array()->empty()) {
    s.scenario_axis = true;
    const toml::array& a = *node.as_array();
    for (size_t i = 0; i < a.size(); ++i)
      add(*a.get(i), "scenario[" + std::to_string(i) + "]");
  } else {
    r.Fail(&node, "scenario",
           "expected a scenario name or .toml path, or a non-empty array of "
           "them (or a set such as \"robustness\")");
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    for (size_t j = 0; j < i; ++j) {
      if (entries[j].name != e.name) continue;
      const auto via = [](const Entry& x) {
        return x.set.empty() ? std::string("by name")
                             : "through \"" + x.set + "\"";
      };
      r.Fail(e.node, "scenario",
             "\"" + e.name + "\" is there twice (" + via(entries[j]) + " and " +
                 via(e) + "): two cells would be one run under one id");
    }
    try {
      s.scenario_files.push_back(
          ResolveDataFile("scenarios", "scenario", e.name, file.parent_path()));
    } catch (const ScenarioError& err) {
      r.Fail(e.node, "scenario", err.what());
    }
    s.scenarios.push_back(e.name);
  }
  try {  // one file by two spellings ("nominal", "../scenarios/nominal.toml")
    DistinctScenarioNames(s.scenario_files);
  } catch (const ScenarioError& err) {
    r.Fail(
        &node, "scenario",
        std::string(err.what()) + ": two cells would be one run under one id");
  }
  s.scenario_file = s.scenario_files.front();
  if (!s.scenario_axis) {
    s.scenario = s.scenarios.front();
    return;
  }
  for (const std::string& name : s.scenarios)
    s.scenario += (s.scenario.empty() ? "" : ", ") + name;
}

// The scenario axis of a list of scenarios (put before the [[axis]] tables
// once they are checked, whose messages count [[axis]] tables only).
SweepAxis ScenarioAxis(const SweepSpec& s, int line) {
  SweepAxis axis;
  axis.key = kScenarioAxisKey;
  axis.line = line;
  for (const std::string& name : s.scenarios)
    axis.values.push_back({name, std::nullopt});
  return axis;
}

}  // namespace

std::vector<std::string> ShippedSweepNames() { return ShippedNames("sweeps"); }

std::filesystem::path ResolveSweepFile(const std::string& name_or_path) {
  return ResolveDataFile("sweeps", "sweep", name_or_path);
}

long SweepSpec::cells() const {
  long n = 1;
  for (const SweepAxis& a : axes) {
    if (__builtin_mul_overflow(n, static_cast<long>(a.values.size()), &n))
      return std::numeric_limits<long>::max();
  }
  return n;
}

const std::filesystem::path& SweepSpec::ScenarioFileOf(
    const std::vector<int>& values) const {
  if (!scenario_axis) return scenario_file;
  return scenario_files.at(static_cast<size_t>(values.at(0)));
}

long SweepSpec::runs() const {
  long n = cells();
  if (__builtin_mul_overflow(n, static_cast<long>(replicates), &n) ||
      __builtin_mul_overflow(n, static_cast<long>(controllers.size()), &n)) {
    return std::numeric_limits<long>::max();
  }
  return n;
}

SweepSpec LoadSweepFile(const std::filesystem::path& file) {
  return ParseSweepText(ReadTextFile(file, "sweep"), file);
}

SweepSpec ParseSweepText(std::string_view text,
                         const std::filesystem::path& file) {
  const toml::table root = ParseToml(text, file);
  const SchemaReader r(file);
  r.OnlyKeys(root, "",
             {"description", "plugins", "scenario", "controllers", "replicates",
              "seed", "duration", "gains", "axis"});
  SweepSpec s;
  s.name = file.stem().string();
  s.file = file;
  s.text = std::string(text);
  if (const toml::node* d = root.get("description"))
    s.description = r.String(*d, "description");
  // plugins = ["lib.so", …] (relative to the sweep file): loaded before the
  // controllers and the scenario name theirs.
  if (const toml::node* p = root.get("plugins")) {
    if (!p->is_array()) r.Fail(p, "plugins", "expected an array of paths");
    for (const toml::node& entry : *p->as_array()) {
      std::filesystem::path lib(r.String(entry, "plugins"));
      if (lib.is_relative()) lib = file.parent_path() / lib;
      try {
        LoadPlugin(lib);
      } catch (const PluginError& e) {
        r.Fail(&entry, "plugins", e.what());
      }
      s.plugins.push_back(lib);
    }
  }

  const toml::node* scenario = root.get("scenario");
  if (scenario == nullptr)
    r.Fail(&root, "scenario", "missing (a scenario name or .toml path)");
  ReadScenarios(r, *scenario, file, s);

  const toml::node* controllers = root.get("controllers");
  if (controllers == nullptr)
    r.Fail(&root, "controllers", "missing (\"all\" or a list of names)");
  if (controllers->is_string() && controllers->as_string()->get() == "all") {
    for (const ControllerDefinition* c : AllControllers())
      s.controllers.push_back(c->name);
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
      if (key == kScenarioAxisKey) {
        r.Fail(a.get(i), "axis[" + std::to_string(i) + "].key",
               "\"scenario\" is not a scenario key: give the scenarios as "
               "scenario = [\"nominal\", \"noise\", …] (they are then the "
               "first axis)");
      }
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
  CheckAxesChangeRuns(r, s);
  if (s.scenario_axis)
    s.axes.insert(s.axes.begin(),
                  ScenarioAxis(s, scenario->source().begin.line));
  CheckSize(r, root, s);
  return s;
}

}  // namespace rfpt
