// A plug-in's text on one line: rfptbench's errors are one line each, and
// `list` gives a controller and each gain one line.
#pragma once

#include <string>

namespace rfpt {

// Line breaks and other control characters become spaces; trailing spaces go.
inline std::string OneLine(const char* text) {
  std::string s = text != nullptr ? text : "";
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace rfpt
