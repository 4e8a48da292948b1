// Loading plug-in libraries and registering their controllers (method §12).
#include "plugin/plugin_library.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "control/registry.h"
#include "experiment/hash.h"
#include "plugin/plugin_controller.h"
#include "rfptbench/plugin.h"
#include "util/one_line.h"

namespace rfpt {
namespace {

using EntryPoint = const rfpt_controller_def* (*)(int*);

struct Loaded {
  std::vector<std::string> names;
};

// Canonical path → what it registered.
std::map<std::filesystem::path, Loaded>& LoadedLibraries() {
  static std::map<std::filesystem::path, Loaded> loaded;
  return loaded;
}

std::mutex& LoadMutex() {
  static std::mutex m;
  return m;
}

std::string Quoted(const std::filesystem::path& p) {
  return "plug-in " + p.string();
}

// A controller's name goes into TOML keys ([gains.<name>]), CSV cells and
// folder names (control/gains.h's IsPlainName).
bool IsValidName(const char* name) {
  return name != nullptr && IsPlainName(name);
}

std::string Text(const char* s) { return s == nullptr ? "" : s; }

GainSpec FromAbi(const rfpt_gain_spec& g) {
  GainSpec s;
  s.name = Text(g.name);
  s.unit = OneLine(g.unit);
  s.meaning = OneLine(g.meaning);
  s.default_value = g.default_value;
  s.min = g.min;
  s.max = g.max;
  s.min_exclusive = g.min_exclusive != 0;
  s.tunable = g.tunable != 0;
  s.tune_min = g.tune_min;
  s.tune_max = g.tune_max;
  s.log_scale = g.log_scale != 0;
  return s;
}

// What a run id adds for the library's controllers: a digest of its bytes.
std::string LibraryIdentity(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) {
    throw PluginError(Quoted(file) + ": cannot be read");
  }
  Fnv128 h;
  h.Add("rfptbench plug-in").Bytes(bytes.str());
  return h.Hex();
}

// The definition's own problems (not the registry's), or "".
std::string DefinitionProblem(const rfpt_controller_def& d, int index) {
  const std::string which = d.name != nullptr
                                ? "controller \"" + std::string(d.name) + "\""
                                : "controller #" + std::to_string(index);
  if (d.abi != RFPT_PLUGIN_ABI_VERSION) {
    return which + " was built for ABI version " + std::to_string(d.abi) +
           ", this rfptbench has version " +
           std::to_string(RFPT_PLUGIN_ABI_VERSION) + " (rebuild it against " +
           "this rfptbench's rfptbench/plugin.h)";
  }
  if (!IsValidName(d.name)) {
    return which +
           ": a name must be letters, digits, '-' and '_' (and not empty)";
  }
  if (d.create == nullptr || d.destroy == nullptr || d.reset == nullptr ||
      d.compute == nullptr || d.advance == nullptr || d.last_error == nullptr) {
    return which +
           " lacks a function (create, destroy, reset, compute, advance and "
           "last_error are all required)";
  }
  if (d.n_gains < 0 || (d.n_gains > 0 && d.gains == nullptr)) {
    return which + " has " + std::to_string(d.n_gains) +
           " gains but no gain array";
  }
  return "";
}

}  // namespace

