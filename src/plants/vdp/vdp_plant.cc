// The MuJoCo plant of eq. 1 for N oscillators (coupled_vdp, vdp_chain3).
#include "plants/vdp/vdp_plant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "control/builtins.h"
#include "control/fixed_size_equations.h"
#include "plant/plant_hooks.h"
#include "plants/vdp/vdp_model.h"

namespace rfpt {
namespace {

constexpr std::array<const char*, 5> kNumericSuffixes = {
    "damping_mu", "limit_cycle_c", "stiffness_k", "cubic_stiffness_beta",
    "quintic_stiffness_lambda"};
// The physical parameters of one oscillator, in method §1's columns: the mass,
// then the quantities of kNumericSuffixes.
constexpr std::array<const char*, 6> kPhysicalNames = {"m", "mu",   "c",
                                                       "k", "beta", "lambda"};

// Method §1's column `c` of an oscillator (0 = m, 1 = μ, … as kPhysicalNames).
double& Column(Eq1Oscillator& o, int c) {
  double* const columns[] = {&o.m, &o.mu, &o.c, &o.k, &o.beta, &o.lambda};
  return *columns[c];
}

template <int N>
class VdpPlant final : public PlantModel {
 public:
  using Model = VdpModel<N>;

  VdpPlant(std::string type_name, VdpReference reference, MjModelPtr model,
           const std::filesystem::path& path)
      : PlantModel(std::move(type_name), std::move(model), path),
        reference_(std::move(reference)) {
    BindJoints(N, mjJNT_SLIDE, "ghost");
    const mjModel* m = this->model();
    for (int i = 0; i < N; ++i) RejectUnmodelledTerms(m, i);
    const std::string n = std::to_string(N);
    theta_true_.resize(Model::kParams);
    theta_initial_.resize(Model::kParams);
    for (int i = 0; i < N; ++i) {
      const std::string osc = "osc" + std::to_string(i + 1);
      const std::string k = std::to_string(i + 1);
      axes_.push_back({"q" + k, "m", "N"});
      const double mass = m->body_mass[m->jnt_bodyid[i]];
      if (!std::isfinite(mass) || mass <= 0) {
        Fail("oscillator " + k + " has a non-positive or non-finite mass (" +
             std::to_string(mass) + " kg)");
      }
      typename Model::Oscillator& o = oscillators_[i];
      o.mu = ReadNumeric(osc + "_" + kNumericSuffixes[0]);
      o.c = ReadNumeric(osc + "_" + kNumericSuffixes[1]);
      o.k = ReadNumeric(osc + "_" + kNumericSuffixes[2]);
      o.beta = ReadNumeric(osc + "_" + kNumericSuffixes[3]);
      o.lambda = ReadNumeric(osc + "_" + kNumericSuffixes[4]);
      // Θ of eq. 2, block i: [m, μ, μ·c, k, β, λ].
      const double block[kVdpParamsPerAxis] = {mass, o.mu,   o.mu * o.c,
                                               o.k,  o.beta, o.lambda};
      const Eq1Oscillator& init = reference_.initial[i];
      const double init_block[kVdpParamsPerAxis] = {
          init.m, init.mu, init.mu * init.c, init.k, init.beta, init.lambda};
      for (int c = 0; c < kVdpParamsPerAxis; ++c) {
        theta_true_(i * kVdpParamsPerAxis + c) = block[c];
        theta_initial_(i * kVdpParamsPerAxis + c) = init_block[c];
      }
      params_.push_back({osc + ".m", "m" + k, "kg", true});
      params_.push_back({osc + ".mu", "mu" + k, "N s/m³"});
      params_.push_back({osc + ".mu_c", "muc" + k, "N s/m"});
      params_.push_back({osc + ".k", "k" + k, "N/m"});
      params_.push_back({osc + ".beta", "beta" + k, "N/m³"});
      params_.push_back({osc + ".lambda", "lambda" + k, "N/m⁵"});
    }
  }

