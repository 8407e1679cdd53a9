#include "sync/smoothing_spline.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace radreg {

using Vec3 = Eigen::Vector3d;

namespace {

/// Index i of the interval [t_i, t_{i+1}] used at x (the end intervals extend outward).
std::size_t interval(const std::vector<double>& t, double x) {
  std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  return std::clamp<std::size_t>(i, 1, t.size() - 1) - 1;
}

void check_input(std::span<const double> t, std::span<const Vec3> y) {
  if (t.size() != y.size()) throw std::invalid_argument("spline: as many times as points are required");
  if (t.empty()) throw std::invalid_argument("spline: no points");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("spline: times must increase strictly (index " + std::to_string(i) + ")");
}

/// The least-squares straight line of each axis against time, as a spline (second derivatives 0).
CubicSpline3 least_squares_line(std::span<const double> t, std::span<const Vec3> y) {
  const std::size_t n = t.size();
  CubicSpline3 s;
  s.t.assign(t.begin(), t.end());
  s.second.assign(n, Vec3::Zero());
  // Centred design [1, t − t̄]: the normal equations are diagonal. Times relative to the first
  // (radreg Times are ~1.5e9 s: their mean would lose microseconds).
  const Eigen::Map<const Eigen::VectorXd> tv(t.data(), static_cast<Eigen::Index>(n));
  const Eigen::VectorXd rel = tv.array() - t.front();
  const Eigen::VectorXd dt = rel.array() - rel.mean();
  Eigen::MatrixXd Y(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) Y.row(static_cast<Eigen::Index>(i)) = y[i].transpose();
  const Eigen::RowVector3d mean = Y.colwise().mean();
  const double sdt = dt.squaredNorm();
  const Eigen::RowVector3d slope =
      sdt > 0.0 ? Eigen::RowVector3d((dt.transpose() * (Y.rowwise() - mean)) / sdt) : Eigen::RowVector3d::Zero();
  s.value.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.value[i] = (mean + dt[static_cast<Eigen::Index>(i)] * slope).transpose();
  return s;
}

/// Reinsch's system for one data set, factorised anew for each λ: (R + λ QᵀQ) γ = Qᵀ y.
class ReinschSystem {
 public:
  ReinschSystem(std::span<const double> t, std::span<const Vec3> y) : t_(t), y_(y) {
    const std::size_t n = t.size();
    m_ = static_cast<Eigen::Index>(n - 2);
    std::vector<Eigen::Triplet<double>> q, r;
    q.reserve(3 * (n - 2));
    r.reserve(2 * (n - 2));
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const auto col = static_cast<Eigen::Index>(i - 1);
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      q.emplace_back(static_cast<Eigen::Index>(i - 1), col, 1.0 / h0);
      q.emplace_back(static_cast<Eigen::Index>(i), col, -1.0 / h0 - 1.0 / h1);
      q.emplace_back(static_cast<Eigen::Index>(i + 1), col, 1.0 / h1);
      r.emplace_back(col, col, (h0 + h1) / 3.0);
      if (i + 2 < n) {
        r.emplace_back(col, col + 1, h1 / 6.0);
        r.emplace_back(col + 1, col, h1 / 6.0);
      }
    }
    Q_.resize(static_cast<Eigen::Index>(n), m_);
    Q_.setFromTriplets(q.begin(), q.end());
    R_.resize(m_, m_);
    R_.setFromTriplets(r.begin(), r.end());
    QtQ_ = Eigen::SparseMatrix<double>(Q_.transpose() * Q_);
    Y_.resize(static_cast<Eigen::Index>(n), 3);
    for (std::size_t i = 0; i < n; ++i) Y_.row(static_cast<Eigen::Index>(i)) = y[i].transpose();
    Qty_ = Q_.transpose() * Y_;
    solver_.analyzePattern(Eigen::SparseMatrix<double>(R_ + QtQ_));
  }

  /// Solves for λ > 0 (finite); returns the RMS 3-D residual and keeps γ for spline().
  double solve(double lambda) {
    const Eigen::SparseMatrix<double> A = R_ + lambda * QtQ_;
    solver_.factorize(A);
    if (solver_.info() != Eigen::Success) throw std::runtime_error("smoothing spline: factorisation failed");
    gamma_ = solver_.solve(Qty_);
    resid_ = lambda * (Q_ * gamma_);  // y − f at the knots
    return std::sqrt(resid_.squaredNorm() / static_cast<double>(t_.size()));
  }

  /// The spline of the last solve().
  CubicSpline3 spline() const {
    const std::size_t n = t_.size();
    CubicSpline3 s;
    s.t.assign(t_.begin(), t_.end());
    s.value.resize(n);
    s.second.assign(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) s.value[i] = y_[i] - resid_.row(static_cast<Eigen::Index>(i)).transpose();
    for (Eigen::Index j = 0; j < m_; ++j) s.second[static_cast<std::size_t>(j + 1)] = gamma_.row(j).transpose();
    return s;
  }

 private:
  std::span<const double> t_;
  std::span<const Vec3> y_;
  Eigen::Index m_ = 0;
  Eigen::SparseMatrix<double> Q_, R_, QtQ_;
  Eigen::MatrixXd Y_, Qty_, gamma_, resid_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver_;
};

}  // namespace