std::vector<std::string> LoadPlugin(const std::filesystem::path& file) {
  const std::lock_guard<std::mutex> lock(LoadMutex());
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(st)) {
    throw PluginError(Quoted(file) + ": no such file");
  }
  if (!std::filesystem::is_regular_file(st)) {
    throw PluginError(Quoted(file) + ": not a regular file");
  }
  const std::filesystem::path canonical =
      std::filesystem::weakly_canonical(file, ec);
  if (const auto it = LoadedLibraries().find(canonical);
      it != LoadedLibraries().end()) {
    return it->second.names;
  }

  // dlopen needs a path with a '/' not to search the library path.
  const std::filesystem::path open_path =
      file.has_parent_path() ? file : std::filesystem::path(".") / file;
  dlerror();
  void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    std::string reason = why != nullptr ? why : "dlopen failed";
    // dlerror repeats the path first; keep only what it says of the file.
    if (const size_t colon = reason.rfind(": "); colon != std::string::npos)
      reason = reason.substr(colon + 2);
    throw PluginError(Quoted(file) + ": not a loadable shared library (" +
                      reason + ")");
  }
  dlerror();
  void* symbol = dlsym(handle, "rfpt_plugin_controllers");
  if (symbol == nullptr) {
    dlclose(handle);
    throw PluginError(Quoted(file) +
                      ": exports no symbol rfpt_plugin_controllers (declare "
                      "it extern \"C\" in C++)");
  }
  const auto entry = reinterpret_cast<EntryPoint>(symbol);
  int count = 0;
  const rfpt_controller_def* defs = entry(&count);
  if (defs == nullptr || count <= 0) {
    dlclose(handle);
    throw PluginError(Quoted(file) + ": defines no controllers");
  }

  // Every definition is checked before any is registered, so a refused
  // library leaves the registry as it was.
  std::vector<ControllerDefinition> ready;
  const std::string identity = LibraryIdentity(file);
  for (int i = 0; i < count; ++i) {
    const rfpt_controller_def& d = defs[i];
    if (const std::string p = DefinitionProblem(d, i); !p.empty()) {
      dlclose(handle);
      throw PluginError(Quoted(file) + ": " + p);
    }
    ControllerDefinition def;
    def.name = d.name;
    def.description = OneLine(d.description);
    for (int g = 0; g < d.n_gains; ++g)
      def.gains.push_back(FromAbi(d.gains[g]));
    def.library = file;
    def.identity = identity;
    const rfpt_controller_def* raw = &d;
    def.factory = [raw](const PlantEquations& plant,
                        const ControllerConfig& config) {
      return std::make_unique<PluginController>(*raw, plant, config);
    };
    if (const ControllerDefinition* other = FindController(def.name)) {
      dlclose(handle);
      throw PluginError(
          Quoted(file) + ": controller \"" + def.name + "\" has the name of " +
          (other->builtin()
               ? std::string("a built-in controller")
               : "a controller of plug-in " + other->library.string()));
    }
    for (const ControllerDefinition& earlier : ready) {
      if (earlier.name == def.name) {
        dlclose(handle);
        throw PluginError(Quoted(file) + ": defines controller \"" + def.name +
                          "\" twice");
      }
    }
    for (size_t g = 0; g < def.gains.size(); ++g) {
      const GainSpec& spec = def.gains[g];
      std::string problem = GainSpecProblem(spec);
      for (size_t k = 0; k < g && problem.empty(); ++k) {
        if (def.gains[k].name == spec.name) problem = "is declared twice";
      }
      if (!problem.empty()) {
        dlclose(handle);
        throw PluginError(Quoted(file) + ": controller \"" + def.name +
                          "\": gain " +
                          (spec.name.empty() ? "#" + std::to_string(g)
                                             : "\"" + spec.name + "\"") +
                          " " + problem);
      }
    }
    ready.push_back(std::move(def));
  }
  Loaded loaded;
  for (ControllerDefinition& def : ready) {
    loaded.names.push_back(def.name);
    RegisterController(std::move(def));
  }
  LoadedLibraries()[canonical] = loaded;
  return loaded.names;
}

std::vector<std::filesystem::path> PluginsFromEnvironment() {
  std::vector<std::filesystem::path> files;
  const char* list = std::getenv("RFPTBENCH_PLUGINS");
  if (list == nullptr) return files;
  std::string entry;
  for (const char* c = list;; ++c) {
    if (*c == ':' || *c == '\0') {
      if (!entry.empty()) files.emplace_back(entry);
      entry.clear();
      if (*c == '\0') break;
    } else {
      entry += *c;
    }
  }
  return files;
}

}  // namespace rfpt
