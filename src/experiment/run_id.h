// One run's identity (method §10): a stable hash of everything that
// determines its numbers, the one scheme `sweep`, `tune` and anything later
// store runs under. A run is a pure function of
//   the scenario's TOML after every override (ResolvedScenarioText: what the
//     file means, not how it is written; a scenario given by path is that
//     file), the model file's bytes, the duration, the controller's name
//     (and for a plug-in, its library's bytes: method §12), the seed and the
//     replicate,
// so equal ids mean equal numbers, and a change to any of them is a new run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "experiment/hash.h"

namespace rfpt {

// The scenario's part of the hash (its resolved text and model bytes) is
// computed once for the many runs of one cell; Id adds each run's own part.
class RunIdHasher {
 public:
  RunIdHasher(std::string_view scenario_text, std::string_view model_bytes);
  // 32 hexadecimal digits.
  std::string Id(double duration, std::string_view controller, uint64_t seed,
                 uint64_t replicate) const;

 private:
  Fnv128 scenario_part_;
};

}  // namespace rfpt
