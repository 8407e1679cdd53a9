// RTS smoother (tracking/rts.hpp): the forward pass is CvFilter's recursion; on a CV track with
// the filter's own model and exact noise, the smoothed error is well below the filtered one, the
// smoothed covariance is below the filtered covariance at every step, and the smoother is
// consistent (NEES inside the 95 % chi-square bounds on average).
#include "tracking/rts.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <vector>

#include "test_util.hpp"

namespace radreg {
namespace {

const MeasurementNoise kNoise{40.0, 0.1, 0.15};
constexpr double kT = 4.0;
constexpr double kQh = 0.5, kQv = 0.05;

State6 start_state() {
  State6 x;
  x << -40e3, 80e3, 8000.0, 200.0, -30.0, 2.0;
  return x;
}

struct Track {
  std::vector<State6> truth;
  std::vector<TimedMeasurement> z;
  std::vector<Polar> polar;
};

Track cv_track(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  Track tr;
  State6 x = start_state();
  for (int k = 0; k < n; ++k) {
    if (k > 0) x = test::cwna_step(x, kT, kQh, kQv, rng);
    tr.truth.push_back(x);
    const Polar p = test::measure(x.head<3>(), kNoise, rng);
    tr.polar.push_back(p);
    tr.z.push_back({1.6e9 + kT * k, convert_measurement(p, kNoise)});
  }
  return tr;
}

CvConfig model() {
  CvConfig c;
  c.q_horizontal = kQh;
  c.q_vertical = kQv;
  return c;
}

TEST(RtsSmoother, ForwardPassIsTheCvFilter) {
  const Track tr = cv_track(7, 50);
  const std::vector<KalmanStep> steps = cv_forward(tr.z, model());
  ASSERT_EQ(steps.size(), tr.z.size());
  CvFilter f(model());
  for (std::size_t k = 0; k < tr.z.size(); ++k) {
    if (k == 0) f.init(tr.z[k].time, tr.polar[k], kNoise);
    else f.update(tr.z[k].time, tr.polar[k], kNoise);
    EXPECT_LT((f.state() - steps[k].x).norm(), 1e-6) << k;
    EXPECT_LT((f.covariance() - steps[k].P).norm(), 1e-6 * f.covariance().norm()) << k;
  }
}

TEST(RtsSmoother, BeatsTheFilterAndItsCovarianceIsSmaller) {
  constexpr int kRuns = 30, kSteps = 120;
  double se_f = 0.0, se_s = 0.0, nees_s = 0.0;
  int n = 0;
  for (int r = 0; r < kRuns; ++r) {
    const Track tr = cv_track(100 + r, kSteps);
    std::vector<KalmanStep> steps = cv_forward(tr.z, model());
    rts_smooth(steps);
    ASSERT_EQ(steps.size(), tr.truth.size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const KalmanStep& s = steps[k];
      // P(k|N) <= P(k|k): P(k|k) - P(k|N) positive semi-definite
      const Eigen::SelfAdjointEigenSolver<Cov6> es(s.P - s.P_smooth);
      EXPECT_GE(es.eigenvalues().minCoeff(), -1e-6 * s.P.norm()) << "run " << r << " step " << k;
      if (k < 5) continue;  // the filter's start-up: the comparison is on the converged part
      se_f += (s.x.head<3>() - tr.truth[k].head<3>()).squaredNorm();
      se_s += (s.x_smooth.head<3>() - tr.truth[k].head<3>()).squaredNorm();
      nees_s += test::nees(tr.truth[k], s.x_smooth, s.P_smooth);
      ++n;
    }
  }
  const double rms_f = std::sqrt(se_f / n), rms_s = std::sqrt(se_s / n);
  EXPECT_LT(rms_s, 0.8 * rms_f) << "smoothed " << rms_s << " m, filtered " << rms_f << " m";
  // consistency: the mean NEES (6 dof) of the smoother near 6 (the samples of one run are
  // correlated, so the bound is the 95 % bound of the runs' count, loosened)
  const double mean_nees = nees_s / n;
  EXPECT_GT(mean_nees, 6.0 * 0.8);
  EXPECT_LT(mean_nees, 6.0 * 1.25);
}

TEST(RtsSmoother, SameTimeMeasurementsAndEmptyTracks) {
  std::vector<KalmanStep> none = cv_forward({}, model());
  rts_smooth(none);
  EXPECT_TRUE(none.empty());
  Track tr = cv_track(3, 10);
  tr.z.insert(tr.z.begin() + 5, tr.z[4]);  // a second plot at the time of the fifth
  std::vector<KalmanStep> steps = cv_forward(tr.z, model());
  rts_smooth(steps);
  ASSERT_EQ(steps.size(), 11u);
  for (const auto& s : steps) EXPECT_TRUE(s.x_smooth.allFinite());
}

}  // namespace
}  // namespace radreg
