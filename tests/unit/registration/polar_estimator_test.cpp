// The polar bias estimator: accuracy, calibration against the truth over many seeds, the
// covariance against the Cramér–Rao bound, and unobservable parameters held at the prior.
#include "registration/polar_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "synthetic.hpp"

using namespace radreg;

namespace {

PolarVector as_vector(const PolarBias& b) {
  PolarVector v;
  v << b.range_offset_m, b.range_gain, b.azimuth_offset_deg, b.elevation_offset_deg, b.time_offset_s;
  return v;
}

synth::Config polar_config(std::uint64_t seed, std::size_t tracks, std::size_t points) {
  synth::Config c;
  c.tracks = tracks;
  c.points = points;
  c.seed = seed;
  c.model = synth::ErrorModel::kPolar;
  c.polar = synth::primary_polar();  // 45 m, gain 1.0003, 0.16°, 0.21°, 0.4 s
  return c;                          // noise 40 m, 0.10°, 0.15°
}

}  // namespace

TEST(PolarEstimator, ForwardModelMatchesDistort) {
  // predict_polar (the estimator's model) reproduces geo/correction.hpp's distort on noiseless
  // straight tracks: same sign conventions for every parameter, including the time offset.
  synth::Config c = polar_config(1, 4, 40);
  c.range_sigma_m = c.azimuth_sigma_deg = c.elevation_sigma_deg = 0.0;
  c.adsb_h_sigma_m = c.adsb_v_sigma_m = 0.0;
  c.turning_share = 0.0;
  const synth::Data d = synth::make(c);
  ASSERT_GT(d.pairs.size(), 100u);
  // Tolerances: times near 1.5e9 s resolve to 2.4e-7 s (≈ 0.06 mm at 250 m/s).
  for (const MatchedPair& p : d.pairs) {
    const Polar q = predict_polar(p, c.polar);
    EXPECT_NEAR(q.range_m, p.radar.range_m, 1e-3);
    EXPECT_NEAR(wrap_180(q.azimuth_deg - p.radar.azimuth_deg), 0.0, 1e-7);
    EXPECT_NEAR(q.elevation_deg, p.radar.elevation_deg, 1e-7);
  }
  // A wrong sign of the time offset would be far off (0.4 s × ~200 m/s).
  PolarBias flipped = c.polar;
  flipped.time_offset_s = -flipped.time_offset_s;
  double worst = 0.0;
  for (const MatchedPair& p : d.pairs)
    worst = std::max(worst, std::abs(predict_polar(p, flipped).range_m - p.radar.range_m) +
                                std::abs(wrap_180(predict_polar(p, flipped).azimuth_deg - p.radar.azimuth_deg)) * 1e3);
  EXPECT_GT(worst, 10.0);
}

TEST(PolarEstimator, RecoversPrimaryPolarBias) {
  const synth::Config c = polar_config(2, 40, 150);
  const synth::Data d = synth::make(c);
  const PolarFit f = estimate_polar_bias(d.pairs, Prior{});
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.converged);
  for (bool h : f.held) EXPECT_FALSE(h);
  const PolarVector err = as_vector(f.bias) - as_vector(c.polar);
  for (int j = 0; j < kPolarParams; ++j) EXPECT_LT(std::abs(err[j]), 4.0 * std::sqrt(f.covariance(j, j))) << j;
  // Absolute accuracy with ~6000 pairs.
  EXPECT_NEAR(f.bias.range_offset_m, 45.0, 5.0);
  EXPECT_NEAR(f.bias.range_gain, 1.0003, 3e-5);
  EXPECT_NEAR(f.bias.azimuth_offset_deg, 0.16, 0.005);
  EXPECT_NEAR(f.bias.elevation_offset_deg, 0.21, 0.005);
  EXPECT_NEAR(f.bias.time_offset_s, 0.4, 0.01);
  // Noise estimated from the residuals (ADS-B adds ~5 m, negligible).
  EXPECT_NEAR(f.range_sigma_m, 40.0, 2.0);
  EXPECT_NEAR(f.azimuth_sigma_deg, 0.10, 0.005);
  EXPECT_NEAR(f.elevation_sigma_deg, 0.15, 0.0075);
}

