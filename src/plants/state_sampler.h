// A fixed-seed generator of the random states a plant's P0 checks its
// equations at: splitmix64, so the states are the same on every platform
// (<random>'s distributions are not).
#pragma once

#include <cstdint>

namespace rfpt {

class StateSampler {
 public:
  explicit StateSampler(uint64_t seed) : state_(seed) {}

  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    state_ += 0x9e3779b97f4a7c15ULL;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  uint64_t state_;
};

}  // namespace rfpt
