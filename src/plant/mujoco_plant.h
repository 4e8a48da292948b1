// The MuJoCo plant of eq. 1: an MJCF model plus the parameters read once from
// its numerics.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "plant/vdp_params.h"

namespace rfpt {

// A model file that cannot be used; the message names the file and the problem.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Names of the <custom><numeric> entries holding eq. 1's parameters; `i` is 1
// or 2. The masses are the bodies' own inertial masses, so the file states each
// once.
std::string NumericName(int oscillator, const char* what);
inline constexpr std::array<const char*, 5> kNumericSuffixes = {
    "damping_mu", "limit_cycle_c", "stiffness_k", "cubic_stiffness_beta",
    "quintic_stiffness_lambda"};

// An immutable, shareable plant: one mjModel read by many episodes (one mjData
// each).
class PlantModel {
 public:
  // Loads and checks an MJCF file; throws ModelError naming `path` and the
  // problem.
  static std::shared_ptr<const PlantModel> Load(
      const std::filesystem::path& path);

  const mjModel* model() const { return model_.get(); }
  const VdpParams& params() const { return params_; }
  const std::filesystem::path& path() const { return path_; }

  // Addresses of oscillator i's joint in qpos / qvel and of its motor in ctrl.
  int qpos_adr(int i) const { return qpos_adr_[i]; }
  int dof_adr(int i) const { return dof_adr_[i]; }
  int actuator(int i) const { return actuator_[i]; }
  // Index into mocap_pos of oscillator i's ghost, or -1 when the model has
  // none.
  int ghost_mocap(int i) const { return ghost_mocap_[i]; }

  // A fresh mjData at the model's reference state.
  MjDataPtr MakeData() const;

 private:
  PlantModel() = default;

  MjModelPtr model_;
  VdpParams params_{};
  std::filesystem::path path_;
  std::array<int, kDof> qpos_adr_{};
  std::array<int, kDof> dof_adr_{};
  std::array<int, kDof> actuator_{};
  std::array<int, kDof> ghost_mocap_{-1, -1};
};

// Adds eq. 1's non-inertial terms, −(μ(q1² + q2² − c)q̇ + kq + βq³ + λq⁵), to
// d->qfrc_passive. This is the body of the plant's mjcb_passive hook.
void ApplyVdpPassiveForce(const PlantModel& plant, mjData* d);

// State accessors in oscillator order.
Vec2 JointPositions(const PlantModel& plant, const mjData* d);
Vec2 JointVelocities(const PlantModel& plant, const mjData* d);
Vec2 JointAccelerations(const PlantModel& plant, const mjData* d);
void SetJointState(const PlantModel& plant, mjData* d, const Vec2& q,
                   const Vec2& qd);
void SetControl(const PlantModel& plant, mjData* d, const Vec2& force);
void SetAppliedForce(const PlantModel& plant, mjData* d, const Vec2& force);

}  // namespace rfpt
