// Natural and smoothing cubic splines (sync/smoothing_spline.hpp): interpolation, the closed forms
// of a line and of three points, the least-squares-line limit, Reinsch's criterion, and the
// bisection to a tolerance.
#include "sync/smoothing_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "types/random.hpp"

using namespace radreg;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kT0 = 1533117600.0;  // radreg Times are large: the fits must not care

/// A noisy curved 3-D path: 10 s points with a few metres of jitter, like the trajectory files.
void noisy_path(std::size_t n, std::vector<double>& t, std::vector<Vec3>& y, double jitter_m = 40.0) {
  Rng rng(7, "smoothing-test");
  t.clear();
  y.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 10.0 * static_cast<double>(i);
    t.push_back(kT0 + s);
    const Vec3 truth(230.0 * s, 20000.0 * std::sin(s / 900.0), 10000.0 + 0.002 * s * s);
    y.push_back(truth + Vec3(rng.normal(0.0, jitter_m), rng.normal(0.0, jitter_m), rng.normal(0.0, 5.0)));
  }
}

/// Σ|y − f(t_i)|² + λ ∫|f''|², the criterion the smoothing spline minimises.
double criterion(const CubicSpline3& s, const std::vector<double>& t, const std::vector<Vec3>& y, double lambda) {
  const double r = rms_residual(s, t, y);
  return r * r * static_cast<double>(t.size()) + lambda * s.roughness();
}

}  // namespace

TEST(NaturalSpline, InterpolatesWithZeroEndCurvatureAndContinuousSlope) {
  std::vector<double> t;
  std::vector<Vec3> y;
  noisy_path(40, t, y);
  const CubicSpline3 s = natural_spline(t, y);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT((s.position(t[i]) - y[i]).norm(), 1e-9) << i;
  EXPECT_EQ(s.acceleration(t.front()), Vec3::Zero());
  EXPECT_LT(s.acceleration(t.back()).norm(), 1e-12);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {  // C1 and C2 across each interior knot
    const double d = 1e-3;  // s; the velocity changes by about 2d·|f''| across, a jump would be m/s
    EXPECT_LT((s.velocity(t[i] - d) - s.velocity(t[i] + d)).norm(), 2.5 * d * s.acceleration(t[i]).norm() + 1e-6) << i;
    const double jerk = (s.second[i + 1] - s.second[i]).norm() / (t[i + 1] - t[i]) +
                        (s.second[i] - s.second[i - 1]).norm() / (t[i] - t[i - 1]);
    EXPECT_LT((s.acceleration(t[i] - d) - s.acceleration(t[i] + d)).norm(), 1.5 * d * jerk + 1e-9) << i;
  }
}

TEST(SmoothingSpline, ToleranceZeroIsTheInterpolatingSplineExactly) {
  std::vector<double> t;
  std::vector<Vec3> y;
  noisy_path(60, t, y);
  const CubicSpline3 nat = natural_spline(t, y);
  const SmoothingFit fit = smoothing_spline_within(t, y, 0.0);
  EXPECT_EQ(fit.lambda, 0.0);
  EXPECT_EQ(fit.rms_m, 0.0);
  ASSERT_EQ(fit.spline.t, nat.t);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(fit.spline.value[i], nat.value[i]);
    EXPECT_EQ(fit.spline.second[i], nat.second[i]);
  }
  // and the general solver (Reinsch's system) tends to the same spline as λ → 0
  const CubicSpline3 tiny = smoothing_spline(t, y, 1e-9);
  for (double x = t.front(); x <= t.back(); x += 3.7) {
    EXPECT_LT((tiny.position(x) - nat.position(x)).norm(), 1e-6) << x - kT0;
    EXPECT_LT((tiny.velocity(x) - nat.velocity(x)).norm(), 1e-6) << x - kT0;
  }
}

TEST(SmoothingSpline, DataOnAStraightLineStayOnIt) {
  // a line has no curvature and no residual: it is the smoothing spline for every λ
  std::vector<double> t;
  std::vector<Vec3> y;
  for (int i = 0; i < 30; ++i) {
    t.push_back(kT0 + 7.0 * i + 0.3 * (i % 4));  // uneven spacing
    const double s = t.back() - kT0;              // exactly the stored time (kT0 + s rounds)
    y.push_back(Vec3(-5000.0 + 210.0 * s, 800.0 - 35.0 * s, 9000.0 + 4.0 * s));
  }
  for (double lambda : {1e-3, 1.0, 1e3, 1e6}) {
    const CubicSpline3 s = smoothing_spline(t, y, lambda);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT((s.value[i] - y[i]).norm(), 1e-6) << lambda;
    EXPECT_LT(s.roughness(), 1e-18) << lambda;
  }
  // and within any tolerance the least-squares line is that line, residual 0
  const SmoothingFit fit = smoothing_spline_within(t, y, 10.0);
  EXPECT_TRUE(std::isinf(fit.lambda));
  EXPECT_LT(fit.rms_m, 1e-6);
}

