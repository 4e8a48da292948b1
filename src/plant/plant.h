// The Plant interface: what every layer above the plant equations needs to know
// about a plant (method §8).
//
// A plant is an MJCF file with N joints and one motor per joint, P true
// parameters stated once in that file, a regressor Y(q, q̇, v, a) linear in Θ
// (the controllers use only Y, see control/plant_equations.h), the non-inertial
// forces the engine does not model itself (the mjcb_passive hook), and an
// independent check of itself (its P0). One immutable PlantModel is shared by
// every episode on the plant (one mjData each).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/plant_equations.h"
#include "core/axes.h"
#include "plant/mujoco_util.h"

namespace rfpt {

// Method §9's plant mismatch: factors on named physical parameters of the
// true plant ("osc1.k" = 1.2), keyed by PlantModel::PhysicalParameters().
using ParameterScale = std::map<std::string, double, std::less<>>;

// One entry of Θ.
struct ParameterInfo {
  std::string key;     // its scenario key under [initial_model], e.g. "osc1.m"
  std::string symbol;  // short name for trace columns and tables, e.g. "m1"
  std::string unit;    // SI unit, e.g. "kg"
  bool positive = false;  // must be > 0 in any model (a mass or an inertia)
};

// One axis (joint) of the plant.
struct AxisInfo {
  std::string name;        // "q1", "q2", …: the key of its nominal trajectory
  std::string unit;        // "m" (slide) or "rad" (hinge)
  std::string force_unit;  // "N" or "N m"
};

// The outcome of a plant's own independent check (its P0, method §7 and §8).
struct PlantCheckResult {
  std::string check;      // what was compared, in words
  std::string claim;      // the same as a short claim, for tables
  std::string quantity;   // what max_error measures, e.g. "max |Δq|"
  std::string reference;  // where the method states it, e.g. "eq. 1"
  std::string unit;       // unit of max_error
  double max_error = 0;   // the largest deviation found
  double tolerance = 0;   // the allowed one
  double at_time = 0;     // simulated time of the maximum [s], if a run
  long steps = 0;         // steps or samples compared
  bool finite = true;     // false when the comparison met a non-finite value
  bool pass() const { return finite && steps > 0 && max_error <= tolerance; }
};

inline bool AllPass(std::span<const PlantCheckResult> parts) {
  for (const PlantCheckResult& r : parts) {
    if (!r.pass()) return false;
  }
  return !parts.empty();
}

class PlantModel : public PlantEquations {
 public:
  virtual ~PlantModel() = default;
  PlantModel(const PlantModel&) = delete;
  PlantModel& operator=(const PlantModel&) = delete;

  // The registry name of the plant type, e.g. "coupled_vdp".
  const std::string& type_name() const { return type_name_; }
  const std::filesystem::path& path() const { return path_; }
  const mjModel* model() const { return model_.get(); }
  double timestep() const { return model_->opt.timestep; }

  int dof() const { return static_cast<int>(axes_.size()); }           // N
  int num_params() const { return static_cast<int>(params_.size()); }  // P
  std::span<const AxisInfo> axes() const { return axes_; }
  std::span<const ParameterInfo> parameters() const { return params_; }
  // Θ_true, read from the model file.
  const ParamVector& theta_true() const { return theta_true_; }
  // The plant's default initial model Θ̂_0 (a scenario may override it).
  const ParamVector& theta_initial() const { return theta_initial_; }

  // Addresses of axis i's joint in qpos / qvel and of its motor in ctrl (−1
  // in a model without actuators, see generalised_forces()).
  int qpos_adr(int i) const { return qpos_adr_[i]; }
  int dof_adr(int i) const { return dof_adr_[i]; }
  int actuator(int i) const { return actuator_[i]; }
  // A generic model without actuators (method §13): the controller's force
  // is a generalised force on each dof. SetControl then adds it to
  // qfrc_passive, which MuJoCo computes afresh in every forward pass before
  // it calls mjcb_control and adds to the others before the acceleration:
  // exact once per mjcb_control call, as the episode makes it.
  bool generalised_forces() const { return generalised_forces_; }
  // Index into mocap_pos of axis i's nominal-trajectory ghost, or -1.
  int ghost_mocap(int i) const { return ghost_mocap_[i]; }

  // A fresh mjData at the model's reference state.
  MjDataPtr MakeData() const;

  // The body of the mjcb_passive hook: adds the forces of the plant's
  // equations that MuJoCo does not model itself to d->qfrc_passive.
  virtual void AddPassiveForce(mjData* d) const = 0;
  // The plant's own checks against oracles that share no code with its
  // regressor or its passive hook (P0); runs last `duration` simulated
  // seconds. P0 passes when every part passes (AllPass).
  virtual std::vector<PlantCheckResult> SelfCheck(double duration) const = 0;
  // Facts about the plant its check reports beside P0, one line each (the
  // generic plant's "identifiable: r of P"); none by default.
  virtual std::vector<std::string> Notes() const { return {}; }
  // PlantEquations: N, P and the names from axes() and parameters(); the
  // regressor, the inertia and the built-in controllers come from each
  // plant's fixed-size equations.
  int axis_count() const final { return dof(); }
  int param_count() const final { return num_params(); }
  std::string_view axis_name(int i) const final { return axes_[i].name; }
  std::string_view param_name(int j) const final { return params_[j].key; }

