#include "io/scenario_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "control/registry.h"
#include "io/toml_parse.h"
#include "plants/registry.h"

namespace rfpt {
namespace {

// One PlantModel per model file and process while anyone holds it, so that
// the scenarios of a compare share their read-only mjModel.
std::shared_ptr<const PlantModel> LoadPlantShared(
    const std::filesystem::path& model) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, std::weak_ptr<const PlantModel>> cache;
  std::error_code ec;
  std::filesystem::path key = std::filesystem::weakly_canonical(model, ec);
  if (ec) key = model;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto plant = cache[key].lock()) return plant;
  std::shared_ptr<const PlantModel> plant = LoadPlant(model);
  cache[key] = plant;
  return plant;
}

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
    const auto& source = node != nullptr ? node->source().path : nullptr;
    if (source != nullptr && source->starts_with("--set ")) {
      where += ": " + *source;  // the node came from the command line
      if (!key.empty() && source->substr(6) != key) where += ": " + key;
    } else if (overridden_.count(key) != 0) {
      where += ": --set " + key;
    } else {
      if (node != nullptr && node->source().begin.line > 0) {
        where += ":" + std::to_string(node->source().begin.line);
      }
      if (!key.empty()) where += ": " + key;
    }
    throw ScenarioError(where + ": " + problem);
  }

  // Fails on a key of `t` not in `allowed`; `what` qualifies the message
  // ("unknown key for plant vdp_chain3").
  template <class Keys>
  void OnlyKeys(const toml::table& t, const std::string& path,
                const Keys& allowed,
                const std::string& what = "unknown key") const {
    for (auto&& [k, v] : t) {
      if (std::find(std::begin(allowed), std::end(allowed), k.str()) ==
          std::end(allowed)) {
        std::string list;
        for (std::string_view a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(&v, Join(path, k.str()), what + " (allowed here: " + list + ")");
      }
    }
  }
  void OnlyKeys(const toml::table& t, const std::string& path,
                std::initializer_list<std::string_view> allowed) const {
    OnlyKeys<std::initializer_list<std::string_view>>(t, path, allowed);
  }

  // `infinity_allowed`: +inf is a value (a limit that is off); NaN never is.
  double Number(const toml::node& n, const std::string& key,
                bool infinity_allowed = false) const {
    if (!n.is_number())
      Fail(&n, key, std::string("expected a number, got ") + TypeName(n));
    // An integer beyond 2^53 has no exact double; it is taken as the nearest
    // one (toml++'s value<double>() refuses such a conversion).
    const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get())
                                    : n.as_floating_point()->get();
    const bool allowed_infinity =
        infinity_allowed && v == std::numeric_limits<double>::infinity();
    if (!std::isfinite(v) && !allowed_infinity) {
      Fail(&n, key,
           infinity_allowed ? "must be finite or inf" : "must be finite");
    }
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

  // A per-axis value: one number for every axis, or an array of `n`.
  // `at_least`: the smallest allowed value; `strictly`: strictly greater;
  // `infinity_allowed`: inf is a value (a limit that is off).
  AxisVector PerAxis(const toml::table& t, const std::string& path,
                     std::string_view key, int n, double fallback,
                     double at_least, bool strictly = false,
                     bool infinity_allowed = false) const {
    const toml::node* node = t.get(key);
    const std::string here = Join(path, key);
    AxisVector v = AxisVector::Constant(n, fallback);
    if (node == nullptr) return v;
    if (node->is_array()) {
      const toml::array& a = *node->as_array();
      if (static_cast<int>(a.size()) != n) {
        Fail(node, here,
             "expected " + std::to_string(n) +
                 " values (one per axis) or one number, got " +
                 std::to_string(a.size()));
      }
      for (int i = 0; i < n; ++i) {
        v(i) = Number(*a.get(static_cast<size_t>(i)),
                      here + "[" + std::to_string(i) + "]", infinity_allowed);
      }
    } else {
      v.setConstant(Number(*node, here, infinity_allowed));
    }
    for (int i = 0; i < n; ++i) {
      if (strictly ? !(v(i) > at_least) : !(v(i) >= at_least)) {
        Fail(node, here,
             std::string("must be ") + (strictly ? "> " : "≥ ") +
                 Num(at_least) + ", got " + Num(v(i)));
      }
    }
    return v;
  }

  // A whole number in [lo, hi] at t[key], or `fallback` when absent.
  int64_t IntegerOr(const toml::table& t, const std::string& path,
                    std::string_view key, int64_t fallback, int64_t lo,
                    int64_t hi) const {
    const toml::node* node = t.get(key);
    if (node == nullptr) return fallback;
    const std::string here = Join(path, key);
    if (!node->is_integer()) {
      Fail(node, here,
           std::string("expected a whole number, got ") + TypeName(*node));
    }
    const int64_t v = node->as_integer()->get();
    if (v < lo || v > hi) {
      Fail(node, here,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], got " + std::to_string(v));
    }
    return v;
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
      OnlyKeys(tt, tk, {"sin", "cos", "const", "omega", "phase"});
      const bool has_sin = tt.contains("sin"), has_cos = tt.contains("cos");
      SineTerm s;
      if (tt.contains("const")) {
        // { const = a }: a constant offset, a cos(0 t).
        if (has_sin || has_cos || tt.contains("omega") || tt.contains("phase"))
          Fail(&term, tk, "a { const = a } term takes no other key");
        s.cosine = true;
        s.amplitude = RequiredNumber(tt, tk, "const");
        sum.terms.push_back(s);
        continue;
      }
      if (has_sin == has_cos)
        Fail(&term, tk,
             "a term needs exactly one of sin = a, cos = a or const = a");
      s.cosine = has_cos;
      s.amplitude = RequiredNumber(tt, tk, has_cos ? "cos" : "sin");
      s.omega = RequiredNumber(tt, tk, "omega");
      s.phase = NumberOr(tt, tk, "phase", 0.0);
      sum.terms.push_back(s);
    }
    return sum;
  }

  // [gains] (controller == nullptr: gains shared by every controller that
  // declares them) or [gains.<controller>] (only that controller's gains).
  void Gains(const toml::table& t, const std::string& path,
             const ControllerInfo* controller, GainOverrides& out) const {
    for (auto&& [k, v] : t) {
      const std::string key = Join(path, k.str());
      if (v.is_table()) {
        if (controller == nullptr)
          continue;  // [gains.<controller>], read apart
        Fail(&v, key, "a table is not allowed here (gains are numbers)");
      }
      const GainSpec* spec = FindGain(k.str());
      if (spec == nullptr ||
          (controller != nullptr && !controller->Has(spec->id))) {
        std::string list;
        if (controller == nullptr) {
          for (const GainSpec& g : AllGains())
            list += (list.empty() ? "" : ", ") + std::string(g.name);
          Fail(&v, key, "unknown gain (known: " + list + ")");
        }
        for (Gain g : controller->gains)
          list += (list.empty() ? "" : ", ") + std::string(SpecOf(g).name);
        Fail(&v, key,
             std::string(controller->name) +
                 " has no such gain (its gains: " + list + ")");
      }
      const double value = Number(v, key);
      const std::string problem = GainProblem(*spec, value);
      if (!problem.empty()) Fail(&v, key, problem);
      out[std::string(k.str())] = value;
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
    // A number after an array picks its element: disturbance.0.t0 is the
    // first [[disturbance]] term's t0.
    while (n->is_array() && i + 2 < parts.size()) {
      const toml::array& a = *n->as_array();
      size_t index = 0;
      const std::string& part = parts[i + 1];
      const auto [end, ec] =
          std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc() || end != part.data() + part.size() ||
          index >= a.size()) {
        throw ScenarioError(file.string() + ": --set " + o.key + ": " +
                            parts[i] + " has no element " + part + " (it has " +
                            std::to_string(a.size()) + ")");
      }
      n = n->as_array()->get(index);
      ++i;
    }
    if (!n->is_table()) {
      throw ScenarioError(file.string() + ": --set " + o.key + ": " + parts[i] +
                          " is not a table");
    }
    t = n->as_table();
  }
  // Parsed under the source name "--set KEY", so that an error about the value
  // (or anything inside it) names the option instead of a line of the file.
  toml::table parsed;
  const std::string source = "--set " + o.key;
  try {
    parsed = toml::parse("value = " + o.value, source);
  } catch (const TomlPreconditionFailed&) {
    throw ScenarioError(file.string() + ": " + source +
                        ": not a valid TOML value");
  } catch (const toml::parse_error&) {
    // An unquoted word is taken as a string.
    parsed = toml::parse("value = \"\"", source);
    parsed.insert_or_assign("value", o.value);
  }
  if (parsed.size() != 1) {
    throw ScenarioError(file.string() + ": " + source +
                        ": the value must be one TOML value");
  }
  t->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

}  // namespace

