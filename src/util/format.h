// Numbers as text, one formatter per form, for every layer (header-only: it
// includes nothing of ours, so control/ may use it as well as io/ and cli/).
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace rfpt {

// printf's "%.<digits>g": the shorter of fixed and exponent form, trailing
// zeros dropped. Short(v) is "%g" (6 digits): 0.001, 1e+06, 2.5.
inline std::string Short(double v, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

// printf's "%.3e": four significant digits in exponent form, 1.235e-03.
inline std::string Sci3(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.3e", v);
  return buf;
}

// A finite double as TOML text that reads back as the same float: the
// shortest round trip, with ".0" when it would read as an integer (5.0).
inline std::string FloatToml(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace rfpt
