// Checking a hand-written Jacobian against central finite differences (manif's habit: every
// analytic derivative in the code has a perturbation test). Generic over the function's
// dimensions: f maps an n-vector to an m-vector, J is its m × n Jacobian at x.
//
//   const auto r = radreg::test::check_jacobian(f, x, J, step);
//   EXPECT_LT(r.max_abs_error, tol) << r.report;
//
// The step may be one number for every coordinate or a vector (coordinates of different units).
// The error is compared with the second-order truncation of the central difference, so choose
// the step for the function's scale (e.g. 1e-6 rad for angles, 1e-3 m for positions).
#pragma once

#include <Eigen/Core>

#include <sstream>
#include <string>

namespace radreg::test {

struct JacobianCheck {
  Eigen::MatrixXd numeric;       ///< the central-difference Jacobian
  double max_abs_error = 0.0;    ///< max |J − numeric| over the entries
  double max_rel_error = 0.0;    ///< max |J − numeric| / (|numeric| + 1e-12·scale) over the entries
  std::string report;            ///< both matrices, for a failure message
};

template <class F>
JacobianCheck check_jacobian(F&& f, const Eigen::VectorXd& x, const Eigen::MatrixXd& analytic,
                             const Eigen::VectorXd& step) {
  const Eigen::VectorXd f0 = f(x);
  JacobianCheck r;
  r.numeric.resize(f0.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += step[j];
    xm[j] -= step[j];
    r.numeric.col(j) = (f(xp) - f(xm)) / (2.0 * step[j]);
  }
  const double scale = r.numeric.cwiseAbs().maxCoeff() + analytic.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < analytic.rows(); ++i)
    for (Eigen::Index j = 0; j < analytic.cols(); ++j) {
      const double e = std::abs(analytic(i, j) - r.numeric(i, j));
      r.max_abs_error = std::max(r.max_abs_error, e);
      r.max_rel_error = std::max(r.max_rel_error, e / (std::abs(r.numeric(i, j)) + 1e-12 * scale + 1e-300));
    }
  std::ostringstream os;
  os << "analytic:\n" << analytic << "\nnumeric:\n" << r.numeric << "\n";
  r.report = os.str();
  return r;
}

template <class F>
JacobianCheck check_jacobian(F&& f, const Eigen::VectorXd& x, const Eigen::MatrixXd& analytic, double step) {
  return check_jacobian(std::forward<F>(f), x, analytic, Eigen::VectorXd::Constant(x.size(), step));
}

}  // namespace radreg::test
