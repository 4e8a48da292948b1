// Tuned-gain files: LoadGainsFile (read with the scenarios' strict reader and
// gain checks), LoadTunedGainsPath (a file or a folder), ApplyTunedGains.
#include "io/tuned_gains.h"

#include <algorithm>
#include <vector>

#include "control/registry.h"
#include "io/scenario_sections.h"
#include "io/schema_reader.h"
#include "io/toml_parse.h"

namespace rfpt {

TunedGains LoadGainsFile(const std::filesystem::path& file) {
  const toml::table root = ParseToml(ReadTextFile(file, "gains"), file);
  const SchemaReader r(file);
  TunedGains out;
  const toml::table* gains = r.Table(root, "", "gains");
  r.OnlyKeys(root, "", {"gains"});
  if (gains == nullptr) r.Fail(&root, "gains", "missing");
  for (auto&& [k, v] : *gains) {
    const std::string name(k.str());
    const ControllerDefinition* controller = FindController(name);
    if (!v.is_table()) {
      r.Fail(&v, "gains." + name,
             "expected a table [gains.<controller>] of a known controller");
    }
    if (controller == nullptr) {
      r.Fail(&v, "gains." + name,
             "unknown controller \"" + name +
                 "\" (see `rfptbench list`; a plug-in's needs its --plugin)");
    }
    ReadGains(r, *v.as_table(), "gains." + name, controller, out[name]);
  }
  return out;
}

TunedGains LoadTunedGainsPath(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    std::filesystem::directory_iterator it(path, ec);
    for (; !ec && it != std::filesystem::directory_iterator();
         it.increment(ec)) {
      if (it->path().extension() == ".toml") files.push_back(it->path());
    }
    if (ec) {
      throw ScenarioError(
          path.string() +
          ": cannot read the tuned-gains folder: " + ec.message());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      throw ScenarioError(path.string() +
                          ": no tuned-gains file (*.toml) in the folder");
    }
  } else {
    files.push_back(path);
  }
  TunedGains all;
  // Which file set each (controller, gain): two files that both set one are a
  // conflict, not "the later file wins".
  std::map<std::pair<std::string, std::string>, std::filesystem::path> from;
  for (const auto& f : files) {
    for (const auto& [controller, gains] : LoadGainsFile(f)) {
      for (const auto& [name, value] : gains) {
        const auto [where, fresh] =
            from.emplace(std::pair(controller, name), f);
        if (!fresh) {
          throw ScenarioError(f.string() + ": gains." + controller + "." +
                              name + " is also set by " +
                              where->second.string() +
                              " (one tuned value per gain: remove one)");
        }
        all[controller][name] = value;
      }
    }
  }
  return all;
}

void ApplyTunedGains(const TunedGains& tuned, Scenario& scenario) {
  for (const auto& [controller, gains] : tuned) {
    for (const auto& [name, value] : gains)
      scenario.controller_gains[controller][name] = value;
  }
}

}  // namespace rfpt
