// The named controllers: the built-ins, then the plug-ins, in one list.
#include "control/registry.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "control/builtins.h"

namespace rfpt {
namespace {

std::deque<ControllerDefinition> MakeBuiltins() {
  std::deque<ControllerDefinition> defs;
  auto add = [&]<class Definition>(Definition) {
    ControllerDefinition def;
    def.name = std::string(Definition::kName);
    def.description = std::string(Definition::kDescription);
    def.gains = Definition::Gains();
    def.factory = [](const PlantEquations& plant,
                     const ControllerConfig& config) {
      return plant.MakeBuiltin(Definition::kName, config);
    };
    defs.push_back(std::move(def));
  };
  std::apply([&](auto... definitions) { (add(definitions), ...); },
             BuiltinControllers{});
  return defs;
}

// A deque: registering never moves an entry, so pointers to it stay valid.
std::deque<ControllerDefinition>& Registry() {
  static std::deque<ControllerDefinition> registry = MakeBuiltins();
  return registry;
}

}  // namespace

const GainSpec* ControllerDefinition::FindGain(std::string_view gain) const {
  for (const GainSpec& g : gains) {
    if (g.name == gain) return &g;
  }
  return nullptr;
}

std::string ControllerDefinition::Origin() const {
  return builtin() ? "built in" : library.string();
}

std::vector<const ControllerDefinition*> AllControllers() {
  std::vector<const ControllerDefinition*> all;
  for (const ControllerDefinition& def : Registry()) all.push_back(&def);
  return all;
}

const ControllerDefinition* FindController(std::string_view name) {
  for (const ControllerDefinition& def : Registry()) {
    if (def.name == name) return &def;
  }
  return nullptr;
}

const ControllerDefinition& ControllerNamed(std::string_view name) {
  if (const ControllerDefinition* def = FindController(name)) return *def;
  std::string known;
  for (const ControllerDefinition& c : Registry()) {
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw std::invalid_argument("unknown controller \"" + std::string(name) +
                              "\" (known: " + known + ")");
}

const ControllerDefinition& RegisterController(ControllerDefinition def) {
  const std::string origin = def.Origin();
  if (def.name.empty()) {
    throw std::invalid_argument(origin + ": a controller without a name");
  }
  if (const ControllerDefinition* other = FindController(def.name)) {
    throw std::invalid_argument("controller \"" + def.name + "\" of " + origin +
                                " has the name of the " +
                                (other->builtin()
                                     ? std::string("built-in one")
                                     : "one of " + other->library.string()));
  }
  if (!def.factory) {
    throw std::invalid_argument(origin + ": controller \"" + def.name +
                                "\" has no factory");
  }
  for (size_t i = 0; i < def.gains.size(); ++i) {
    const GainSpec& g = def.gains[i];
    const std::string problem = GainSpecProblem(g);
    if (!problem.empty()) {
      throw std::invalid_argument(
          origin + ": controller \"" + def.name + "\": gain " +
          (g.name.empty() ? "#" + std::to_string(i) : "\"" + g.name + "\"") +
          " " + problem);
    }
    for (size_t j = 0; j < i; ++j) {
      if (def.gains[j].name == g.name) {
        throw std::invalid_argument(origin + ": controller \"" + def.name +
                                    "\" declares gain \"" + g.name +
                                    "\" twice");
      }
    }
  }
  return Registry().emplace_back(std::move(def));
}

const GainSpec* FindAnyGain(std::string_view name) {
  for (const ControllerDefinition& def : Registry()) {
    if (const GainSpec* g = def.FindGain(name)) return g;
  }
  return nullptr;
}

std::vector<const GainSpec*> AllGainSpecs() {
  std::vector<const GainSpec*> specs;
  for (const ControllerDefinition& def : Registry()) {
    for (const GainSpec& g : def.gains) {
      if (FindAnyGain(g.name) == &g) specs.push_back(&g);
    }
  }
  return specs;
}

std::vector<std::string> AllGainNames() {
  std::vector<std::string> names;
  for (const GainSpec* g : AllGainSpecs()) names.push_back(g->name);
  return names;
}

void CheckGains(std::string_view controller, const GainValues& gains) {
  const auto specs = gains.specs();
  for (size_t i = 0; i < specs.size(); ++i) {
    const std::string problem =
        GainProblem(specs[i], gains.at(static_cast<int>(i)));
    if (!problem.empty()) {
      throw std::invalid_argument(std::string(controller) + ": gain " +
                                  specs[i].name + " " + problem);
    }
  }
}

GainValues ResolveGains(const ControllerDefinition& controller,
                        const GainOverrides& common, const GainOverrides& own) {
  GainValues values = controller.Defaults();
  for (const auto& [name, value] : common) {
    if (FindAnyGain(name) == nullptr) {
      throw std::invalid_argument("unknown gain \"" + name + "\"");
    }
    if (controller.Has(name)) values.Set(name, value);
  }
  for (const auto& [name, value] : own) {
    if (!controller.Has(name)) {
      throw std::invalid_argument(controller.name + " has no gain \"" + name +
                                  "\"");
    }
    values.Set(name, value);
  }
  CheckGains(controller.name, values);
  return values;
}

std::unique_ptr<Controller> MakeController(const ControllerDefinition& def,
                                           const PlantEquations& plant,
                                           const ControllerConfig& config) {
  return def.factory(plant, config);
}

}  // namespace rfpt
