// The built-in controllers of method §5, in its order: the one list. Each
// entry is a definition (name, description, gains, and its implementation for
// a plant's fixed-size equations `For<Model>`); a new built-in is its file
// pair and one line here. control/registry.cc registers them beside the
// plug-ins; a plant instantiates them through MakeBuiltinFor<Model>.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include "control/inverse_dynamics.h"
#include "control/pd.h"
#include "control/slotine_li.h"

namespace rfpt {

using BuiltinControllers =
    std::tuple<builtin::PdDefinition, builtin::CtDefinition,
               builtin::AidcrDefinition, builtin::MaidcrDefinition,
               builtin::RfptDefinition, builtin::RfptMaidcrDefinition,
               builtin::SlotineLiDefinition>;

// The built-in `name` as its definition's For<Model>, constructed from its
// name and `args`; throws std::invalid_argument for a name that is not a
// built-in's. `Model` is a plant's fixed-size equations, or the run-time
// sizes' tag of control/run_time_controllers.cc.
template <class Model, class... Args>
std::unique_ptr<Controller> MakeBuiltinAs(std::string_view name,
                                          const Args&... args) {
  std::unique_ptr<Controller> made;
  auto try_one = [&]<class Definition>(Definition) {
    if (made == nullptr && Definition::kName == name) {
      made = std::make_unique<typename Definition::template For<Model>>(
          Definition::kName, args...);
    }
  };
  std::apply([&](auto... definitions) { (try_one(definitions), ...); },
             BuiltinControllers{});
  if (made == nullptr) {
    throw std::invalid_argument("\"" + std::string(name) +
                                "\" is not a built-in controller");
  }
  return made;
}

// The built-in `name` for plant equations `Model`.
template <class Model>
std::unique_ptr<Controller> MakeBuiltinFor(std::string_view name,
                                           const ControllerConfig& config) {
  return MakeBuiltinAs<Model>(name, config);
}

}  // namespace rfpt