Vec3 CubicSpline3::position(double x) const {
  if (t.size() == 1) return value[0];
  const std::size_t i = interval(t, x);
  const double h = t[i + 1] - t[i];
  const double a = (t[i + 1] - x) / h, b = (x - t[i]) / h;
  return a * value[i] + b * value[i + 1] +
         ((a * a * a - a) * second[i] + (b * b * b - b) * second[i + 1]) * (h * h / 6.0);
}

Vec3 CubicSpline3::velocity(double x) const {
  if (t.size() == 1) return Vec3::Zero();
  const std::size_t i = interval(t, x);
  const double h = t[i + 1] - t[i];
  const double a = (t[i + 1] - x) / h, b = (x - t[i]) / h;
  return (value[i + 1] - value[i]) / h +
         ((1.0 - 3.0 * a * a) * second[i] + (3.0 * b * b - 1.0) * second[i + 1]) * (h / 6.0);
}

Vec3 CubicSpline3::acceleration(double x) const {
  if (t.size() == 1) return Vec3::Zero();
  const std::size_t i = interval(t, x);
  const double h = t[i + 1] - t[i];
  const double a = (t[i + 1] - x) / h, b = (x - t[i]) / h;
  return a * second[i] + b * second[i + 1];
}

double CubicSpline3::roughness() const {
  // f'' is linear on each interval: ∫ (a m_i + b m_{i+1})² = h/3 (m_i² + m_i·m_{i+1} + m_{i+1}²).
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double h = t[i + 1] - t[i];
    s += h / 3.0 * (second[i].squaredNorm() + second[i].dot(second[i + 1]) + second[i + 1].squaredNorm());
  }
  return s;
}

CubicSpline3 natural_spline(std::span<const double> t, std::span<const Vec3> y) {
  check_input(t, y);
  const std::size_t n = t.size();
  CubicSpline3 s;
  s.t.assign(t.begin(), t.end());
  s.value.assign(y.begin(), y.end());
  s.second.assign(n, Vec3::Zero());
  if (n < 3) return s;  // a straight line between two points (second derivatives zero)
  // Continuity of f' at the interior knots, f'' = 0 at both ends: a tridiagonal system for the
  // second derivatives (Thomas algorithm), the natural spline the simulator's truth has always used.
  std::vector<double> c(n, 0.0);
  std::vector<Vec3> d(n, Vec3::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    const Vec3 r = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    s.second[i] = d[i] - c[i] * s.second[i + 1];
    if (i == 1) break;
  }
  return s;
}

CubicSpline3 smoothing_spline(std::span<const double> t, std::span<const Vec3> y, double lambda) {
  check_input(t, y);
  if (!(lambda >= 0.0)) throw std::invalid_argument("smoothing spline: the weight must be >= 0");
  if (lambda == 0.0 || t.size() < 3) return natural_spline(t, y);
  if (std::isinf(lambda)) return least_squares_line(t, y);
  ReinschSystem sys(t, y);
  sys.solve(lambda);
  return sys.spline();
}

double rms_residual(const CubicSpline3& s, std::span<const double> t, std::span<const Vec3> y) {
  if (t.empty()) return 0.0;
  double ss = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) ss += (y[i] - s.position(t[i])).squaredNorm();
  return std::sqrt(ss / static_cast<double>(t.size()));
}

SmoothingFit smoothing_spline_within(std::span<const double> t, std::span<const Vec3> y, double tolerance_m,
                                     const SmoothingOptions& options) {
  check_input(t, y);
  SmoothingFit fit;
  const std::size_t n = t.size();
  if (!(tolerance_m > 0.0) || n < 3) {  // interpolation (two points: the line through them)
    fit.spline = natural_spline(t, y);
    return fit;
  }
  // The limit λ → ∞: if the least-squares line is within the tolerance, it is the smoothest.
  CubicSpline3 line = least_squares_line(t, y);
  const double rms_line = rms_residual(line, t, y);
  if (rms_line <= tolerance_m) {
    fit.spline = std::move(line);
    fit.lambda = std::numeric_limits<double>::infinity();
    fit.rms_m = rms_line;
    return fit;
  }
  ReinschSystem sys(t, y);
  double lambda = 0.0, r = 0.0;  // the last λ solved for, and its residual
  auto solve = [&](double l) {
    lambda = l;
    r = sys.solve(l);
    ++fit.iterations;
  };
  const double h = (t.back() - t.front()) / static_cast<double>(n - 1);
  const double eps = options.rel_tolerance * tolerance_m;
  // Bracket rms(lo) < tolerance <= rms(hi) by decades from the data's natural scale h³.
  double lo = h * h * h, hi = lo;
  solve(hi);
  if (r < tolerance_m) {
    while (r < tolerance_m && fit.iterations < options.max_iterations) {
      lo = hi;
      solve(hi *= 10.0);
    }
  } else {
    while (r >= tolerance_m && fit.iterations < options.max_iterations) {
      hi = lo;
      solve(lo /= 10.0);
    }
  }
  // Bisection on log λ (the residual increases with λ).
  while (std::abs(r - tolerance_m) > eps && hi / lo - 1.0 > options.rel_tolerance &&
         fit.iterations < options.max_iterations) {
    solve(std::sqrt(lo * hi));
    (r < tolerance_m ? lo : hi) = lambda;
  }
  fit.spline = sys.spline();
  fit.lambda = lambda;
  fit.rms_m = r;
  return fit;
}

}  // namespace radreg
