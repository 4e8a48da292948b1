// The modified AIDCR tuner of eqs. 5 and 7: Θ̂ moves along
// Gram–Schmidt-orthogonalised rows of the regressor, so each row's residual is
// removed without undoing the others.
#pragma once

#include <Eigen/Core>

namespace rfpt {

// Θ̂ ← Θ̂ + hα Σ_i ỹ_i b̃_i / (‖ỹ_i‖² + ε), where the ỹ_i come from the rows y_i
// of Y by modified Gram–Schmidt (in row order) and b is transformed alike:
//   for each j < i in turn: c = (ỹ_j·ỹ_i)/(‖ỹ_j‖² + ε), ỹ_i −= c ỹ_j, b̃_i −= c
//   b̃_j.
// With b = Y Θ̃ this is hα times the projection of Θ̃ on the row space of Y (for
// ε = 0). Written for any N rows and P parameters; the van der Pol pair uses N
// = 2, P = 12.
template <int N, int P, int Layout>
void GramSchmidtUpdate(
    const Eigen::Matrix<double, N, P, Layout>& y,
    const Eigen::Matrix<double, N, 1>& b, double h_alpha, double epsilon,
    Eigen::Matrix<double, P, 1>& theta_hat,
    Eigen::Matrix<double, N, P, Layout>* orthogonal_rows = nullptr) {
  Eigen::Matrix<double, N, P, Layout> yt = y;
  Eigen::Matrix<double, N, 1> bt = b;
  for (int i = 1; i < N; ++i) {
    for (int j = 0; j < i; ++j) {
      const double c =
          yt.row(j).dot(yt.row(i)) / (yt.row(j).squaredNorm() + epsilon);
      yt.row(i) -= c * yt.row(j);
      bt(i) -= c * bt(j);
    }
  }
  for (int i = 0; i < N; ++i) {
    theta_hat += (h_alpha * bt(i) / (yt.row(i).squaredNorm() + epsilon)) *
                 yt.row(i).transpose();
  }
  if (orthogonal_rows != nullptr) *orthogonal_rows = yt;
}

}  // namespace rfpt
