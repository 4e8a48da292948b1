// The regressor of method §13's generic rigid-body plant: any tree of hinge
// and slide joints, its Y(q, q̇, v, a) computed from the engine's kinematics
// (body frames xpos/xmat, joint axes xaxis/xanchor after mj_kinematics at q).
//
//   Y(q, q̇, v, a) Θ = M(q) a + C(q, q̇) v + g(q) + D v
//
// Θ holds, for each moving body with mass (in body order), its 10 inertial
// parameters π_b = (m, m c_x, m c_y, m c_z, I_xx, I_yy, I_zz, I_xy, I_xz,
// I_yz) with c the centre of mass and I the inertia about the body frame's
// origin, both in the body frame; then for each dof its damping and armature.
//
// C is the factorisation for which Ṁ − 2C is skew-symmetric (Slotine–Li): with
// J_b the world spatial Jacobian of body b, I_b its spatial inertia and
// V_b = J_b q̇ (all in world coordinates about the world origin),
//   C(q, q̇) v = Σ_b J_bᵀ [I_b J̇_b v + V_b ×* (I_b J_b v)],
// since İ_b = V_b×* I_b − I_b V_b× makes Ṁ − 2C = Σ_b (J̇_bᵀ I_b J_b −
// J_bᵀ I_b J̇_b) + J_bᵀ(−V_b×* I_b − I_b V_b×)J_b, a sum of skew matrices.
// For v = q̇ it is the Newton–Euler bias force (V×V = 0).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plant/mujoco_util.h"

namespace rfpt {

// The columns of one body's block of Θ (method §13).
enum RigidBodyColumn : int {
  kBodyMass = 0,  // m            [kg]
  kBodyMcx = 1,   // m c_x        [kg m]
  kBodyMcy = 2,   // m c_y
  kBodyMcz = 3,   // m c_z
  kBodyIxx = 4,   // I_xx about the body origin, body frame  [kg m²]
  kBodyIyy = 5,
  kBodyIzz = 6,
  kBodyIxy = 7,
  kBodyIxz = 8,
  kBodyIyz = 9,
};
inline constexpr int kBodyParams = 10;
// Each dof's two columns after the body blocks: damping, then armature.
inline constexpr int kDofParams = 2;

// The tree of a compiled model as the regressor sees it: which bodies carry a
// block of Θ, how the dofs chain, Θ_true and its names. Immutable; shares the
// model with its owner, who keeps it alive.
class RigidTree {
 public:
  // Throws std::invalid_argument, one line naming the element and attribute,
  // for a model §13 refuses (RefuseUnsupportedRigidModel).
  explicit RigidTree(const mjModel* m);

  const mjModel* model() const { return m_; }
  int dof_count() const { return m_->nv; }                                 // N
  int param_count() const { return kBodyParams * nblocks_ + 2 * m_->nv; }  // P
  int block_count() const { return static_cast<int>(block_body_.size()); }
  // The MuJoCo body of block k, and the block of a body (−1: none).
  int block_body(int k) const { return block_body_[k]; }
  int body_block(int body) const { return body_block_[body]; }
  // The columns of dof i's damping and armature.
  int damping_column(int i) const { return kBodyParams * nblocks_ + 2 * i; }
  int armature_column(int i) const { return damping_column(i) + 1; }
  // The last dof on the path from `body` to the world (−1: welded to it);
  // the rest follow through mjModel::dof_parentid.
  int last_dof(int body) const { return last_dof_[body]; }

  // Θ_true from the compiled model (I = R diag(inertia) Rᵀ + m(‖c‖² 𝟙 − c cᵀ),
  // R from body_iquat, c = body_ipos).
  Eigen::VectorXd ThetaTrue() const;
  // `<body>.m`, `<body>.mc_x`, …, `<joint>.damping`, `<joint>.armature`.
  std::vector<std::string> ParamNames() const;
  std::vector<std::string> ParamUnits() const;

 private:
  const mjModel* m_;
  int nblocks_ = 0;
  std::vector<int> block_body_, body_block_, last_dof_;
};

// Y(q, q̇, v, a) for a RigidTree. Owns the workspace (an mjData for the
// kinematics and every buffer), sized once here: Evaluate allocates nothing.
// One per thread; the tree (and its model) must outlive it.
class RigidRegressor {
 public:
  explicit RigidRegressor(const RigidTree& tree);

  const RigidTree& tree() const { return tree_; }
  // Y(q, q̇, v, a), N × P; q, q̇, v, a in dof order (N entries each). The
  // result lives in the workspace until the next call.
  const Eigen::MatrixXd& Evaluate(const double* q, const double* qd,
                                  const double* v, const double* a);
  // The same, row-major N × P into y (PlantEquations' layout).
  void EvaluateRowMajor(const double* q, const double* qd, const double* v,
                        const double* a, double* y);

 private:
  const RigidTree& tree_;
  MjDataPtr data_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> axis_;  // S_i per dof, world
  // X_b S_i per (block, dof on its path) pair, in Fill's order (blocks in
  // order, each one's dofs from its last towards the world): depends on q
  // alone, so it is kept with the kinematics.
  Eigen::Matrix<double, 6, Eigen::Dynamic> pair_axis_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> vel_;   // V_b = J_b q̇ per body
  Eigen::Matrix<double, 6, Eigen::Dynamic> velv_;  // W_b = J_b v per body
  Eigen::Matrix<double, 6, Eigen::Dynamic> acc_;   // J_b a + J̇_b v − a_g
  Eigen::MatrixXd y_;
  Eigen::VectorXd last_q_;  // the q of the kinematics in data_ and axis_
  bool has_q_ = false;
  // 1 where dof i lies between block k's body and the world.
  Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic> on_path_;

  // mj_kinematics at q, each dof's world axis into axis_ and each pair's
  // body-frame axis into pair_axis_.
  void Kinematics(const double* q);
  // Y(q, q̇, v, a) into y (N × P, either layout): every entry written.
  template <class Out>
  void Fill(const double* q, const double* qd, const double* v, const double* a,
            Out& y);
};

// How many of Θ's P entries the forces determine: the rank of Y(q, q̇, q̇, q̈)
// stacked over `states` random states (fixed seed: hinge angles in [−π, π],
// slides in [−0.5, 0.5] m, q̇ in [−3, 3], q̈ in [−10, 10]), its columns scaled
// to unit norm, counting singular values above 1e-9 of the largest. A
// column below 1e-10 of the largest column's norm (a parameter no force
// depends on, up to rounding) counts as zero.
int IdentifiableRank(const RigidTree& tree, int states = 200);

}  // namespace rfpt
