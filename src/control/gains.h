// Every gain a controller can have, declared once: name, unit, default,
// validity bounds, and whether and where the fair tuner may search it
// (method §5 and §11). The scenario parser, --set, construction-time
// validation and `rfptbench describe` read this table; the README's gain
// table is written from `describe --json` (make docs, tools/doc_tables.py),
// and a test fails when the two differ.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

namespace rfpt {

enum class Gain : int {
  kLambda,
  kRfptKc,
  kRfptBc,
  kRfptAc,
  kMaidcrAlpha,
  kMaidcrEpsilon,
  kAidcrGamma,
  kSlKD,
  kSlGamma,
};
inline constexpr int kGainCount = 9;

struct GainSpec {
  Gain id;
  std::string_view name;  // the scenario key under [gains]
  std::string_view unit;
  std::string_view meaning;
  double default_value;
  // Valid values: min < v (min_exclusive) or min ≤ v, and v ≤ max.
  double min;
  bool min_exclusive;
  double max;
  // The fair tuner's search interval (method §11); log: searched on a log
  // scale of |v| (the sign of the interval is kept).
  bool tunable;
  double tune_min;
  double tune_max;
  bool log_scale;
};

// All gains, in `Gain` order.
std::span<const GainSpec> AllGains();
const GainSpec& SpecOf(Gain g);
// nullptr when no controller has a gain of that name.
const GainSpec* FindGain(std::string_view name);
// "" when `value` is valid for `spec`, else the problem ("must be positive").
std::string GainProblem(const GainSpec& spec, double value);

// The resolved gains of one controller: every gain at its default unless set.
class GainValues {
 public:
  GainValues();
  double operator[](Gain g) const { return values_[static_cast<int>(g)]; }
  void Set(Gain g, double v) { values_[static_cast<int>(g)] = v; }

  // K1 = Λ², K2 = 2Λ of the kinematic rule (method §3).
  double K1() const { return (*this)[Gain::kLambda] * (*this)[Gain::kLambda]; }
  double K2() const { return 2.0 * (*this)[Gain::kLambda]; }

 private:
  std::array<double, kGainCount> values_;
};

}  // namespace rfpt
