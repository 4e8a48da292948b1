// A small JSON writer for the summaries (numbers in shortest round-trip form;
// NaN → null).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace rfpt {

class JsonWriter {
 public:
  JsonWriter& BeginObject() { return Open('{'); }
  JsonWriter& EndObject() { return Close('}'); }
  JsonWriter& BeginArray() { return Open('['); }
  JsonWriter& EndArray() { return Close(']'); }

  JsonWriter& Key(std::string_view k) {
    Separate();
    String(k);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }
  JsonWriter& Value(double v) {
    Separate();
    if (!std::isfinite(v)) {
      out_ += "null";
    } else {
      char buf[32];
      out_.append(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
    }
    return *this;
  }
  JsonWriter& Value(long v) {
    Separate();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& Value(bool v) {
    Separate();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonWriter& Value(std::string_view s) {
    Separate();
    String(s);
    return *this;
  }
  JsonWriter& Value(const char* s) { return Value(std::string_view(s)); }
  JsonWriter& Null() {
    Separate();
    out_ += "null";
    return *this;
  }
  // A complete JSON value written elsewhere (another JsonWriter's str()),
  // inserted as it is; a trailing newline is dropped.
  JsonWriter& Raw(std::string_view json) {
    Separate();
    while (!json.empty() && json.back() == '\n') json.remove_suffix(1);
    out_ += json;
    return *this;
  }
  // Arrays of numbers stay on one line.
  template <typename Range>
  JsonWriter& NumberArray(const Range& values) {
    Separate();
    out_ += '[';
    bool first = true;
    for (double v : values) {
      if (!first) out_ += ", ";
      first = false;
      if (!std::isfinite(v)) {
        out_ += "null";
      } else {
        char buf[32];
        out_.append(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
      }
    }
    out_ += ']';
    return *this;
  }

  std::string str() const { return out_ + "\n"; }

 private:
  JsonWriter& Open(char c) {
    Separate();
    out_ += c;
    ++depth_;
    first_ = true;
    return *this;
  }
  JsonWriter& Close(char c) {
    --depth_;
    if (!first_) Newline();
    out_ += c;
    first_ = false;
    return *this;
  }
  void Separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (depth_ == 0) return;
    if (!first_) out_ += ',';
    Newline();
    first_ = false;
  }
  void Newline() {
    out_ += '\n';
    out_.append(static_cast<size_t>(2 * depth_), ' ');
  }
  void String(std::string_view s) {
    out_ += '"';
    for (char ch : s) {
      switch (ch) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\t':
          out_ += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(ch) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", ch);
            out_ += buf;
          } else {
            out_ += ch;
          }
      }
    }
    out_ += '"';
  }

  std::string out_;
  int depth_ = 0;
  bool first_ = true;
  bool after_key_ = false;
};

}  // namespace rfpt
