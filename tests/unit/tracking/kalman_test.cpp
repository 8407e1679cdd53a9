// CvFilter: consistency (NEES within χ² bounds) on tracks simulated with the filter's own model,
// noise reduction against the raw converted measurements, and out-of-order handling.
#include "tracking/kalman.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "test_util.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const MeasurementNoise kNoise{40.0, 0.1, 0.15};

/// A straight track (CWNA with the filter's q) at 50–150 km: starts at 100 km range, flies
/// within ±30° of the tangential direction at 150–220 m/s for 400 s.
State6 random_start(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double az = 2.0 * std::numbers::pi * u(rng);
  const double range_h = 100e3;
  const double speed = 150.0 + 70.0 * u(rng);
  const double heading = az + (u(rng) < 0.5 ? 1.0 : -1.0) * (std::numbers::pi / 2.0) +
                         (u(rng) - 0.5) * (60.0 * kDeg);  // azimuth-like: from north, clockwise
  State6 x;
  x << range_h * std::sin(az), range_h * std::cos(az), 3000.0 + 7000.0 * u(rng),
      speed * std::sin(heading), speed * std::cos(heading), 0.0;
  return x;
}

struct McResult {
  std::vector<double> mean_nees;  // per step, averaged over runs
  double rms_filter = 0.0;        // position, over runs and steps >= first_step
  double rms_raw = 0.0;
  double grand_mean_nees = 0.0;
};

McResult run_mc(int runs, int steps, int first_step, const CvConfig& cfg) {
  constexpr double kT = 4.0;
  McResult r;
  r.mean_nees.assign(steps, 0.0);
  double se_f = 0.0, se_r = 0.0, sum_nees = 0.0;
  int n = 0;
  for (int run = 0; run < runs; ++run) {
    std::mt19937_64 rng(1000 + run);
    State6 truth = random_start(rng);
    CvFilter f(cfg);
    Time t = 1.5e9;
    for (int k = 0; k < steps; ++k) {
      if (k > 0) {
        truth = test::cwna_step(truth, kT, cfg.q_horizontal, cfg.q_vertical, rng);
        t += kT;
      }
      const Vec3 pos = truth.head<3>();
      const Polar z = test::measure(pos, kNoise, rng);
      if (!f.initialized()) {
        f.init(t, z, kNoise);
      } else {
        f.predict(t);
        EXPECT_GE(f.update(z, kNoise), 0.0);
      }
      const double e = test::nees(truth, f.state(), f.covariance());
      r.mean_nees[k] += e / runs;
      if (k >= first_step) {
        se_f += (f.position() - pos).squaredNorm();
        se_r += (polar_to_enu(z) - pos).squaredNorm();
        sum_nees += e;
        ++n;
      }
    }
  }
  r.rms_filter = std::sqrt(se_f / n);
  r.rms_raw = std::sqrt(se_r / n);
  r.grand_mean_nees = sum_nees / n;
  return r;
}

TEST(CvFilter, NeesWithinChi2BoundsOnStraightTracks) {
  constexpr int kRuns = 50, kSteps = 100;
  // The truth's velocity is not a sample of the zero-velocity initial prior: skip the first
  // steps, where that prior still weighs (its weight falls below 1 % after ~5 updates).
  constexpr int kFirst = 5;
  const McResult r = run_mc(kRuns, kSteps, kFirst, CvConfig{});
  // Per-step average over N runs: N·NEES ~ χ²(6N).
  const double lo = test::chi2_quantile(6.0 * kRuns, -1.959964) / kRuns;
  const double hi = test::chi2_quantile(6.0 * kRuns, 1.959964) / kRuns;
  int inside = 0;
  for (int k = kFirst; k < kSteps; ++k) inside += (r.mean_nees[k] >= lo && r.mean_nees[k] <= hi);
  const double frac = double(inside) / (kSteps - kFirst);
  EXPECT_GE(frac, 0.90) << "bounds [" << lo << ", " << hi << "]";
  // Grand mean: 4750 samples, correlated in time (a few steps): ±0.5 is > 4 of its sigmas.
  EXPECT_NEAR(r.grand_mean_nees, 6.0, 0.5);
  RecordProperty("grand_mean_nees", std::to_string(r.grand_mean_nees));
}

TEST(CvFilter, FilteredPositionErrorBelowRawMeasurementError) {
  const McResult r = run_mc(20, 100, 5, CvConfig{});
  EXPECT_LT(r.rms_filter, 0.7 * r.rms_raw) << r.rms_filter << " vs raw " << r.rms_raw;
}

