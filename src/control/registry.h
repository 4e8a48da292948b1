// The named controllers: one list of {name, description, gains, factory} that
// serves the built-ins of method §5 (control/builtins.h, registered first, in
// its order) and the plug-ins of method §12 (plugin/, registered as their
// libraries load) alike. A controller's implementation for a plant comes from
// its factory, given the plant's equations (control/plant_equations.h).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.h"
#include "control/gains.h"
#include "control/plant_equations.h"

namespace rfpt {

using ControllerFactory = std::function<std::unique_ptr<Controller>(
    const PlantEquations& plant, const ControllerConfig& config)>;

struct ControllerDefinition {
  std::string name;
  std::string description;
  std::vector<GainSpec> gains;  // in the order GainValues holds them
  ControllerFactory factory;
  // Where it comes from: empty for a built-in, else the plug-in library.
  std::filesystem::path library;
  // What a run's id adds for it (method §12): empty for a built-in (so the
  // ids of built-in runs never change), else a hash of the library's bytes.
  std::string identity;

  bool builtin() const { return library.empty(); }
  const GainSpec* FindGain(std::string_view gain) const;
  bool Has(std::string_view gain) const { return FindGain(gain) != nullptr; }
  // Every gain at its default.
  GainValues Defaults() const { return GainValues(gains); }
  // "built in" or the library's path.
  std::string Origin() const;
};

// All controllers: the built-ins in method §5's order, then the plug-ins' in
// the order they were registered. Pointers stay valid for the program's life.
std::vector<const ControllerDefinition*> AllControllers();
// nullptr when `name` is unknown.
const ControllerDefinition* FindController(std::string_view name);
// The entry for `name`; throws std::invalid_argument naming the unknown
// controller and the known ones.
const ControllerDefinition& ControllerNamed(std::string_view name);
// Adds a controller; throws std::invalid_argument when its name is taken
// (naming both origins), it has no factory, or a gain spec is unsound or
// declared twice. Not thread-safe: register before runs start.
const ControllerDefinition& RegisterController(ControllerDefinition def);

// The first registered controller's spec of gain `name` (a scenario's common
// [gains] key must be some controller's), or nullptr.
const GainSpec* FindAnyGain(std::string_view name);
// Every gain some controller declares, each name once (its first
// declaration's spec), in registry order.
std::vector<const GainSpec*> AllGainSpecs();
std::vector<std::string> AllGainNames();

// Gains by name, as a scenario states them.
using GainOverrides = std::map<std::string, double, std::less<>>;

// The gains of `controller`: the defaults, then `common` (each gain the
// controller declares; a name no controller declares is refused), then `own`
// (which must only name its gains). Every value is checked; throws
// std::invalid_argument naming the gain and the problem.
GainValues ResolveGains(const ControllerDefinition& controller,
                        const GainOverrides& common, const GainOverrides& own);

// The controller `config` asks for, built by its factory for `plant`.
std::unique_ptr<Controller> MakeController(const ControllerDefinition& def,
                                           const PlantEquations& plant,
                                           const ControllerConfig& config);

}  // namespace rfpt
