#include "sim/scenario_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <set>

#include "control/registry.h"
#include "plant/vdp_params.h"

namespace rfpt {
namespace {

constexpr const char* kAxisKeys[kDof] = {"q1", "q2"};
constexpr const char* kOscillatorKeys[kDof] = {"osc1", "osc2"};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

std::string Join(std::string_view a, std::string_view b) {
  return a.empty() ? std::string(b) : std::string(a) + "." + std::string(b);
}

// Reads one parsed file against the scenario schema, failing with file, line
// and key.
class SchemaReader {
 public:
  SchemaReader(std::filesystem::path file, std::set<std::string> overridden)
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  [[noreturn]] void Fail(const toml::node* node, const std::string& key,
                         const std::string& problem) const {
    std::string where = file_.string();
    if (overridden_.count(key) != 0) {
      where += ": --set " + key;
    } else {
      if (node != nullptr && node->source().begin.line > 0) {
        where += ":" + std::to_string(node->source().begin.line);
      }
      if (!key.empty()) where += ": " + key;
    }
    throw ScenarioError(where + ": " + problem);
  }

  void OnlyKeys(const toml::table& t, const std::string& path,
                std::initializer_list<std::string_view> allowed) const {
    for (auto&& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (std::string_view a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(&v, Join(path, k.str()),
             "unknown key (allowed here: " + list + ")");
      }
    }
  }

  double Number(const toml::node& n, const std::string& key) const {
    if (!n.is_number())
      Fail(&n, key, std::string("expected a number, got ") + TypeName(n));
    const double v = n.value<double>().value();
    if (!std::isfinite(v)) Fail(&n, key, "must be finite");
    return v;
  }

  // The number at t[key], or `fallback` when absent.
  double NumberOr(const toml::table& t, const std::string& path,
                  std::string_view key, double fallback) const {
    const toml::node* n = t.get(key);
    return n == nullptr ? fallback : Number(*n, Join(path, key));
  }

  double RequiredNumber(const toml::table& t, const std::string& path,
                        std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) Fail(&t, Join(path, key), "missing");
    return Number(*n, Join(path, key));
  }

  const toml::table* Table(const toml::table& t, const std::string& path,
                           std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) return nullptr;
    if (!n->is_table())
      Fail(n, Join(path, key),
           std::string("expected a table, got ") + TypeName(*n));
    return n->as_table();
  }

  std::string String(const toml::table& t, std::string_view key,
                     std::string fallback) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) return fallback;
    if (!n->is_string())
      Fail(n, std::string(key),
           std::string("expected a string, got ") + TypeName(*n));
    return std::string(n->value<std::string>().value());
  }

  static const char* TypeName(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::table:
        return "a table";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      default:
        return "a date or time";
    }
  }

  SineSum Sines(const toml::table& parent, const std::string& path,
                std::string_view key) const {
    SineSum sum;
    const toml::node* n = parent.get(key);
    if (n == nullptr) return sum;
    const std::string here = Join(path, key);
    if (!n->is_array())
      Fail(n, here,
           std::string("expected an array of terms, got ") + TypeName(*n));
    int index = 0;
    for (const toml::node& term : *n->as_array()) {
      const std::string tk = here + "[" + std::to_string(index++) + "]";
      if (!term.is_table())
        Fail(
            &term, tk,
            "expected a term { sin = a, omega = w } or { cos = a, omega = w }");
      const toml::table& tt = *term.as_table();
      OnlyKeys(tt, tk, {"sin", "cos", "omega", "phase"});
      const bool has_sin = tt.contains("sin"), has_cos = tt.contains("cos");
      if (has_sin == has_cos)
        Fail(&term, tk, "a term needs exactly one of sin = a or cos = a");
      SineTerm s;
      s.cosine = has_cos;
      s.amplitude = RequiredNumber(tt, tk, has_cos ? "cos" : "sin");
      s.omega = RequiredNumber(tt, tk, "omega");
      s.phase = NumberOr(tt, tk, "phase", 0.0);
      sum.terms.push_back(s);
    }
    return sum;
  }

  void Gains(const toml::table& t, const std::string& path,
             ControllerGains& g) const {
    struct Field {
      std::string_view key;
      double ControllerGains::*member;
      double min;     // inclusive lower bound
      bool strictly;  // the bound is exclusive
    };
    constexpr double kAny = -HUGE_VAL;
    static const Field kFields[] = {
        {"lambda", &ControllerGains::lambda, 0, true},
        {"rfpt_Kc", &ControllerGains::rfpt_Kc, kAny, false},
        {"rfpt_Bc", &ControllerGains::rfpt_Bc, kAny, false},
        {"rfpt_Ac", &ControllerGains::rfpt_Ac, kAny, false},
        {"maidcr_alpha", &ControllerGains::maidcr_alpha, 0, false},
        {"maidcr_epsilon", &ControllerGains::maidcr_epsilon, 0, false},
        {"aidcr_gamma", &ControllerGains::aidcr_gamma, 0, false},
        {"sl_KD", &ControllerGains::sl_KD, 0, false},
        {"sl_gamma", &ControllerGains::sl_gamma, 0, false},
    };
    for (auto&& [k, v] : t) {
      if (v.is_table()) continue;  // [gains.<controller>], read by the caller
      const Field* f = nullptr;
      for (const Field& field : kFields) {
        if (field.key == k.str()) f = &field;
      }
      if (f == nullptr) {
        std::string list;
        for (const Field& field : kFields)
          list += (list.empty() ? "" : ", ") + std::string(field.key);
        Fail(&v, Join(path, k.str()), "unknown gain (known: " + list + ")");
      }
      const double value = Number(v, Join(path, k.str()));
      if (value < f->min || (f->strictly && value == f->min)) {
        Fail(&v, Join(path, k.str()),
             std::string("must be ") +
                 (f->strictly ? "positive" : "non-negative"));
      }
      g.*(f->member) = value;
    }
  }

 private:
  std::filesystem::path file_;
  std::set<std::string> overridden_;
};

