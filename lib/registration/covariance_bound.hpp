// The floor that keeps a reported covariance from falling below its Cramér–Rao bound (the
// estimators' robust statistics are errormodel/robust.hpp).
#pragma once

#include <Eigen/Core>

namespace radreg {

/// The smallest covariance C' ⪰ cov with C' ⪰ bound (in the Loewner order along the bound's
/// whitened eigen-directions): in coordinates where `bound` is the identity, the eigenvalues of
/// `cov` are raised to at least 1. Returns `cov` unchanged if `bound` is not positive definite.
Eigen::MatrixXd floor_to_bound(const Eigen::MatrixXd& cov, const Eigen::MatrixXd& bound);

}  // namespace radreg