  void AddPassiveForce(mjData* d) const override {
    typename Model::Vec q, qd;
    for (int i = 0; i < N; ++i) {
      q(i) = d->qpos[qpos_adr(i)];
      qd(i) = d->qvel[dof_adr(i)];
    }
    const typename Model::Vec f = Model::NonInertialForce(oscillators_, q, qd);
    for (int i = 0; i < N; ++i) d->qfrc_passive[dof_adr(i)] -= f(i);
  }

  std::vector<PlantCheckResult> SelfCheck(double duration) const override {
    return {Eq1Check(duration)};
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
    std::vector<std::string> names;
    for (int i = 0; i < N; ++i) {
      for (const char* p : kPhysicalNames)
        names.push_back("osc" + std::to_string(i + 1) + "." + p);
    }
    return names;
  }

  std::shared_ptr<const PlantModel> Scaled(
      const ParameterScale& factors) const override;

 private:
  // Eq. 1 has no joint damping, stiffness, armature, limits, gear other than 1
  // or gravity along a rail; a model with them would be another plant.
  void RejectUnmodelledTerms(const mjModel* m, int j) const {
    const std::string joint = "joint " + std::to_string(j);
    const int dof = m->jnt_dofadr[j];
    if (m->dof_damping[dof] != 0)
      Fail(joint + ": damping must be 0 (eq. 1 has none)");
    if (m->dof_armature[dof] != 0)
      Fail(joint + ": armature must be 0 (eq. 1 has none)");
    if (m->jnt_stiffness[j] != 0)
      Fail(joint + ": stiffness must be 0 (the stiffness is eq. 1's k)");
    if (m->jnt_limited[j])
      Fail(joint + ": must not be limited (eq. 1 has no limits)");
    const int a = actuator(j);
    if (m->actuator_ctrllimited[a])
      Fail("the motor of " + joint +
           " must not be ctrllimited (eq. 1 has no force limit)");
    if (m->actuator_forcelimited[a])
      Fail("the motor of " + joint +
           " must not be forcelimited (eq. 1 has no force limit)");
    // The slide axis in world coordinates: gravity along it is a force eq. 1
    // does not contain.
    double g_along = 0;
    for (int k = 0; k < 3; ++k)
      g_along += m->opt.gravity[k] * m->jnt_axis[3 * j + k];
    if (g_along != 0)
      Fail(joint +
           ": gravity acts along the slide axis (eq. 1 has no gravity)");
  }

  PlantCheckResult Eq1Check(double duration) const;

