// Column alignment for terminal tables whose cells hold UTF-8 (‖Θ̂−Θ‖, 4–8 s).
#pragma once

#include <string>

namespace rfpt {

// Code points, not bytes (combining marks count as one; good enough for our
// labels).
inline size_t DisplayWidth(const std::string& s) {
  size_t n = 0;
  for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
  return n;
}

inline std::string PadRight(const std::string& s, size_t width) {
  const size_t n = DisplayWidth(s);
  return n >= width ? s : s + std::string(width - n, ' ');
}

inline std::string PadLeft(const std::string& s, size_t width) {
  const size_t n = DisplayWidth(s);
  return n >= width ? s : std::string(width - n, ' ') + s;
}

// A Markdown table cell: '|' would end the cell, so it is escaped.
inline std::string MarkdownCell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace rfpt
