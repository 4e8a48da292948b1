// The plant registry and the model loader that picks a plant type from the MJCF
// file.
#include "plants/registry.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "plant/mujoco_errors.h"
#include "plants/planar_arm2/arm_plant.h"
#include "plants/rigid/rigid_plant.h"
#include "plants/vdp/vdp_plant.h"
#include "util/one_line.h"

namespace rfpt {
namespace {

const std::array<PlantType, 3> kPlants = {{
    {"coupled_vdp", "two coupled van der Pol oscillators (the paper's plant)",
     "§1–2", "coupled_vdp.xml", "",
     [](MjModelPtr m, const std::filesystem::path& p) {
       return LoadVdpPlant("coupled_vdp", 2, CoupledVdpReference(),
                           std::move(m), p);
     }},
    {"vdp_chain3", "three coupled van der Pol oscillators", "§8.1",
     "vdp_chain3.xml", "chain3-",
     [](MjModelPtr m, const std::filesystem::path& p) {
       return LoadVdpPlant("vdp_chain3", 3, VdpChain3Reference(), std::move(m),
                           p);
     }},
    {"planar_arm2", "a two-link arm under gravity", "§8.2", "planar_arm2.xml",
     "arm-",
     [](MjModelPtr m, const std::filesystem::path& p) {
       return LoadArmPlant(std::move(m), p);
     }},
}};

// The generic plant of method §13 is not one of kPlants: it has no shipped
// scenarios of its own yet, and the suites over kPlants run its controllers.
constexpr const char* kRigidPlantName = "rigid";

std::string KnownPlants() {
  std::string known;
  for (const PlantType& t : kPlants) {
    known += (known.empty() ? "" : ", ") + std::string(t.name);
  }
  return known;
}

[[noreturn]] void FailModel(const std::filesystem::path& path,
                            const std::string& problem) {
  throw ModelError(path.string() + ": " + problem);
}

// The value of each `name="…"` (or '…') attribute in `xml`, comments removed.
std::vector<std::string> AttributeValues(std::string xml,
                                         const std::string& name) {
  for (size_t a = xml.find("<!--"); a != std::string::npos;
       a = xml.find("<!--", a)) {
    const size_t b = xml.find("-->", a + 4);
    xml.erase(a, b == std::string::npos ? std::string::npos : b + 3 - a);
  }
  std::vector<std::string> values;
  for (size_t at = xml.find(name); at != std::string::npos;
       at = xml.find(name, at + 1)) {
    const bool starts_word =
        at > 0 && std::isspace(static_cast<unsigned char>(xml[at - 1]));
    size_t i = at + name.size();
    while (i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i])))
      ++i;
    if (!starts_word || i >= xml.size() || xml[i] != '=') continue;
    ++i;
    while (i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i])))
      ++i;
    if (i >= xml.size() || (xml[i] != '"' && xml[i] != '\'')) continue;
    const size_t end = xml.find(xml[i], i + 1);
    if (end == std::string::npos) continue;
    values.push_back(xml.substr(i + 1, end - i - 1));
  }
  return values;
}

// MuJoCo opens every file a model names (includes, meshes, textures) with a
// plain blocking open(): a FIFO or a device there would hang the load for
// ever. Refuse any that is not a regular file, through nested includes.
void RefuseIrregularFiles(const std::filesystem::path& model,
                          const std::filesystem::path& file, int depth) {
  std::error_code ec;
  std::string text;
  {
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (f == nullptr) return;  // MuJoCo says what is wrong with it
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof(buf), f)) > 0;)
      text.append(buf, n);
    std::fclose(f);
  }
  const std::filesystem::path dir = model.parent_path();
  std::vector<std::filesystem::path> bases = {dir, file.parent_path()};
  for (const char* key : {"meshdir", "texturedir", "assetdir"}) {
    for (const std::string& d : AttributeValues(text, key))
      bases.push_back(dir / d);
  }
  for (const std::string& name : AttributeValues(text, "file")) {
    for (const std::filesystem::path& base : bases) {
      const std::filesystem::path p = base / name;
      if (!std::filesystem::exists(p, ec)) continue;
      if (!std::filesystem::is_regular_file(p, ec)) {
        FailModel(model, "file=\"" + name + "\" (in " + file.string() +
                             ") is not a regular file (" + p.string() +
                             "); the loader would block on it");
      }
      if (depth < 8 && p.extension() == ".xml")
        RefuseIrregularFiles(model, p, depth + 1);
      break;
    }
  }
}

