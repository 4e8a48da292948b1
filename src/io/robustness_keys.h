// The table of method §9's robustness keys: what the parser allows in
// [[disturbance]], [sensor], [actuator] and [plant], with units and meanings
// for `rfptbench describe`.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "plant/plant.h"

namespace rfpt {

// One key of method §9's scenario tables: where it goes ("sensor",
// "actuator", "disturbance" for every term, "disturbance.<type>" for one
// type), its unit and meaning. The parser allows exactly these keys there;
// `rfptbench describe` lists them. Units that depend on the plant name its
// axes' units: "{q}" the position unit (m on a slide, rad on a hinge) and
// "{F}" the force unit (N or N m).
struct ScenarioKeyInfo {
  std::string_view section;
  std::string_view key;
  std::string_view unit;
  std::string_view meaning;
};
std::span<const ScenarioKeyInfo> RobustnessKeys();
// `unit` of a ScenarioKeyInfo with {q} and {F} replaced by `axis`'s units.
std::string UnitFor(std::string_view unit, const AxisInfo& axis);

// The keys of `section` in the table ("f1 … fN" expanded to `axes` keys).
std::vector<std::string> KeysOf(std::string_view section, int axes);

}  // namespace rfpt
