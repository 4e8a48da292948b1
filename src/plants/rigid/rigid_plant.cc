// Method §13's generic plant: the PlantModel around RigidTree and
// RigidRegressor, and its P0 against the engine.
#include "plants/rigid/rigid_plant.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/controller.h"
#include "control/inertia.h"
#include "control/run_time_controllers.h"
#include "plants/rigid/rigid_model_checks.h"
#include "plants/rigid/rigid_regressor.h"
#include "plants/state_sampler.h"

namespace rfpt {
namespace {

// Method §13 (as §8.2): Θ̂_0 = 0.6 Θ_true.
constexpr double kInitialModelFactor = 0.6;

using DynVec = Eigen::VectorXd;
using DynMat = Eigen::MatrixXd;

PlantCheckResult Part(std::string check, std::string claim,
                      std::string quantity, double tolerance) {
  PlantCheckResult r;
  r.check = std::move(check);
  r.claim = std::move(claim);
  r.quantity = std::move(quantity);
  r.reference = "§13";
  r.tolerance = tolerance;
  return r;
}

// Records one comparison's relative error; false once it is not finite.
bool Note(PlantCheckResult& r, double rel) {
  r.steps += 1;
  if (!std::isfinite(rel)) {
    r.finite = false;
    return false;
  }
  r.max_error = std::max(r.max_error, rel);
  return true;
}

class RigidPlant final : public PlantModel {
 public:
  RigidPlant(MjModelPtr model, const std::filesystem::path& path)
      : PlantModel("rigid", std::move(model), path) {
    const mjModel* m = this->model();
    try {
      RefuseUnsupportedRigidModel(m);
    } catch (const std::invalid_argument& e) {
      Fail(e.what());
    }
    BindDofs("ghost");
    tree_ = std::make_unique<RigidTree>(m);
    const int n = tree_->dof_count(), p = tree_->param_count();
    if (n > kMaxAxes) {
      Fail("N = " + std::to_string(n) + " joints exceed the " +
           std::to_string(kMaxAxes) + " a run takes (kMaxAxes, core/axes.h)");
    }
    const DynVec theta = tree_->ThetaTrue();
    theta_true_ = theta;
    theta_initial_ = kInitialModelFactor * theta_true_;
    const std::vector<std::string> names = tree_->ParamNames();
    const std::vector<std::string> units = tree_->ParamUnits();
    for (int k = 0; k < p; ++k) {
      const bool mass = k < kBodyParams * tree_->block_count() &&
                        k % kBodyParams == kBodyMass;
      params_.push_back({names[k], names[k], units[k], mass});
    }
    for (int i = 0; i < n; ++i) {
      const bool hinge = m->jnt_type[m->dof_jntid[i]] == mjJNT_HINGE;
      axes_.push_back({"q" + std::to_string(i + 1), hinge ? "rad" : "m",
                       hinge ? "N m" : "N"});
    }
    free_.reserve(16);
  }

  ~RigidPlant() override;

  // The engine writes every force itself (inertia, Coriolis, gravity, the
  // joints' damping): nothing to add.
  void AddPassiveForce(mjData*) const override {}

  std::vector<PlantCheckResult> SelfCheck(double duration) const override {
    std::vector<PlantCheckResult> parts = StateChecks();
    parts.push_back(EnergyCheck(duration));
    return parts;
  }

  std::vector<std::string> Notes() const override {
    return {"identifiable: " + std::to_string(IdentifiableRank(*tree_)) +
            " of " + std::to_string(tree_->param_count()) +
            " (rank of Y stacked over 200 random states)"};
  }

  // The built-ins at this model's N and P (control/run_time_controllers.h).
  std::unique_ptr<Controller> MakeBuiltin(
      std::string_view name, const ControllerConfig& config) const override {
    return MakeRunTimeBuiltin(name, config, *this);
  }

