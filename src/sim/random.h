// Random streams for the stochastic models of method §9: one PCG64 stream
// (pcg-cpp's pcg64, Debian's libpcg-cpp-dev) per stochastic element, keyed by
// (scenario seed, replicate, element name), so that a run is a pure function
// of its scenario, seed and replicate — the same on any thread, shard or
// machine — and every controller of a cell sees the same noise.
//
// Gaussian samples: the Box–Muller transform, both outputs used in turn, from
// uniforms u = (x >> 11) · 2⁻⁵³ of the 64-bit outputs x (u₁ taken as 1 − u so
// that log never sees 0).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <pcg_random.hpp>
#include <string_view>

namespace rfpt {

class RandomStream {
 public:
  RandomStream(uint64_t seed, uint64_t replicate, std::string_view element)
      : engine_(StateOf(seed, replicate), StreamOf(element)) {}

  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Standard normal.
  double Gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  // SplitMix64's finaliser: nearby seeds and replicates give unrelated states.
  static uint64_t Mix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  }
  static pcg64::state_type StateOf(uint64_t seed, uint64_t replicate) {
    const uint64_t hi = Mix(seed), lo = Mix(hi ^ Mix(replicate + 1));
    return (static_cast<pcg64::state_type>(hi) << 64) | lo;
  }
  // FNV-1a of the element's name selects the stream (PCG's increment).
  static pcg64::state_type StreamOf(std::string_view element) {
    uint64_t h = 0xCBF29CE484222325ull;
    for (char c : element) {
      h ^= static_cast<unsigned char>(c);
      h *= 0x100000001B3ull;
    }
    return h;
  }

  pcg64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace rfpt
