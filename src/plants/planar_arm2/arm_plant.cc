// The two-link arm of method §8.2: its regressor, Θ_true from the model, and
// its P0.
#include "plants/planar_arm2/arm_plant.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/builtins.h"
#include "control/fixed_size_equations.h"
#include "plant/plant_hooks.h"
#include "plants/planar_arm2/arm_model.h"
#include "plants/state_sampler.h"

namespace rfpt {
namespace {

// Method §8.2: Θ̂_0 = 0.6 Θ_true.
constexpr double kInitialModelFactor = 0.6;

// The physical parameters a scenario's [plant] scale may multiply.
constexpr std::array<const char*, 5> kPhysicalNames = {
    "link1.m", "link2.m", "joint1.damping", "joint2.damping", "g"};

// What a link is, read from the compiled model.
struct LinkProperties {
  double mass;     // [kg]
  double lc;       // distance of its centre of mass from its joint [m]
  double inertia;  // about its centre of mass, around the hinge axis [kg m²]
};

class ArmPlant final : public PlantModel {
 public:
  using Model = ArmModel;

  ArmPlant(MjModelPtr model, const std::filesystem::path& path)
      : PlantModel("planar_arm2", std::move(model), path) {
    BindJoints(2, mjJNT_HINGE, "ghost");
    const mjModel* m = this->model();
    CheckStructure(m);
    const LinkProperties l1 = Link(m, 0), l2 = Link(m, 1);
    const int body2 = m->jnt_bodyid[1];
    const double length1 = m->body_pos[3 * body2 + 0];
    const double g = -m->opt.gravity[2];
    theta_true_.resize(kArmParams);
    theta_true_(kArmA1) = l1.inertia + l1.mass * l1.lc * l1.lc + l2.inertia +
                          l2.mass * (length1 * length1 + l2.lc * l2.lc);
    theta_true_(kArmA2) = l2.mass * length1 * l2.lc;
    theta_true_(kArmA3) = l2.inertia + l2.mass * l2.lc * l2.lc;
    theta_true_(kArmA4) = g * (l1.mass * l1.lc + l2.mass * length1);
    theta_true_(kArmA5) = g * l2.mass * l2.lc;
    theta_true_(kArmA6) = m->dof_damping[dof_adr(0)];
    theta_true_(kArmA7) = m->dof_damping[dof_adr(1)];
    theta_initial_ = kInitialModelFactor * theta_true_;

    axes_ = {{"q1", "rad", "N m"}, {"q2", "rad", "N m"}};
    params_ = {
        {"a1", "a1", "kg m²", true}, {"a2", "a2", "kg m²"},
        {"a3", "a3", "kg m²", true}, {"a4", "a4", "N m"},
        {"a5", "a5", "N m"},         {"a6", "b1", "N m s/rad"},
        {"a7", "b2", "N m s/rad"},
    };
  }

  // The arm has no force beyond MuJoCo's own: its joint damping is the
  // engine's (dof_damping, integrated implicitly by the Euler integrator), and
  // inertia, Coriolis and gravity are its multibody dynamics.
  void AddPassiveForce(mjData*) const override {}

  std::vector<PlantCheckResult> SelfCheck(double duration) const override {
    return {InverseDynamicsCheck(), EnergyCheck(duration)};
  }

  std::unique_ptr<Controller> MakeBuiltin(
      std::string_view name, const ControllerConfig& config) const override {
    return MakeBuiltinFor<Model>(name, config);
  }
  void EvalRegressor(const double* q, const double* qd, const double* v,
                     const double* a, double* y) const override {
    EvalRegressorOf<Model>(q, qd, v, a, y);
  }
  void EvalInertia(const double* q, const double* theta, bool clamp,
                   double* m) const override {
    EvalInertiaOf<Model>(q, theta, clamp, m);
  }

  std::vector<std::string> PhysicalParameters() const override {
    return {kPhysicalNames.begin(), kPhysicalNames.end()};
  }