TEST(CvFilter, InitialStateFromMeasurement) {
  CvFilter f;
  EXPECT_FALSE(f.initialized());
  const Polar z{80e3, 45.0, 3.0};
  f.init(100.0, z, kNoise);
  ASSERT_TRUE(f.initialized());
  EXPECT_EQ(f.time(), 100.0);
  EXPECT_LT((f.position() - polar_to_enu(z)).norm(), 1e-9);
  EXPECT_EQ(f.velocity().norm(), 0.0);
  EXPECT_NEAR(f.covariance()(3, 3), 150.0 * 150.0, 1e-9);
  EXPECT_NEAR(f.covariance()(5, 5), 20.0 * 20.0, 1e-9);
  const ConvertedMeasurement c = convert_measurement(z, kNoise);
  EXPECT_LT((f.covariance().topLeftCorner<3, 3>() - c.R).norm(), 1e-6);
  // Cross-range σ at 80 km, 0.1°: 80e3·0.1·π/180 ≈ 139.6 m, along the east-north diagonal.
  const Vec3 cross(std::cos(45.0 * kDeg), -std::sin(45.0 * kDeg), 0.0);
  EXPECT_NEAR(std::sqrt(cross.dot(c.R * cross)), 80e3 * std::cos(3.0 * kDeg) * 0.1 * kDeg, 0.5);
}

TEST(CvFilter, UpdateBeforeInitIsRejected) {
  CvFilter f;
  EXPECT_LT(f.update(Polar{50e3, 10.0, 2.0}, kNoise), 0.0);
  EXPECT_FALSE(f.initialized());
}

TEST(CvFilter, OutOfOrderMeasurementIsRejectedWithoutTouchingState) {
  std::mt19937_64 rng(7);
  CvFilter f;
  State6 truth;
  truth << 60e3, 40e3, 8000.0, -200.0, 50.0, 0.0;
  Time t = 0.0;
  for (int k = 0; k < 10; ++k, t += 4.0) {
    if (k > 0) truth = test::turn_step(truth, 4.0, 0.0);
    const Polar z = test::measure(truth.head<3>(), kNoise, rng);
    if (k == 0) f.init(t, z, kNoise);
    else ASSERT_GE(f.update(t, z, kNoise), 0.0);
  }
  const State6 x = f.state();
  const Cov6 p = f.covariance();
  const Time t0 = f.time();
  const Polar late = test::measure(truth.head<3>(), kNoise, rng);
  // predict() to an earlier time, then update(): rejected.
  f.predict(t0 - 2.0);
  EXPECT_LT(f.update(late, kNoise), 0.0);
  // combined form
  EXPECT_LT(f.update(t0 - 2.0, late, kNoise), 0.0);
  EXPECT_EQ(f.time(), t0);
  EXPECT_EQ((f.state() - x).norm(), 0.0);
  EXPECT_EQ((f.covariance() - p).norm(), 0.0);
  // The filter carries on normally afterwards.
  truth = test::turn_step(truth, 4.0, 0.0);
  EXPECT_GE(f.update(t0 + 4.0, test::measure(truth.head<3>(), kNoise, rng), kNoise), 0.0);
  EXPECT_LT((f.position() - truth.head<3>()).norm(), 500.0);
  // A second plot at the same time is accepted.
  EXPECT_GE(f.update(t0 + 4.0, test::measure(truth.head<3>(), kNoise, rng), kNoise), 0.0);
}

TEST(CvFilter, PredictMatchesTransitionAndProcessNoise) {
  CvFilter f(CvConfig{2.0, 0.3, 100.0, 10.0});
  f.init(0.0, Polar{70e3, 200.0, 4.0}, kNoise);
  const State6 x0 = f.state();
  const Cov6 p0 = f.covariance();
  f.predict(7.5);
  const Cov6 fm = cv_transition(7.5);
  EXPECT_LT((f.state() - fm * x0).norm(), 1e-9);
  const Cov6 expect = fm * p0 * fm.transpose() + cv_process_noise(7.5, 2.0, 0.3);
  EXPECT_LT((f.covariance() - expect).norm(), 1e-6 * expect.norm());
  EXPECT_NEAR(cv_process_noise(7.5, 2.0, 0.3)(0, 0), 2.0 * 7.5 * 7.5 * 7.5 / 3.0, 1e-9);
  EXPECT_NEAR(cv_process_noise(7.5, 2.0, 0.3)(2, 5), 0.3 * 7.5 * 7.5 / 2.0, 1e-9);
}

}  // namespace
}  // namespace radreg
