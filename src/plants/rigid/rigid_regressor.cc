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
#include "plants/state_sampler.h"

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

// The per-body arithmetic below is written out on 3-vectors of plain arrays:
// it runs for every body and every (dof, body) pair at each evaluation, and
// Eigen's fixed-size 6 × 10 products left most of their cost in overhead.
inline void Cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
inline double Dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// Rᵀ x for R the row-major body → world rotation (mjData::xmat).
inline void ToBody(const double* r, const double* x, double* out) {
  out[0] = r[0] * x[0] + r[3] * x[1] + r[6] * x[2];
  out[1] = r[1] * x[0] + r[4] * x[1] + r[7] * x[2];
  out[2] = r[2] * x[0] + r[5] * x[1] + r[8] * x[2];
}

// A motion vector s = [ω; v] about the world origin in world axes, expressed
// about the point p in the axes of R (body → world): [Rᵀ ω; Rᵀ(v + ω × p)].
inline void MotionToBody(const double* s, const double* r, const double* p,
                         double* out) {
  double t[3];
  Cross(s, p, t);
  for (int i = 0; i < 3; ++i) t[i] += s[3 + i];
  ToBody(r, s, out);
  ToBody(r, t, out + 3);
}

// One body's spatial force I A + V ×* (I W) in body coordinates as K π, for
// A = [α; a], V = [ω; u], W = [ω_w; u_w] in body coordinates and
// π = (m, h = m c, Ī about the origin):
//   n = Ī α + h × a + ω × (Ī ω_w + h × u_w) + u × (m u_w + ω_w × h)
//   f = m a + α × h + ω × (m u_w + ω_w × h)
// K's columns: m's is [u × u_w; a + ω × u_w]; h's three are [N; F] with
//   N h = h × a + ω × (h × u_w) + u × (ω_w × h)
//       = (−[a×] − u_w ωᵀ + ω_w uᵀ + (ω·u_w − u·ω_w) 𝟙) h,
//   F h = α × h + ω × (ω_w × h) = ([α×] + ω_w ωᵀ − (ω·ω_w) 𝟙) h
// ([x×][y×] = y xᵀ − (x·y) 𝟙); Ī's six have no force part, and a dof's
// row needs of them only sᵀ(E_k α + ω × E_k ω_w), taken in Row.
struct BodyForce {
  double alpha[3], ww[3], w[3];  // α, ω_w, ω
  double nm[3], fm[3];           // m's column
  double n[3][3], f[3][3];       // N, F (row, column)

