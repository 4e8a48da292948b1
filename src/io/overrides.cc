// --set overrides: parsing "key=value", applying it to a parsed file (the
// key-path code), and the file's text with them applied.
#include "io/overrides.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "io/toml_parse.h"

namespace rfpt {
namespace {

void ApplyOverride(const std::filesystem::path& file, toml::table& root,
                   const ScenarioOverride& o) {
  const std::vector<std::string> parts = SplitKey(o.key);
  toml::table* t = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    // A number after an array picks its element: disturbance.0.t0 is the
    // first [[disturbance]] term's t0.
    while (n->is_array() && i + 2 < parts.size()) {
      const toml::array& a = *n->as_array();
      size_t index = 0;
      const std::string& part = parts[i + 1];
      const auto [end, ec] =
          std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc() || end != part.data() + part.size() ||
          index >= a.size()) {
        throw ScenarioError(file.string() + ": --set " + o.key + ": " +
                            parts[i] + " has no element " + part + " (it has " +
                            std::to_string(a.size()) + ")");
      }
      n = n->as_array()->get(index);
      ++i;
    }
    if (!n->is_table()) {
      throw ScenarioError(file.string() + ": --set " + o.key + ": " + parts[i] +
                          " is not a table");
    }
    t = n->as_table();
  }
  // Parsed under the source name "--set KEY", so that an error about the value
  // (or anything inside it) names the option instead of a line of the file.
  toml::table parsed;
  const std::string source = "--set " + o.key;
  try {
    parsed = toml::parse("value = " + o.value, source);
  } catch (const TomlPreconditionFailed&) {
    throw ScenarioError(file.string() + ": " + source +
                        ": not a valid TOML value");
  } catch (const toml::parse_error&) {
    // An unquoted word is taken as a string.
    parsed = toml::parse("value = \"\"", source);
    parsed.insert_or_assign("value", o.value);
  }
  if (parsed.size() != 1) {
    throw ScenarioError(file.string() + ": " + source +
                        ": the value must be one TOML value");
  }
  t->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

}  // namespace

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string CanonicalKey(const std::string& key) {
  std::vector<std::string> parts = SplitKey(key);
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    std::string& p = parts[i];
    if (i + 1 < parts.size() && !p.empty() &&
        p.find_first_not_of("0123456789") == std::string::npos) {
      p.erase(0, std::min(p.find_first_not_of('0'), p.size() - 1));
    }
    out += (i == 0 ? "" : ".") + p;
  }
  return out;
}

ScenarioOverride ParseOverride(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size()) {
    throw ScenarioError("--set " + assignment +
                        ": expected key=value, e.g. gains.lambda=12");
  }
  ScenarioOverride o{assignment.substr(0, eq), assignment.substr(eq + 1)};
  if (assignment.find_first_of("\n\r") != std::string::npos) {
    throw ScenarioError("--set " + o.key + ": contains a line break");
  }

  for (const std::string& part : SplitKey(o.key)) {
    if (part.empty())
      throw ScenarioError("--set " + assignment + ": empty part in key \"" +
                          o.key + "\"");
  }
  return o;
}

toml::table ParseWithOverrides(std::string_view text,
                               const std::filesystem::path& file,
                               const std::vector<ScenarioOverride>& overrides) {
  toml::table root = ParseToml(text, file);
  for (const ScenarioOverride& o : overrides) ApplyOverride(file, root, o);
  return root;
}

std::string ResolvedScenarioText(
    const std::filesystem::path& file,
    const std::vector<ScenarioOverride>& overrides) {
  const toml::table root =
      ParseWithOverrides(ReadTextFile(file, "scenario"), file, overrides);
  std::ostringstream out;
  out << root;
  return out.str();
}

}  // namespace rfpt