namespace {

constexpr ScenarioKeyInfo kRobustnessKeys[] = {
    {"disturbance", "type", "",
     "enveloped, step, impulse, sine, white or ou (method §9)"},
    {"disturbance", "axes", "",
     "1-based axis numbers it acts on (default all)"},
    {"disturbance", "start", "s",
     "window start (optional; required: enveloped)"},
    {"disturbance", "end", "s", "window end, start < end ≤ duration"},
    {"disturbance.enveloped", "f1 … fN", "{F}",
     "sums of sines, times sin(π (t − start)/(end − start))"},
    {"disturbance.step", "f", "{F}", "constant force (per axis or one value)"},
    {"disturbance.impulse", "J", "{F} s", "impulse (per axis or one value)"},
    {"disturbance.impulse", "t0", "s", "pulse start"},
    {"disturbance.impulse", "width", "s", "pulse width ≥ h: f = J/width"},
    {"disturbance.sine", "a", "{F}", "amplitude of a sin(ω t + φ)"},
    {"disturbance.sine", "omega", "rad/s", "ω"},
    {"disturbance.sine", "phase", "rad", "φ (default 0)"},
    {"disturbance.white", "sigma", "{F}", "σ of the held Gaussian samples"},
    {"disturbance.white", "hold", "s",
     "a new sample every hold ≥ h (default h)"},
    {"disturbance.ou", "sigma", "{F}",
     "stationary σ of the Ornstein–Uhlenbeck force"},
    {"disturbance.ou", "tau", "s", "correlation time τ > 0"},
    {"sensor", "noise_q", "{q}",
     "σ of white noise on q (per axis or one value)"},
    {"sensor", "noise_qd", "{q}/s", "σ of white noise on q̇"},
    {"sensor", "quantum_q", "{q}", "q rounded to a multiple (0: off)"},
    {"sensor", "delay", "cycles",
     "the controller sees cycle n − k's measurement"},
    {"sensor", "qdd", "", "\"engine\" (realised q̈) or \"difference\" (of q̇ᵐ)"},
    {"sensor", "qdd_cutoff_hz", "Hz",
     "first-order low-pass of the difference (0: none)"},
    {"actuator", "lag", "s", "first-order lag τ_a (0: off)"},
    {"actuator", "rate_limit", "{F}/s",
     "|F_a,n − F_a,n−1| ≤ R h (per axis or one value; inf: off)"},
    {"actuator", "saturation", "{F}",
     "|F_a| ≤ F_max (per axis or one value; inf: off)"},
    {"plant", "scale", "",
     "factors > 0 on the true physical parameters: { k = 1.2 } on every axis, "
     "{ osc1 = { k = 1.2 } } on one (names: rfptbench describe)"},
    {"plant", "initial_model_error", "",
     "relative σ of Θ̂_0's error, drawn per replicate (0: off)"},
};

// The keys of `section` in the table above ("f1 … fN" expanded to N keys).
std::vector<std::string> KeysOf(std::string_view section, int axes) {
  std::vector<std::string> keys;
  for (const ScenarioKeyInfo& k : kRobustnessKeys) {
    if (k.section != section) continue;
    if (k.key == "f1 … fN") {
      for (int i = 0; i < axes; ++i)
        keys.push_back("f" + std::to_string(i + 1));
    } else {
      keys.emplace_back(k.key);
    }
  }
  return keys;
}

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
           "window [" + Num(start) + ", " + Num(end) +
               ") s must lie inside the run [0, " + Num(s.duration) +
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
    d.force[i] = r.Sines(t, path, "f" + std::to_string(i + 1));
  }
  return d;
}

