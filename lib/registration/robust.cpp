#include "registration/robust.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace radreg {

double median_inplace(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double hi = *mid;
  const double lo = *std::max_element(v.begin(), mid);
  return 0.5 * (lo + hi);
}

double mad_sigma(std::span<const double> x, std::vector<double>& s) {
  if (x.empty()) return 0.0;
  s.assign(x.begin(), x.end());
  const double med = median_inplace(s);
  for (double& v : s) v = std::abs(v - med);
  return 1.4826 * median_inplace(s);
}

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