// `kind "name"`, or `kind #id` for an unnamed element.
std::string Element(const mjModel* m, int type, int id, const char* kind) {
  const char* name = mj_id2name(m, type, id);
  if (name != nullptr && name[0] != '\0')
    return std::string(kind) + " \"" + name + "\"";
  return std::string(kind) + " #" + std::to_string(id);
}

// The first number of the compiled model that is not finite, named by its
// element and attribute, or "". MuJoCo compiles "nan" and "inf" with at most
// a warning; a run on such a model would only diverge at t = 0.
std::string NonFiniteNumber(const mjModel* m) {
  struct Field {
    int type;
    const char* kind;
    int count;
    const mjtNum* data;
    int width;
    const char* attribute;
  };
  const Field fields[] = {
      {mjOBJ_BODY, "body", m->nbody, m->body_pos, 3, "pos"},
      {mjOBJ_BODY, "body", m->nbody, m->body_quat, 4, "quat"},
      {mjOBJ_BODY, "body", m->nbody, m->body_ipos, 3, "inertial pos"},
      {mjOBJ_BODY, "body", m->nbody, m->body_iquat, 4, "inertial quat"},
      {mjOBJ_BODY, "body", m->nbody, m->body_mass, 1, "mass"},
      {mjOBJ_BODY, "body", m->nbody, m->body_inertia, 3, "inertia"},
      {mjOBJ_JOINT, "joint", m->njnt, m->jnt_pos, 3, "pos"},
      {mjOBJ_JOINT, "joint", m->njnt, m->jnt_axis, 3, "axis"},
      {mjOBJ_JOINT, "joint", m->njnt, m->jnt_stiffness, 1, "stiffness"},
      {mjOBJ_JOINT, "joint", m->njnt, m->jnt_range, 2, "range"},
      {mjOBJ_GEOM, "geom", m->ngeom, m->geom_size, 3, "size"},
      {mjOBJ_GEOM, "geom", m->ngeom, m->geom_pos, 3, "pos"},
      {mjOBJ_GEOM, "geom", m->ngeom, m->geom_quat, 4, "quat"},
      {mjOBJ_ACTUATOR, "actuator", m->nu, m->actuator_gear, 6, "gear"},
      {mjOBJ_ACTUATOR, "actuator", m->nu, m->actuator_gainprm, mjNGAIN,
       "gainprm"},
      {mjOBJ_ACTUATOR, "actuator", m->nu, m->actuator_biasprm, mjNBIAS,
       "biasprm"},
      {mjOBJ_ACTUATOR, "actuator", m->nu, m->actuator_ctrlrange, 2,
       "ctrlrange"},
      {mjOBJ_ACTUATOR, "actuator", m->nu, m->actuator_forcerange, 2,
       "forcerange"},
  };
  auto bad = [](const std::string& element, const char* attribute,
                double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g", value);
    return element + ": " + attribute + " is not a finite number (" + text +
           ")";
  };
  for (const Field& f : fields) {
    for (int id = 0; id < f.count; ++id) {
      for (int k = 0; k < f.width; ++k) {
        const double v = f.data[id * f.width + k];
        if (!std::isfinite(v))
          return bad(Element(m, f.type, id, f.kind), f.attribute, v);
      }
    }
  }
  // Per degree of freedom, named by its joint.
  const std::pair<const mjtNum*, const char*> dofs[] = {
      {m->dof_damping, "damping"},
      {m->dof_armature, "armature"},
      {m->dof_frictionloss, "frictionloss"}};
  for (const auto& [data, attribute] : dofs) {
    for (int i = 0; i < m->nv; ++i) {
      if (!std::isfinite(data[i]))
        return bad(Element(m, mjOBJ_JOINT, m->dof_jntid[i], "joint"), attribute,
                   data[i]);
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(m->qpos0[i])) {
      int joint = 0;  // the joint whose coordinates hold qpos0[i]
      for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_qposadr[j] <= i) joint = j;
      }
      return bad(Element(m, mjOBJ_JOINT, joint, "joint"), "ref", m->qpos0[i]);
    }
  }
  const std::pair<const mjtNum*, const char*> option[] = {
      {m->opt.gravity, "gravity"},
      {m->opt.wind, "wind"},
      {m->opt.magnetic, "magnetic"}};
  for (const auto& [data, attribute] : option) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(data[k])) return bad("option", attribute, data[k]);
    }
  }
  if (!std::isfinite(m->opt.density))
    return bad("option", "density", m->opt.density);
  if (!std::isfinite(m->opt.viscosity))
    return bad("option", "viscosity", m->opt.viscosity);
  return "";
}

}  // namespace

