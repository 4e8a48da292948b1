#include "plant/mujoco_plant.h"

#include <cmath>
#include <system_error>

#include "plant/regressor.h"

namespace rfpt {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path,
                       const std::string& problem) {
  throw ModelError(path.string() + ": " + problem);
}

double ReadNumeric(const mjModel* m, const std::filesystem::path& path,
                   const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) Fail(path, "missing <custom><numeric name=\"" + name + "\">");
  if (m->numeric_size[id] != 1) {
    Fail(path, "numeric \"" + name + "\" must hold exactly one value, has " +
                   std::to_string(m->numeric_size[id]));
  }
  const double value = m->numeric_data[m->numeric_adr[id]];
  if (!std::isfinite(value)) {
    Fail(path, "numeric \"" + name + "\" is not finite (" +
                   std::to_string(value) + ")");
  }
  return value;
}

}  // namespace

std::string NumericName(int oscillator, const char* what) {
  return "osc" + std::to_string(oscillator) + "_" + what;
}

std::shared_ptr<const PlantModel> PlantModel::Load(
    const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    Fail(path, std::filesystem::exists(path, ec) ? "not a regular file"
                                                 : "no such file");
  }
  char error[1024] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (raw == nullptr) {
    Fail(path, std::string("not a valid MJCF model: ") +
                   (error[0] ? error : "unknown error"));
  }
  auto plant = std::shared_ptr<PlantModel>(new PlantModel());
  plant->model_.reset(raw);
  plant->path_ = path;
  const mjModel* m = raw;

  if (m->njnt != kDof || m->nv != kDof) {
    Fail(path, "expected exactly 2 slide joints, found " +
                   std::to_string(m->njnt) + " joints and " +
                   std::to_string(m->nv) + " degrees of freedom");
  }
  for (int j = 0; j < kDof; ++j) {
    if (m->jnt_type[j] != mjJNT_SLIDE) {
      Fail(path, "joint " + std::to_string(j) + " is not a slide joint");
    }
  }
  if (m->nu != kDof) {
    Fail(path,
         "expected 2 motors (one per joint), found " + std::to_string(m->nu));
  }

  for (int i = 0; i < kDof; ++i) {
    plant->qpos_adr_[i] = m->jnt_qposadr[i];
    plant->dof_adr_[i] = m->jnt_dofadr[i];
    plant->actuator_[i] = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT &&
          m->actuator_trnid[2 * a] == i) {
        plant->actuator_[i] = a;
      }
    }
    if (plant->actuator_[i] < 0)
      Fail(path, "joint " + std::to_string(i) + " has no motor");

    const int body = m->jnt_bodyid[i];
    const double mass = m->body_mass[body];
    if (!std::isfinite(mass) || mass <= 0) {
      Fail(path, "oscillator " + std::to_string(i + 1) +
                     " has a non-positive or non-finite mass (" +
                     std::to_string(mass) + " kg)");
    }
    OscillatorParams& o = plant->params_.osc[i];
    o.mass = mass;
    const int n = i + 1;
    o.mu = ReadNumeric(m, path, NumericName(n, kNumericSuffixes[0]));
    o.c = ReadNumeric(m, path, NumericName(n, kNumericSuffixes[1]));
    o.k = ReadNumeric(m, path, NumericName(n, kNumericSuffixes[2]));
    o.beta = ReadNumeric(m, path, NumericName(n, kNumericSuffixes[3]));
    o.lambda = ReadNumeric(m, path, NumericName(n, kNumericSuffixes[4]));

    const std::string ghost = "ghost" + std::to_string(n);
    const int ghost_body = mj_name2id(m, mjOBJ_BODY, ghost.c_str());
    plant->ghost_mocap_[i] = ghost_body >= 0 ? m->body_mocapid[ghost_body] : -1;
  }
  return plant;
}

MjDataPtr PlantModel::MakeData() const {
  MjDataPtr d(mj_makeData(model_.get()));
  if (!d) throw ModelError(path_.string() + ": could not allocate mjData");
  return d;
}

void ApplyVdpPassiveForce(const PlantModel& plant, mjData* d) {
  const Vec2 f = VdpNonInertialForce(plant.params(), JointPositions(plant, d),
                                     JointVelocities(plant, d));
  for (int i = 0; i < kDof; ++i) d->qfrc_passive[plant.dof_adr(i)] -= f(i);
}

Vec2 JointPositions(const PlantModel& plant, const mjData* d) {
  return Vec2(d->qpos[plant.qpos_adr(0)], d->qpos[plant.qpos_adr(1)]);
}
Vec2 JointVelocities(const PlantModel& plant, const mjData* d) {
  return Vec2(d->qvel[plant.dof_adr(0)], d->qvel[plant.dof_adr(1)]);
}
Vec2 JointAccelerations(const PlantModel& plant, const mjData* d) {
  return Vec2(d->qacc[plant.dof_adr(0)], d->qacc[plant.dof_adr(1)]);
}
void SetJointState(const PlantModel& plant, mjData* d, const Vec2& q,
                   const Vec2& qd) {
  for (int i = 0; i < kDof; ++i) {
    d->qpos[plant.qpos_adr(i)] = q(i);
    d->qvel[plant.dof_adr(i)] = qd(i);
  }
}
void SetControl(const PlantModel& plant, mjData* d, const Vec2& force) {
  for (int i = 0; i < kDof; ++i) d->ctrl[plant.actuator(i)] = force(i);
}
void SetAppliedForce(const PlantModel& plant, mjData* d, const Vec2& force) {
  for (int i = 0; i < kDof; ++i) d->qfrc_applied[plant.dof_adr(i)] = force(i);
}

}  // namespace rfpt