std::vector<std::string> SplitKey(const std::string& key) {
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

void ApplyOverride(const std::filesystem::path& file, toml::table& root,
                   const ScenarioOverride& o) {
  const std::vector<std::string> parts = SplitKey(o.key);
  toml::table* t = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (!n->is_table()) {
      throw ScenarioError(file.string() + ": --set " + o.key + ": " + parts[i] +
                          " is not a table");
    }
    t = n->as_table();
  }
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + o.value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{
        {"value", o.value}};  // an unquoted word is taken as a string
  }
  t->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

}  // namespace

ScenarioOverride ParseOverride(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size()) {
    throw ScenarioError("--set " + assignment +
                        ": expected key=value, e.g. gains.lambda=12");
  }
  ScenarioOverride o{assignment.substr(0, eq), assignment.substr(eq + 1)};
  for (const std::string& part : SplitKey(o.key)) {
    if (part.empty())
      throw ScenarioError("--set " + assignment + ": empty part in key \"" +
                          o.key + "\"");
  }
  return o;
}

Scenario LoadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ScenarioError(file.string() + ": no such scenario file");
  }
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file.string() + ":" +
                        std::to_string(e.source().begin.line) +
                        ": not valid TOML: " + std::string(e.description()));
  }
  std::set<std::string> overridden;
  for (const ScenarioOverride& o : overrides) {
    ApplyOverride(file, root, o);
    overridden.insert(o.key);
  }
  const SchemaReader r(file, overridden);
  r.OnlyKeys(root, "",
             {"description", "model", "duration", "trace_every", "nominal",
              "disturbance", "initial_model", "gains", "metrics"});

  Scenario s;
  s.name = file.stem().string();
  s.source = file;
  s.description = r.String(root, "description", "");
  const std::string model = r.String(root, "model", "");
  if (model.empty())
    r.Fail(&root, "model", "missing (the MJCF plant, relative to this file)");
  s.model = std::filesystem::path(model).is_absolute()
                ? std::filesystem::path(model)
                : file.parent_path() / model;
  s.model = s.model.lexically_normal();

  s.duration = r.RequiredNumber(root, "", "duration");
  if (s.duration <= 0)
    r.Fail(root.get("duration"), "duration", "must be positive");
  if (const toml::node* n = root.get("trace_every")) {
    if (!n->is_integer() || n->value<int64_t>().value() < 1 ||
        n->value<int64_t>().value() > 1000000) {
      r.Fail(n, "trace_every", "expected a whole number of cycles ≥ 1");
    }
    s.trace_every = static_cast<int>(n->value<int64_t>().value());
  }

  const toml::table* nominal = r.Table(root, "", "nominal");
  if (nominal == nullptr)
    r.Fail(&root, "nominal", "missing (the nominal trajectory q1, q2)");
  r.OnlyKeys(*nominal, "nominal", {"q1", "q2"});
  for (int i = 0; i < kDof; ++i) {
    const std::string key = kAxisKeys[i];
    if (!nominal->contains(key)) r.Fail(nominal, "nominal." + key, "missing");
    s.nominal.axis[i] = r.Sines(*nominal, "nominal", key);
  }

  if (const toml::table* dist = r.Table(root, "", "disturbance")) {
    r.OnlyKeys(*dist, "disturbance", {"start", "end", "f1", "f2"});
    s.disturbance.enabled = true;
    s.disturbance.start = r.RequiredNumber(*dist, "disturbance", "start");
    s.disturbance.end = r.RequiredNumber(*dist, "disturbance", "end");
    s.disturbance.force[0] = r.Sines(*dist, "disturbance", "f1");
    s.disturbance.force[1] = r.Sines(*dist, "disturbance", "f2");
    if (s.disturbance.start < 0 || s.disturbance.end <= s.disturbance.start ||
        s.disturbance.end > s.duration) {
      r.Fail(dist, "disturbance",
             "window [" + Num(s.disturbance.start) + ", " +
                 Num(s.disturbance.end) + ") s must lie inside the run [0, " +
                 Num(s.duration) + "] s with start < end");
    }
  }

  s.theta0 = InitialModelTheta();
  if (const toml::table* init = r.Table(root, "", "initial_model")) {
    r.OnlyKeys(*init, "initial_model", {"osc1", "osc2"});
    for (int i = 0; i < kDof; ++i) {
      const std::string key = kOscillatorKeys[i];
      const std::string path = "initial_model." + key;
      const toml::table* osc = r.Table(*init, "initial_model", key);
      if (osc == nullptr) r.Fail(init, path, "missing");
      r.OnlyKeys(*osc, path, {"m", "mu", "mu_c", "k", "beta", "lambda"});
      const double m = r.RequiredNumber(*osc, path, "m");
      if (m <= 0)
        r.Fail(osc->get("m"), path + ".m", "the mass must be positive");
      s.theta0(ThetaIndex(i, kMassCol)) = m;
      s.theta0(ThetaIndex(i, kMuCol)) = r.RequiredNumber(*osc, path, "mu");
      s.theta0(ThetaIndex(i, kMuCCol)) = r.RequiredNumber(*osc, path, "mu_c");
      s.theta0(ThetaIndex(i, kKCol)) = r.RequiredNumber(*osc, path, "k");
      s.theta0(ThetaIndex(i, kBetaCol)) = r.RequiredNumber(*osc, path, "beta");
      s.theta0(ThetaIndex(i, kLambdaCol)) =
          r.RequiredNumber(*osc, path, "lambda");
    }
  }

  if (const toml::table* gains = r.Table(root, "", "gains")) {
    r.Gains(*gains, "gains", s.gains);
    for (auto&& [k, v] : *gains) {
      if (!v.is_table()) continue;
      const std::string name(k.str());
      if (FindController(name) == nullptr) {
        r.Fail(&v, "gains." + name,
               "unknown controller (see `rfptbench list`)");
      }
      ControllerGains g = s.gains;
      r.Gains(*v.as_table(), "gains." + name, g);
      s.controller_gains[name] = g;
    }
  }

  if (const toml::table* metrics = r.Table(root, "", "metrics")) {
    r.OnlyKeys(*metrics, "metrics",
               {"early_end", "late_fraction", "def_late_span", "window"});
    MetricWindows& w = s.windows;
    w.early_end = r.NumberOr(*metrics, "metrics", "early_end", w.early_end);
    w.late_fraction =
        r.NumberOr(*metrics, "metrics", "late_fraction", w.late_fraction);
    w.def_late_span =
        r.NumberOr(*metrics, "metrics", "def_late_span", w.def_late_span);
    if (w.early_end <= 0)
      r.Fail(metrics->get("early_end"), "metrics.early_end",
             "must be positive");
    if (w.late_fraction <= 0 || w.late_fraction > 1) {
      r.Fail(metrics->get("late_fraction"), "metrics.late_fraction",
             "must be in (0, 1]");
    }
    if (w.def_late_span <= 0)
      r.Fail(metrics->get("def_late_span"), "metrics.def_late_span",
             "must be positive");
    if (const toml::node* n = metrics->get("window")) {
      const toml::array* a = n->as_array();
      if (a == nullptr || a->size() != 2)
        r.Fail(n, "metrics.window", "expected [start, end] in seconds");
      w.window_start = r.Number(*a->get(0), "metrics.window[0]");
      w.window_end = r.Number(*a->get(1), "metrics.window[1]");
      if (w.window_start < 0 || w.window_end <= w.window_start) {
        r.Fail(n, "metrics.window", "expected 0 ≤ start < end");
      }
    }
  }
  return s;
}

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("RFPTBENCH_DATA_DIR");
      env != nullptr && *env != '\0') {
    return env;
  }
  return RFPT_DEFAULT_DATA_DIR;
}

std::vector<std::string> ShippedScenarioNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry :
       std::filesystem::directory_iterator(DataDir() / "scenarios", ec)) {
    if (entry.path().extension() == ".toml")
      names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path ResolveScenario(const std::string& name_or_path) {
  const std::filesystem::path p(name_or_path);
  const bool is_path =
      p.extension() == ".toml" || name_or_path.find('/') != std::string::npos;
  if (is_path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      throw ScenarioError(name_or_path + ": no such scenario file");
    }
    return p;
  }
  const std::filesystem::path shipped =
      DataDir() / "scenarios" / (name_or_path + ".toml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(shipped, ec)) {
    std::string known;
    for (const std::string& n : ShippedScenarioNames())
      known += (known.empty() ? "" : ", ") + n;
    throw ScenarioError("unknown scenario \"" + name_or_path + "\" (known: " +
                        known + "; or give a path to a .toml file)");
  }
  return shipped;
}

}  // namespace rfpt
