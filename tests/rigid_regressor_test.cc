// Method §13's generic regressor against the engine itself: (i) Y(q, q̇, q̇, q̈)
// Θ_true = mj_inverse's qfrc_inverse, (ii) M̂(q; Θ_true) = mj_fullM, (iii)
// xᵀ(Ṁ − 2C)x = 0 with Ṁ by central differences of mj_fullM; on the shipped
// models and on 50 seeded random trees. The oracles are MuJoCo's recursions
// (mj_rne inside mj_inverse, mj_crb behind mj_fullM), which share no code with
// the regressor.
#include "plants/rigid/rigid_regressor.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/QR>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "plants/planar_arm2/arm_model.h"
#include "test_util.h"

namespace rfpt {
namespace {

namespace tu = testing_util;
using Eigen::MatrixXd;
using Eigen::VectorXd;

MjModelPtr LoadFile(const std::filesystem::path& path) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (m == nullptr)
    throw std::runtime_error(path.string() + ": " + std::string(error));
  return m;
}

MjModelPtr LoadText(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "tree.xml", static_cast<int>(xml.size())))
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  const int i = mj_findFileVFS(vfs.get(), "tree.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = "";
  MjModelPtr m(mj_loadXML("tree.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (m == nullptr)
    throw std::runtime_error("random tree: " + std::string(error) + "\n" + xml);
  return m;
}

struct State {
  VectorXd q, qd, qdd;
};

State RandomState(const mjModel* m, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  State s{VectorXd(m->nv), VectorXd(m->nv), VectorXd(m->nv)};
  for (int i = 0; i < m->nv; ++i) {
    const bool hinge = m->jnt_type[m->dof_jntid[i]] == mjJNT_HINGE;
    s.q(i) = (hinge ? M_PI : 0.3) * unit(rng);
    s.qd(i) = 3 * unit(rng);
    s.qdd(i) = 10 * unit(rng);
  }
  return s;
}

void SetQ(const mjModel* m, mjData* d, const VectorXd& q) {
  for (int i = 0; i < m->nv; ++i)
    d->qpos[m->jnt_qposadr[m->dof_jntid[i]]] = q(i);
}

// The engine's inverse dynamics at (q, q̇, q̈).
VectorXd EngineInverse(const mjModel* m, mjData* d, const State& s) {
  SetQ(m, d, s.q);
  for (int i = 0; i < m->nv; ++i) {
    d->qvel[i] = s.qd(i);
    d->qacc[i] = s.qdd(i);
  }
  mj_inverse(m, d);
  return Eigen::Map<const VectorXd>(d->qfrc_inverse, m->nv);
}

// The engine's joint-space inertia at q.
MatrixXd EngineInertia(const mjModel* m, mjData* d, const VectorXd& q) {
  SetQ(m, d, q);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(
      m->nv, m->nv);
  mj_fullM(m, full.data(), d->qM);
  return full;
}

VectorXd Force(RigidRegressor& y, const VectorXd& q, const VectorXd& qd,
               const VectorXd& v, const VectorXd& a, const VectorXd& theta) {
  return y.Evaluate(q.data(), qd.data(), v.data(), a.data()) * theta;
}

// M̂(q; Θ) = ∂(YΘ)/∂a column by column (method §8).
MatrixXd RegressorInertia(RigidRegressor& y, const VectorXd& q,
                          const VectorXd& theta) {
  const int n = static_cast<int>(q.size());
  const VectorXd zero = VectorXd::Zero(n);
  const VectorXd base = Force(y, q, zero, zero, zero, theta);
  MatrixXd out(n, n);
  for (int j = 0; j < n; ++j)
    out.col(j) = Force(y, q, zero, zero, VectorXd::Unit(n, j), theta) - base;
  return out;
}

struct Errors {
  double inverse = 0;  // (i)  max |YΘ − τ| / max |τ|
  double inertia = 0;  // (ii) max |M̂ − M| / max |M|
  double skew = 0;  // (iii) |xᵀ(Ṁ − 2C)x| / (max(‖Ṁ‖, ‖M‖ ‖q̇‖) ‖x‖²)
};

Errors CheckModel(const mjModel* m, int states, unsigned seed) {
  const RigidTree tree(m);
  RigidRegressor y(tree);
  const VectorXd theta = tree.ThetaTrue();
  VectorXd undamped = theta;
  for (int i = 0; i < m->nv; ++i) undamped(tree.damping_column(i)) = 0;
  MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  Errors e;
  const int n = m->nv;
  for (int k = 0; k < states; ++k) {
    const State s = RandomState(m, rng);
    const VectorXd tau = EngineInverse(m, d, s);
    const VectorXd ours = Force(y, s.q, s.qd, s.qd, s.qdd, theta);
    e.inverse = std::max(e.inverse, (ours - tau).cwiseAbs().maxCoeff() /
                                        tau.cwiseAbs().maxCoeff());

    const MatrixXd mass = EngineInertia(m, d, s.q);
    e.inertia = std::max(
        e.inertia,
        (RegressorInertia(y, s.q, theta) - mass).cwiseAbs().maxCoeff() /
            mass.cwiseAbs().maxCoeff());

    // Ṁ along q̇ by central differences; C(q, q̇) x = Y(q, q̇, x, 0)Θ' − Y(q,
    // q̇, 0, 0)Θ' with Θ' = Θ_true without damping (D v is Y's too).
    const double eps = 1e-6;
    const MatrixXd mdot = (EngineInertia(m, d, s.q + eps * s.qd) -
                           EngineInertia(m, d, s.q - eps * s.qd)) /
                          (2 * eps);
    const VectorXd zero = VectorXd::Zero(n);
    const VectorXd bias = Force(y, s.q, s.qd, zero, zero, undamped);
    MatrixXd c(n, n);
    for (int j = 0; j < n; ++j) {
      c.col(j) =
          Force(y, s.q, s.qd, VectorXd::Unit(n, j), zero, undamped) - bias;
    }
    VectorXd x(n);
    for (int i = 0; i < n; ++i) x(i) = unit(rng);
    const double residual = std::abs(x.dot((mdot - 2 * c) * x));
    // Relative to Ṁ's size, or to ‖M‖ ‖q̇‖ where Ṁ = 0 (every body hung from
    // the world by one joint: C = 0 and the residual is rounding).
    const double scale =
        std::max(mdot.norm(), mass.norm() * s.qd.norm()) * x.squaredNorm();
    e.skew = std::max(e.skew, residual / scale);
  }
  return e;
}

void ExpectModelPasses(const std::filesystem::path& file) {
  const MjModelPtr m = LoadFile(file);
  const Errors e = CheckModel(m.get(), 1000, 7);
  EXPECT_LE(e.inverse, 1e-9) << file;
  EXPECT_LE(e.inertia, 1e-9) << file;
  EXPECT_LE(e.skew, 1e-6) << file;
  std::cout << file.filename().string() << ": (i) " << e.inverse << "  (ii) "
            << e.inertia << "  (iii) " << e.skew << "\n";
}

TEST(RigidRegressor, PlanarArmThroughTheGenericPath) {
  ExpectModelPasses(tu::ShippedModel("planar_arm2.xml"));
}
TEST(RigidRegressor, SpatialArm3) {
  ExpectModelPasses(tu::ShippedModel("spatial_arm3.xml"));
}
TEST(RigidRegressor, Arm6) { ExpectModelPasses(tu::ShippedModel("arm6.xml")); }
TEST(RigidRegressor, BranchedTreeWithSlide) {
  ExpectModelPasses(tu::ShippedModel("branched_tree.xml"));
}
TEST(RigidRegressor, ShippedRigidArm) {
  ExpectModelPasses(tu::ShippedModel("planar_arm2_rigid.xml"));
}

// The arm's two parameterisations give the same forces (issue 26's 1e-12).
TEST(RigidRegressor, PlanarArmEqualsItsOwnRegressor) {
  const auto arm = LoadPlant(tu::ShippedModel("planar_arm2.xml"));
  const MjModelPtr m = LoadFile(tu::ShippedModel("planar_arm2.xml"));
  const RigidTree tree(m.get());
  ASSERT_EQ(tree.param_count(), 2 * 10 + 2 * 2);
  RigidRegressor y(tree);
  const VectorXd theta = tree.ThetaTrue();
  const ArmModel::Theta arm_theta = arm->theta_true();
  std::mt19937 rng(11);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const State s = RandomState(m.get(), rng);
    const VectorXd v = VectorXd::Random(2);
    const VectorXd ours = Force(y, s.q, s.qd, v, s.qdd, theta);
    const ArmModel::Vec theirs = ArmModel::Y(s.q, s.qd, v, s.qdd) * arm_theta;
    worst = std::max(worst, (ours - theirs).cwiseAbs().maxCoeff() /
                                theirs.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

// The shipped generic copy of the arm (models/planar_arm2_rigid.xml, no
// rfpt_plant tag) through the loader: the generic plant, whose Y Θ_true is
// the hand-derived arm's Y Θ_true at random states (the same forces, so the
// same arm).
TEST(RigidRegressor, ShippedRigidArmEqualsTheHandDerivedArm) {
  const auto arm = LoadPlant(tu::ShippedModel("planar_arm2.xml"));
  const auto rigid = LoadPlant(tu::ShippedModel("planar_arm2_rigid.xml"));
  ASSERT_EQ(arm->type_name(), "planar_arm2");
  ASSERT_EQ(rigid->type_name(), "rigid");
  ASSERT_EQ(rigid->dof(), 2);
  ASSERT_EQ(rigid->num_params(), 24);
  const VectorXd theta = rigid->theta_true();
  const ArmModel::Theta arm_theta = arm->theta_true();
  Eigen::Matrix<double, 2, 24, Eigen::RowMajor> y;
  std::mt19937 rng(12);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const State s = RandomState(rigid->model(), rng);
    const VectorXd v = VectorXd::Random(2);
    rigid->EvalRegressor(s.q.data(), s.qd.data(), v.data(), s.qdd.data(),
                         y.data());
    const VectorXd ours = y * theta;
    const ArmModel::Vec theirs = ArmModel::Y(s.q, s.qd, v, s.qdd) * arm_theta;
    worst = std::max(worst, (ours - theirs).cwiseAbs().maxCoeff() /
                                theirs.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
  std::cout << "planar_arm2_rigid.xml against the arm: " << worst << "\n";
}

TEST(RigidRegressor, NamesAndThetaFollowSection13) {
  const MjModelPtr m = LoadFile(tu::ShippedModel("spatial_arm3.xml"));
  const RigidTree tree(m.get());
  ASSERT_EQ(tree.param_count(), 36);
  const std::vector<std::string> names = tree.ParamNames();
  EXPECT_EQ(names[0], "base_link.m");
  EXPECT_EQ(names[11], "upper_arm.mc_x");
  EXPECT_EQ(names[29], "forearm.I_yz");
  EXPECT_EQ(names[30], "waist.damping");
  EXPECT_EQ(names[35], "elbow.armature");
  const VectorXd theta = tree.ThetaTrue();
  const int forearm = mj_name2id(m.get(), mjOBJ_BODY, "forearm");
  EXPECT_EQ(theta(20), m->body_mass[forearm]);
  EXPECT_DOUBLE_EQ(theta(21),
                   m->body_mass[forearm] * m->body_ipos[3 * forearm]);
  EXPECT_EQ(theta(32), 0.5);   // shoulder.damping
  EXPECT_EQ(theta(33), 0.02);  // shoulder.armature
  EXPECT_EQ(theta(34), 0.3);   // elbow.damping
  // The trace of I about the origin: Σ diag(inertia) + 2 m ‖c‖².
  const double* c = m->body_ipos + 3 * forearm;
  const double trace =
      m->body_inertia[3 * forearm] + m->body_inertia[3 * forearm + 1] +
      m->body_inertia[3 * forearm + 2] +
      2 * m->body_mass[forearm] * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  EXPECT_NEAR(theta(24) + theta(25) + theta(26), trace, 1e-14);
}

TEST(RigidRegressor, RefusesBallJoints) {
  const MjModelPtr m = LoadText(
      "<mujoco><worldbody><body><joint name=\"wrist\" type=\"ball\"/>"
      "<geom size=\"0.1\"/></body></worldbody></mujoco>");
  try {
    RigidTree tree(m.get());
    FAIL() << "accepted a ball joint";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"wrist\""), std::string::npos)
        << e.what();
  }
}

// A random tree: bodies hung from random earlier bodies, 0–2 joints each
// (hinge or slide, random axes and anchors), random inertial frames, masses,
// inertias, damping and armature; gravity on, off, or disabled by the flag.
std::string RandomTree(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), pos01(0, 1);
  auto vec = [&](double scale) {
    std::ostringstream s;
    s << scale * unit(rng) << " " << scale * unit(rng) << " "
      << scale * unit(rng);
    return s.str();
  };
  const int bodies = 1 + static_cast<int>(rng() % 7);
  std::vector<std::vector<std::string>> children(bodies + 1);
  std::vector<std::string> text(bodies + 1);
  int joints = 0;
  for (int b = 1; b <= bodies; ++b) {
    const int parent = static_cast<int>(rng() % b);
    std::ostringstream s;
    s << "<body name=\"b" << b << "\" pos=\"" << vec(0.4) << "\" euler=\""
      << vec(M_PI) << "\">";
    // Body 1 moves (N ≥ 1); others have 0 (welded), 1 or 2 joints.
    const auto roll = rng() % 10;
    const int nj = b == 1 ? 1 + static_cast<int>(roll % 2)
                          : (roll < 2   ? 0
                             : roll < 9 ? 1
                                        : 2);
    for (int j = 0; j < nj; ++j) {
      const bool slide = rng() % 3 == 0;
      s << "<joint name=\"j" << joints++ << "\" type=\""
        << (slide ? "slide" : "hinge") << "\" axis=\"" << vec(1) << "\" pos=\""
        << vec(0.2) << "\" damping=\"" << (rng() % 4 == 0 ? 0 : 2 * pos01(rng))
        << "\" armature=\"" << (rng() % 3 == 0 ? 0 : 0.3 * pos01(rng))
        << "\"/>";
    }
    // Principal moments that satisfy the triangle inequality.
    const double i1 = 0.01 + 0.2 * pos01(rng), i2 = 0.01 + 0.2 * pos01(rng);
    const double i3 = std::abs(i1 - i2) + 0.01 +
                      (i1 + i2 - std::abs(i1 - i2) - 0.02) * pos01(rng);
    s << "<inertial pos=\"" << vec(0.3) << "\" euler=\"" << vec(M_PI)
      << "\" mass=\"" << 0.1 + 5 * pos01(rng) << "\" diaginertia=\"" << i1
      << " " << i2 << " " << i3 << "\"/>";
    text[b] = s.str();
    children[parent].push_back(std::to_string(b));
  }
  // Emit the bodies nested under their parents.
  std::function<std::string(int)> emit = [&](int b) {
    std::string out = b == 0 ? "" : text[b];
    for (const std::string& c : children[b]) out += emit(std::stoi(c));
    return b == 0 ? out : out + "</body>";
  };
  std::ostringstream xml;
  const int gravity = static_cast<int>(rng() % 3);
  xml << "<mujoco><compiler angle=\"radian\"/><option gravity=\""
      << (gravity == 1 ? "0 0 0" : vec(10)) << "\"><flag contact=\"disable\""
      << (gravity == 2 ? " gravity=\"disable\"" : "") << "/></option>"
      << "<worldbody>" << emit(0) << "</worldbody></mujoco>";
  return xml.str();
}

TEST(RigidRegressor, FiftyRandomTrees) {
  Errors worst;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const std::string xml = RandomTree(seed);
    const MjModelPtr m = LoadText(xml);
    const Errors e = CheckModel(m.get(), 200, seed);
    EXPECT_LE(e.inverse, 1e-9) << "seed " << seed << "\n" << xml;
    EXPECT_LE(e.inertia, 1e-9) << "seed " << seed << "\n" << xml;
    EXPECT_LE(e.skew, 1e-6) << "seed " << seed << "\n" << xml;
    worst.inverse = std::max(worst.inverse, e.inverse);
    worst.inertia = std::max(worst.inertia, e.inertia);
    worst.skew = std::max(worst.skew, e.skew);
  }
  std::cout << "50 random trees: (i) " << worst.inverse << "  (ii) "
            << worst.inertia << "  (iii) " << worst.skew << "\n";
}

// Writes Θ into a copy of the model the engine reads (the oracle's own
// inverse of Θ_true: c = h/m, the inertia about the centre of mass from the
// one about the origin, its principal axes as body_iquat).
void SetTheta(mjModel* m, const RigidTree& tree, const VectorXd& theta) {
  for (int k = 0; k < tree.block_count(); ++k) {
    const int b = tree.block_body(k);
    const double* pi = theta.data() + 10 * k;
    const double mass = pi[0];
    const Eigen::Vector3d c = Eigen::Vector3d(pi[1], pi[2], pi[3]) / mass;
    Eigen::Matrix3d origin;
    origin << pi[4], pi[7], pi[8], pi[7], pi[5], pi[9], pi[8], pi[9], pi[6];
    const Eigen::Matrix3d com =
        origin - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() -
                         c * c.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(com);
    Eigen::Matrix3d r = eig.eigenvectors();
    if (r.determinant() < 0) r.col(2) *= -1;
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rm = r;
    mju_mat2Quat(m->body_iquat + 4 * b, rm.data());
    m->body_mass[b] = mass;
    for (int i = 0; i < 3; ++i) {
      m->body_ipos[3 * b + i] = c(i);
      m->body_inertia[3 * b + i] = eig.eigenvalues()(i);
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    m->dof_damping[i] = theta(tree.damping_column(i));
    m->dof_armature[i] = theta(tree.armature_column(i));
  }
}

// Column k of Y(q, q̇, q̇, q̈) is the engine's response to Θ_k: the central
// difference of mj_inverse's force in the model rewritten with Θ_true ± δ e_k
// (the force is linear in Θ, so the difference is exact up to rounding).
MatrixXd EngineColumns(const mjModel* model, const RigidTree& tree,
                       const State& s) {
  MjModelPtr copy(mj_copyModel(nullptr, model));
  MjDataPtr data(mj_makeData(copy.get()));
  const VectorXd theta = tree.ThetaTrue();
  MatrixXd y(model->nv, tree.param_count());
  for (int k = 0; k < tree.param_count(); ++k) {
    const double delta = 1e-4 * std::max(1.0, std::abs(theta(k)));
    VectorXd plus = theta, minus = theta;
    plus(k) += delta;
    minus(k) -= delta;
    SetTheta(copy.get(), tree, plus);
    const VectorXd up = EngineInverse(copy.get(), data.get(), s);
    SetTheta(copy.get(), tree, minus);
    y.col(k) = (up - EngineInverse(copy.get(), data.get(), s)) / (2 * delta);
  }
  return y;
}

// Every column of Y, not only Y Θ_true: max |Y − Y_engine| / max |Y_engine|.
double WorstColumnError(const mjModel* m, int states, unsigned seed) {
  const RigidTree tree(m);
  RigidRegressor y(tree);
  std::mt19937 rng(seed);
  double worst = 0;
  for (int k = 0; k < states; ++k) {
    const State s = RandomState(m, rng);
    const MatrixXd engine = EngineColumns(m, tree, s);
    const MatrixXd ours =
        y.Evaluate(s.q.data(), s.qd.data(), s.qd.data(), s.qdd.data());
    worst = std::max(worst, (ours - engine).cwiseAbs().maxCoeff() /
                                engine.cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(RigidRegressor, EveryColumnIsTheEnginesResponse) {
  for (const char* file : {"planar_arm2.xml", "spatial_arm3.xml", "arm6.xml",
                           "branched_tree.xml", "planar_arm2_rigid.xml"}) {
    const MjModelPtr m = LoadFile(tu::ShippedModel(file));
    const double worst = WorstColumnError(m.get(), 20, 3);
    EXPECT_LE(worst, 1e-7) << file;
    std::cout << file << ": columns " << worst << "\n";
  }
  double worst = 0;
  for (unsigned seed = 101; seed <= 110; ++seed) {
    const MjModelPtr m = LoadText(RandomTree(seed));
    worst = std::max(worst, WorstColumnError(m.get(), 5, seed));
  }
  EXPECT_LE(worst, 1e-7) << "random trees";
  std::cout << "10 random trees: columns " << worst << "\n";
}

// The row-major form writes every entry (a scratch buffer full of NaN comes
// back as Y), and the kinematics kept for a repeated q change nothing: the
// same numbers as a fresh regressor's, bit for bit, in any call order.
TEST(RigidRegressor, RowMajorFormAndRepeatedStatesAreExact) {
  const MjModelPtr m = LoadFile(tu::ShippedModel("branched_tree.xml"));
  const RigidTree tree(m.get());
  RigidRegressor used(tree);
  const int n = tree.dof_count(), p = tree.param_count();
  std::vector<double> q1(n), q2(n), qd(n), v(n), a(n);
  for (int i = 0; i < n; ++i) {
    q1[i] = 0.3 * i - 0.5;
    q2[i] = -0.2 * i + 0.1;
    qd[i] = 0.7 - 0.1 * i;
    v[i] = 0.2 * i;
    a[i] = 1.5 - 0.4 * i;
  }
  using RowMajor =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (const std::vector<double>* q : {&q1, &q1, &q2, &q1, &q2, &q2}) {
    RigidRegressor fresh(tree);
    const MatrixXd expected =
        fresh.Evaluate(q->data(), qd.data(), v.data(), a.data());
    RowMajor out = RowMajor::Constant(n, p, std::nan(""));
    used.EvaluateRowMajor(q->data(), qd.data(), v.data(), a.data(), out.data());
    EXPECT_TRUE(MatrixXd(out) == expected);
    EXPECT_TRUE(used.Evaluate(q->data(), qd.data(), v.data(), a.data()) ==
                expected);
  }
}

// The planar arm through the generic path: 9 of 24. Its planar forces see, of
// each link, m c_x, m c_z (gravity, and link 2's coupling through l1) and the
// inertia about y, lumped as ZZ1 + terms of link 2 (with the shoulder's
// armature), MX1, MZ1, ZZ2, MX2, MZ2; then the elbow's armature (M22 only)
// and the two dampings. The arm's own 7 lumped parameters assume the centres
// of mass on the links' x axes (no MZ) and keep a2 = m2 l1 lc2 and a5 =
// g m2 lc2 apart, so its space differs; the oracle is the engine's columns.
// The rank of the engine's columns stacked over random states.
int EngineRank(const mjModel* m, const RigidTree& tree, int states) {
  std::mt19937 rng(2);
  const int n = m->nv;
  MatrixXd stacked(n * states, tree.param_count());
  for (int k = 0; k < states; ++k) {
    stacked.middleRows(n * k, n) = EngineColumns(m, tree, RandomState(m, rng));
  }
  for (int c = 0; c < stacked.cols(); ++c) {
    const double norm = stacked.col(c).norm();
    if (norm > 1e-6) {
      stacked.col(c) /= norm;
    } else {
      stacked.col(c).setZero();  // rounding of a parameter no force sees
    }
  }
  Eigen::ColPivHouseholderQR<MatrixXd> qr(stacked);
  qr.setThreshold(1e-6);
  return static_cast<int>(qr.rank());
}

TEST(RigidIdentifiability, PlanarArmHasNineOfTwentyFour) {
  const MjModelPtr m = LoadFile(tu::ShippedModel("planar_arm2.xml"));
  const RigidTree tree(m.get());
  EXPECT_EQ(IdentifiableRank(tree), 9);
  EXPECT_EQ(EngineRank(m.get(), tree, 40), 9);
}

// One body on a slide: without gravity only m + armature (both multiply q̈)
// and the damping show; gravity along the slide tells m from the armature.
TEST(RigidIdentifiability, SlideSeesMassArmatureAndDamping) {
  const std::string body =
      R"(<worldbody><body><joint type="slide" axis="1 0 0" damping="1"
         armature="0.1"/><geom size="0.1" mass="2"/></body></worldbody>)";
  const MjModelPtr flat = LoadText(
      "<mujoco><option gravity=\"0 0 0\"><flag contact=\"disable\"/>"
      "</option>" +
      body + "</mujoco>");
  EXPECT_EQ(IdentifiableRank(RigidTree(flat.get())), 2);
  const MjModelPtr tilted = LoadText(
      "<mujoco><option gravity=\"-3 0 -9\"><flag contact=\"disable\"/>"
      "</option>" +
      body + "</mujoco>");
  EXPECT_EQ(IdentifiableRank(RigidTree(tilted.get())), 3);
}

TEST(RigidIdentifiability, ShippedModels) {
  for (const char* file : {"spatial_arm3.xml", "arm6.xml", "branched_tree.xml",
                           "planar_arm2_rigid.xml"}) {
    const MjModelPtr m = LoadFile(tu::ShippedModel(file));
    const RigidTree tree(m.get());
    const int rank = IdentifiableRank(tree);
    EXPECT_EQ(rank, EngineRank(m.get(), tree, 60)) << file;
    EXPECT_LT(rank, tree.param_count()) << file;
    std::cout << file << ": identifiable: " << rank << " of "
              << tree.param_count() << "\n";
  }
}

// Not a check: what one Y costs on the six-joint arm (printed).
TEST(RigidRegressor, TimingOfArm6) {
  const MjModelPtr m = LoadFile(tu::ShippedModel("arm6.xml"));
  const RigidTree tree(m.get());
  RigidRegressor y(tree);
  std::mt19937 rng(5);
  const State s = RandomState(m.get(), rng);
  double sink = 0;
  const int reps = 20000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) {
    sink +=
        y.Evaluate(s.q.data(), s.qd.data(), s.qd.data(), s.qdd.data())(0, 0);
  }
  const auto t1 = std::chrono::steady_clock::now();
  MjDataPtr d(mj_makeData(m.get()));
  const auto t2 = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) mj_step(m.get(), d.get());
  const auto t3 = std::chrono::steady_clock::now();
  const double ny =
      std::chrono::duration<double, std::nano>(t1 - t0).count() / reps;
  const double ns =
      std::chrono::duration<double, std::nano>(t3 - t2).count() / reps;
  std::cout << "arm6: Y " << ny << " ns, mj_step " << ns << " ns (sink " << sink
            << ")\n";
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace rfpt
