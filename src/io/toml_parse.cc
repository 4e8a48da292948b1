// Reading a text file and parsing it as TOML, errors as ScenarioError.
#include "io/toml_parse.h"

#include <fstream>
#include <sstream>

#include "io/scenario_error.h"

namespace rfpt {

std::string ReadTextFile(const std::filesystem::path& file,
                         std::string_view what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ScenarioError(file.string() + ": no such " + std::string(what) +
                        " file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(file.string() + ": cannot read the file");
  return text.str();
}

toml::table ParseToml(std::string_view text,
                      const std::filesystem::path& file) {
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file.string() + ":" +
                        std::to_string(e.source().begin.line) +
                        ": not valid TOML: " + std::string(e.description()));
  } catch (const TomlPreconditionFailed& e) {
    throw ScenarioError(file.string() +
                        ": not valid TOML (the parser's check " + e.what() +
                        " failed)");
  }
}

}  // namespace rfpt