TEST(SmoothingSpline, ThreePointsMatchTheClosedForm) {
  // t = 0, 1, 2 and y = (0, 1, 0) on the east axis. With d = f0 − 2 f1 + f2, the natural spline's
  // interior curvature is 3d/2 and ∫f''² = 3d²/2, so minimising Σ(y − f)² + λ·3d²/2 gives
  // d = −2/(1 + 9λ) and f = y − (3λd/2)(1, −2, 1).
  const std::vector<double> t{kT0, kT0 + 1.0, kT0 + 2.0};
  const std::vector<Vec3> y{Vec3::Zero(), Vec3(1.0, 0.0, 0.0), Vec3::Zero()};
  for (double lambda : {0.1, 1.0, 10.0}) {
    const CubicSpline3 s = smoothing_spline(t, y, lambda);
    const double d = -2.0 / (1.0 + 9.0 * lambda);
    const double c = 1.5 * lambda * d;
    EXPECT_NEAR(s.value[0].x(), -c, 1e-12) << lambda;
    EXPECT_NEAR(s.value[1].x(), 1.0 + 2.0 * c, 1e-12) << lambda;
    EXPECT_NEAR(s.value[2].x(), -c, 1e-12) << lambda;
    EXPECT_NEAR(s.second[1].x(), 1.5 * d, 1e-12) << lambda;
    EXPECT_NEAR(s.roughness(), 1.5 * d * d, 1e-12) << lambda;
    EXPECT_EQ(s.value[1].y(), 0.0);
  }
  // λ = 1: (0.3, 0.4, 0.3), by hand
  const CubicSpline3 one = smoothing_spline(t, y, 1.0);
  EXPECT_NEAR(one.value[0].x(), 0.3, 1e-12);
  EXPECT_NEAR(one.value[1].x(), 0.4, 1e-12);
  // RMS residual = 3√2 λ / (1 + 9λ): the tolerance 0.3 is reached at λ = 0.3 / (3√2 − 2.7)
  const SmoothingFit fit = smoothing_spline_within(t, y, 0.3);
  EXPECT_NEAR(fit.lambda, 0.3 / (3.0 * std::sqrt(2.0) - 2.7), 1e-8);
  EXPECT_NEAR(fit.rms_m, 0.3, 1e-9);
  // beyond the least-squares line's residual sqrt(2/9) the line itself: f = 1/3 everywhere
  const SmoothingFit line = smoothing_spline_within(t, y, 0.5);
  EXPECT_TRUE(std::isinf(line.lambda));
  EXPECT_NEAR(line.rms_m, std::sqrt(2.0 / 9.0), 1e-12);
  for (const auto& v : line.spline.value) EXPECT_NEAR(v.x(), 1.0 / 3.0, 1e-12);
}

TEST(SmoothingSpline, LargeWeightTendsToTheLeastSquaresLine) {
  std::vector<double> t;
  std::vector<Vec3> y;
  noisy_path(50, t, y);
  const CubicSpline3 line = smoothing_spline(t, y, std::numeric_limits<double>::infinity());
  // the line is the least-squares fit: residuals orthogonal to 1 and to t
  Vec3 r0 = Vec3::Zero(), r1 = Vec3::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    r0 += y[i] - line.value[i];
    r1 += (t[i] - kT0) * (y[i] - line.value[i]);
  }
  EXPECT_LT(r0.norm(), 1e-6);
  EXPECT_LT(r1.norm(), 1e-3);
  const CubicSpline3 big = smoothing_spline(t, y, 1e14);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT((big.value[i] - line.value[i]).norm(), 0.05) << i;
}

TEST(SmoothingSpline, MinimisesReinschsCriterion) {
  // no perturbation of the knot values (re-splined naturally) lowers Σ|y − f|² + λ∫|f''|²
  std::vector<double> t;
  std::vector<Vec3> y;
  noisy_path(25, t, y);
  const double lambda = 2e4;
  const CubicSpline3 s = smoothing_spline(t, y, lambda);
  const double best = criterion(s, t, y, lambda);
  Rng rng(3, "perturb");
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> g = s.value;
    for (auto& v : g) v += Vec3(rng.normal(), rng.normal(), rng.normal()) * 0.5;
    EXPECT_GT(criterion(natural_spline(t, g), t, y, lambda), best) << trial;
  }
  // the smoothing spline is a natural spline through its own knot values
  const CubicSpline3 again = natural_spline(t, s.value);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT((again.second[i] - s.second[i]).norm(), 1e-9) << i;
}

TEST(SmoothingSpline, BisectionReachesTheToleranceAndResidualGrowsWithTheWeight) {
  std::vector<double> t;
  std::vector<Vec3> y;
  noisy_path(400, t, y);
  double prev = 0.0;
  for (double lambda : {1.0, 1e2, 1e4, 1e6, 1e8}) {
    const double r = rms_residual(smoothing_spline(t, y, lambda), t, y);
    EXPECT_GT(r, prev) << lambda;
    prev = r;
  }
  for (double tol : {5.0, 30.0, 45.0, 80.0}) {
    const SmoothingFit fit = smoothing_spline_within(t, y, tol);
    EXPECT_NEAR(fit.rms_m, tol, 1e-6 * tol) << tol;
    EXPECT_NEAR(rms_residual(fit.spline, t, y), tol, 1e-6 * tol) << tol;
    EXPECT_GT(fit.lambda, 0.0);
    EXPECT_LT(fit.iterations, 200);
  }
  // 40 m of jitter per horizontal axis (≈ 57 m in 3-D): a 57 m truth is far smoother than the points
  const SmoothingFit fit = smoothing_spline_within(t, y, 57.0);
  EXPECT_LT(fit.spline.roughness(), 1e-3 * natural_spline(t, y).roughness());
}

TEST(SmoothingSpline, RejectsBadInput) {
  const std::vector<double> t{kT0, kT0 + 1.0, kT0 + 1.0};
  const std::vector<Vec3> y(3, Vec3::Zero());
  EXPECT_THROW(natural_spline(t, y), std::invalid_argument);
  EXPECT_THROW(smoothing_spline(std::vector<double>{kT0, kT0 + 1.0}, y, 1.0), std::invalid_argument);
  EXPECT_THROW(smoothing_spline(std::vector<double>{kT0, kT0 + 1.0, kT0 + 2.0}, y, -1.0), std::invalid_argument);
}
