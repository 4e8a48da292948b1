#include "experiment/run_id.h"

#include <charconv>

namespace rfpt {

std::string ShortestFloat(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

RunIdHasher::RunIdHasher(std::string_view scenario_text,
                         std::string_view model_bytes) {
  scenario_part_.Add("rfptbench run v1").Add(scenario_text).Add(model_bytes);
}

std::string RunIdHasher::Id(double duration, std::string_view controller,
                            std::string_view controller_bytes, uint64_t seed,
                            uint64_t replicate) const {
  Fnv128 id = scenario_part_;  // the same stream as hashing it all per run
  id.Add(ShortestFloat(duration)).Add(controller);
  // A built-in adds nothing here, so its ids are those of before plug-ins.
  if (!controller_bytes.empty()) id.Add("library").Add(controller_bytes);
  id.Add(std::to_string(seed)).Add(std::to_string(replicate));
  return id.Hex();
}

std::string RunId(const RunIdentity& run) {
  return RunIdHasher(run.scenario_text, run.model_bytes)
      .Id(run.duration, run.controller, run.controller_bytes, run.seed,
          run.replicate);
}

}  // namespace rfpt
