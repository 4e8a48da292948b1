// The section readers of a scenario file ([nominal]'s sums of sines,
// [[disturbance]], [sensor], [actuator], [plant], [initial_model], [gains],
// [metrics]).
#include "io/scenario_sections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "io/robustness_keys.h"
#include "util/format.h"

namespace rfpt {
namespace {

// The window [start, end) of a term or table: both or neither (both when
// `required`); inside the run.
void ReadWindow(const SchemaReader& r, const toml::table& t,
                const std::string& path, const Scenario& s, bool required,
                bool& windowed, double& start, double& end) {
  const bool has_start = t.contains("start"), has_end = t.contains("end");
  if (!required && has_start != has_end) {
    r.Fail(&t, path, "give both start and end [s], or neither");
  }
  windowed = required || has_start;
  if (!windowed) return;
  start = r.RequiredNumber(t, path, "start");
  end = r.RequiredNumber(t, path, "end");
  if (start < 0 || end <= start || end > s.duration) {
    r.Fail(&t, path,
           "window [" + Short(start) + ", " + Short(end) +
               ") s must lie inside the run [0, " + Short(s.duration) +
               "] s with start < end");
  }
}

// Method §4's form (the [disturbance] table and an enveloped term): start, end
// and one sum of sines f1 … fN per axis.
Disturbance ReadEnveloped(const SchemaReader& r, const toml::table& t,
                          const std::string& path, const Scenario& s, int n) {
  Disturbance d;
  ReadWindow(r, t, path, s, true, d.enabled, d.start, d.end);
  d.force.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    d.force[i] = ReadSines(r, t, path, "f" + std::to_string(i + 1));
  }
  return d;
}

// [[disturbance]] terms (method §9).
void ReadDisturbanceTerms(const SchemaReader& r, const toml::array& terms,
                          Scenario& s) {
  const PlantModel& plant = *s.plant;
  using Type = DisturbanceTermSpec::Type;
  static constexpr std::pair<std::string_view, Type> kTypes[] = {
      {"enveloped", Type::kEnveloped}, {"step", Type::kStep},
      {"impulse", Type::kImpulse},     {"sine", Type::kSine},
      {"white", Type::kWhite},         {"ou", Type::kOu}};
  const int n = plant.dof();
  const double h = plant.timestep();
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::string path = "disturbance[" + std::to_string(k) + "]";
    const toml::node& node = *terms.get(k);
    if (!node.is_table()) r.Fail(&node, path, "expected a table (a term)");
    const toml::table& t = *node.as_table();
    DisturbanceTermSpec d;
    d.name = path;
    const std::string type = r.String(t, "type", "");
    const auto* found =
        std::find_if(std::begin(kTypes), std::end(kTypes),
                     [&](const auto& p) { return p.first == type; });
    if (found == std::end(kTypes)) {
      r.Fail(t.get("type") ? t.get("type") : &t, path + ".type",
             "expected one of enveloped, step, impulse, sine, white, ou");
    }
    d.type = found->second;
    std::vector<std::string> allowed = KeysOf("disturbance", n);
    const std::vector<std::string> own = KeysOf("disturbance." + type, n);
    allowed.insert(allowed.end(), own.begin(), own.end());
    r.OnlyKeys(t, path, allowed, "unknown key for a " + type + " term");
    // axes = [1, 3]: 1-based axis numbers; absent: every axis.
    d.on.assign(static_cast<size_t>(n), true);
    if (const toml::node* a = t.get("axes")) {
      if (!a->is_array() || a->as_array()->empty()) {
        r.Fail(a, path + ".axes", "expected an array of axis numbers 1..N");
      }
      d.on.assign(static_cast<size_t>(n), false);
      for (const toml::node& e : *a->as_array()) {
        if (!e.is_integer() || e.as_integer()->get() < 1 ||
            e.as_integer()->get() > n) {
          r.Fail(&e, path + ".axes",
                 "axis numbers are 1.." + std::to_string(n));
        }
        d.on[static_cast<size_t>(e.as_integer()->get() - 1)] = true;
      }
    }
    if (d.type == Type::kEnveloped) {
      d.enveloped = ReadEnveloped(r, t, path, s, n);
    } else {
      ReadWindow(r, t, path, s, false, d.windowed, d.start, d.end);
    }
    const double inf = std::numeric_limits<double>::infinity();
    d.value = d.omega = d.phase = AxisVector::Zero(n);
    switch (d.type) {
      case Type::kEnveloped:
        break;  // read above
      case Type::kStep:
        d.value = r.PerAxis(t, path, "f", n, 0, -inf);
        break;
      case Type::kImpulse:
        d.value = r.PerAxis(t, path, "J", n, 0, -inf);
        d.t0 = r.RequiredNumber(t, path, "t0");
        d.width = r.RequiredNumber(t, path, "width");
        if (!(d.width >= h)) {
          r.Fail(t.get("width"), path + ".width",
                 "must be ≥ the timestep h = " + Short(h) + " s");
        }
        if (d.t0 < 0 || d.t0 + d.width > s.duration) {
          r.Fail(t.get("t0"), path + ".t0",
                 "the pulse [t0, t0 + width) must lie inside the run");
        }
        break;
      case Type::kSine:
        d.value = r.PerAxis(t, path, "a", n, 0, -inf);
        d.omega = r.PerAxis(t, path, "omega", n, 0, -inf);
        d.phase = r.PerAxis(t, path, "phase", n, 0, -inf);
        break;
      case Type::kWhite:
        d.value = r.PerAxis(t, path, "sigma", n, 0, 0);
        d.hold = r.NumberOr(t, path, "hold", h);
        if (!(d.hold >= h * (1 - 1e-12))) {
          r.Fail(t.get("hold"), path + ".hold",
                 "must be ≥ the timestep h = " + Short(h) + " s");
        }
        break;
      case Type::kOu:
        d.value = r.PerAxis(t, path, "sigma", n, 0, 0);
        d.tau = r.RequiredNumber(t, path, "tau");
        if (!(d.tau > 0)) r.Fail(t.get("tau"), path + ".tau", "must be > 0");
        break;
    }
    s.disturbance_terms.push_back(std::move(d));
  }
}

}  // namespace

