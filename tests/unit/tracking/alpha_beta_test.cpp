// α-β filter: Kalata gains, convergence on a straight track, noise reduction, out-of-order.
#include "tracking/alpha_beta.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <stdexcept>
#include <vector>

#include "test_util.hpp"

namespace radreg {
namespace {

const MeasurementNoise kNoise{40.0, 0.1, 0.15};

TEST(AlphaBeta, KalataGains) {
  double a = 0.0, b = 0.0;
  // Kalata's relations: β = 2(2 − α) − 4√(1 − α) and λ² = β²/(1 − α).
  for (double lambda : {0.01, 0.1, 1.0, 10.0}) {
    alpha_beta_from_tracking_index(lambda, a, b);
    EXPECT_GT(a, 0.0);
    EXPECT_LE(a, 1.0);
    EXPECT_NEAR(b, 2.0 * (2.0 - a) - 4.0 * std::sqrt(1.0 - a), 1e-9) << lambda;
    EXPECT_NEAR(lambda * lambda, b * b / (1.0 - a), 1e-9 * std::max(1.0, lambda * lambda));
  }
  alpha_beta_from_tracking_index(0.01, a, b);
  EXPECT_LT(a, 0.2);
  EXPECT_THROW(alpha_beta_from_tracking_index(0.0, a, b), std::invalid_argument);
  EXPECT_THROW(AlphaBetaFilter(AlphaBetaGains{Vec3(1.5, 0.5, 0.5), Vec3::Constant(0.1)}),
               std::invalid_argument);
}

TEST(AlphaBeta, ConvergesOnAStraightTrack) {
  State6 start;
  start << 30e3, 90e3, 9000.0, 180.0, -120.0, 0.0;  // ~95 km
  const auto truth = test::fly(start, {{600.0, 0.0}}, 4.0);
  // Gains for σ_a = 0.05 m/s² (straight flight), σ_m per axis ≈ cross-range/range/height.
  const AlphaBetaGains gains = alpha_beta_gains(0.05, 0.02, 4.0, Vec3(120.0, 120.0, 250.0));
  double se_pos = 0.0, se_raw = 0.0, se_vel = 0.0, se_vel_early = 0.0;
  int n = 0, n_early = 0;
  for (int run = 0; run < 20; ++run) {
    std::mt19937_64 rng(40 + run);
    AlphaBetaFilter f(gains);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Polar z = test::measure(truth[k].head<3>(), kNoise, rng);
      if (k == 0) f.init(4.0 * k, z);
      else ASSERT_GE(f.update(4.0 * k, z), 0.0);
      const double ev = (f.velocity() - truth[k].tail<3>()).squaredNorm();
      if (k >= 2 && k < 10) {
        se_vel_early += ev;
        ++n_early;
      }
      if (k >= 100) {  // last 200 s
        se_pos += (f.position() - truth[k].head<3>()).squaredNorm();
        se_raw += (polar_to_enu(z) - truth[k].head<3>()).squaredNorm();
        se_vel += ev;
        ++n;
      }
    }
  }
  const double rms_pos = std::sqrt(se_pos / n), rms_raw = std::sqrt(se_raw / n);
  const double rms_vel = std::sqrt(se_vel / n), rms_vel_early = std::sqrt(se_vel_early / n_early);
  RecordProperty("rms_pos_m", std::to_string(rms_pos));
  RecordProperty("rms_raw_m", std::to_string(rms_raw));
  RecordProperty("rms_vel_mps", std::to_string(rms_vel));
  RecordProperty("rms_vel_early_mps", std::to_string(rms_vel_early));
  EXPECT_LT(rms_pos, 0.35 * rms_raw) << rms_pos << " vs raw " << rms_raw;
  EXPECT_LT(rms_vel, 3.0);                  // m/s, converged
  EXPECT_LT(rms_vel, 0.1 * rms_vel_early);  // and much better than just after initialisation
}

TEST(AlphaBeta, NoiseFreeTrackIsFollowedExactly) {
  State6 start;
  start << 60e3, -20e3, 5000.0, -150.0, 100.0, 5.0;
  const auto truth = test::fly(start, {{100.0, 0.0}}, 4.0);
  AlphaBetaFilter f;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Polar z = enu_to_polar(truth[k].head<3>());
    if (k == 0) f.init(4.0 * k, z);
    else f.update(4.0 * k, z);
  }
  EXPECT_LT((f.state() - truth.back()).norm(), 1e-6);
}

TEST(AlphaBeta, RejectsOutOfOrder) {
  AlphaBetaFilter f;
  EXPECT_LT(f.update(0.0, Polar{50e3, 10.0, 2.0}), 0.0);
  f.init(10.0, Polar{50e3, 10.0, 2.0});
  f.update(14.0, Polar{50.2e3, 10.1, 2.0});
  const State6 x = f.state();
  EXPECT_LT(f.update(12.0, Polar{50.1e3, 10.0, 2.0}), 0.0);
  EXPECT_EQ((f.state() - x).norm(), 0.0);
  EXPECT_EQ(f.time(), 14.0);
}

}  // namespace
}  // namespace radreg
