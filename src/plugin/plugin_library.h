// Loading plug-in libraries (method §12): dlopen, the one exported symbol
// rfpt_plugin_controllers, every definition checked (ABI version, names,
// functions, gain specs) before any is registered, then each registered in
// control/registry.h beside the built-ins. A library is never unloaded.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfpt {

// A plug-in that cannot be used: one line naming the file and the problem.
class PluginError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Loads `file` and registers its controllers; returns their names. Loading a
// file already loaded (the same file by any path) registers nothing again and
// returns its names. Throws PluginError.
std::vector<std::string> LoadPlugin(const std::filesystem::path& file);

// The files of $RFPTBENCH_PLUGINS (separated by ':'; empty entries skipped).
std::vector<std::filesystem::path> PluginsFromEnvironment();

}  // namespace rfpt
