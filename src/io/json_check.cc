// A strict check of JSON text (RFC 8259's grammar).
#include "io/json_check.h"

#include <cctype>

namespace rfpt {
namespace {

class Checker {
 public:
  explicit Checker(std::string_view text) : s_(text) {}

  std::string Run() {
    Space();
    if (!Value(0)) return error_;
    Space();
    if (i_ != s_.size()) Fail("text after the value");
    return error_;
  }

 private:
  static constexpr int kMaxDepth = 256;

  bool Fail(const char* what) {
    if (error_.empty())
      error_ = std::string(what) + " at byte " + std::to_string(i_);
    return false;
  }
  bool At(char c) const { return i_ < s_.size() && s_[i_] == c; }
  void Space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' ||
                              s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  bool Literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) return Fail("invalid literal");
    i_ += word.size();
    return true;
  }
  bool Digits() {
    const size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
      ++i_;
    return i_ > start || Fail("expected a digit");
  }
  bool Number() {
    if (At('-')) ++i_;
    if (At('0')) {
      ++i_;
    } else if (!Digits()) {
      return false;
    }
    if (At('.')) {
      ++i_;
      if (!Digits()) return false;
    }
    if (At('e') || At('E')) {
      ++i_;
      if (At('+') || At('-')) ++i_;
      if (!Digits()) return false;
    }
    return true;
  }
  bool String() {
    ++i_;  // the opening quote
    while (i_ < s_.size()) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return true;
      }
      if (c < 0x20) return Fail("control character in a string");
      if (c == '\\') {
        ++i_;
        if (i_ >= s_.size()) break;
        const char e = s_[i_];
        if (e == 'u') {
          for (int k = 0; k < 4; ++k) {
            ++i_;
            if (i_ >= s_.size() ||
                !std::isxdigit(static_cast<unsigned char>(s_[i_])))
              return Fail("invalid \\u escape");
          }
        } else if (std::string_view("\"\\/bfnrt").find(e) ==
                   std::string_view::npos) {
          return Fail("invalid escape");
        }
      }
      ++i_;
    }
    return Fail("unterminated string");
  }
  bool Value(int depth) {
    if (depth > kMaxDepth) return Fail("nested too deep");
    if (i_ >= s_.size()) return Fail("expected a value");
    switch (s_[i_]) {
      case '{':
        return Container(depth, '}', true);
      case '[':
        return Container(depth, ']', false);
      case '"':
        return String();
      case 't':
        return Literal("true");
      case 'f':
        return Literal("false");
      case 'n':
        return Literal("null");
      default:
        return Number();
    }
  }
  bool Container(int depth, char close, bool object) {
    ++i_;
    Space();
    if (At(close)) {
      ++i_;
      return true;
    }
    while (true) {
      if (object) {
        if (!At('"')) return Fail("expected a key");
        if (!String()) return false;
        Space();
        if (!At(':')) return Fail("expected ':'");
        ++i_;
        Space();
      }
      if (!Value(depth + 1)) return false;
      Space();
      if (At(close)) {
        ++i_;
        return true;
      }
      if (!At(','))
        return Fail(object ? "expected ',' or '}'" : "expected ',' or ']'");
      ++i_;
      Space();
    }
  }

  std::string_view s_;
  size_t i_ = 0;
  std::string error_;
};

}  // namespace

std::string JsonSyntaxError(std::string_view text) {
  return Checker(text).Run();
}

}  // namespace rfpt
