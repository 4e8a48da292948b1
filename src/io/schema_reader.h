// The strict TOML reader of every input file (scenarios, sweep files, tuned
// gains): typed reads of a parsed table whose every failure names the file,
// the line and the key.
#pragma once

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <set>
#include <string>
#include <string_view>

#include "io/scenario_error.h"
#include "io/toml_parse.h"
#include "plant/plant.h"

namespace rfpt {

// "a.b" from "a" and "b"; "b" when `a` is empty.
std::string JoinKey(std::string_view a, std::string_view b);

// Reads one parsed file against a schema. Failures throw ScenarioError
// "file:line: key: problem"; a key set by --set (in `overridden`, or a node
// parsed under the source name "--set KEY") is named as the option instead of
// a line.
class SchemaReader {
 public:
  explicit SchemaReader(std::filesystem::path file,
                        std::set<std::string> overridden = {})
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  [[noreturn]] void Fail(const toml::node* node, const std::string& key,
                         const std::string& problem) const;
  // The same at a line of the file (0: none), for what no node holds.
  [[noreturn]] void FailAt(int line, const std::string& key,
                           const std::string& problem) const;
  // "file:line: key" (line 0: none), for a warning.
  std::string Where(int line, const std::string& key) const;

  // Fails on a key of `t` not in `allowed`; `what` qualifies the message
  // ("unknown key for plant vdp_chain3").
  template <class Keys>
  void OnlyKeys(const toml::table& t, const std::string& path,
                const Keys& allowed,
                const std::string& what = "unknown key") const {
    for (auto&& [k, v] : t) {
      if (std::find(std::begin(allowed), std::end(allowed), k.str()) ==
          std::end(allowed)) {
        std::string list;
        for (std::string_view a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(&v, JoinKey(path, k.str()),
             what + " (allowed here: " + list + ")");
      }
    }
  }
  void OnlyKeys(const toml::table& t, const std::string& path,
                std::initializer_list<std::string_view> allowed) const {
    OnlyKeys<std::initializer_list<std::string_view>>(t, path, allowed);
  }

  // `infinity_allowed`: +inf is a value (a limit that is off); NaN never is.
  double Number(const toml::node& n, const std::string& key,
                bool infinity_allowed = false) const;
  // The number at t[key], or `fallback` when absent.
  double NumberOr(const toml::table& t, const std::string& path,
                  std::string_view key, double fallback) const;
  double RequiredNumber(const toml::table& t, const std::string& path,
                        std::string_view key) const;

  // A per-axis value: one number for every axis, or an array of `n`.
  // `at_least`: the smallest allowed value; `strictly`: strictly greater;
  // `infinity_allowed`: inf is a value (a limit that is off).
  AxisVector PerAxis(const toml::table& t, const std::string& path,
                     std::string_view key, int n, double fallback,
                     double at_least, bool strictly = false,
                     bool infinity_allowed = false) const;

  // A whole number in [lo, hi].
  int64_t Integer(const toml::node& n, const std::string& key, int64_t lo,
                  int64_t hi) const;
  // The same at t[key], or `fallback` when absent.
  int64_t IntegerOr(const toml::table& t, const std::string& path,
                    std::string_view key, int64_t fallback, int64_t lo,
                    int64_t hi) const;

  // The table at t[key], or nullptr when absent.
  const toml::table* Table(const toml::table& t, const std::string& path,
                           std::string_view key) const;

  std::string String(const toml::node& n, const std::string& key) const;
  // The string at t[key] (named `key` in messages), or `fallback` when absent.
  std::string String(const toml::table& t, std::string_view key,
                     std::string fallback) const;

  // "a table", "an integer", … for messages.
  static const char* TypeName(const toml::node& n);

 private:
  std::filesystem::path file_;
  std::set<std::string> overridden_;
};

}  // namespace rfpt