  // The physical parameters of the model file a scenario's [plant] scale may
  // multiply, e.g. "osc1.m", "osc1.c" (Θ may hold products of them, as μ·c).
  virtual std::vector<std::string> PhysicalParameters() const = 0;
  // A copy of this plant whose true parameters are multiplied by `factors`
  // (method §9's mismatch); its Θ_true, passive forces and P0 oracle follow,
  // its initial model does not. Throws std::invalid_argument for a name not
  // in PhysicalParameters() or a factor that is not finite and > 0.
  virtual std::shared_ptr<const PlantModel> Scaled(
      const ParameterScale& factors) const = 0;
  // The factors this plant carries relative to its model file (empty: none).
  const ParameterScale& scale() const { return scale_; }

  // State accessors in axis order; the Read… forms fill `out`, whose size
  // they set to dof() (the control cycle's path: no temporary to copy).
  AxisVector Positions(const mjData* d) const;
  AxisVector Velocities(const mjData* d) const;
  AxisVector Accelerations(const mjData* d) const;
  // (Inline: they run several times a cycle.)
  void ReadPositions(const mjData* d, AxisVector& out) const {
    Gather(d->qpos, qpos_adr_, out);
  }
  void ReadVelocities(const mjData* d, AxisVector& out) const {
    Gather(d->qvel, dof_adr_, out);
  }
  void ReadAccelerations(const mjData* d, AxisVector& out) const {
    Gather(d->qacc, dof_adr_, out);
  }
  void SetState(mjData* d, const AxisVector& q, const AxisVector& qd) const;
  // The controller's force: each motor's ctrl, or (generalised_forces())
  // added to qfrc_passive, which only mjcb_control may do.
  void SetControl(mjData* d, const AxisVector& force) const {
    if (generalised_forces_) {
      AddScattered(force, dof_adr_, d->qfrc_passive);
    } else {
      Scatter(force, actuator_, d->ctrl);
    }
  }
  void SetAppliedForce(mjData* d, const AxisVector& force) const {
    Scatter(force, dof_adr_, d->qfrc_applied);
  }

 protected:
  // Takes the compiled model; the subclass then calls BindJoints and fills
  // the parameter tables.
  PlantModel(std::string type_name, MjModelPtr model,
             std::filesystem::path path);
  [[noreturn]] void Fail(const std::string& problem) const;
  // Checks that the model has exactly `n` joints of `joint_type`, each with
  // one gear-1 motor, and records the addresses; the ghost of axis i is the
  // mocap body named `ghost_prefix` + (i + 1), when present.
  void BindJoints(int n, int joint_type, const std::string& ghost_prefix);
  // The same for every dof of a model of hinge and slide joints, in dof
  // order (method §13), each with the one gear-1 motor that drives it, or
  // none at all in a model without actuators (generalised_forces()).
  void BindDofs(const std::string& ghost_prefix);
  // A <custom><numeric> entry holding exactly one finite value.
  double ReadNumeric(const std::string& name) const;
  // For Scaled: the index of `name` in PhysicalParameters(); throws
  // std::invalid_argument for an unknown name or a factor that is not finite
  // and > 0.
  int ScaleIndex(const std::string& name, double factor) const;
  // For Scaled: multiplies a body's mass and inertia in `m` (the same shape of
  // another density); the caller then runs mj_setConst once.
  static void ScaleBodyMass(mjModel* m, int body, double factor);

  std::vector<AxisInfo> axes_;
  std::vector<ParameterInfo> params_;
  ParamVector theta_true_;
  ParamVector theta_initial_;
  ParameterScale scale_;

 private:
  std::string type_name_;
  MjModelPtr model_;
  std::filesystem::path path_;
  // out(i) = from[address[i]], and the reverse; on raw pointers and a count
  // read once, so that no store can make the compiler re-read them.
  static void Gather(const mjtNum* from, const std::vector<int>& address,
                     AxisVector& out) {
    const int n = static_cast<int>(address.size());
    out.resize(n);
    const int* adr = address.data();
    double* to = out.data();
    for (int i = 0; i < n; ++i) to[i] = from[adr[i]];
  }
  static void Scatter(const AxisVector& values, const std::vector<int>& address,
                      mjtNum* to) {
    const int n = static_cast<int>(address.size());
    const int* adr = address.data();
    const double* from = values.data();
    for (int i = 0; i < n; ++i) to[adr[i]] = from[i];
  }
  static void AddScattered(const AxisVector& values,
                           const std::vector<int>& address, mjtNum* to) {
    const int n = static_cast<int>(address.size());
    const int* adr = address.data();
    const double* from = values.data();
    for (int i = 0; i < n; ++i) to[adr[i]] += from[i];
  }

  std::vector<int> qpos_adr_, dof_adr_, actuator_, ghost_mocap_;
  bool generalised_forces_ = false;
};

}  // namespace rfpt
