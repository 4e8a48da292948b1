// The named controllers of method §5: one plain list, looked up by name. A
// controller's implementation for a given plant comes from that plant
// (PlantModel::MakeController); this list says which controllers exist and
// which gains each one has.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>

#include "control/gains.h"

namespace rfpt {

enum class ControllerKind {
  kPd,
  kCt,
  kAidcr,
  kMaidcr,
  kRfpt,
  kRfptMaidcr,
  kSlotineLi
};

struct ControllerInfo {
  ControllerKind kind;
  std::string_view name;
  std::string_view description;
  std::span<const Gain> gains;  // the gains it declares (and reads)

  bool Has(Gain g) const;
};

// All controllers, in method §5's order.
std::span<const ControllerInfo> AllControllers();
// nullptr when `name` is unknown.
const ControllerInfo* FindController(std::string_view name);
// The entry for `name`; throws std::invalid_argument naming the unknown
// controller and the known ones.
const ControllerInfo& ControllerNamed(std::string_view name);

// Gains by name, as a scenario states them.
using GainOverrides = std::map<std::string, double, std::less<>>;

// The gains of `controller`: the defaults, then `common` (each gain the
// controller declares), then `own` (which must only name its gains). Every
// value is checked; throws std::invalid_argument naming the gain and the
// problem.
GainValues ResolveGains(const ControllerInfo& controller,
                        const GainOverrides& common, const GainOverrides& own);
// Checks the gains `controller` reads; throws std::invalid_argument.
void CheckGains(const ControllerInfo& controller, const GainValues& gains);

}  // namespace rfpt
