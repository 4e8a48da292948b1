// The error of every input file of ours (scenario, --set, sweep, tuned gains)
// that cannot be used.
#pragma once

#include <stdexcept>

namespace rfpt {

// A file that cannot be used. The message names the file, the key and, where
// the parser knows it, the line: "scenarios/x.toml:12: gains.rfpt_Kc: expected
// a number".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rfpt
