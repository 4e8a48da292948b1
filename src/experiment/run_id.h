// One run's identity (method §10): a stable hash of everything that
// determines its numbers, the one scheme `sweep`, `tune` and anything later
// store runs under. A run is a pure function of
//   the scenario's TOML after every override (ResolvedScenarioText: what the
//     file means, not how it is written; a scenario given by path is that
//     file), the model file's bytes, the duration, the controller's identity
//     (its name; a controller from a library adds that library's bytes), the
//     seed and the replicate,
// so equal ids mean equal numbers, and a change to any of them is a new run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "experiment/hash.h"

namespace rfpt {

struct RunIdentity {
  std::string scenario_text;     // ResolvedScenarioText(file, overrides)
  std::string model_bytes;       // the model file as read
  double duration = 0;           // [s]
  std::string controller;        // the controller's name
  std::string controller_bytes;  // a plug-in library's bytes; empty built in
  uint64_t seed = 0;
  uint64_t replicate = 0;
};

// The scenario's part of the hash, computed once for the many runs of one
// cell (every controller and replicate of it).
class RunIdHasher {
 public:
  RunIdHasher(std::string_view scenario_text, std::string_view model_bytes);
  // 32 hexadecimal digits.
  std::string Id(double duration, std::string_view controller,
                 std::string_view controller_bytes, uint64_t seed,
                 uint64_t replicate) const;

 private:
  Fnv128 scenario_part_;
};

std::string RunId(const RunIdentity& run);

}  // namespace rfpt