SineSum ReadSines(const SchemaReader& r, const toml::table& parent,
                  const std::string& path, std::string_view key) {
  SineSum sum;
  const toml::node* n = parent.get(key);
  if (n == nullptr) return sum;
  const std::string here = JoinKey(path, key);
  if (!n->is_array())
    r.Fail(n, here,
           std::string("expected an array of terms, got ") +
               SchemaReader::TypeName(*n));
  int index = 0;
  for (const toml::node& term : *n->as_array()) {
    const std::string tk = here + "[" + std::to_string(index++) + "]";
    if (!term.is_table())
      r.Fail(
          &term, tk,
          "expected a term { sin = a, omega = w } or { cos = a, omega = w }");
    const toml::table& tt = *term.as_table();
    r.OnlyKeys(tt, tk, {"sin", "cos", "const", "omega", "phase"});
    const bool has_sin = tt.contains("sin"), has_cos = tt.contains("cos");
    SineTerm s;
    if (tt.contains("const")) {
      // { const = a }: a constant offset, a cos(0 t).
      if (has_sin || has_cos || tt.contains("omega") || tt.contains("phase"))
        r.Fail(&term, tk, "a { const = a } term takes no other key");
      s.cosine = true;
      s.amplitude = r.RequiredNumber(tt, tk, "const");
      sum.terms.push_back(s);
      continue;
    }
    if (has_sin == has_cos)
      r.Fail(&term, tk,
             "a term needs exactly one of sin = a, cos = a or const = a");
    s.cosine = has_cos;
    s.amplitude = r.RequiredNumber(tt, tk, has_cos ? "cos" : "sin");
    s.omega = r.RequiredNumber(tt, tk, "omega");
    s.phase = r.NumberOr(tt, tk, "phase", 0.0);
    sum.terms.push_back(s);
  }
  return sum;
}

