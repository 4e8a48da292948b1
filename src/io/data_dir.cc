// The data directory and name resolution: where the shipped files are, and
// which file a name or path given by the user means.
#include "io/data_dir.h"

#include <algorithm>
#include <cstdlib>
#include <set>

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
  // A name with a '/' ("arm6/nominal": a shipped file in a subfolder,
  // scenarios/<model>/) is a path only when it ends in .toml or a file of
  // that path exists; otherwise it is looked up, and an unknown one is
  // reported with the known names.
  if (relative_to && p.is_relative()) p = (*relative_to / p).lexically_normal();
  const bool is_path = p.extension() == ".toml" ||
                       (name_or_path.find('/') != std::string::npos &&
                        std::filesystem::is_regular_file(p, ec));
  if (is_path) {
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

std::optional<std::string> ShippedScenarioName(
    const std::filesystem::path& file) {
  if (file.extension() != ".toml") return std::nullopt;
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::weakly_canonical(DataDir() / "scenarios", ec);
  if (ec) return std::nullopt;
  const std::filesystem::path full =
      std::filesystem::weakly_canonical(file, ec);
  if (ec) return std::nullopt;
  const std::filesystem::path rel = full.lexically_relative(dir);
  if (rel.empty() || *rel.begin() == "..") return std::nullopt;
  return rel.parent_path().empty()
             ? rel.stem().string()
             : (rel.parent_path() / rel.stem()).generic_string();
}

namespace {

// A file's stem as a scenario's name; ScenarioError for one that cannot name
// a folder.
std::string StemName(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  if (stem.empty() || stem == "." || stem == "..") {
    throw ScenarioError(file.string() + ": its stem \"" + stem +
                        "\" cannot name the scenario's results folder "
                        "(runs/<scenario>/); rename the file");
  }
  return stem;
}

}  // namespace

std::string ScenarioNameOf(const std::filesystem::path& file) {
  if (std::optional<std::string> shipped = ShippedScenarioName(file))
    return *shipped;
  return StemName(file);
}

std::vector<std::string> DistinctScenarioNames(
    const std::vector<std::filesystem::path>& files) {
  // Per file: its name fixed (shipped), or the components of its absolute
  // path (the last one's stem) and how many of them name it so far.
  struct Naming {
    std::optional<std::string> shipped;
    std::vector<std::string> parts;
    size_t used = 1;
    std::string Name() const {
      if (shipped) return *shipped;
      std::string name;
      for (size_t i = parts.size() - used; i < parts.size(); ++i)
        name += (name.empty() ? "" : "/") + parts[i];
      return name;
    }
  };
  std::vector<Naming> namings;
  for (const std::filesystem::path& file : files) {
    Naming n;
    n.shipped = ShippedScenarioName(file);
    if (!n.shipped) {
      const std::string stem = StemName(file);
      const std::filesystem::path full =
          std::filesystem::absolute(file).lexically_normal();
      for (const std::filesystem::path& part :
           full.parent_path().relative_path())
        n.parts.push_back(part.string());
      n.parts.push_back(stem);
    }
    namings.push_back(std::move(n));
  }
  // The same file twice: one name whatever its length (today's message).
  for (size_t i = 0; i < namings.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (namings[i].shipped == namings[j].shipped &&
          namings[i].parts == namings[j].parts) {
        throw ScenarioError("two scenarios are named \"" + namings[i].Name() +
                            "\": " + files[i].string() + " is given twice");
      }
    }
  }
  // Two names clash when they are one or one's results folder would hold the
  // other's (runs/arm6/ and runs/arm6/nominal/). The user files of every clash
  // take one more folder, until none clashes; a clash where neither can is a
  // file at the root beside a shipped name.
  const auto nests = [](const std::string& outer, const std::string& inner) {
    return inner.size() > outer.size() && inner.starts_with(outer) &&
           inner[outer.size()] == '/';
  };
  for (;;) {
    std::set<size_t> grow;
    for (size_t j = 0; j < namings.size(); ++j) {
      for (size_t i = 0; i < j; ++i) {
        const std::string a = namings[i].Name(), b = namings[j].Name();
        if (a != b && !nests(a, b) && !nests(b, a)) continue;
        bool can = false;
        for (const size_t k : {i, j}) {
          if (!namings[k].shipped &&
              namings[k].used < namings[k].parts.size()) {
            grow.insert(k);
            can = true;
          }
        }
        if (can) continue;
        if (a == b) {
          throw ScenarioError("two scenarios are named \"" + a + "\" (" +
                              files[i].string() + " and " + files[j].string() +
                              ")");
        }
        throw ScenarioError("scenarios \"" + a + "\" (" + files[i].string() +
                            ") and \"" + b + "\" (" + files[j].string() +
                            ") would nest one's results folder in the other's");
      }
    }
    if (grow.empty()) break;
    for (const size_t k : grow) ++namings[k].used;
  }
  std::vector<std::string> names;
  for (const Naming& n : namings) names.push_back(n.Name());
  return names;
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
