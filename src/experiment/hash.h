// FNV-1a with a 128-bit state (the FNV authors' parameters): a stable,
// platform-independent digest for a sweep's run ids. Not cryptographic; it
// names runs, it does not guard them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rfpt {

// GCC's and clang's 128-bit integer (__extension__: not ISO C++).
__extension__ typedef unsigned __int128 Uint128;

class Fnv128 {
 public:
  // Adds `bytes` as they are (plain FNV-1a).
  Fnv128& Bytes(std::string_view bytes) {
    for (const char c : bytes) Byte(static_cast<unsigned char>(c));
    return *this;
  }
  // Adds `bytes`, then a 0 byte, so that ("ab", "c") and ("a", "bc") differ.
  Fnv128& Add(std::string_view bytes) {
    Bytes(bytes);
    Byte(0);
    return *this;
  }
  // 32 lowercase hexadecimal digits.
  std::string Hex() const {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out(32, '0');
    Uint128 v = state_;
    for (int i = 31; i >= 0; --i) {
      out[static_cast<size_t>(i)] = kDigits[static_cast<int>(v & 0xF)];
      v >>= 4;
    }
    return out;
  }

 private:
  void Byte(unsigned char b) {
    state_ ^= b;
    state_ *= kPrime;
  }
  // offset basis 0x6c62272e07bb014262b821756295c58d, prime 2^88 + 0x13b.
  static constexpr Uint128 kOffset =
      (static_cast<Uint128>(0x6c62272e07bb0142ull) << 64) |
      0x62b821756295c58dull;
  static constexpr Uint128 kPrime = (static_cast<Uint128>(1) << 88) | 0x13b;
  Uint128 state_ = kOffset;
};

}  // namespace rfpt
