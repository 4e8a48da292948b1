// Method §13's regressor: a Newton–Euler pass over the engine's body frames and
// joint axes, every body's force written as a 6 × 10 matrix times π_b.
#include "plants/rigid/rigid_regressor.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "plants/rigid/rigid_model_checks.h"

namespace rfpt {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;

constexpr std::array<const char*, kBodyParams> kBodyNames = {
    "m",    "mc_x", "mc_y", "mc_z", "I_xx",
    "I_yy", "I_zz", "I_xy", "I_xz", "I_yz"};
constexpr std::array<const char*, kBodyParams> kBodyUnits = {
    "kg",    "kg m",  "kg m",  "kg m",  "kg m²",
    "kg m²", "kg m²", "kg m²", "kg m²", "kg m²"};

std::string NameOf(const mjModel* m, int type, int id, const char* fallback) {
  const char* name = mj_id2name(m, type, id);
  if (name != nullptr && name[0] != '\0') return name;
  return fallback + std::to_string(id);
}

// Motion cross product [ω; v] × [ω'; v'] = [ω × ω'; ω × v' + v × ω'].
Vec6 CrossMotion(const Vec6& a, const Vec6& b) {
  Vec6 out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() =
      a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return out;
}

// A motion vector about the world origin in world axes, expressed about the
// point p in the axes of R (body → world): [Rᵀ ω; Rᵀ(v + ω × p)].
Vec6 MotionToBody(const Vec6& s, const Mat3& r, const Vec3& p) {
  Vec6 out;
  out.head<3>() = r.transpose() * s.head<3>();
  out.tail<3>() = r.transpose() * (s.tail<3>() + s.head<3>().cross(p));
  return out;
}

// E_k x for the symmetric unit matrix of inertia entry k (I_xx … I_yz).
Vec3 UnitInertiaTimes(int k, const Vec3& x) {
  switch (k) {
    case 0:
      return {x(0), 0, 0};
    case 1:
      return {0, x(1), 0};
    case 2:
      return {0, 0, x(2)};
    case 3:
      return {x(1), x(0), 0};
    case 4:
      return {x(2), 0, x(0)};
    default:
      return {0, x(2), x(1)};
  }
}

// The body's spatial force I A + V ×* (I W) in body coordinates as K π, for
// A = [α; a], V = [ω; u], W = [ω_w; u_w] in body coordinates and
// π = (m, h = m c, Ī about the origin):
//   n = Ī α + h × a + ω × (Ī ω_w + h × u_w) + u × (m u_w + ω_w × h)
//   f = m a + α × h + ω × (m u_w + ω_w × h)
Eigen::Matrix<double, 6, kBodyParams> BodyForceMatrix(const Vec6& acc,
                                                      const Vec6& vel,
                                                      const Vec6& velv) {
  const Vec3 alpha = acc.head<3>(), a = acc.tail<3>();
  const Vec3 w = vel.head<3>(), u = vel.tail<3>();
  const Vec3 ww = velv.head<3>(), uw = velv.tail<3>();
  Eigen::Matrix<double, 6, kBodyParams> k;
  k.col(kBodyMass).head<3>() = u.cross(uw);
  k.col(kBodyMass).tail<3>() = a + w.cross(uw);
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = Vec3::Unit(i);
    const Vec3 wwxe = ww.cross(e);
    k.col(kBodyMcx + i).head<3>() =
        e.cross(a) + w.cross(e.cross(uw)) + u.cross(wwxe);
    k.col(kBodyMcx + i).tail<3>() = alpha.cross(e) + w.cross(wwxe);
  }
  for (int i = 0; i < 6; ++i) {
    k.col(kBodyIxx + i).head<3>() =
        UnitInertiaTimes(i, alpha) + w.cross(UnitInertiaTimes(i, ww));
    k.col(kBodyIxx + i).tail<3>().setZero();
  }
  return k;
}

}  // namespace

RigidTree::RigidTree(const mjModel* m) : m_(m) {
  RefuseUnsupportedRigidModel(m);
  body_block_.assign(m->nbody, -1);
  last_dof_.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    last_dof_[b] = m->body_dofnum[b] > 0
                       ? m->body_dofadr[b] + m->body_dofnum[b] - 1
                       : last_dof_[m->body_parentid[b]];
    const double* inertia = m->body_inertia + 3 * b;
    const bool has_mass = m->body_mass[b] > 0 || inertia[0] > 0 ||
                          inertia[1] > 0 || inertia[2] > 0;
    if (has_mass && last_dof_[b] >= 0) {
      body_block_[b] = static_cast<int>(block_body_.size());
      block_body_.push_back(b);
    }
  }
  nblocks_ = static_cast<int>(block_body_.size());
}

