// Shared test helpers: the shipped files and temporary variants of them.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rfpt::testing_util {

inline std::filesystem::path DataDir() { return RFPT_DEFAULT_DATA_DIR; }
inline std::filesystem::path ShippedModel() {
  return DataDir() / "models/coupled_vdp.xml";
}

inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A per-test scratch folder under the build tree, emptied on creation.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RFPT_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path WriteFile(const std::filesystem::path& p,
                                       const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
  return p;
}

// `text` with the first occurrence of `from` replaced by `to`; throws if
// absent.
inline std::string ReplaceOnce(std::string text, const std::string& from,
                               const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos)
    throw std::runtime_error("test fixture: no '" + from + "'");
  return text.replace(pos, from.size(), to);
}

}  // namespace rfpt::testing_util