  std::shared_ptr<const PlantModel> Scaled(
      const ParameterScale& factors) const override;

 private:
  // Method §8.2's arm and nothing else: a term Θ does not hold would make Y
  // wrong without the controllers knowing.
  void CheckStructure(const mjModel* m) const {
    const int body1 = m->jnt_bodyid[0], body2 = m->jnt_bodyid[1];
    if (m->body_parentid[body1] != 0)
      Fail("joint 0 (the shoulder) must move a child of the world body");
    if (m->body_parentid[body2] != body1)
      Fail("joint 1 (the elbow) must move a child of the shoulder's link");
    for (int b = 1; b < m->nbody; ++b) {
      if (b != body1 && b != body2 && m->body_parentid[b] != 0) {
        Fail("body " + std::to_string(b) +
             " hangs from a link; its mass would not be in Θ");
      }
    }
    for (int j = 0; j < 2; ++j) {
      const std::string joint = "joint " + std::to_string(j);
      const double* axis = m->jnt_axis + 3 * j;
      if (axis[0] != 0 || axis[1] != -1 || axis[2] != 0)
        Fail(joint + ": the hinge axis must be 0 -1 0 (method §8.2)");
      const double* pos = m->jnt_pos + 3 * j;
      if (pos[0] != 0 || pos[1] != 0 || pos[2] != 0)
        Fail(joint + ": the hinge must sit at its body's origin");
      const int body = m->jnt_bodyid[j];
      const double* quat = m->body_quat + 4 * body;
      if (quat[0] != 1 || quat[1] != 0 || quat[2] != 0 || quat[3] != 0)
        Fail(joint + ": its body must not be rotated (q = 0 is along +x)");
      const int dof = m->jnt_dofadr[j];
      if (m->dof_armature[dof] != 0) Fail(joint + ": armature must be 0");
      if (m->dof_frictionloss[dof] != 0)
        Fail(joint + ": frictionloss must be 0 (Θ has no dry friction)");
      if (m->jnt_stiffness[j] != 0) Fail(joint + ": stiffness must be 0");
      if (m->jnt_limited[j]) Fail(joint + ": must not be limited");
      if (!(m->dof_damping[dof] >= 0) || !std::isfinite(m->dof_damping[dof]))
        Fail(joint + ": damping must be finite and ≥ 0");
      const int a = actuator(j);
      if (m->actuator_ctrllimited[a] || m->actuator_forcelimited[a])
        Fail("the motor of " + joint +
             " must not be limited (Θ has no torque limit)");
    }
    const double* pos2 = m->body_pos + 3 * body2;
    if (!(pos2[0] > 0) || pos2[2] != 0)
      Fail("the elbow must sit on the first link's +x axis");
    if (m->opt.gravity[0] != 0) Fail("gravity must act along z (method §8.2)");
    if (!std::isfinite(m->opt.gravity[2])) Fail("gravity must be finite");
    if (m->opt.disableflags & mjDSBL_GRAVITY) {
      Fail(
          "<flag gravity=\"disable\"/>: Θ holds the model's gravity (method "
          "§8.2); give gravity=\"0 0 0\" instead");
    }
    if (m->opt.density != 0 || m->opt.viscosity != 0)
      Fail("fluid forces (density, viscosity) must be off");
    if (!(m->opt.disableflags & mjDSBL_CONTACT)) {
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0)
          Fail("contacts must be disabled (<flag contact=\"disable\"/>)");
      }
    }
  }

  LinkProperties Link(const mjModel* m, int j) const {
    const int b = m->jnt_bodyid[j];
    const std::string link = "link " + std::to_string(j + 1);
    LinkProperties l;
    l.mass = m->body_mass[b];
    if (!std::isfinite(l.mass) || l.mass <= 0)
      Fail(link + " has a non-positive or non-finite mass");
    const double* ipos = m->body_ipos + 3 * b;
    if (std::abs(ipos[2]) > 1e-12)
      Fail(link + ": its centre of mass must lie on the link's x axis");
    l.lc = ipos[0];
    // The inertia tensor in the body frame, R diag(I) Rᵀ, around y.
    mjtNum rot[9];
    mju_quat2Mat(rot, m->body_iquat + 4 * b);
    l.inertia = 0;
    for (int k = 0; k < 3; ++k)
      l.inertia += rot[3 + k] * rot[3 + k] * m->body_inertia[3 * b + k];
    if (!(l.inertia > 0)) Fail(link + " has no inertia about the hinge axis");
    return l;
  }