Eigen::VectorXd RigidTree::ThetaTrue() const {
  Eigen::VectorXd theta(param_count());
  for (int k = 0; k < nblocks_; ++k) {
    const int b = block_body_[k];
    const double mass = m_->body_mass[b];
    const Vec3 c(m_->body_ipos + 3 * b);
    mjtNum rot[9];
    mju_quat2Mat(rot, m_->body_iquat + 4 * b);
    const Mat3 r =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rot);
    const Vec3 diag(m_->body_inertia + 3 * b);
    const Mat3 inertia =
        r * diag.asDiagonal() * r.transpose() +
        mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    double* block = theta.data() + kBodyParams * k;
    block[kBodyMass] = mass;
    for (int i = 0; i < 3; ++i) block[kBodyMcx + i] = mass * c(i);
    block[kBodyIxx] = inertia(0, 0);
    block[kBodyIyy] = inertia(1, 1);
    block[kBodyIzz] = inertia(2, 2);
    block[kBodyIxy] = inertia(0, 1);
    block[kBodyIxz] = inertia(0, 2);
    block[kBodyIyz] = inertia(1, 2);
  }
  for (int i = 0; i < m_->nv; ++i) {
    theta(damping_column(i)) = m_->dof_damping[i];
    theta(armature_column(i)) = m_->dof_armature[i];
  }
  return theta;
}

std::vector<std::string> RigidTree::ParamNames() const {
  std::vector<std::string> names;
  names.reserve(param_count());
  for (int k = 0; k < nblocks_; ++k) {
    const std::string body = NameOf(m_, mjOBJ_BODY, block_body_[k], "body");
    for (const char* n : kBodyNames) names.push_back(body + "." + n);
  }
  for (int i = 0; i < m_->nv; ++i) {
    const std::string joint =
        NameOf(m_, mjOBJ_JOINT, m_->dof_jntid[i], "joint");
    names.push_back(joint + ".damping");
    names.push_back(joint + ".armature");
  }
  return names;
}

std::vector<std::string> RigidTree::ParamUnits() const {
  std::vector<std::string> units;
  units.reserve(param_count());
  for (int k = 0; k < nblocks_; ++k) {
    for (const char* u : kBodyUnits) units.push_back(u);
  }
  for (int i = 0; i < m_->nv; ++i) {
    const bool hinge = m_->jnt_type[m_->dof_jntid[i]] == mjJNT_HINGE;
    units.push_back(hinge ? "N m s/rad" : "N s/m");
    units.push_back(hinge ? "kg m²" : "kg");
  }
  return units;
}

RigidRegressor::RigidRegressor(const RigidTree& tree)
    : tree_(tree),
      data_(mj_makeData(tree.model())),
      axis_(6, tree.dof_count()),
      vel_(6, tree.model()->nbody),
      velv_(6, tree.model()->nbody),
      acc_(6, tree.model()->nbody),
      y_(tree.dof_count(), tree.param_count()),
      last_q_(tree.dof_count()),
      on_path_(tree.dof_count(), tree.block_count()) {
  if (data_ == nullptr) throw std::runtime_error("mj_makeData failed");
  const mjModel* m = tree.model();
  on_path_.setZero();
  for (int k = 0; k < tree.block_count(); ++k) {
    for (int i = tree.last_dof(tree.block_body(k)); i >= 0;
         i = m->dof_parentid[i])
      on_path_(i, k) = 1;
  }
}

void RigidRegressor::Kinematics(const double* q) {
  const mjModel* m = tree_.model();
  mjData* d = data_.get();
  const int nv = m->nv;
  for (int i = 0; i < nv; ++i) d->qpos[m->jnt_qposadr[m->dof_jntid[i]]] = q[i];
  mj_kinematics(m, d);

  // The spatial axis of each dof about the world origin: a hinge through the
  // anchor p along ω is [ω; p × ω], a slide along ω is [0; ω].
  for (int i = 0; i < nv; ++i) {
    const int j = m->dof_jntid[i];
    const Vec3 w(d->xaxis + 3 * j);
    if (m->jnt_type[j] == mjJNT_HINGE) {
      axis_.col(i).head<3>() = w;
      axis_.col(i).tail<3>() = Vec3(d->xanchor + 3 * j).cross(w);
    } else {
      axis_.col(i).head<3>().setZero();
      axis_.col(i).tail<3>() = w;
    }
  }
}

