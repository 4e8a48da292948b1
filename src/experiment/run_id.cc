// One run's identity: the stable hash of what determines its numbers.
#include "experiment/run_id.h"

#include "util/format.h"

namespace rfpt {

RunIdHasher::RunIdHasher(std::string_view scenario_text,
                         std::string_view model_bytes) {
  scenario_part_.Add("rfptbench run v1").Add(scenario_text).Add(model_bytes);
}

std::string RunIdHasher::Id(double duration, std::string_view controller,
                            std::string_view controller_bytes, uint64_t seed,
                            uint64_t replicate) const {
  Fnv128 id = scenario_part_;  // the same stream as hashing it all per run
  id.Add(FloatToml(duration)).Add(controller);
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