  BodyForce(const double* acc, const double* vel, const double* velv) {
    const double* a = acc + 3;
    const double* u = vel + 3;
    const double* uw = velv + 3;
    for (int i = 0; i < 3; ++i) {
      alpha[i] = acc[i];
      w[i] = vel[i];
      ww[i] = velv[i];
    }
    Cross(u, uw, nm);
    Cross(w, uw, fm);
    for (int i = 0; i < 3; ++i) fm[i] += a[i];
    const double dn = Dot(w, uw) - Dot(u, ww), df = -Dot(w, ww);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        n[r][c] = ww[r] * u[c] - uw[r] * w[c];
        f[r][c] = ww[r] * w[c];
      }
      n[r][r] += dn;
      f[r][r] += df;
    }
    // −[a×] into N, [α×] into F.
    n[0][1] += a[2];
    n[0][2] -= a[1];
    n[1][0] -= a[2];
    n[1][2] += a[0];
    n[2][0] += a[1];
    n[2][1] -= a[0];
    f[0][1] -= alpha[2];
    f[0][2] += alpha[1];
    f[1][0] += alpha[2];
    f[1][2] -= alpha[0];
    f[2][0] -= alpha[1];
    f[2][1] += alpha[0];
  }

  // sᵀ K for s = [s_ω; s_v], a dof's axis in body coordinates, into the
  // block's 10 entries. Ī's columns: sᵀ(E_k α + ω × E_k ω_w) =
  // s_ωᵀ E_k α + (s_ω × ω)ᵀ E_k ω_w, E_k the symmetric unit matrix of entry k.
  void Row(const double* s, double* out) const {
    const double* sw = s;
    const double* sv = s + 3;
    out[kBodyMass] = Dot(sw, nm) + Dot(sv, fm);
    for (int c = 0; c < 3; ++c) {
      out[kBodyMcx + c] = sw[0] * n[0][c] + sw[1] * n[1][c] + sw[2] * n[2][c] +
                          sv[0] * f[0][c] + sv[1] * f[1][c] + sv[2] * f[2][c];
    }
    double z[3];
    Cross(sw, w, z);
    out[kBodyIxx] = sw[0] * alpha[0] + z[0] * ww[0];
    out[kBodyIyy] = sw[1] * alpha[1] + z[1] * ww[1];
    out[kBodyIzz] = sw[2] * alpha[2] + z[2] * ww[2];
    out[kBodyIxy] =
        sw[0] * alpha[1] + sw[1] * alpha[0] + z[0] * ww[1] + z[1] * ww[0];
    out[kBodyIxz] =
        sw[0] * alpha[2] + sw[2] * alpha[0] + z[0] * ww[2] + z[2] * ww[0];
    out[kBodyIyz] =
        sw[1] * alpha[2] + sw[2] * alpha[1] + z[1] * ww[2] + z[2] * ww[1];
  }
};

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
  int pairs = 0;
  for (int k = 0; k < tree.block_count(); ++k) {
    for (int i = tree.last_dof(tree.block_body(k)); i >= 0;
         i = m->dof_parentid[i]) {
      on_path_(i, k) = 1;
      ++pairs;
    }
  }
  pair_axis_.resize(6, pairs);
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
  // Power is frame-invariant: S_iᵀ (X* f) = (X S_i)ᵀ f, so each dof's axis
  // goes to the frame of every body beyond it (6 numbers) rather than the
  // body's 10 forces to the world's.
  int pair = 0;
  for (int k = 0; k < tree_.block_count(); ++k) {
    const int b = tree_.block_body(k);
    for (int i = tree_.last_dof(b); i >= 0; i = m->dof_parentid[i]) {
      MotionToBody(axis_.col(i).data(), d->xmat + 9 * b, d->xpos + 3 * b,
                   pair_axis_.col(pair++).data());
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
  // that frame, pair_axis_) of every dof between it and the world; the blocks
  // of the other dofs are zero. Every entry of y is written once (no pass of
  // zeros first).
  int pair = 0;
  for (int k = 0; k < tree_.block_count(); ++k) {
    const int b = tree_.block_body(k);
    const double* r = d->xmat + 9 * b;
    const double* p = d->xpos + 3 * b;
    double acc[6], vel[6], velv[6];
    MotionToBody(acc_.col(b).data(), r, p, acc);
    MotionToBody(vel_.col(b).data(), r, p, vel);
    MotionToBody(velv_.col(b).data(), r, p, velv);
    const BodyForce kb(acc, vel, velv);
    const int col0 = kBodyParams * k;
    for (int i = 0; i < nv; ++i) {
      if (!on_path_(i, k))
        y.row(i).template segment<kBodyParams>(col0).setZero();
    }
    for (int i = tree_.last_dof(b); i >= 0; i = m->dof_parentid[i]) {
      double row[kBodyParams];
      kb.Row(pair_axis_.col(pair++).data(), row);
      y.row(i).template segment<kBodyParams>(col0) =
          Eigen::Map<const Eigen::Matrix<double, 1, kBodyParams>>(row);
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
  StateSampler sample(0x1dea5eedULL);  // the same states on every platform
  Eigen::MatrixXd stacked(states * n, p);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < states; ++k) {
    for (int i = 0; i < n; ++i) {
      const bool hinge = m->jnt_type[m->dof_jntid[i]] == mjJNT_HINGE;
      q(i) = hinge ? sample.Uniform(-M_PI, M_PI) : sample.Uniform(-0.5, 0.5);
      qd(i) = sample.Uniform(-3, 3);
      qdd(i) = sample.Uniform(-10, 10);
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
