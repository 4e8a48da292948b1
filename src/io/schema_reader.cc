// The strict TOML reader (SchemaReader): typed reads whose failures name the
// file, the line and the key.
#include "io/schema_reader.h"

#include <cmath>
#include <limits>

#include "util/format.h"

namespace rfpt {

std::string JoinKey(std::string_view a, std::string_view b) {
  return a.empty() ? std::string(b) : std::string(a) + "." + std::string(b);
}

void SchemaReader::Fail(const toml::node* node, const std::string& key,
                        const std::string& problem) const {
  std::string where = file_.string();
  const auto& source = node != nullptr ? node->source().path : nullptr;
  if (source != nullptr && source->starts_with("--set ")) {
    where += ": " + *source;  // the node came from the command line
    if (!key.empty() && source->substr(6) != key) where += ": " + key;
  } else if (overridden_.count(key) != 0) {
    where += ": --set " + key;
  } else {
    if (node != nullptr && node->source().begin.line > 0) {
      where += ":" + std::to_string(node->source().begin.line);
    }
    if (!key.empty()) where += ": " + key;
  }
  throw ScenarioError(where + ": " + problem);
}

void SchemaReader::FailAt(int line, const std::string& key,
                          const std::string& problem) const {
  throw ScenarioError(Where(line, key) + ": " + problem);
}

std::string SchemaReader::Where(int line, const std::string& key) const {
  std::string where = file_.string();
  if (line > 0) where += ":" + std::to_string(line);
  if (!key.empty()) where += ": " + key;
  return where;
}

double SchemaReader::Number(const toml::node& n, const std::string& key,
                            bool infinity_allowed) const {
  if (!n.is_number())
    Fail(&n, key, std::string("expected a number, got ") + TypeName(n));
  // An integer beyond 2^53 has no exact double; it is taken as the nearest
  // one (toml++'s value<double>() refuses such a conversion).
  const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get())
                                  : n.as_floating_point()->get();
  const bool allowed_infinity =
      infinity_allowed && v == std::numeric_limits<double>::infinity();
  if (!std::isfinite(v) && !allowed_infinity) {
    Fail(&n, key,
         infinity_allowed ? "must be finite or inf" : "must be finite");
  }
  return v;
}

double SchemaReader::NumberOr(const toml::table& t, const std::string& path,
                              std::string_view key, double fallback) const {
  const toml::node* n = t.get(key);
  return n == nullptr ? fallback : Number(*n, JoinKey(path, key));
}

double SchemaReader::RequiredNumber(const toml::table& t,
                                    const std::string& path,
                                    std::string_view key) const {
  const toml::node* n = t.get(key);
  if (n == nullptr) Fail(&t, JoinKey(path, key), "missing");
  return Number(*n, JoinKey(path, key));
}

AxisVector SchemaReader::PerAxis(const toml::table& t, const std::string& path,
                                 std::string_view key, int n, double fallback,
                                 double at_least, bool strictly,
                                 bool infinity_allowed) const {
  const toml::node* node = t.get(key);
  const std::string here = JoinKey(path, key);
  AxisVector v = AxisVector::Constant(n, fallback);
  if (node == nullptr) return v;
  if (node->is_array()) {
    const toml::array& a = *node->as_array();
    if (static_cast<int>(a.size()) != n) {
      Fail(node, here,
           "expected " + std::to_string(n) +
               " values (one per axis) or one number, got " +
               std::to_string(a.size()));
    }
    for (int i = 0; i < n; ++i) {
      v(i) = Number(*a.get(static_cast<size_t>(i)),
                    here + "[" + std::to_string(i) + "]", infinity_allowed);
    }
  } else {
    v.setConstant(Number(*node, here, infinity_allowed));
  }
  for (int i = 0; i < n; ++i) {
    if (strictly ? !(v(i) > at_least) : !(v(i) >= at_least)) {
      Fail(node, here,
           std::string("must be ") + (strictly ? "> " : "≥ ") +
               Short(at_least) + ", got " + Short(v(i)));
    }
  }
  return v;
}

int64_t SchemaReader::Integer(const toml::node& n, const std::string& key,
                              int64_t lo, int64_t hi) const {
  if (!n.is_integer()) {
    Fail(&n, key, std::string("expected a whole number, got ") + TypeName(n));
  }
  const int64_t v = n.as_integer()->get();
  if (v < lo || v > hi) {
    Fail(&n, key,
         "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "], got " + std::to_string(v));
  }
  return v;
}

int64_t SchemaReader::IntegerOr(const toml::table& t, const std::string& path,
                                std::string_view key, int64_t fallback,
                                int64_t lo, int64_t hi) const {
  const toml::node* node = t.get(key);
  return node == nullptr ? fallback
                         : Integer(*node, JoinKey(path, key), lo, hi);
}

const toml::table* SchemaReader::Table(const toml::table& t,
                                       const std::string& path,
                                       std::string_view key) const {
  const toml::node* n = t.get(key);
  if (n == nullptr) return nullptr;
  if (!n->is_table())
    Fail(n, JoinKey(path, key),
         std::string("expected a table, got ") + TypeName(*n));
  return n->as_table();
}

std::string SchemaReader::String(const toml::node& n,
                                 const std::string& key) const {
  if (!n.is_string())
    Fail(&n, key, std::string("expected a string, got ") + TypeName(n));
  return std::string(n.as_string()->get());
}

std::string SchemaReader::String(const toml::table& t, std::string_view key,
                                 std::string fallback) const {
  const toml::node* n = t.get(key);
  return n == nullptr ? fallback : String(*n, std::string(key));
}

const char* SchemaReader::TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

}  // namespace rfpt
