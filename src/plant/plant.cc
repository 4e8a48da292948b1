// The Plant interface's shared parts: binding joints, reading the model's
// numerics and state, scaling parameters.
#include "plant/plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rfpt {

PlantModel::PlantModel(std::string type_name, MjModelPtr model,
                       std::filesystem::path path)
    : type_name_(std::move(type_name)),
      model_(std::move(model)),
      path_(std::move(path)) {}

void PlantModel::Fail(const std::string& problem) const {
  throw ModelError(path_.string() + ": " + problem);
}

void PlantModel::BindJoints(int n, int joint_type,
                            const std::string& ghost_prefix) {
  const mjModel* m = model_.get();
  const char* kind = joint_type == mjJNT_SLIDE ? "slide" : "hinge";
  if (m->njnt != n || m->nv != n) {
    Fail("expected exactly " + std::to_string(n) + " " + kind +
         " joints, found " + std::to_string(m->njnt) + " joints and " +
         std::to_string(m->nv) + " degrees of freedom");
  }
  if (m->nu != n) {
    Fail("expected " + std::to_string(n) + " motors (one per joint), found " +
         std::to_string(m->nu));
  }
  qpos_adr_.assign(n, -1);
  dof_adr_.assign(n, -1);
  actuator_.assign(n, -1);
  ghost_mocap_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    if (m->jnt_type[j] != joint_type) {
      Fail("joint " + std::to_string(j) + " is not a " + kind + " joint");
    }
    qpos_adr_[j] = m->jnt_qposadr[j];
    dof_adr_[j] = m->jnt_dofadr[j];
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT &&
          m->actuator_trnid[2 * a] == j) {
        actuator_[j] = a;
      }
    }
    if (actuator_[j] < 0) Fail("joint " + std::to_string(j) + " has no motor");
    if (m->actuator_gear[6 * actuator_[j]] != 1.0) {
      Fail("the motor of joint " + std::to_string(j) + " must have gear 1");
    }
    const std::string ghost = ghost_prefix + std::to_string(j + 1);
    const int ghost_body = mj_name2id(m, mjOBJ_BODY, ghost.c_str());
    ghost_mocap_[j] = ghost_body >= 0 ? m->body_mocapid[ghost_body] : -1;
  }
}

void PlantModel::BindDofs(const std::string& ghost_prefix) {
  const mjModel* m = model_.get();
  const int n = m->nv;
  qpos_adr_.assign(n, -1);
  dof_adr_.assign(n, -1);
  actuator_.assign(n, -1);
  ghost_mocap_.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const int j = m->dof_jntid[i];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      Fail("joint " + std::to_string(j) + " is neither a hinge nor a slide");
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = i;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT &&
          m->actuator_trnid[2 * a] == j) {
        actuator_[i] = a;
      }
    }
    if (actuator_[i] < 0) {
      if (m->nu == 0) continue;  // no actuators: generalised forces (§13)
      Fail("joint " + std::to_string(j) + " has no motor");
    }
    if (m->actuator_gear[6 * actuator_[i]] != 1.0) {
      Fail("the motor of joint " + std::to_string(j) + " must have gear 1");
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string ghost = ghost_prefix + std::to_string(i + 1);
    const int ghost_body = mj_name2id(m, mjOBJ_BODY, ghost.c_str());
    ghost_mocap_[i] = ghost_body >= 0 ? m->body_mocapid[ghost_body] : -1;
  }
  generalised_forces_ = n > 0 && m->nu == 0;
}

double PlantModel::ReadNumeric(const std::string& name) const {
  const mjModel* m = model_.get();
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) Fail("missing <custom><numeric name=\"" + name + "\">");
  if (m->numeric_size[id] != 1) {
    Fail("numeric \"" + name + "\" must hold exactly one value, has " +
         std::to_string(m->numeric_size[id]));
  }
  const double value = m->numeric_data[m->numeric_adr[id]];
  if (!std::isfinite(value)) {
    Fail("numeric \"" + name + "\" is not finite (" + std::to_string(value) +
         ")");
  }
  return value;
}

int PlantModel::ScaleIndex(const std::string& name, double factor) const {
  const std::vector<std::string> known = PhysicalParameters();
  const auto found = std::find(known.begin(), known.end(), name);
  if (found == known.end()) {
    throw std::invalid_argument("plant " + type_name() +
                                " has no physical parameter \"" + name + "\"");
  }
  if (!std::isfinite(factor) || factor <= 0) {
    throw std::invalid_argument("the scale of " + name +
                                " must be finite and > 0");
  }
  return static_cast<int>(found - known.begin());
}

void PlantModel::ScaleBodyMass(mjModel* m, int body, double factor) {
  m->body_mass[body] *= factor;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] *= factor;
}

MjDataPtr PlantModel::MakeData() const {
  MjDataPtr d(mj_makeData(model_.get()));
  if (!d) throw ModelError(path_.string() + ": could not allocate mjData");
  return d;
}

AxisVector PlantModel::Positions(const mjData* d) const {
  AxisVector v;
  ReadPositions(d, v);
  return v;
}
AxisVector PlantModel::Velocities(const mjData* d) const {
  AxisVector v;
  ReadVelocities(d, v);
  return v;
}
AxisVector PlantModel::Accelerations(const mjData* d) const {
  AxisVector v;
  ReadAccelerations(d, v);
  return v;
}
void PlantModel::SetState(mjData* d, const AxisVector& q,
                          const AxisVector& qd) const {
  for (int i = 0; i < dof(); ++i) {
    d->qpos[qpos_adr_[i]] = q(i);
    d->qvel[dof_adr_[i]] = qd(i);
  }
}

}  // namespace rfpt