  VdpReference reference_;  // its truth scaled as the model, for P0
  std::array<typename Model::Oscillator, N> oscillators_{};
};

// The model file's numbers are multiplied in a copy of the compiled model, and
// the plant is built from that copy as from a file, so Θ_true, the passive hook
// and the engine's mass all come from one place as before; the P0 oracle's
// table is scaled alike.
template <int N>
std::shared_ptr<const PlantModel> VdpPlant<N>::Scaled(
    const ParameterScale& factors) const {
  MjModelPtr copy(mj_copyModel(nullptr, model()));
  if (copy == nullptr) throw std::runtime_error("mj_copyModel failed");
  mjModel* m = copy.get();
  VdpReference reference = reference_;
  ParameterScale scale = this->scale();
  bool mass_changed = false;
  for (const auto& [name, factor] : factors) {
    const int index = ScaleIndex(name, factor);
    const int axis = index / 6, column = index % 6;
    if (column == 0) {
      ScaleBodyMass(m, m->jnt_bodyid[axis], factor);
      mass_changed = true;
    } else {
      const std::string numeric =
          "osc" + std::to_string(axis + 1) + "_" + kNumericSuffixes[column - 1];
      const int id = mj_name2id(m, mjOBJ_NUMERIC, numeric.c_str());
      m->numeric_data[m->numeric_adr[id]] *= factor;
    }
    Column(reference.truth[axis], column) *= factor;
    auto [it, inserted] = scale.emplace(name, factor);
    if (!inserted) it->second *= factor;
  }
  if (mass_changed) {
    // The constants MuJoCo derives from the masses at compile time.
    MjDataPtr data(mj_makeData(m));
    mj_setConst(m, data.get());
  }
  auto plant = std::make_shared<VdpPlant<N>>(type_name(), std::move(reference),
                                             std::move(copy), path());
  plant->scale_ = std::move(scale);
  return plant;
}

// P0: MuJoCo against the independent Euler integration of eq. 1 under the
// same open-loop force, from rest at the reference's q0. The oracle uses the
// method's table, not the model's numerics, so the check covers the model
// file as well as the passive hook.
template <int N>
PlantCheckResult VdpPlant<N>::Eq1Check(double duration) const {
  PlantCheckResult result;
  result.check =
      "max |q_mujoco − q_eq1| over an open-loop run against an independent "
      "integration of eq. 1 with the method's table (P0)";
  result.claim = "MuJoCo plant = independent integration of eq. 1";
  result.quantity = "max |Δq|";
  result.reference = "eq. 1";
  result.unit = "m";
  result.tolerance = kVdpPlantCheckTolerance;
  const mjModel* m = model();
  const double h = m->opt.timestep;
  const long steps = std::lround(duration / h);
  MjDataPtr data = MakeData();
  mjData* d = data.get();
  PassiveOnlyHooks hooks(*this);
  HookBinding binding(d, &hooks);

  AxisVector q0(N);
  for (int i = 0; i < N; ++i) q0(i) = reference_.check_q0[i];
  SetState(d, q0, AxisVector::Zero(N));
  Eq1State oracle{reference_.check_q0, std::vector<double>(N, 0.0)};
  std::vector<double> force(N);
  AxisVector force_vec(N);
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h;
    for (int i = 0; i < N; ++i) {
      const VdpReference::Force& f = reference_.check_force[i];
      force[i] = f.amplitude *
                 (f.cosine ? std::cos(f.omega * t) : std::sin(f.omega * t));
      force_vec(i) = force[i];
    }
    SetControl(d, force_vec);
    mj_step(m, d);
    Eq1EulerStep(reference_.truth, h, force, oracle);
    double dq = 0;
    for (int i = 0; i < N; ++i) {
      dq = std::max(dq, std::abs(d->qpos[qpos_adr(i)] - oracle.q[i]));
      if (!std::isfinite(d->qpos[qpos_adr(i)]) || !std::isfinite(oracle.q[i])) {
        result.finite = false;
      }
    }
    result.steps = n + 1;
    if (!result.finite) {
      result.at_time = t + h;
      return result;
    }
    if (dq > result.max_error) {
      result.max_error = dq;
      result.at_time = t + h;
    }
  }
  return result;
}

}  // namespace

const VdpReference& CoupledVdpReference() {
  // Method §1's table.
  static const VdpReference r{
      {{10, 1, 3, 100, 1, 2}, {15, 2, 3, 120, 2, 3}},
      {{5, 2, 3.5, 110, 0.9, 1.5}, {5, 2, 3.5, 110, 3, 4}},
      {0.5, -0.3},
      {{50, 2, false}, {-30, 3, true}},
  };
  return r;
}

const VdpReference& VdpChain3Reference() {
  // Method §8.1: oscillators 1 and 2 as in §1, oscillator 3 added.
  static const VdpReference r{
      {{10, 1, 3, 100, 1, 2},
       {15, 2, 3, 120, 2, 3},
       {12, 1.5, 3, 90, 1.5, 2.5}},
      {{5, 2, 3.5, 110, 0.9, 1.5},
       {5, 2, 3.5, 110, 3, 4},
       {6, 2, 3.5, 100, 1, 2}},
      {0.5, -0.3, 0.2},
      {{50, 2, false}, {-30, 3, true}, {40, 1.5, false}},
  };
  return r;
}

std::shared_ptr<const PlantModel> LoadVdpPlant(
    std::string type_name, int n, const VdpReference& reference,
    MjModelPtr model, const std::filesystem::path& path) {
  switch (n) {
    case 2:
      return std::make_shared<VdpPlant<2>>(std::move(type_name), reference,
                                           std::move(model), path);
    case 3:
      return std::make_shared<VdpPlant<3>>(std::move(type_name), reference,
                                           std::move(model), path);
    default:
      throw ModelError(path.string() + ": no van der Pol plant of " +
                       std::to_string(n) + " oscillators is built in");
  }
}

}  // namespace rfpt
