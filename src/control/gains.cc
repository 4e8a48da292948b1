// A controller's gains: checks of values and of specs, and resolved values.
#include "control/gains.h"

#include <stdexcept>

#include "util/format.h"

namespace rfpt {

std::string GainProblem(const GainSpec& spec, double value) {
  if (!std::isfinite(value)) return "must be finite";
  if (spec.min_exclusive ? !(value > spec.min) : !(value >= spec.min)) {
    if (spec.min == 0) {
      return spec.min_exclusive ? "must be positive" : "must be non-negative";
    }
    return std::string("must be ") + (spec.min_exclusive ? "> " : "≥ ") +
           Short(spec.min);
  }
  if (value > spec.max) return "must be ≤ " + Short(spec.max);
  return "";
}

bool IsPlainName(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string GainSpecProblem(const GainSpec& spec) {
  if (spec.name.empty()) return "has no name";
  if (!IsPlainName(spec.name))
    return "has a name that is not letters, digits, '-' and '_'";
  if (std::isnan(spec.min) || std::isnan(spec.max) || spec.min > spec.max) {
    return "has min " + Short(spec.min) + " > max " + Short(spec.max);
  }
  if (const std::string p = GainProblem(spec, spec.default_value); !p.empty()) {
    return "has a default " + Short(spec.default_value) + " that " + p;
  }
  if (!spec.tunable) return "";
  if (!(spec.tune_min < spec.tune_max)) {
    return "has a tuning interval [" + Short(spec.tune_min) + ", " +
           Short(spec.tune_max) + "] that is not increasing";
  }
  for (const double end : {spec.tune_min, spec.tune_max}) {
    if (const std::string p = GainProblem(spec, end); !p.empty()) {
      return "has a tuning interval [" + Short(spec.tune_min) + ", " +
             Short(spec.tune_max) + "] outside its valid range (" + Short(end) +
             " " + p + ")";
    }
  }
  if (spec.log_scale && !(spec.tune_min > 0 || spec.tune_max < 0)) {
    return "has a log-scale tuning interval [" + Short(spec.tune_min) + ", " +
           Short(spec.tune_max) + "] that is not of one sign";
  }
  return "";
}

GainValues::GainValues(std::span<const GainSpec> specs)
    : specs_(specs.begin(), specs.end()) {
  values_.reserve(specs.size());
  for (const GainSpec& g : specs) values_.push_back(g.default_value);
}

int GainValues::IndexOf(std::string_view name) const {
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

double GainValues::operator[](std::string_view name) const {
  const int i = IndexOf(name);
  if (i < 0) {
    throw std::invalid_argument("no gain \"" + std::string(name) +
                                "\" among the controller's gains");
  }
  return values_[i];
}

void GainValues::Set(std::string_view name, double value) {
  const int i = IndexOf(name);
  if (i < 0) {
    throw std::invalid_argument("no gain \"" + std::string(name) +
                                "\" among the controller's gains");
  }
  values_[i] = value;
}

}  // namespace rfpt
