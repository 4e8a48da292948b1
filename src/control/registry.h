// The named controllers of SPEC §5: one plain list, looked up by name.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "control/controller.h"

namespace rfpt {

struct ControllerInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<Controller> (*make)(const ControllerConfig&);
};

// All controllers, in SPEC §5's order.
std::span<const ControllerInfo> AllControllers();
// nullptr when `name` is unknown.
const ControllerInfo* FindController(std::string_view name);
// The entry for `name`; throws std::invalid_argument naming the unknown
// controller and the known ones.
const ControllerInfo& ControllerNamed(std::string_view name);
// ControllerNamed(name).make(config).
std::unique_ptr<Controller> MakeController(std::string_view name,
                                           const ControllerConfig& config);

}  // namespace rfpt
