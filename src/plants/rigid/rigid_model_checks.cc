// Method §13's refusals, each a one-line message naming element and attribute.
#include "plants/rigid/rigid_model_checks.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfpt {
namespace {

// `kind "name"`, or `kind #id` for an unnamed element.
std::string Element(const mjModel* m, int type, int id, const char* kind) {
  const char* name = mj_id2name(m, type, id);
  if (name != nullptr && name[0] != '\0')
    return std::string(kind) + " \"" + name + "\"";
  return std::string(kind) + " #" + std::to_string(id);
}

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", x);
  return text;
}

[[noreturn]] void Refuse(const std::string& element,
                         const std::string& problem) {
  throw std::invalid_argument(element + ": " + problem);
}

void CheckJoints(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j) {
    const std::string joint = Element(m, mjOBJ_JOINT, j, "joint");
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      Refuse(joint, std::string("type=\"") +
                        (type == mjJNT_FREE ? "free" : "ball") +
                        "\" is not supported (hinge and slide joints only)");
    }
    if (m->jnt_limited[j])
      Refuse(joint, "limited=\"true\" (joint limits are not in Θ)");
    if (m->jnt_stiffness[j] != 0) {
      Refuse(joint, "stiffness=\"" + Number(m->jnt_stiffness[j]) +
                        "\" (springs are not in Θ; use 0)");
    }
    const int dof = m->jnt_dofadr[j];
    if (m->dof_frictionloss[dof] != 0) {
      Refuse(joint, "frictionloss=\"" + Number(m->dof_frictionloss[dof]) +
                        "\" (dry friction is not in Θ; use 0)");
    }
  }
}

// Whether the engine filters every contact between bodies a and b: the same
// rigid body (welded together, or both fixed to the world), or a body and its
// parent unless the filterparent flag is disabled.
bool Filtered(const mjModel* m, int a, int b) {
  const int wa = m->body_weldid[a], wb = m->body_weldid[b];
  if (wa == wb) return true;
  if (m->opt.disableflags & mjDSBL_FILTERPARENT) return false;
  return wa == m->body_weldid[m->body_parentid[wb]] ||
         wb == m->body_weldid[m->body_parentid[wa]];
}

// A contact can occur unless contacts are disabled: an explicit <pair>, or
// two geoms of bodies the engine does not filter whose contype and
// conaffinity match (<exclude> is not consulted: such a model is refused).
void CheckContacts(const mjModel* m) {
  if (m->opt.disableflags & mjDSBL_CONTACT) return;
  if (m->npair > 0) {
    Refuse(Element(m, mjOBJ_PAIR, 0, "contact pair"),
           "can collide (add <flag contact=\"disable\"/> to <option>)");
  }
  for (int a = 0; a < m->ngeom; ++a) {
    for (int b = a + 1; b < m->ngeom; ++b) {
      if (Filtered(m, m->geom_bodyid[a], m->geom_bodyid[b])) continue;
      const bool match = (m->geom_contype[a] & m->geom_conaffinity[b]) ||
                         (m->geom_contype[b] & m->geom_conaffinity[a]);
      if (!match) continue;
      Refuse(Element(m, mjOBJ_GEOM, a, "geom"),
             "contype=\"" + std::to_string(m->geom_contype[a]) +
                 "\" conaffinity=\"" + std::to_string(m->geom_conaffinity[a]) +
                 "\" can collide with " + Element(m, mjOBJ_GEOM, b, "geom") +
                 " (add <flag contact=\"disable\"/> to <option>, or "
                 "contype=\"0\" conaffinity=\"0\")");
    }
  }
}

