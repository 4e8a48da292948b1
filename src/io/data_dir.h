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