  // Y(q, q̇, q̈) Θ_true against MuJoCo's own inverse dynamics at random states:
  // the oracle is the engine, not a second copy of the formula.
  PlantCheckResult InverseDynamicsCheck() const {
    PlantCheckResult r;
    r.check =
        "max |Y(q, q̇, q̈) Θ_true − τ| / |τ| against MuJoCo's inverse dynamics "
        "(mj_inverse) at random states (P0)";
    r.claim = "Y Θ_true = MuJoCo's inverse dynamics";
    r.quantity = "max |YΘ − τ_inv| / |τ_inv|";
    r.reference = "§8.2";
    r.unit = "";
    r.tolerance = kArmInverseDynamicsTolerance;
    const mjModel* m = model();
    MjDataPtr data = MakeData();
    mjData* d = data.get();
    StateSampler sample(0x5eed0a4d2ULL);
    const ParamVector& theta = theta_true();
    const Model::Theta th = theta;
    for (int n = 0; n < kArmInverseDynamicsStates; ++n) {
      Model::Vec q, qd, qdd;
      for (int i = 0; i < 2; ++i) {
        q(i) = sample.Uniform(-M_PI, M_PI);
        qd(i) = sample.Uniform(-4, 4);
        qdd(i) = sample.Uniform(-20, 20);
      }
      for (int i = 0; i < 2; ++i) {
        d->qpos[qpos_adr(i)] = q(i);
        d->qvel[dof_adr(i)] = qd(i);
        d->qacc[dof_adr(i)] = qdd(i);
      }
      mj_inverse(m, d);
      const Model::Vec tau(d->qfrc_inverse[dof_adr(0)],
                           d->qfrc_inverse[dof_adr(1)]);
      const Model::Vec ours = Model::Y(q, qd, qd, qdd) * th;
      const double scale = std::max(tau.cwiseAbs().maxCoeff(), 1e-6);
      const double rel = (ours - tau).cwiseAbs().maxCoeff() / scale;
      r.steps = n + 1;
      if (!std::isfinite(rel)) {
        r.finite = false;
        return r;
      }
      r.max_error = std::max(r.max_error, rel);
    }
    return r;
  }

  // An open-loop run under a known torque: the energy E = ½ q̇ᵀ M q̇ + V of
  // Θ_true changes by the motors' work less the damping's. The run uses RK4 at
  // the model's h, so that what is measured is the model, not the integrator:
  // under the model's own semi-implicit Euler the balance drifts at first
  // order in h (1.6e-4 of the energy flowed over 20 s at h = 1e-4, 8.0e-5 at
  // h/2), the velocity lag of its Coriolis and damping terms.
  PlantCheckResult EnergyCheck(double duration) const;

  std::shared_ptr<const PlantModel> WithTheta(MjModelPtr copy,
                                              ParameterScale scale) const {
    auto plant = std::make_shared<ArmPlant>(std::move(copy), path());
    plant->scale_ = std::move(scale);
    plant->theta_initial_ = theta_initial_;  // the controllers' model stays
    return plant;
  }
};

