#include "sim/scenario.h"

#include "plant/vdp_params.h"

namespace rfpt {

Scenario BuiltinScenario(bool disturbed, const std::filesystem::path& model) {
  Scenario s;
  s.name = disturbed ? "disturbed" : "nominal";
  s.description =
      disturbed
          ? "SPEC §3 trajectory with SPEC §4's disturbance for 4 ≤ t < 8 s"
          : "SPEC §3 trajectory, no disturbance";
  s.model = model;
  // q1N = sin t + 0.3 sin 2.3t,  q2N = 0.8 cos 1.7t + 0.2 sin 3.1t
  s.nominal.axis[0].terms = {{1.0, 1.0, 0.0, false}, {0.3, 2.3, 0.0, false}};
  s.nominal.axis[1].terms = {{0.8, 1.7, 0.0, true}, {0.2, 3.1, 0.0, false}};
  s.disturbance.enabled = disturbed;
  s.disturbance.start = 4.0;
  s.disturbance.end = 8.0;
  // Fd1 = 30 w sin 3t,  Fd2 = −40 w cos 2t
  s.disturbance.force[0].terms = {{30.0, 3.0, 0.0, false}};
  s.disturbance.force[1].terms = {{-40.0, 2.0, 0.0, true}};
  s.theta0 = InitialModelTheta();
  return s;
}

}  // namespace rfpt