  void EvalRegressor(const double* q, const double* qd, const double* v,
                     const double* a, double* y) const override {
    Lease lease(*this);
    lease->EvaluateRowMajor(q, qd, v, a, y);
  }

  // M̂(q; Θ) column by column (method §8); clamp: symmetrised, eigenvalues
  // at ≥ kMinInertiaEigenvalue.
  void EvalInertia(const double* q, const double* theta, bool clamp,
                   double* out) const override {
    using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                              kMaxAxes, kMaxAxes>;
    using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes, 1>;
    const int n = dof();
    const Eigen::Map<const Eigen::VectorXd> th(theta, num_params());
    Lease lease(*this);
    // noalias: each product straight into inline storage (no temporary).
    Vec zero = Vec::Zero(n), unit = Vec::Zero(n), base(n);
    base.noalias() =
        lease->Evaluate(q, zero.data(), zero.data(), zero.data()) * th;
    Mat m(n, n);
    for (int j = 0; j < n; ++j) {
      unit.setZero();
      unit(j) = 1;
      m.col(j).noalias() =
          lease->Evaluate(q, zero.data(), zero.data(), unit.data()) * th;
      m.col(j) -= base;
    }
    if (clamp) {
      const Mat sym = 0.5 * (m + m.transpose());
      const Eigen::SelfAdjointEigenSolver<Mat> eig(sym);
      m = eig.eigenvectors() *
          eig.eigenvalues().cwiseMax(kMinInertiaEigenvalue).asDiagonal() *
          eig.eigenvectors().transpose();
    }
    Eigen::Map<
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        out, n, n) = m;
  }

  std::vector<std::string> PhysicalParameters() const override { return {}; }

  std::shared_ptr<const PlantModel> Scaled(
      const ParameterScale& factors) const override {
    for (const auto& [name, factor] : factors) ScaleIndex(name, factor);
    MjModelPtr copy(mj_copyModel(nullptr, model()));
    if (copy == nullptr) throw std::runtime_error("mj_copyModel failed");
    return std::make_shared<RigidPlant>(std::move(copy), path());
  }

 private:
  // A workspace for one evaluation: regressors are pooled, one per thread
  // evaluating at once (allocated on first need, then reused). One of them
  // waits in hot_, taken and given back by one atomic exchange each: an
  // episode's thread (a controller evaluates Y two or three times a cycle)
  // never takes the lock.
  class Lease {
   public:
    explicit Lease(const RigidPlant& plant) : plant_(plant) {
      y_.reset(plant_.hot_.exchange(nullptr, std::memory_order_acquire));
      if (y_ != nullptr) return;
      std::lock_guard<std::mutex> lock(plant_.mutex_);
      if (plant_.free_.empty()) {
        y_ = std::make_unique<RigidRegressor>(*plant_.tree_);
      } else {
        y_ = std::move(plant_.free_.back());
        plant_.free_.pop_back();
      }
    }
    ~Lease() {
      RigidRegressor* empty = nullptr;
      if (plant_.hot_.compare_exchange_strong(empty, y_.get(),
                                              std::memory_order_release)) {
        (void)y_.release();  // hot_ owns it now
        return;
      }
      std::lock_guard<std::mutex> lock(plant_.mutex_);
      plant_.free_.push_back(std::move(y_));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    RigidRegressor* operator->() { return y_.get(); }

   private:
    const RigidPlant& plant_;
    std::unique_ptr<RigidRegressor> y_;
  };