PlantCheckResult ArmPlant::EnergyCheck(double duration) const {
  PlantCheckResult r;
  r.check =
      "max |E(t) − E(0) − W_motor(t) + W_damping(t)| over the energy that "
      "flowed, in an open-loop RK4 run under a known torque (P0)";
  r.claim = "the energy balance of an open-loop run holds";
  r.quantity = "max |energy residual| / energy flowed";
  r.reference = "§8.2";
  r.unit = "";
  r.tolerance = kArmEnergyBalanceTolerance;
  MjModelPtr rk4(mj_copyModel(nullptr, model()));
  if (rk4 == nullptr) throw std::runtime_error("mj_copyModel failed");
  rk4->opt.integrator = mjINT_RK4;
  const mjModel* m = rk4.get();
  const double h = m->opt.timestep;
  const long steps = std::lround(duration / h);
  MjDataPtr data(mj_makeData(m));
  if (data == nullptr) throw std::runtime_error("mj_makeData failed");
  mjData* d = data.get();
  PassiveOnlyHooks hooks(*this);
  HookBinding binding(d, &hooks);
  const Model::Theta th = theta_true();
  const Model::Vec b(th(kArmA6), th(kArmA7));
  auto energy = [&th](const Model::Vec& q, const Model::Vec& qd) {
    return 0.5 * qd.dot(Model::Inertia(q, th) * qd) +
           Model::PotentialEnergy(q, th);
  };
  SetState(d, AxisValues(-0.6, 0.9), AxisValues(0.0, 0.0));
  Model::Vec q(-0.6, 0.9), qd = Model::Vec::Zero();
  const double e0 = energy(q, qd);
  double work = 0, flowed = 0, worst = 0;
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h;
    const Model::Vec tau(25.0 * std::sin(1.3 * t), 8.0 * std::cos(2.1 * t));
    SetControl(d, AxisValues(tau(0), tau(1)));
    mj_step(m, d);
    const Model::Vec q1(d->qpos[qpos_adr(0)], d->qpos[qpos_adr(1)]);
    const Model::Vec qd1(d->qvel[dof_adr(0)], d->qvel[dof_adr(1)]);
    // The torque is held over the step; the trapezoid rule for the rest.
    const double motor = h * tau.dot(0.5 * (qd + qd1));
    const double damping =
        0.5 * h * (qd.dot(b.cwiseProduct(qd)) + qd1.dot(b.cwiseProduct(qd1)));
    work += motor - damping;
    flowed += std::abs(motor) + damping;
    q = q1;
    qd = qd1;
    const double residual = energy(q, qd) - e0 - work;
    r.steps = n + 1;
    if (!std::isfinite(residual)) {
      r.finite = false;
      r.at_time = t + h;
      return r;
    }
    if (std::abs(residual) > worst) {
      worst = std::abs(residual);
      r.at_time = t + h;
    }
  }
  r.max_error = flowed > 0 ? worst / flowed : 0;
  return r;
}

std::shared_ptr<const PlantModel> ArmPlant::Scaled(
    const ParameterScale& factors) const {
  MjModelPtr copy(mj_copyModel(nullptr, model()));
  if (copy == nullptr) throw std::runtime_error("mj_copyModel failed");
  mjModel* m = copy.get();
  ParameterScale scale = this->scale();
  bool mass_changed = false;
  for (const auto& [name, factor] : factors) {
    const int index = ScaleIndex(name, factor);
    if (index < 2) {
      // A link of the same shape and another density: mass and inertia.
      ScaleBodyMass(m, m->jnt_bodyid[index], factor);
      mass_changed = true;
    } else if (index < 4) {
      m->dof_damping[m->jnt_dofadr[index - 2]] *= factor;
    } else {
      for (int k = 0; k < 3; ++k) m->opt.gravity[k] *= factor;
    }
    auto [it, inserted] = scale.emplace(name, factor);
    if (!inserted) it->second *= factor;
  }
  if (mass_changed) {
    MjDataPtr data(mj_makeData(m));
    mj_setConst(m, data.get());
  }
  return WithTheta(std::move(copy), std::move(scale));
}

}  // namespace

std::shared_ptr<const PlantModel> LoadArmPlant(
    MjModelPtr model, const std::filesystem::path& path) {
  return std::make_shared<ArmPlant>(std::move(model), path);
}

}  // namespace rfpt
