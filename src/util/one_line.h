// A message on one line: rfptbench's errors are one line each, and `list`
// gives a controller and each gain one line; MuJoCo's messages and a
// plug-in's texts may span several.
#pragma once

#include <string>

namespace rfpt {

// Line breaks and other control characters become spaces; trailing spaces go.
inline std::string OneLine(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
// The same of a C string, "" for none.
inline std::string OneLine(const char* text) {
  return OneLine(std::string(text != nullptr ? text : ""));
}

}  // namespace rfpt