// [gains] (controller == nullptr: gains shared by every controller that
// declares them) or [gains.<controller>] (only that controller's gains).
void ReadGains(const SchemaReader& r, const toml::table& t,
               const std::string& path, const ControllerDefinition* controller,
               GainOverrides& out) {
  for (auto&& [k, v] : t) {
    const std::string key = JoinKey(path, k.str());
    if (v.is_table()) {
      if (controller == nullptr) continue;  // [gains.<controller>], read apart
      r.Fail(&v, key, "a table is not allowed here (gains are numbers)");
    }
    const GainSpec* spec = controller == nullptr
                               ? FindAnyGain(k.str())
                               : controller->FindGain(k.str());
    if (spec == nullptr) {
      std::string list;
      if (controller == nullptr) {
        for (const std::string& g : AllGainNames())
          list += (list.empty() ? "" : ", ") + g;
        r.Fail(&v, key, "unknown gain (known: " + list + ")");
      }
      for (const GainSpec& g : controller->gains)
        list += (list.empty() ? "" : ", ") + g.name;
      r.Fail(&v, key,
             controller->name + " has no such gain (its gains: " + list + ")");
    }
    const double value = r.Number(v, key);
    const std::string problem = GainProblem(*spec, value);
    if (!problem.empty()) r.Fail(&v, key, problem);
    out[std::string(k.str())] = value;
  }
}

void ReadDisturbance(const SchemaReader& r, const toml::table& root,
                     Scenario& s) {
  const int n_axes = s.plant->dof();
  if (const toml::node* d = root.get("disturbance"); d && d->is_array()) {
    ReadDisturbanceTerms(r, *d->as_array(), s);
  } else if (const toml::table* dist = r.Table(root, "", "disturbance")) {
    std::vector<std::string> allowed = {"start", "end"};
    for (int i = 0; i < n_axes; ++i)
      allowed.push_back("f" + std::to_string(i + 1));
    r.OnlyKeys(*dist, "disturbance", allowed,
               "unknown key for plant " + s.plant->type_name());
    s.disturbance = ReadEnveloped(r, *dist, "disturbance", s, n_axes);
  }
}

// [sensor] and [actuator] (method §9): their keys, and the values that are not
// per axis.
void ReadSignalModelSettings(const SchemaReader& r, const toml::table& root,
                             Scenario& s) {
  SensorConfig& c = s.sensor;
  if (const toml::table* t = r.Table(root, "", "sensor")) {
    r.OnlyKeys(*t, "sensor", KeysOf("sensor", 0));
    c.present = true;
    c.delay =
        static_cast<int>(r.IntegerOr(*t, "sensor", "delay", 0, 0, 100000));
    const std::string qdd = r.String(*t, "qdd", "engine");
    if (qdd != "engine" && qdd != "difference") {
      r.Fail(t->get("qdd"), "sensor.qdd",
             "expected \"engine\" or \"difference\", got \"" + qdd + "\"");
    }
    c.qdd_difference = qdd == "difference";
    c.qdd_cutoff_hz = r.NumberOr(*t, "sensor", "qdd_cutoff_hz", 0);
    if (c.qdd_cutoff_hz < 0) {
      r.Fail(t->get("qdd_cutoff_hz"), "sensor.qdd_cutoff_hz", "must be ≥ 0");
    }
  }
  ActuatorConfig& a = s.actuator;
  if (const toml::table* t = r.Table(root, "", "actuator")) {
    r.OnlyKeys(*t, "actuator", KeysOf("actuator", 0));
    a.present = true;
    a.lag = r.NumberOr(*t, "actuator", "lag", 0);
    if (a.lag < 0) r.Fail(t->get("lag"), "actuator.lag", "must be ≥ 0");
  }
}

