// The data directory (models/, scenarios/, sweeps/) and the resolution of a
// name given on the command line or in a file: a shipped name or a path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/scenario_error.h"

namespace rfpt {

// The folder holding models/, scenarios/ and sweeps/: $RFPTBENCH_DATA_DIR,
// else the installed one next to the binary (bin/../share/rfptbench), else
// the source tree the binary was built from.
std::filesystem::path DataDir();

// The names (sorted) of DataDir()/<folder>/*.toml.
std::vector<std::string> ShippedNames(std::string_view folder);

// A file of kind `what` ("scenario", "sweep"): `name_or_path` is a path when
// it ends in ".toml" or contains a '/' (taken relative to `relative_to` when
// that is given and the path is relative), else the name of a file in
// DataDir()/<folder>; "arm6/nominal" (no ".toml", no such file here) names
// DataDir()/<folder>/arm6/nominal.toml when that exists. Throws ScenarioError
// "<path>: no such <what> file", or for an unknown name one that lists the
// shipped ones.
std::filesystem::path ResolveDataFile(
    std::string_view folder, std::string_view what,
    const std::string& name_or_path,
    const std::optional<std::filesystem::path>& relative_to = std::nullopt);

// ResolveDataFile for a scenario (DataDir()/scenarios).
std::filesystem::path ResolveScenario(const std::string& name_or_path);

// The name -s takes for a shipped scenario file (one under
// DataDir()/scenarios, symbolic links resolved): its path relative to that
// folder without ".toml", "nominal" for scenarios/nominal.toml,
// "arm6/nominal" for scenarios/arm6/nominal.toml. nullopt for a file
// elsewhere.
std::optional<std::string> ShippedScenarioName(
    const std::filesystem::path& file);

// A scenario's own name (README "Scenario names"): a shipped one's
// ShippedScenarioName, else the file's stem. Throws ScenarioError for a stem
// that cannot name a folder ("", "." or "..": a file "...toml").
std::string ScenarioNameOf(const std::filesystem::path& file);

// The names of the scenarios of `files`, one command's, in order: each its
// ScenarioNameOf, except that the files outside the shipped folder whose names
// clash with another's (the same name, or one a folder of the other:
// "arm6" and "arm6/nominal") are each named by as many trailing components of
// their absolute path (without ".toml") as end the clash ("a/nominal",
// "b/nominal"). Throws ScenarioError "two scenarios are named \"X\": F is
// given twice" for the same file twice (a shipped one by name and by path
// too), and one naming both files when no name can grow.
std::vector<std::string> DistinctScenarioNames(
    const std::vector<std::filesystem::path>& files);

// The shipped scenarios' names: DataDir()/scenarios/*.toml (sorted), then
// "<model>/<name>" for each DataDir()/scenarios/<model>/*.toml whose folder
// names a model, DataDir()/models/<model>.xml (method §13's generic models;
// sorted by model, then name). What `-s` takes, `list` and `describe` show.
std::vector<std::string> ShippedScenarioNames();

// The models with a folder of scenarios, scenarios/<model>/ beside
// models/<model>.xml (sorted).
std::vector<std::string> ShippedScenarioFolders();

// A named set of shipped scenarios for -s, or empty: "robustness" (method §9's
// variations of `disturbed`; the one list of them, which --help and the tests
// read).
std::vector<std::string> ScenarioSet(const std::string& name);

}  // namespace rfpt
