// The model's inertia from the regressor alone (method §8):
//   M̂(q; Θ̂) = ∂(Y Θ̂)/∂a,  column j = Y(q, 0, 0, e_j) Θ̂ − Y(q, 0, 0, 0) Θ̂,
// symmetrised and with its eigenvalues clamped at ≥ 1e-6 (method §5's mass
// clamp, generalised). Y is affine in a with a coefficient that depends on q
// only, so q̇ = v = 0 loses nothing.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace rfpt {

inline constexpr double kMinInertiaEigenvalue = 1e-6;  // [kg] or [kg m²]

template <class Model>
typename Model::Mat InertiaByDifferences(const typename Model::Vec& q,
                                         const typename Model::Theta& theta) {
  using Vec = typename Model::Vec;
  const Vec zero = Vec::Zero();
  const typename Model::Regressor y0 = Model::Y(q, zero, zero, zero);
  typename Model::Mat m;
  for (int j = 0; j < Model::kAxes; ++j) {
    m.col(j).noalias() = (Model::Y(q, zero, zero, Vec::Unit(j)) - y0) * theta;
  }
  return m;
}

// A plant may state ∂(Y Θ)/∂a in closed form (Model::Inertia(q, Θ)), which
// saves the N + 1 evaluations of Y per use; the plant tests hold it equal to
// InertiaByDifferences at random states. Otherwise the differences are used.
template <class Model>
typename Model::Mat InertiaFromRegressor(const typename Model::Vec& q,
                                         const typename Model::Theta& theta) {
  if constexpr (requires { Model::Inertia(q, theta); }) {
    return Model::Inertia(q, theta);
  } else {
    return InertiaByDifferences<Model>(q, theta);
  }
}

// Every off-diagonal entry an exact zero (the van der Pol plants' M̂).
template <int N>
bool IsExactlyDiagonal(const Eigen::Matrix<double, N, N>& m) {
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      if (i != j && m(i, j) != 0.0) return false;
    }
  }
  return true;
}

// M̂ v with M̂ exactly as Θ̂ gives it, even with an entry gone negative: the
// mass clamp applies only where M̂ is inverted (method §5 and §8), not in the
// modified AIDCR's b = M̂(r − q̈) or pd's M̂(q; Θ̂_0)(K1 e + K2 ė). A diagonal
// M̂ is applied element-wise, as ClampedInertia::Apply does.
template <int N>
Eigen::Matrix<double, N, 1> ApplyInertia(const Eigen::Matrix<double, N, N>& m,
                                         const Eigen::Matrix<double, N, 1>& v) {
  if (!IsExactlyDiagonal<N>(m)) return m * v;
  return m.diagonal().cwiseProduct(v);
}

// A symmetric positive definite M̂, ready to solve with (and to multiply). For a
// diagonal M̂ (the van der Pol plants, where the entries of the difference
// above are exact zeros and ones) the eigenvalue clamp is exactly the
// per-mass clamp max(m_i, 1e-6), and both operations are element-wise.
template <int N>
class ClampedInertia {
 public:
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit ClampedInertia(const Mat& m) {
    const Mat sym = 0.5 * (m + m.transpose());
    diagonal_ = IsExactlyDiagonal<N>(sym);
    if (diagonal_) {
      diag_ = sym.diagonal().cwiseMax(kMinInertiaEigenvalue);
      return;
    }
    // The usual case, every eigenvalue above the clamp: then sym − εI is
    // positive definite (its Cholesky factorisation succeeds) and the clamp
    // changes nothing, so the eigendecomposition (≈ 4× the cost on the arm) is
    // needed only when it fails.
    Mat shifted = sym;
    shifted.diagonal().array() -= kMinInertiaEigenvalue;
    if (Eigen::LLT<Mat>(shifted).info() == Eigen::Success) {
      m_ = sym;  // factorised on the first Solve: Apply needs no factors
      return;
    }
    const Eigen::SelfAdjointEigenSolver<Mat> eig(sym);
    const Vec values = eig.eigenvalues().cwiseMax(kMinInertiaEigenvalue);
    m_ = eig.eigenvectors() * values.asDiagonal() *
         eig.eigenvectors().transpose();
  }

  Vec Apply(const Vec& v) const {
    return diagonal_ ? Vec(diag_.cwiseProduct(v)) : Vec(m_ * v);
  }
  Vec Solve(const Vec& v) const {
    if (diagonal_) return v.cwiseQuotient(diag_);
    if (!factorised_) {
      llt_.compute(m_);
      factorised_ = true;
    }
    return llt_.solve(v);
  }
  Mat matrix() const { return diagonal_ ? Mat(diag_.asDiagonal()) : m_; }

 private:
  bool diagonal_ = true;
  Vec diag_ = Vec::Zero();
  Mat m_ = Mat::Zero();
  mutable Eigen::LLT<Mat> llt_;
  mutable bool factorised_ = false;
};

}  // namespace rfpt
