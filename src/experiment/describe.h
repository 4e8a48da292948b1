// `rfptbench describe --json` (and the Python module's describe()): the one
// source of truth for names — plants (axes, parameters with units, true Θ,
// default Θ̂_0, trace columns), controllers with their gains (unit, default,
// bounds, tuning interval), the metrics, the robustness keys and the shipped
// scenarios.
#pragma once

#include <string>

namespace rfpt {

// The JSON document (loads every plant and every shipped scenario; throws
// what loading them throws).
std::string DescribeJson();

}  // namespace rfpt
