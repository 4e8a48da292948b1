// The data directory and name resolution: where the shipped files are, and
// which file a name or path given by the user means.
#include "io/data_dir.h"

#include <algorithm>
#include <cstdlib>

namespace rfpt {

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("RFPTBENCH_DATA_DIR");
      env != nullptr && *env != '\0') {
    return env;
  }
  // An installed binary: P/bin/rfptbench next to P/share/rfptbench (found
  // from the binary's own path, so the prefix can be moved).
  static const std::filesystem::path installed = [] {
    std::error_code ec;
    const std::filesystem::path exe =
        std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return std::filesystem::path();
    const std::filesystem::path dir =
        (exe.parent_path() / RFPT_INSTALL_DATA_RELATIVE).lexically_normal();
    return std::filesystem::is_directory(dir / "scenarios", ec)
               ? dir
               : std::filesystem::path();
  }();
  if (!installed.empty()) return installed;
  return RFPT_DEFAULT_DATA_DIR;
}

std::vector<std::string> ShippedNames(std::string_view folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry :
       std::filesystem::directory_iterator(DataDir() / folder, ec)) {
    if (entry.path().extension() == ".toml")
      names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path ResolveDataFile(
    std::string_view folder, std::string_view what,
    const std::string& name_or_path,
    const std::optional<std::filesystem::path>& relative_to) {
  std::filesystem::path p(name_or_path);
  std::error_code ec;
  // "arm6/nominal": a shipped file in a subfolder (scenarios/<model>/), unless
  // a file of that path exists.
  const bool shipped_in_folder =
      p.extension() != ".toml" && !std::filesystem::exists(p, ec) &&
      std::filesystem::is_regular_file(
          DataDir() / folder / (name_or_path + ".toml"), ec);
  const bool is_path =
      p.extension() == ".toml" ||
      (name_or_path.find('/') != std::string::npos && !shipped_in_folder);
  if (is_path) {
    if (relative_to && p.is_relative())
      p = (*relative_to / p).lexically_normal();
    if (!std::filesystem::is_regular_file(p, ec)) {
      throw ScenarioError(p.string() + ": no such " + std::string(what) +
                          " file");
    }
    return p;
  }
  const std::filesystem::path shipped =
      DataDir() / folder / (name_or_path + ".toml");
  if (!std::filesystem::is_regular_file(shipped, ec)) {
    std::string known;
    for (const std::string& n :
         folder == "scenarios" ? ShippedScenarioNames() : ShippedNames(folder))
      known += (known.empty() ? "" : ", ") + n;
    throw ScenarioError("unknown " + std::string(what) + " \"" + name_or_path +
                        "\" (known: " + known +
                        "; or give a path to a .toml file)");
  }
  return shipped;
}

std::filesystem::path ResolveScenario(const std::string& name_or_path) {
  return ResolveDataFile("scenarios", "scenario", name_or_path);
}

std::vector<std::string> ShippedScenarioFolders() {
  std::vector<std::string> folders;
  std::error_code ec;
  const std::filesystem::path dir = DataDir() / "scenarios";
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::error_code entry_ec;
    const std::string model = entry.path().filename().string();
    if (entry.is_directory(entry_ec) &&
        std::filesystem::is_regular_file(
            DataDir() / "models" / (model + ".xml"), entry_ec)) {
      folders.push_back(model);
    }
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

std::vector<std::string> ShippedScenarioNames() {
  std::vector<std::string> names = ShippedNames("scenarios");
  for (const std::string& model : ShippedScenarioFolders()) {
    const std::string folder = "scenarios/" + model;
    for (const std::string& name : ShippedNames(folder))
      names.push_back(model + "/" + name);
  }
  return names;
}

std::vector<std::string> ScenarioSet(const std::string& name) {
  if (name == "robustness") {
    return {"noise",      "delay",    "impulse",  "coloured",
            "saturation", "mismatch", "realistic"};
  }
  return {};
}

}  // namespace rfpt