std::span<const PlantType> AllPlants() { return kPlants; }

const PlantType* FindPlant(std::string_view name) {
  for (const PlantType& t : kPlants) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const PlantType& PlantNamed(std::string_view name) {
  if (const PlantType* type = FindPlant(name)) return *type;
  throw std::invalid_argument("unknown plant \"" + std::string(name) +
                              "\" (known: " + KnownPlants() + ")");
}

std::shared_ptr<const PlantModel> LoadPlant(const std::filesystem::path& path) {
  auto fail = [&path](const std::string& problem) { FailModel(path, problem); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fail(std::filesystem::exists(path, ec) ? "not a regular file"
                                           : "no such file");
  }
  RefuseIrregularFiles(path, path, 0);
  char error[1024] = "";
  MjModelPtr model;
  {
    MujocoWarningCapture warnings;
    model.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
    if (!model) {
      fail("not a valid MJCF model: " +
           OneLine(error[0] ? error : "unknown error") +
           (warnings.text().empty()
                ? ""
                : " (MuJoCo warned: " + OneLine(warnings.text()) + ")"));
    }
    // Refused before the warning is said: one line.
    if (const std::string p = NonFiniteNumber(model.get()); !p.empty()) fail(p);
    // Every plant's force enters through its motors, when it has any.
    if (model->nu > 0 && (model->opt.disableflags & mjDSBL_ACTUATION)) {
      fail(
          "option: <flag actuation=\"disable\"/> (the controller's force "
          "goes through the motors; remove the flag)");
    }
    // The plants' own forces (the generic plant's damping, the oscillators'
    // and the arm's hooks) are passive ones.
    if (model->opt.disableflags & mjDSBL_PASSIVE) {
      fail(
          "option: <flag passive=\"disable\"/> (the plant's passive forces "
          "are part of its equations; remove the flag)");
    }
    // A model that compiles despite a warning is used; say it once.
    if (!warnings.text().empty()) {
      std::fprintf(stderr, "rfptbench: warning: %s: %s\n",
                   path.string().c_str(), OneLine(warnings.text()).c_str());
    }
  }
  const mjModel* m = model.get();
  const double h = m->opt.timestep;
  if (!std::isfinite(h) || h < 1e-7 || h > 1.0) {
    char text[64];
    std::snprintf(text, sizeof(text), "timestep %g s", h);
    fail(std::string(text) +
         " is outside [1e-7, 1] s (the control cycle is one step)");
  }
  // Method §13: a file without the tag, or tagged "rigid", is the generic
  // rigid-body plant.
  const int id = mj_name2id(m, mjOBJ_TEXT, "rfpt_plant");
  if (id < 0) return LoadRigidPlant(std::move(model), path);
  const std::string name(m->text_data + m->text_adr[id]);
  if (name == kRigidPlantName) return LoadRigidPlant(std::move(model), path);
  const PlantType* type = FindPlant(name);
  if (type == nullptr) {
    fail("unknown plant type \"" + name + "\" (known: " + KnownPlants() +
         ", and " + kRigidPlantName +
         " for any tree of hinge and slide joints)");
  }
  return type->build(std::move(model), path);
}

}  // namespace rfpt