// [sensor] and [actuator]: the per-axis values.
void ReadSignalModelAxes(const SchemaReader& r, const toml::table& root,
                         Scenario& s) {
  const int n = s.plant->dof();
  const double inf = std::numeric_limits<double>::infinity();
  SensorConfig& c = s.sensor;
  c.noise_q = c.noise_qd = c.quantum_q = AxisVector::Zero(n);
  if (const toml::table* t = r.Table(root, "", "sensor")) {
    c.noise_q = r.PerAxis(*t, "sensor", "noise_q", n, 0, 0);
    c.noise_qd = r.PerAxis(*t, "sensor", "noise_qd", n, 0, 0);
    c.quantum_q = r.PerAxis(*t, "sensor", "quantum_q", n, 0, 0);
  }
  ActuatorConfig& a = s.actuator;
  a.rate_limit = a.saturation = AxisVector::Constant(n, inf);
  if (const toml::table* t = r.Table(root, "", "actuator")) {
    a.rate_limit =
        r.PerAxis(*t, "actuator", "rate_limit", n, inf, 0, true, true);
    a.saturation =
        r.PerAxis(*t, "actuator", "saturation", n, inf, 0, true, true);
  }
}

// [plant] (method §9's mismatch): its keys, initial_model_error, and that
// `scale` is a table.
void ReadPlantSettings(const SchemaReader& r, const toml::table& root,
                       Scenario& s) {
  const toml::table* t = r.Table(root, "", "plant");
  if (t == nullptr) return;
  r.OnlyKeys(*t, "plant", KeysOf("plant", 0));
  s.initial_model_error = r.NumberOr(*t, "plant", "initial_model_error", 0);
  if (s.initial_model_error < 0) {
    r.Fail(t->get("initial_model_error"), "plant.initial_model_error",
           "must be ≥ 0");
  }
  r.Table(*t, "plant", "scale");
}

// [plant] scale: turns s.plant into its scaled copy.
void ReadPlantScale(const SchemaReader& r, const toml::table& root,
                    Scenario& s) {
  const toml::table* t = r.Table(root, "", "plant");
  if (t == nullptr) return;
  const toml::table* scale = r.Table(*t, "plant", "scale");
  if (scale == nullptr) return;
  // "osc1.k" is written osc1 = { k = … } (one axis) or k = … (every axis).
  std::vector<std::string> heads, members;
  std::map<std::string, std::vector<std::string>> by_head;
  for (const std::string& name : s.plant->PhysicalParameters()) {
    const size_t dot = name.find('.');
    const std::string head = name.substr(0, dot), member = name.substr(dot + 1);
    if (by_head.count(head) == 0) heads.push_back(head);
    by_head[head].push_back(member);
    if (std::find(members.begin(), members.end(), member) == members.end())
      members.push_back(member);
  }
  std::vector<std::string> allowed = members;
  allowed.insert(allowed.end(), heads.begin(), heads.end());
  r.OnlyKeys(*scale, "plant.scale", allowed,
             "unknown parameter of plant " + s.plant->type_name());
  ParameterScale factors;
  auto set = [&](const std::string& name, const toml::node& node,
                 const std::string& path) {
    const double f = r.Number(node, path);
    if (!(f > 0)) r.Fail(&node, path, "a scale must be > 0, got " + Short(f));
    if (!factors.emplace(name, f).second) {
      r.Fail(&node, path,
             name + " is scaled twice (once for every axis, once for its own)");
    }
  };
  for (auto&& [key, node] : *scale) {  // the one-axis tables first
    if (!node.is_table()) continue;
    const std::string head(key.str());
    const std::string path = "plant.scale." + head;
    if (by_head.count(head) == 0) {
      r.Fail(&node, path, "expected a number (the factor on every axis)");
    }
    r.OnlyKeys(*node.as_table(), path, by_head[head],
               "unknown parameter of plant " + s.plant->type_name());
    for (auto&& [member, value] : *node.as_table())
      set(head + "." + std::string(member.str()), value,
          path + "." + std::string(member.str()));
  }
  for (auto&& [key, node] : *scale) {
    if (node.is_table()) continue;
    const std::string member(key.str());
    if (by_head.count(member) != 0) {
      r.Fail(&node, "plant.scale." + member,
             "expected a table of factors on this axis' parameters");
    }
    for (const std::string& head : heads) {
      const std::vector<std::string>& own = by_head[head];
      if (std::find(own.begin(), own.end(), member) != own.end())
        set(head + "." + member, node, "plant.scale." + member);
    }
  }
  try {
    s.plant = s.plant->Scaled(factors);
  } catch (const std::invalid_argument& e) {
    r.Fail(scale, "plant.scale", e.what());
  }
}

