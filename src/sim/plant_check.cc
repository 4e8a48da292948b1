#include "sim/plant_check.h"

#include <cmath>

#include "sim/eq1_integrator.h"
#include "sim/plant_hooks.h"

namespace rfpt {
namespace {

Vec2 CheckForce(double t) {
  return Vec2(50 * std::sin(2 * t), -30 * std::cos(3 * t));
}

}  // namespace

PlantCheckResult RunPlantCheck(const PlantModel& plant, double duration) {
  const mjModel* m = plant.model();
  const double h = m->opt.timestep;
  const long steps = std::lround(duration / h);
  MjDataPtr data = plant.MakeData();
  mjData* d = data.get();
  PassivePlantHooks hooks(plant);
  HookBinding binding(d, &hooks);

  const Vec2 q0(0.5, -0.3);
  SetJointState(plant, d, q0, Vec2::Zero());
  Eq1State oracle{q0, Vec2::Zero()};
  const VdpParams spec_params = VdpParams::FromTheta(TrueTheta());

  PlantCheckResult result;
  result.steps = steps;
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h;
    const Vec2 force = CheckForce(t);
    SetControl(plant, d, force);
    mj_step(m, d);
    Eq1EulerStep(spec_params, h, force, oracle);
    const Vec2 q = JointPositions(plant, d);
    const double dq = (q - oracle.q).cwiseAbs().maxCoeff();
    if (!std::isfinite(dq)) {
      result.finite = false;
      result.at_time = t + h;
      return result;
    }
    if (dq > result.max_abs_dq) {
      result.max_abs_dq = dq;
      result.at_time = t + h;
    }
  }
  return result;
}

}  // namespace rfpt