// [[disturbance]] terms (method §9).
void ReadDisturbanceTerms(const SchemaReader& r, const toml::array& terms,
                          const PlantModel& plant, Scenario& s) {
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
                 "must be ≥ the timestep h = " + Num(h) + " s");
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
                 "must be ≥ the timestep h = " + Num(h) + " s");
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

// [sensor] and [actuator] (method §9).
void ReadSensorAndActuator(const SchemaReader& r, const toml::table& root,
                           const PlantModel& plant, Scenario& s) {
  const int n = plant.dof();
  const double inf = std::numeric_limits<double>::infinity();
  SensorConfig& c = s.sensor;
  c.noise_q = c.noise_qd = c.quantum_q = AxisVector::Zero(n);
  if (const toml::table* t = r.Table(root, "", "sensor")) {
    r.OnlyKeys(*t, "sensor", KeysOf("sensor", n));
    c.present = true;
    c.noise_q = r.PerAxis(*t, "sensor", "noise_q", n, 0, 0);
    c.noise_qd = r.PerAxis(*t, "sensor", "noise_qd", n, 0, 0);
    c.quantum_q = r.PerAxis(*t, "sensor", "quantum_q", n, 0, 0);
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
  a.rate_limit = a.saturation = AxisVector::Constant(n, inf);
  if (const toml::table* t = r.Table(root, "", "actuator")) {
    r.OnlyKeys(*t, "actuator", KeysOf("actuator", n));
    a.present = true;
    a.lag = r.NumberOr(*t, "actuator", "lag", 0);
    if (a.lag < 0) r.Fail(t->get("lag"), "actuator.lag", "must be ≥ 0");
    a.rate_limit =
        r.PerAxis(*t, "actuator", "rate_limit", n, inf, 0, true, true);
    a.saturation =
        r.PerAxis(*t, "actuator", "saturation", n, inf, 0, true, true);
  }
}

// [plant] (method §9's mismatch): `scale` turns s.plant into its scaled copy.
void ReadPlantMismatch(const SchemaReader& r, const toml::table& root,
                       Scenario& s) {
  const toml::table* t = r.Table(root, "", "plant");
  if (t == nullptr) return;
  r.OnlyKeys(*t, "plant", KeysOf("plant", 0));
  s.initial_model_error = r.NumberOr(*t, "plant", "initial_model_error", 0);
  if (s.initial_model_error < 0) {
    r.Fail(t->get("initial_model_error"), "plant.initial_model_error",
           "must be ≥ 0");
  }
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
    if (!(f > 0)) r.Fail(&node, path, "a scale must be > 0, got " + Num(f));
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

}  // namespace

ScenarioOverride ParseOverride(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size()) {
    throw ScenarioError("--set " + assignment +
                        ": expected key=value, e.g. gains.lambda=12");
  }
  ScenarioOverride o{assignment.substr(0, eq), assignment.substr(eq + 1)};
  if (assignment.find_first_of("\n\r") != std::string::npos) {
    throw ScenarioError("--set " + o.key + ": contains a line break");
  }

  for (const std::string& part : SplitKey(o.key)) {
    if (part.empty())
      throw ScenarioError("--set " + assignment + ": empty part in key \"" +
                          o.key + "\"");
  }
  return o;
}

