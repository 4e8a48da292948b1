#include "sim/scenario.h"

#include <cmath>
#include <stdexcept>

namespace rfpt {

GainValues Scenario::GainsFor(std::string_view controller) const {
  static const GainOverrides kNone;
  const auto it = controller_gains.find(controller);
  return ResolveGains(ControllerNamed(controller), gains,
                      it == controller_gains.end() ? kNone : it->second);
}

long Scenario::cycles() const {
  return std::lround(duration / plant->timestep());
}

Scenario BuiltinScenario(bool disturbed,
                         std::shared_ptr<const PlantModel> plant) {
  if (plant->type_name() != "coupled_vdp") {
    throw std::invalid_argument(
        "the built-in scenarios are for the coupled_vdp plant, not " +
        plant->type_name());
  }
  Scenario s;
  s.name = disturbed ? "disturbed" : "nominal";
  s.description =
      disturbed
          ? "method §3 trajectory with method §4's disturbance for 4 ≤ t < 8 s"
          : "method §3 trajectory, no disturbance";
  // q1N = sin t + 0.3 sin 2.3t,  q2N = 0.8 cos 1.7t + 0.2 sin 3.1t
  s.nominal.axis = {SineSum{{{1.0, 1.0, 0.0, false}, {0.3, 2.3, 0.0, false}}},
                    SineSum{{{0.8, 1.7, 0.0, true}, {0.2, 3.1, 0.0, false}}}};
  s.disturbance.enabled = disturbed;
  s.disturbance.start = 4.0;
  s.disturbance.end = 8.0;
  // Fd1 = 30 w sin 3t,  Fd2 = −40 w cos 2t
  s.disturbance.force = {SineSum{{{30.0, 3.0, 0.0, false}}},
                         SineSum{{{-40.0, 2.0, 0.0, true}}}};
  s.theta0 = plant->theta_initial();
  s.plant = std::move(plant);
  return s;
}

}  // namespace rfpt
