// A controller's gains: each controller declares its own list of GainSpecs
// (name, unit, default, validity bounds, and whether and where the fair tuner
// may search it; method §5 and §11), the built-ins in control/builtin_gains.h,
// a plug-in through rfpt_gain_spec (method §12). GainValues holds one
// controller's resolved values in the order of its list.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rfpt {

struct GainSpec {
  std::string name;  // the scenario key under [gains]
  std::string unit;
  std::string meaning;
  double default_value = 0;
  // Valid values: min < v (min_exclusive) or min ≤ v, and v ≤ max.
  double min = -HUGE_VAL;
  bool min_exclusive = false;
  double max = HUGE_VAL;
  // The fair tuner's search interval (method §11); log: searched on a log
  // scale of |v| (the sign of the interval is kept).
  bool tunable = false;
  double tune_min = 0;
  double tune_max = 0;
  bool log_scale = false;
};

// "" when `value` is valid for `spec`, else the problem ("must be positive").
std::string GainProblem(const GainSpec& spec, double value);
// Whether `name` can name a controller or a gain: it goes into TOML keys
// ([gains.<controller>], --set gains.<controller>.<gain>), CSV columns and
// folder names, so letters, digits, '-' and '_' only, and not empty.
bool IsPlainName(std::string_view name);
// "" when the spec itself is sound: a plain name, min ≤ max, the default
// valid, a tuning interval that is ordered and valid (and of one sign when
// log).
std::string GainSpecProblem(const GainSpec& spec);

// One controller's gains, every one at its default unless set, with a copy of
// their specs (built once per run, never per cycle).
class GainValues {
 public:
  GainValues() = default;
  explicit GainValues(std::span<const GainSpec> specs);

  std::span<const GainSpec> specs() const { return specs_; }
  std::span<const double> values() const { return values_; }
  // The index of `name` in specs(), or -1.
  int IndexOf(std::string_view name) const;
  bool Has(std::string_view name) const { return IndexOf(name) >= 0; }
  // The value of a declared gain; throws std::invalid_argument otherwise.
  double operator[](std::string_view name) const;
  void Set(std::string_view name, double value);
  double at(int i) const { return values_[i]; }
  void SetAt(int i, double value) { values_[i] = value; }

 private:
  std::vector<GainSpec> specs_;
  std::vector<double> values_;
};

// K1 = Λ², K2 = 2Λ of the kinematic rule (method §3).
inline double K1Of(double lambda) { return lambda * lambda; }
inline double K2Of(double lambda) { return 2.0 * lambda; }

}  // namespace rfpt
