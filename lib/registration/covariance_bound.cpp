#include "registration/covariance_bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace radreg {

Eigen::MatrixXd floor_to_bound(const Eigen::MatrixXd& cov, const Eigen::MatrixXd& bound) {
  const Eigen::LLT<Eigen::MatrixXd> llt(bound);
  if (llt.info() != Eigen::Success || bound.rows() == 0) return cov;
  const Eigen::MatrixXd l = llt.matrixL();
  // M = L⁻¹ C L⁻ᵀ
  const Eigen::MatrixXd li_c = l.triangularView<Eigen::Lower>().solve(cov);
  const Eigen::MatrixXd m = l.triangularView<Eigen::Lower>().solve(li_c.transpose()).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (m + m.transpose()));
  const Eigen::VectorXd ev = es.eigenvalues().cwiseMax(1.0);
  const Eigen::MatrixXd m2 = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  const Eigen::MatrixXd out = l * m2 * l.transpose();
  return 0.5 * (out + out.transpose());
}

}  // namespace radreg