  // (i)–(iii) at the same random states, each against the engine.
  std::vector<PlantCheckResult> StateChecks() const {
    PlantCheckResult inverse = Part(
        "max |Y(q, q̇, q̈) Θ_true − τ| / max |τ| against MuJoCo's inverse "
        "dynamics (mj_inverse) at random states (P0 i)",
        "Y Θ_true = MuJoCo's inverse dynamics",
        "max |YΘ − τ_inv| / max |τ_inv|", kRigidInverseDynamicsTolerance);
    PlantCheckResult inertia = Part(
        "max |M̂(q; Θ_true) − M(q)| / max |M| against MuJoCo's inertia "
        "(mj_fullM) at random states (P0 ii)",
        "M̂(q; Θ_true) = MuJoCo's inertia", "max |M̂ − M| / max |M|",
        kRigidInertiaTolerance);
    PlantCheckResult skew = Part(
        "|xᵀ(Ṁ − 2C)x| / (max(‖Ṁ‖, ‖M‖ ‖q̇‖) ‖x‖²), Ṁ by central "
        "differences of mj_fullM, at random states and x (P0 iii)",
        "Ṁ − 2C is skew-symmetric", "|xᵀ(Ṁ − 2C)x| / scale",
        kRigidSkewTolerance);
    const mjModel* m = model();
    const int n = dof();
    MjDataPtr data = MakeData();
    mjData* d = data.get();
    RigidRegressor y(*tree_);
    const DynVec theta = theta_true();
    DynVec undamped = theta;
    for (int i = 0; i < n; ++i) undamped(tree_->damping_column(i)) = 0;
    StateSampler sample(0x5eed0413ULL);
    DynVec q(n), qd(n), qdd(n), x(n), zero = DynVec::Zero(n);
    auto engine_inertia = [&](const DynVec& at) {
      for (int i = 0; i < n; ++i) d->qpos[qpos_adr(i)] = at(i);
      mj_kinematics(m, d);
      mj_comPos(m, d);
      mj_crb(m, d);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
          full(m->nv, m->nv);
      mj_fullM(m, full.data(), d->qM);
      DynMat out(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) out(i, j) = full(dof_adr(i), dof_adr(j));
      }
      return out;
    };
    auto force = [&](const DynVec& qd_, const DynVec& v, const DynVec& a,
                     const DynVec& th) {
      return DynVec(y.Evaluate(q.data(), qd_.data(), v.data(), a.data()) * th);
    };
    for (int k = 0; k < kRigidCheckStates; ++k) {
      for (int i = 0; i < n; ++i) {
        const bool hinge = axes_[i].unit == "rad";
        q(i) = hinge ? sample.Uniform(-M_PI, M_PI) : sample.Uniform(-0.5, 0.5);
        qd(i) = sample.Uniform(-3, 3);
        qdd(i) = sample.Uniform(-10, 10);
        x(i) = sample.Uniform(-1, 1);
      }
      // (i)
      for (int i = 0; i < n; ++i) {
        d->qpos[qpos_adr(i)] = q(i);
        d->qvel[dof_adr(i)] = qd(i);
        d->qacc[dof_adr(i)] = qdd(i);
      }
      mj_inverse(m, d);
      DynVec tau(n);
      for (int i = 0; i < n; ++i) tau(i) = d->qfrc_inverse[dof_adr(i)];
      const DynVec ours = force(qd, qd, qdd, theta);
      if (!Note(inverse, (ours - tau).cwiseAbs().maxCoeff() /
                             std::max(tau.cwiseAbs().maxCoeff(), 1e-300)))
        break;
      // (ii)
      const DynMat mass = engine_inertia(q);
      DynMat mhat(n, n);
      const DynVec base = force(zero, zero, zero, theta);
      for (int j = 0; j < n; ++j)
        mhat.col(j) = force(zero, zero, DynVec::Unit(n, j), theta) - base;
      if (!Note(inertia, (mhat - mass).cwiseAbs().maxCoeff() /
                             mass.cwiseAbs().maxCoeff()))
        break;
      // (iii): C x = Y(q, q̇, x, 0)Θ − Y(q, q̇, 0, 0)Θ without damping.
      const double eps = 1e-6;
      const DynMat mdot =
          (engine_inertia(q + eps * qd) - engine_inertia(q - eps * qd)) /
          (2 * eps);
      const DynVec cx =
          force(qd, x, zero, undamped) - force(qd, zero, zero, undamped);
      const double residual = std::abs(x.dot(mdot * x) - 2 * x.dot(cx));
      const double scale =
          std::max(mdot.norm(), mass.norm() * qd.norm()) * x.squaredNorm();
      if (!Note(skew, residual / scale)) break;
    }
    return {inverse, inertia, skew};
  }

