// The one way our code includes toml++ (scenario, sweep and tuned-gain
// files), and the reading and parsing they share.
#pragma once

#include <stdexcept>

// toml++ 3.3.0 states its parser's preconditions with TOML_ASSERT_ASSUME,
// which under NDEBUG becomes __builtin_assume where the compiler has it
// (clang): an input like "[}" that breaks one (parse_key, fixed upstream after
// 3.3.0) is then undefined behaviour instead of an error. So toml++ is
// included as if NDEBUG were not defined, in every build of ours, and its
// assertions throw; ParseToml reports them as invalid TOML. Every file of
// ours that needs toml++ includes it through this header.
namespace rfpt {
struct TomlPreconditionFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] inline void FailTomlPrecondition(const char* expr) {
  throw TomlPreconditionFailed(expr);
}
}  // namespace rfpt
#pragma push_macro("NDEBUG")
#undef NDEBUG
#define TOML_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::rfpt::FailTomlPrecondition(#expr))
#include <toml++/toml.h>
#pragma pop_macro("NDEBUG")

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/overrides.h"

namespace rfpt {

// The bytes of a text file; ScenarioError "<file>: no such <what> file" or
// "<file>: cannot read the file".
std::string ReadTextFile(const std::filesystem::path& file,
                         std::string_view what);

// toml::parse, with a syntax error (or a broken parser precondition) as a
// ScenarioError naming the file and, where known, the line.
toml::table ParseToml(std::string_view text, const std::filesystem::path& file);

// ParseToml, then `overrides` applied on top (io/overrides.cc): an override's
// value is parsed under the source name "--set KEY", which SchemaReader names.
toml::table ParseWithOverrides(std::string_view text,
                               const std::filesystem::path& file,
                               const std::vector<ScenarioOverride>& overrides);

}  // namespace rfpt