void CheckActuators(const mjModel* m) {
  std::vector<int> motor_of(m->njnt, -1);
  for (int u = 0; u < m->nu; ++u) {
    const std::string actuator = Element(m, mjOBJ_ACTUATOR, u, "actuator");
    if (m->actuator_trntype[u] != mjTRN_JOINT) {
      Refuse(actuator,
             "must act on a joint (joint=\"…\"; tendon, site and "
             "jointinparent transmissions are not supported)");
    }
    // A <motor> is dyntype none, gaintype fixed with gain 1, biastype none.
    constexpr const char* kDyn[] = {"none", "integrator", "filter", "muscle",
                                    "user"};
    constexpr const char* kGain[] = {"fixed", "muscle", "user"};
    constexpr const char* kBias[] = {"none", "affine", "muscle", "user"};
    const std::string not_motor =
        " (not a <motor>: only a motor's force is the controller's)";
    if (m->actuator_dyntype[u] != mjDYN_NONE) {
      Refuse(actuator, std::string("dyntype=\"") +
                           kDyn[m->actuator_dyntype[u] % 5] + "\"" + not_motor);
    }
    if (m->actuator_gaintype[u] != mjGAIN_FIXED) {
      Refuse(actuator, std::string("gaintype=\"") +
                           kGain[m->actuator_gaintype[u] % 3] + "\"" +
                           not_motor);
    }
    if (m->actuator_biastype[u] != mjBIAS_NONE) {
      Refuse(actuator,
             std::string("biastype=\"") + kBias[m->actuator_biastype[u] % 4] +
                 "\" (a <position> or <velocity> servo?)" + not_motor);
    }
    if (m->actuator_gainprm[u * mjNGAIN] != 1) {
      Refuse(actuator, "gainprm=\"" + Number(m->actuator_gainprm[u * mjNGAIN]) +
                           "\"" + not_motor);
    }
    const double* gear = m->actuator_gear + 6 * u;
    if (gear[0] != 1 || gear[1] != 0 || gear[2] != 0 || gear[3] != 0 ||
        gear[4] != 0 || gear[5] != 0) {
      Refuse(actuator, "gear=\"" + Number(gear[0]) +
                           "\" (the generic plant needs gear 1)");
    }
    if (m->actuator_ctrllimited[u])
      Refuse(actuator, "ctrllimited=\"true\" (no control limits)");
    if (m->actuator_forcelimited[u])
      Refuse(actuator, "forcelimited=\"true\" (no force limits)");
    const int joint = m->actuator_trnid[2 * u];
    if (motor_of[joint] >= 0) {
      Refuse(Element(m, mjOBJ_JOINT, joint, "joint"),
             "has two actuators (" +
                 Element(m, mjOBJ_ACTUATOR, motor_of[joint], "actuator") +
                 " and " + actuator + "); one motor per joint");
    }
    motor_of[joint] = u;
  }
  if (m->nu == 0) return;  // forces enter as generalised forces
  for (int j = 0; j < m->njnt; ++j) {
    if (motor_of[j] < 0) {
      Refuse(Element(m, mjOBJ_JOINT, j, "joint"),
             "has no motor (with actuators, every joint needs one)");
    }
  }
}

}  // namespace

void RefuseUnsupportedRigidModel(const mjModel* m) {
  CheckJoints(m);
  if (m->nv == 0) Refuse("worldbody", "has no joint (N = 0)");
  if (m->neq > 0) {
    Refuse(Element(m, mjOBJ_EQUALITY, 0, "equality"),
           "equality constraints are not supported");
  }
  if (m->ntendon > 0) {
    Refuse(Element(m, mjOBJ_TENDON, 0, "tendon"), "tendons are not supported");
  }
  CheckContacts(m);
  CheckActuators(m);
  if (m->opt.density != 0 || m->opt.viscosity != 0) {
    Refuse("option", "density=\"" + Number(m->opt.density) + "\" viscosity=\"" +
                         Number(m->opt.viscosity) +
                         "\" (fluid forces are not in Θ; use 0)");
  }
  if (m->opt.disableflags & mjDSBL_PASSIVE) {
    Refuse("option",
           "<flag passive=\"disable\"/> (Θ's damping is the engine's; "
           "remove the flag)");
  }
}

}  // namespace rfpt