namespace {

// The file's TOML with the overrides applied on top.
toml::table ParseWithOverrides(std::string_view text,
                               const std::filesystem::path& file,
                               const std::vector<ScenarioOverride>& overrides) {
  toml::table root = ParseToml(text, file);
  for (const ScenarioOverride& o : overrides) ApplyOverride(file, root, o);
  return root;
}

std::string ReadScenarioFile(const std::filesystem::path& file) {
  return ReadTextFile(file, "scenario");
}

}  // namespace

std::string ResolvedScenarioText(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides) {
  const toml::table root =
      ParseWithOverrides(ReadScenarioFile(file), file, overrides);
  std::ostringstream out;
  out << root;
  return out.str();
}

Scenario LoadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides) {
  return ParseScenarioText(ReadScenarioFile(file), file, overrides);
}

Scenario ParseScenarioText(std::string_view text,
                           const std::filesystem::path& file,
                           const std::vector<ScenarioOverride>& overrides) {
  toml::table root = ParseWithOverrides(text, file, overrides);
  std::set<std::string> overridden;
  for (const ScenarioOverride& o : overrides) overridden.insert(o.key);
  const SchemaReader r(file, overridden);
  r.OnlyKeys(root, "",
             {"description", "model", "duration", "trace_every", "seed",
              "nominal", "disturbance", "sensor", "actuator", "plant",
              "initial_model", "gains", "metrics"});

  Scenario s;
  s.name = file.stem().string();
  s.source = file;
  s.description = r.String(root, "description", "");
  const std::string model = r.String(root, "model", "");
  if (model.empty())
    r.Fail(&root, "model", "missing (the MJCF plant, relative to this file)");
  if (model.find('\0') != std::string::npos)
    r.Fail(root.get("model"), "model", "contains a NUL character");
  std::filesystem::path model_path = std::filesystem::path(model).is_absolute()
                                         ? std::filesystem::path(model)
                                         : file.parent_path() / model;
  model_path = model_path.lexically_normal();
  try {
    s.plant = LoadPlantShared(model_path);
  } catch (const ModelError& e) {
    r.Fail(root.get("model"), "model", e.what());
  }
  ReadPlantMismatch(r, root, s);
  const PlantModel& plant = *s.plant;
  const int n_axes = plant.dof();

  s.duration = r.RequiredNumber(root, "", "duration");
  if (s.duration <= 0)
    r.Fail(root.get("duration"), "duration", "must be positive");
  if (!(s.cycle_count() >= 1)) {  // an upper bound is the command's to set
    r.Fail(
        root.get("duration"), "duration",
        "shorter than one control cycle (h = " + Num(plant.timestep()) + " s)");
  }
  if (const toml::node* n = root.get("trace_every")) {
    if (!n->is_integer() || n->value<int64_t>().value() < 1 ||
        n->value<int64_t>().value() > 1000000) {
      r.Fail(n, "trace_every", "expected a whole number of cycles ≥ 1");
    }
    s.trace_every = static_cast<int>(n->value<int64_t>().value());
  }

  const std::string unknown_for_plant =
      "unknown key for plant " + plant.type_name();
  std::vector<std::string> axis_keys, force_keys;
  for (int i = 0; i < n_axes; ++i) {
    axis_keys.push_back(plant.axes()[i].name);
    force_keys.push_back("f" + std::to_string(i + 1));
  }

  const toml::table* nominal = r.Table(root, "", "nominal");
  if (nominal == nullptr)
    r.Fail(&root, "nominal", "missing (the nominal trajectory of every axis)");
  r.OnlyKeys(*nominal, "nominal", axis_keys, unknown_for_plant);
  s.nominal.axis.resize(n_axes);
  for (int i = 0; i < n_axes; ++i) {
    const std::string& key = axis_keys[i];
    if (!nominal->contains(key)) r.Fail(nominal, "nominal." + key, "missing");
    s.nominal.axis[i] = r.Sines(*nominal, "nominal", key);
  }

  s.disturbance.force.resize(n_axes);
  s.seed = static_cast<uint64_t>(
      r.IntegerOr(root, "", "seed", 0, 0, std::numeric_limits<int64_t>::max()));
  if (const toml::node* d = root.get("disturbance"); d && d->is_array()) {
    ReadDisturbanceTerms(r, *d->as_array(), plant, s);
  } else if (const toml::table* dist = r.Table(root, "", "disturbance")) {
    std::vector<std::string> allowed = {"start", "end"};
    allowed.insert(allowed.end(), force_keys.begin(), force_keys.end());
    r.OnlyKeys(*dist, "disturbance", allowed, unknown_for_plant);
    s.disturbance = ReadEnveloped(r, *dist, "disturbance", s, n_axes);
  }

  ReadSensorAndActuator(r, root, plant, s);

  // [initial_model] in the plant's parameter keys: "osc1.m" is read as
  // osc1 = { m = … }, a key without a dot as a plain number. A key not given
  // keeps the plant's own initial model (`rfptbench describe`), so that
  // --set initial_model.a4=80 changes one entry.
  s.theta0 = plant.theta_initial();
  if (const toml::table* init = r.Table(root, "", "initial_model")) {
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

  if (const toml::table* gains = r.Table(root, "", "gains")) {
    r.Gains(*gains, "gains", nullptr, s.gains);
    for (auto&& [k, v] : *gains) {
      if (!v.is_table()) continue;
      const std::string name(k.str());
      const ControllerInfo* controller = FindController(name);
      if (controller == nullptr) {
        r.Fail(&v, "gains." + name,
               "unknown controller (see `rfptbench list`)");
      }
      r.Gains(*v.as_table(), "gains." + name, controller,
              s.controller_gains[name]);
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
  // An installed binary: P/bin/rfptbench next to P/share/rfptbench (found
  // from the binary's own path, so the prefix can be moved).
  static const std::filesystem::path installed = [] {
    std::error_code ec;
    const std::filesystem::path exe =
        std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return std::filesystem::path();
    const std::filesystem::path dir =
        (exe.parent_path() / RFPT_INSTALL_DATA_RELATIVE).lexically_normal();
    return std::filesystem::is_directory(dir / "scenarios", ec)
               ? dir
               : std::filesystem::path();
  }();
  if (!installed.empty()) return installed;
  return RFPT_DEFAULT_DATA_DIR;
}

std::span<const ScenarioKeyInfo> RobustnessKeys() { return kRobustnessKeys; }

std::string UnitFor(std::string_view unit, const AxisInfo& axis) {
  std::string out;
  for (size_t i = 0; i < unit.size();) {
    if (unit.substr(i, 3) == "{q}") {
      out += axis.unit;
      i += 3;
    } else if (unit.substr(i, 3) == "{F}") {
      out += axis.force_unit;
      i += 3;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

std::vector<std::string> ScenarioSet(const std::string& name) {
  if (name == "robustness") {
    return {"noise",      "delay",    "impulse",  "coloured",
            "saturation", "mismatch", "realistic"};
  }
  return {};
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

TunedGains LoadGainsFile(const std::filesystem::path& file) {
  const toml::table root = ParseToml(ReadTextFile(file, "gains"), file);
  const SchemaReader r(file, {});
  TunedGains out;
  const toml::table* gains = r.Table(root, "", "gains");
  r.OnlyKeys(root, "", {"gains"});
  if (gains == nullptr) r.Fail(&root, "gains", "missing");
  for (auto&& [k, v] : *gains) {
    const std::string name(k.str());
    const ControllerInfo* controller = FindController(name);
    if (!v.is_table() || controller == nullptr) {
      r.Fail(&v, "gains." + name,
             "expected a table [gains.<controller>] of a known controller");
    }
    r.Gains(*v.as_table(), "gains." + name, controller, out[name]);
  }
  return out;
}

TunedGains LoadTunedGainsPath(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    std::filesystem::directory_iterator it(path, ec);
    for (; !ec && it != std::filesystem::directory_iterator();
         it.increment(ec)) {
      if (it->path().extension() == ".toml") files.push_back(it->path());
    }
    if (ec) {
      throw ScenarioError(
          path.string() +
          ": cannot read the tuned-gains folder: " + ec.message());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      throw ScenarioError(path.string() +
                          ": no tuned-gains file (*.toml) in the folder");
    }
  } else {
    files.push_back(path);
  }
  TunedGains all;
  // Which file set each (controller, gain): two files that both set one are a
  // conflict, not "the later file wins".
  std::map<std::pair<std::string, std::string>, std::filesystem::path> from;
  for (const auto& f : files) {
    for (const auto& [controller, gains] : LoadGainsFile(f)) {
      for (const auto& [name, value] : gains) {
        const auto [where, fresh] =
            from.emplace(std::pair(controller, name), f);
        if (!fresh) {
          throw ScenarioError(f.string() + ": gains." + controller + "." +
                              name + " is also set by " +
                              where->second.string() +
                              " (one tuned value per gain: remove one)");
        }
        all[controller][name] = value;
      }
    }
  }
  return all;
}

void ApplyTunedGains(const TunedGains& tuned, Scenario& scenario) {
  for (const auto& [controller, gains] : tuned) {
    for (const auto& [name, value] : gains)
      scenario.controller_gains[controller][name] = value;
  }
}

}  // namespace rfpt