template <class Out>
void RigidRegressor::Fill(const double* q, const double* qd, const double* v,
                          const double* a, Out& y) {
  const mjModel* m = tree_.model();
  const mjData* d = data_.get();
  const int nv = m->nv;
  // The kinematics depend on q alone: kept from the last call at the same q
  // (a controller evaluates Y twice a cycle, at q_{n−1} and at q_n, so one of
  // the two repeats the last call's q).
  if (!(has_q_ && std::equal(q, q + nv, last_q_.data()))) {
    std::copy(q, q + nv, last_q_.data());
    has_q_ = true;
    Kinematics(q);
  }

  // Forward pass, parents before children (MuJoCo's body order). The world
  // accelerates at −gravity; within a body its joints act in order, each
  // moved by the ones before it (Ṡ_i = V × S_i with V before joint i).
  vel_.col(0).setZero();
  velv_.col(0).setZero();
  acc_.col(0).setZero();
  if (!(m->opt.disableflags & mjDSBL_GRAVITY))
    acc_.col(0).tail<3>() = -Vec3(m->opt.gravity);
  for (int b = 1; b < m->nbody; ++b) {
    const int parent = m->body_parentid[b];
    Vec6 vb = vel_.col(parent), wb = velv_.col(parent), ab = acc_.col(parent);
    for (int i = m->body_dofadr[b]; i < m->body_dofadr[b] + m->body_dofnum[b];
         ++i) {
      const Vec6 s = axis_.col(i);
      ab += CrossMotion(vb, s) * v[i] + s * a[i];
      vb += s * qd[i];
      wb += s * v[i];
    }
    vel_.col(b) = vb;
    velv_.col(b) = wb;
    acc_.col(b) = ab;
  }

  // Each body's force K π in its own frame, projected on the axis (taken to
  // that frame) of every dof between it and the world; the blocks of the
  // other dofs are zero. Every entry of y is written once (no pass of zeros
  // first).
  for (int k = 0; k < tree_.block_count(); ++k) {
    const int b = tree_.block_body(k);
    const Mat3 r =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat +
                                                                       9 * b);
    const Vec3 p(d->xpos + 3 * b);
    const Eigen::Matrix<double, 6, kBodyParams> kb = BodyForceMatrix(
        MotionToBody(acc_.col(b), r, p), MotionToBody(vel_.col(b), r, p),
        MotionToBody(velv_.col(b), r, p));
    for (int i = 0; i < nv; ++i) {
      if (!on_path_(i, k))
        y.row(i).template segment<kBodyParams>(kBodyParams * k).setZero();
    }
    // Power is frame-invariant: S_iᵀ (X* f) = (X S_i)ᵀ f, so the dof's axis
    // goes to the body frame (6 numbers) rather than its 10 forces to the
    // world's.
    for (int i = tree_.last_dof(b); i >= 0; i = m->dof_parentid[i]) {
      y.row(i).template segment<kBodyParams>(kBodyParams * k) =
          MotionToBody(axis_.col(i), r, p).transpose() * kb;
    }
  }
  const int damping0 = tree_.damping_column(0);
  for (int i = 0; i < nv; ++i) {
    y.row(i).segment(damping0, 2 * nv).setZero();
    y(i, tree_.damping_column(i)) = v[i];
    y(i, tree_.armature_column(i)) = a[i];
  }
}

const Eigen::MatrixXd& RigidRegressor::Evaluate(const double* q,
                                                const double* qd,
                                                const double* v,
                                                const double* a) {
  Fill(q, qd, v, a, y_);
  return y_;
}

void RigidRegressor::EvaluateRowMajor(const double* q, const double* qd,
                                      const double* v, const double* a,
                                      double* y) {
  Eigen::Map<
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
      out(y, tree_.dof_count(), tree_.param_count());
  Fill(q, qd, v, a, out);
}

int IdentifiableRank(const RigidTree& tree, int states) {
  const mjModel* m = tree.model();
  const int n = tree.dof_count(), p = tree.param_count();
  RigidRegressor y(tree);
  // splitmix64: the same states on every platform.
  uint64_t seed = 0x1dea5eedULL;
  auto uniform = [&seed](double lo, double hi) {
    seed += 0x9e3779b97f4a7c15ULL;
    uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  };
  Eigen::MatrixXd stacked(states * n, p);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < states; ++k) {
    for (int i = 0; i < n; ++i) {
      const bool hinge = m->jnt_type[m->dof_jntid[i]] == mjJNT_HINGE;
      q(i) = hinge ? uniform(-M_PI, M_PI) : uniform(-0.5, 0.5);
      qd(i) = uniform(-3, 3);
      qdd(i) = uniform(-10, 10);
    }
    stacked.middleRows(k * n, n) =
        y.Evaluate(q.data(), qd.data(), qd.data(), qdd.data());
  }
  // A column of rounding only (a parameter no force sees, e.g. the mass of a
  // body turning about an axis through its origin) would become a random
  // unit direction if scaled: it is zeroed instead.
  double largest = 0;
  for (int c = 0; c < p; ++c)
    largest = std::max(largest, stacked.col(c).norm());
  for (int c = 0; c < p; ++c) {
    const double norm = stacked.col(c).norm();
    if (norm > 1e-10 * largest) {
      stacked.col(c) /= norm;
    } else {
      stacked.col(c).setZero();
    }
  }
  const Eigen::VectorXd sigma =
      Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) {
    if (sigma(i) > 1e-9 * sigma(0)) ++rank;
  }
  return rank;
}

}  // namespace rfpt