TEST(PolarEstimator, CalibratedOverSeedsAndCovarianceNotBelowCrlb) {
  // 200 independent data sets (12 tracks × 60 plots ≈ 700 pairs each): the normalised errors
  // (estimate − truth)/σ_reported must be ~N(0, 1) for every parameter.
  constexpr int kSeeds = 200;
  std::vector<PolarVector> z;
  for (int s = 0; s < kSeeds; ++s) {
    const synth::Config c = polar_config(1000 + static_cast<std::uint64_t>(s), 12, 60);
    const synth::Data d = synth::make(c);
    const PolarFit f = estimate_polar_bias(d.pairs, Prior{});
    ASSERT_TRUE(f.valid);
    for (bool h : f.held) ASSERT_FALSE(h);
    z.push_back((as_vector(f.bias) - as_vector(c.polar)).cwiseQuotient(f.covariance.diagonal().cwiseSqrt()));
    // Covariance ⪰ CRLB (the difference is positive semi-definite) ...
    const Eigen::SelfAdjointEigenSolver<PolarMatrix> es(f.covariance - f.crlb);
    const PolarVector sc = f.crlb.diagonal().cwiseSqrt();
    const PolarMatrix rel = sc.cwiseInverse().asDiagonal() * (f.covariance - f.crlb) * sc.cwiseInverse().asDiagonal();
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<PolarMatrix>(rel).eigenvalues().minCoeff(), -1e-9);
    // ... and, for a Huber M-estimator on Gaussian data, only a little above it.
    for (int j = 0; j < kPolarParams; ++j) EXPECT_LT(f.covariance(j, j), 1.6 * f.crlb(j, j));
  }
  for (int j = 0; j < kPolarParams; ++j) {
    double mean = 0.0, var = 0.0;
    for (const PolarVector& v : z) mean += v[j];
    mean /= kSeeds;
    for (const PolarVector& v : z) var += (v[j] - mean) * (v[j] - mean);
    const double sd = std::sqrt(var / (kSeeds - 1));
    EXPECT_NEAR(mean, 0.0, 0.25) << "parameter " << j;
    EXPECT_GT(sd, 0.8) << "parameter " << j;
    EXPECT_LT(sd, 1.25) << "parameter " << j;
  }
}

TEST(PolarEstimator, GainHeldWhenAllTargetsAreAtOneRange) {
  // Every target circles the radar at 100 km slant range: gain and offset only enter as
  // g·100 km + r₀, so the gain is unobservable; it is held at the prior (1) and the offset
  // absorbs the rest: r₀ = 45 m + 0.0003 × 100 km = 75 m.
  synth::Config c = polar_config(3, 20, 100);
  c.geometry = synth::Geometry::kConstantRange;
  c.constant_range_m = 100e3;
  const synth::Data d = synth::make(c);
  const Prior prior;
  const PolarFit f = estimate_polar_bias(d.pairs, prior);
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.held[kRangeGain]);
  EXPECT_FALSE(f.held[kRangeOffset]);
  EXPECT_FALSE(f.held[kAzimuthOffset]);
  EXPECT_FALSE(f.held[kElevationOffset]);
  EXPECT_FALSE(f.held[kTimeOffset]);
  EXPECT_EQ(f.bias.range_gain, prior.polar_mean.range_gain);
  EXPECT_DOUBLE_EQ(f.covariance(kRangeGain, kRangeGain), std::pow(prior.polar_scale.range_gain, 2));
  EXPECT_GT(f.relative_bound[kRangeGain], 1.0);  // the data alone say nothing about it
  EXPECT_NEAR(f.bias.range_offset_m, 75.0, 4.0 * std::sqrt(f.covariance(kRangeOffset, kRangeOffset)));
  EXPECT_NEAR(f.bias.azimuth_offset_deg, 0.16, 4.0 * std::sqrt(f.covariance(kAzimuthOffset, kAzimuthOffset)));
  EXPECT_NEAR(f.bias.time_offset_s, 0.4, 4.0 * std::sqrt(f.covariance(kTimeOffset, kTimeOffset)));
}