  // (iv) An open-loop RK4 run under a known torque: the engine's own energy
  // (mj_energyPos + mj_energyVel: gravity's potential and ½ q̇ᵀ M q̇) changes
  // by the motors' work less the damping's (the trapezoid rule, the torque
  // held over each step), as §8.2's check.
  PlantCheckResult EnergyCheck(double duration) const {
    PlantCheckResult r = Part(
        "max |E(t) − E(0) − W_motor(t) + W_damping(t)| over the energy that "
        "flowed, E the engine's own energy, in an open-loop RK4 run under a "
        "known torque (P0 iv)",
        "the energy balance of an open-loop run holds",
        "max |energy residual| / energy flowed", kRigidEnergyBalanceTolerance);
    MjModelPtr rk4(mj_copyModel(nullptr, model()));
    if (rk4 == nullptr) throw std::runtime_error("mj_copyModel failed");
    rk4->opt.integrator = mjINT_RK4;
    rk4->opt.enableflags |= mjENBL_ENERGY;
    const mjModel* m = rk4.get();
    const int n = dof();
    const double h = m->opt.timestep;
    const long steps = std::lround(duration / h);
    MjDataPtr data(mj_makeData(m));
    if (data == nullptr) throw std::runtime_error("mj_makeData failed");
    mjData* d = data.get();
    mj_forward(m, d);
    // Torques of the size that accelerates each joint by ~5 at the start.
    DynVec amplitude(n), qd(n), qd1(n), tau(n);
    for (int i = 0; i < n; ++i) {
      amplitude(i) = 5 * d->qM[m->dof_Madr[dof_adr(i)]];
      qd(i) = d->qvel[dof_adr(i)];
    }
    const double e0 = d->energy[0] + d->energy[1];
    double work = 0, flowed = 0, worst = 0;
    for (long k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * h;
      for (int i = 0; i < n; ++i) {
        tau(i) = amplitude(i) * std::sin((1.1 + 0.37 * i) * t + 0.5 * i);
        if (generalised_forces()) {
          d->qfrc_applied[dof_adr(i)] = tau(i);  // no hooks here: only τ
        } else {
          d->ctrl[actuator(i)] = tau(i);
        }
      }
      mj_step(m, d);
      mj_forward(m, d);  // the energy of the new state
      double damping = 0;
      for (int i = 0; i < n; ++i) {
        qd1(i) = d->qvel[dof_adr(i)];
        const double b = m->dof_damping[dof_adr(i)];
        damping += 0.5 * h * b * (qd(i) * qd(i) + qd1(i) * qd1(i));
      }
      const double motor = h * tau.dot(0.5 * (qd + qd1));
      work += motor - damping;
      flowed += std::abs(motor) + damping;
      qd = qd1;
      const double residual = d->energy[0] + d->energy[1] - e0 - work;
      r.steps = k + 1;
      if (!std::isfinite(residual)) {
        r.finite = false;
        r.at_time = t + h;
        return r;
      }
      if (std::abs(residual) > worst) {
        worst = std::abs(residual);
        r.at_time = t + h;
      }
    }
    r.max_error = flowed > 0 ? worst / flowed : 0;
    return r;
  }

  std::unique_ptr<RigidTree> tree_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<RigidRegressor>> free_;
  mutable std::atomic<RigidRegressor*> hot_{nullptr};  // owned; see Lease
};

RigidPlant::~RigidPlant() { delete hot_.load(); }

}  // namespace

std::shared_ptr<const PlantModel> LoadRigidPlant(
    MjModelPtr model, const std::filesystem::path& path) {
  return std::make_shared<RigidPlant>(std::move(model), path);
}

}  // namespace rfpt
