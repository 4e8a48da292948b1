// One run's identity: the stable hash of what determines its numbers.
#include "experiment/run_id.h"

#include "control/registry.h"
#include "util/format.h"

namespace rfpt {

RunIdHasher::RunIdHasher(std::string_view scenario_text,
                         std::string_view model_bytes) {
  scenario_part_.Add("rfptbench run v1").Add(scenario_text).Add(model_bytes);
}

std::string RunIdHasher::Id(double duration, std::string_view controller,
                            uint64_t seed, uint64_t replicate) const {
  Fnv128 id = scenario_part_;  // the same stream as hashing it all per run
  id.Add(FloatToml(duration)).Add(controller);
  id.Add(std::to_string(seed)).Add(std::to_string(replicate));
  // A plug-in's runs are also identified by its library's bytes (method
  // §12): a rebuilt plug-in never resumes stale runs. A built-in adds
  // nothing, so its ids are those of every earlier version.
  if (const ControllerDefinition* def = FindController(controller);
      def != nullptr && !def->identity.empty()) {
    id.Add("plug-in").Add(def->identity);
  }
  return id.Hex();
}

}  // namespace rfpt