TEST(PolarEstimator, TimeOffsetHeldWhenNothingMoves) {
  synth::Config c = polar_config(4, 20, 60);
  c.geometry = synth::Geometry::kHovering;
  const synth::Data d = synth::make(c);
  const Prior prior;
  const PolarFit f = estimate_polar_bias(d.pairs, prior);
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.held[kTimeOffset]);
  EXPECT_EQ(f.bias.time_offset_s, prior.polar_mean.time_offset_s);
  EXPECT_FALSE(f.held[kRangeGain]);
  EXPECT_NEAR(f.bias.azimuth_offset_deg, 0.16, 4.0 * std::sqrt(f.covariance(kAzimuthOffset, kAzimuthOffset)));
  EXPECT_NEAR(f.bias.range_gain, 1.0003, 4.0 * std::sqrt(f.covariance(kRangeGain, kRangeGain)));
}

TEST(PolarEstimator, ConfigCanHoldAParameter) {
  synth::Config c = polar_config(5, 20, 60);
  c.polar.time_offset_s = 0.0;
  const synth::Data d = synth::make(c);
  PolarEstimatorConfig cfg;
  cfg.estimate[kTimeOffset] = false;
  const PolarFit f = estimate_polar_bias(d.pairs, Prior{}, cfg);
  EXPECT_TRUE(f.held[kTimeOffset]);
  EXPECT_EQ(f.covariance(kTimeOffset, kAzimuthOffset), 0.0);
  EXPECT_NEAR(f.bias.azimuth_offset_deg, 0.16, 4.0 * std::sqrt(f.covariance(kAzimuthOffset, kAzimuthOffset)));
}

TEST(PolarEstimator, RobustToGrossOutliers) {
  synth::Config c = polar_config(6, 30, 100);
  synth::Data d = synth::make(c);
  const PolarFit clean = estimate_polar_bias(d.pairs, Prior{});
  Rng rng(7);
  for (std::size_t i = 0; i < d.pairs.size(); i += 20) {  // 5 % of the plots
    d.pairs[i].radar.range_m += rng.uniform(-3000.0, 3000.0);
    d.pairs[i].radar.azimuth_deg = wrap_360(d.pairs[i].radar.azimuth_deg + rng.uniform(-2.0, 2.0));
  }
  const PolarFit f = estimate_polar_bias(d.pairs, Prior{});
  ASSERT_TRUE(f.valid);
  // Plain least squares (Huber k → ∞) on the same data: its (sandwich) covariance shows the
  // outliers' leverage that the Huber weights remove.
  PolarEstimatorConfig ls;
  ls.huber_k = 1e9;
  const PolarFit g = estimate_polar_bias(d.pairs, Prior{}, ls);
  EXPECT_GT(std::sqrt(g.covariance(kRangeOffset, kRangeOffset)),
            3.0 * std::sqrt(f.covariance(kRangeOffset, kRangeOffset)));
  // (expected ratios: range ≈ √(0.95·40² + 0.05·3000²/3)/40 ≈ 10, azimuth ≈ 2.8)
  EXPECT_GT(std::sqrt(g.covariance(kAzimuthOffset, kAzimuthOffset)),
            2.0 * std::sqrt(f.covariance(kAzimuthOffset, kAzimuthOffset)));
  const PolarVector err = as_vector(f.bias) - as_vector(c.polar);
  for (int j = 0; j < kPolarParams; ++j)
    EXPECT_LT(std::abs(err[j]), 4.0 * std::sqrt(clean.covariance(j, j)) * 1.2) << j;
}

TEST(PolarEstimator, TooFewPairsIsInvalid) {
  const synth::Data d = synth::make(polar_config(7, 1, 5));
  const PolarFit f = estimate_polar_bias(d.pairs, Prior{});
  EXPECT_FALSE(f.valid);
  for (bool h : f.held) EXPECT_TRUE(h);
}