// [initial_model]'s shorthand for Θ̂_0 = f Θ_true.
constexpr const char* kInitialModelScaleKey = "scale";

// [initial_model] in the plant's parameter keys: "osc1.m" is read as
// osc1 = { m = … }, a key without a dot as a plain number. A key not given
// keeps the plant's own initial model (`rfptbench describe`), so that
// --set initial_model.a4=80 changes one entry.
void ReadInitialModel(const SchemaReader& r, const toml::table& root,
                      Scenario& s, const ParamVector& file_theta_true) {
  const PlantModel& plant = *s.plant;
  const std::string unknown_for_plant =
      "unknown key for plant " + plant.type_name();
  s.theta0 = plant.theta_initial();
  if (const toml::table* init = r.Table(root, "", "initial_model")) {
    // The shorthand scale = f: Θ̂_0 = f Θ_true (a number; a table named scale
    // would be a body's parameters).
    const toml::node* scale = init->get(kInitialModelScaleKey);
    const bool shorthand = scale != nullptr && !scale->is_table();
    if (shorthand) {
      const std::string path =
          std::string("initial_model.") + kInitialModelScaleKey;
      const double f = r.Number(*scale, path);
      if (!(f > 0) || !std::isfinite(f)) {
        r.Fail(scale, path,
               "the factor on Θ_true must be finite and > 0, got " + Short(f));
      }
      s.theta0 = f * file_theta_true;
    }
    // The allowed keys: the heads, and the members under each head.
    std::map<std::string, std::vector<std::string>> members;
    std::vector<std::string> heads;
    for (const ParameterInfo& p : plant.parameters()) {
      const size_t dot = p.key.find('.');
      const std::string head = p.key.substr(0, dot);
      if (members.count(head) == 0) heads.push_back(head);
      std::vector<std::string>& under_head = members[head];
      if (dot != std::string::npos) under_head.push_back(p.key.substr(dot + 1));
    }
    if (shorthand) heads.push_back(kInitialModelScaleKey);
    r.OnlyKeys(*init, "initial_model", heads, unknown_for_plant);
    for (const auto& [head, keys] : members) {
      if (keys.empty()) continue;
      const toml::table* group = r.Table(*init, "initial_model", head);
      if (group != nullptr)
        r.OnlyKeys(*group, "initial_model." + head, keys, unknown_for_plant);
    }
    const auto params = plant.parameters();
    for (size_t k = 0; k < params.size(); ++k) {
      const std::string& key = params[k].key;
      if (shorthand && key == kInitialModelScaleKey) continue;
      const size_t dot = key.find('.');
      const std::string path = "initial_model." + key;
      const toml::node* node = nullptr;
      if (dot == std::string::npos) {
        node = init->get(key);
      } else if (const toml::node* group = init->get(key.substr(0, dot))) {
        node = group->as_table()->get(key.substr(dot + 1));
      }
      if (node == nullptr) continue;  // the plant's own
      const double v = r.Number(*node, path);
      if (params[k].positive && v <= 0) {
        r.Fail(node, path, "the mass must be positive");
      }
      s.theta0(static_cast<long>(k)) = v;
    }
  }
}

// [gains] (shared by every controller that declares them) and
// [gains.<controller>].
void ReadGainTables(const SchemaReader& r, const toml::table& root,
                    Scenario& s) {
  if (const toml::table* gains = r.Table(root, "", "gains")) {
    ReadGains(r, *gains, "gains", nullptr, s.gains);
    for (auto&& [k, v] : *gains) {
      if (!v.is_table()) continue;
      const std::string name(k.str());
      const ControllerDefinition* controller = FindController(name);
      if (controller == nullptr) {
        r.Fail(
            &v, "gains." + name,
            "unknown controller (see `rfptbench list`; a plug-in's needs its "
            "--plugin)");
      }
      ReadGains(r, *v.as_table(), "gains." + name, controller,
                s.controller_gains[name]);
    }
  }
}

// [metrics]: method §6's time windows.
void ReadMetricWindows(const SchemaReader& r, const toml::table& root,
                       Scenario& s) {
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
}

}  // namespace rfpt
