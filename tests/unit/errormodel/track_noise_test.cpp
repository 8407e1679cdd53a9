// The track-noise estimator (errormodel/track_noise.hpp) on synthetic tracks of known noise.
#include "errormodel/track_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geo/frames.hpp"
#include "types/random.hpp"

using namespace radreg;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Noise {
  double r = 40.0, a = 0.10, e = 0.15;
};

struct TrackSpec {
  double turn_deg_s = 0.0;       ///< coordinated turn rate (60 s turns every 240 s, alternating left/right)
  double accel_mps2 = 0.0;       ///< along-track acceleration during the first half
  double detection = 1.0;        ///< probability of a plot per scan
  double clutter = 0.0;          ///< probability that a plot is a gross error (a far-off clutter plot)
  double jitter_s = 0.0;         ///< plot time jitter within the scan
  bool mode_c_elevation = false; ///< every other track's elevation comes from Mode C
};

/// Feeds `tracks` synthetic tracks of 120 scans at period T to `est`.
void feed(TrackNoiseEstimator& est, int tracks, const Noise& n, const TrackSpec& spec, std::uint64_t seed,
          double T = 4.0, double start_az_deg = -1.0) {
  Rng rng(seed);
  for (int k = 0; k < tracks; ++k) {
    // start 40-180 km out, heading anywhere, 150-260 m/s, 3-11 km high
    const double r0 = rng.uniform(40e3, 180e3), az0 = start_az_deg >= 0 ? start_az_deg : rng.uniform(0.0, 360.0);
    Vec3 pos(r0 * std::sin(az0 * kDeg), r0 * std::cos(az0 * kDeg), rng.uniform(3000.0, 11000.0));
    double heading = rng.uniform(0.0, 2 * std::numbers::pi), speed = rng.uniform(150.0, 260.0);
    const bool modec = spec.mode_c_elevation && (k % 2 == 1);
    const double dt = 0.05;
    double t = 0.0;
    for (int s = 0; s < 120; ++s) {
      const double t_plot = s * T + rng.uniform(-spec.jitter_s, spec.jitter_s);
      while (t < t_plot) {  // integrate the motion to the plot time
        const double h = std::min(dt, t_plot - t);
        const bool turning = spec.turn_deg_s != 0.0 && (static_cast<int>(t / 60.0) % 4 == 1);
        const double sign = (static_cast<int>(t / 240.0) % 2 == 0) ? 1.0 : -1.0;
        if (turning) heading += sign * spec.turn_deg_s * kDeg * h;
        if (t < 240.0) speed += spec.accel_mps2 * h;
        pos += Vec3(std::sin(heading), std::cos(heading), 0.0) * speed * h;
        t += h;
      }
      if (rng.uniform() >= spec.detection) continue;
      Polar p = enu_to_polar(pos);
      if (rng.uniform() < spec.clutter) {  // 10 to 50 sigma off on every axis, either side
        auto off = [&](double sigma) { return (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(10.0, 50.0) * sigma; };
        p.range_m += off(n.r);
        p.azimuth_deg = wrap_360(p.azimuth_deg + off(n.a));
        p.elevation_deg += off(n.e);
      } else {
        p.range_m += rng.normal(0.0, n.r);
        p.azimuth_deg = wrap_360(p.azimuth_deg + rng.normal(0.0, n.a));
        p.elevation_deg += rng.normal(0.0, n.e);
      }
      TrackNoisePlot tp{t_plot, p, !modec};
      if (modec) tp.polar.elevation_deg += 0.5 * std::sin(0.01 * t_plot);  // Mode C: a smooth height error, never noise
      est.add(static_cast<TrackNumber>(k + 1), tp);
    }
  }
}

TrackNoiseConfig big_window(double T = 4.0) {
  TrackNoiseConfig c;
  c.scan_period_s = T;
  c.window = 1000000;
  return c;
}

void expect_near_noise(const TrackNoiseEstimate& e, const Noise& n, double tol) {
  ASSERT_TRUE(e.range.valid);
  ASSERT_TRUE(e.azimuth.valid);
  ASSERT_TRUE(e.elevation.valid);
  EXPECT_NEAR(e.range.sigma / n.r, 1.0, tol) << e.range.sigma;
  EXPECT_NEAR(e.azimuth.sigma / n.a, 1.0, tol) << e.azimuth.sigma;
  EXPECT_NEAR(e.elevation.sigma / n.e, 1.0, tol) << e.elevation.sigma;
}

}  // namespace

TEST(TrackNoise, ThirdDifferenceIsZeroOnAQuadraticAndUnitVarianceOnNoise) {
  // irregular times: a quadratic is annihilated exactly
  const double t[4] = {0.0, 4.1, 11.9, 16.2};
  double z[4];
  for (int i = 0; i < 4; ++i) z[i] = 3.0 - 2.0 * t[i] + 0.7 * t[i] * t[i];
  EXPECT_NEAR(normalised_third_difference(t, z), 0.0, 1e-9);
  // equal spacing: (z3 - 3 z2 + 3 z1 - z0) / sqrt(20)
  const double te[4] = {0.0, 4.0, 8.0, 12.0};
  const double ze[4] = {1.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(normalised_third_difference(te, ze), -1.0 / std::sqrt(20.0), 1e-12);
  // unit variance on white noise at an irregular spacing
  Rng rng(7);
  double s2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    double w[4];
    for (double& v : w) v = rng.normal();
    const double u = normalised_third_difference(t, w);
    s2 += u * u;
  }
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
}

TEST(TrackNoise, StraightTracks) {
  TrackNoiseEstimator est(big_window());
  const Noise n;
  feed(est, 200, n, {}, 1);
  const TrackNoiseEstimate e = est.estimate();
  EXPECT_GT(e.range.samples, 20000u);
  expect_near_noise(e, n, 0.03);
}

TEST(TrackNoise, OtherNoiseLevelsAndScanPeriods) {
  for (const double T : {2.0, 10.0}) {
    TrackNoiseEstimator est(big_window(T));
    const Noise n{120.0, 0.05, 0.4};
    feed(est, 200, n, {}, 2, T);
    expect_near_noise(est.estimate(), n, 0.03);
  }
}

TEST(TrackNoise, TurningAndAcceleratingTracks) {
  TrackNoiseEstimator est(big_window());
  const Noise n;
  TrackSpec s;
  s.turn_deg_s = 3.0;  // standard-rate turns half of the time
  s.accel_mps2 = 1.5;
  feed(est, 200, n, s, 3);
  expect_near_noise(est.estimate(), n, 0.04);
}

TEST(TrackNoise, GrossErrors) {
  TrackNoiseEstimator est(big_window());
  const Noise n;
  TrackSpec s;
  s.clutter = 0.03;  // 3 % of the plots are gross errors: each spoils four quadruples (~12 %)
  feed(est, 300, n, s, 4);
  expect_near_noise(est.estimate(), n, 0.04);
}

TEST(TrackNoise, MissedPlotsAndTimeJitter) {
  TrackNoiseEstimator est(big_window());
  const Noise n;
  TrackSpec s;
  s.detection = 0.8;  // irregular spacing: one scan in five missed
  s.jitter_s = 0.3;
  feed(est, 300, n, s, 10);
  const TrackNoiseEstimate e = est.estimate();
  expect_near_noise(e, n, 0.03);
  // a quadruple spanning more than 4.5 scans is skipped: fewer samples than plots
  EXPECT_LT(static_cast<double>(e.range.samples), 0.8 * 0.8 * 300 * 120);
}

TEST(TrackNoise, AzimuthWrapsAtNorth) {
  // every track starts due north of the site: half of them cross 0/360 at once
  TrackNoiseEstimator est(big_window());
  const Noise n;
  feed(est, 200, n, {}, 5, 4.0, 0.0);
  expect_near_noise(est.estimate(), n, 0.03);
}

TEST(TrackNoise, ModeCElevationsDoNotFeedTheElevationAxis) {
  TrackNoiseEstimator est(big_window());
  const Noise n;
  TrackSpec s;
  s.mode_c_elevation = true;
  feed(est, 200, n, s, 6);
  const TrackNoiseEstimate e = est.estimate();
  // only the tracks with measured elevations gave elevation samples
  EXPECT_LT(e.elevation.samples, 0.55 * static_cast<double>(e.range.samples));
  EXPECT_GT(e.elevation.samples, 0.45 * static_cast<double>(e.range.samples));
  expect_near_noise(e, n, 0.04);
}

TEST(TrackNoise, NeedsTheMinimumSampleCountAndKeepsTheWindow) {
  TrackNoiseConfig c;
  c.scan_period_s = 4.0;
  c.window = 500;
  c.min_samples = 200;
  TrackNoiseEstimator est(c);
  const Noise n;
  // two tracks of 120 scans: 2 x 117 quadruples = 234 samples: valid; one track: not
  feed(est, 1, n, {}, 8);
  EXPECT_FALSE(est.estimate().range.valid);
  EXPECT_EQ(est.estimate().range.samples, 117u);
  feed(est, 5, n, {}, 9);  // track 1's times are now all older than its last plot: ignored; 2..5: 468 more
  EXPECT_TRUE(est.estimate().range.valid);
  EXPECT_EQ(est.estimate().range.samples, 500u);
  // duplicates and out-of-order plots give no sample
  TrackNoiseEstimator d(c);
  for (int k = 0; k < 10; ++k) d.add(1, {100.0 + 4.0 * k, {50e3 + k, 10.0, 2.0}, true});
  const std::size_t before = d.estimate().range.samples;
  d.add(1, {100.0 + 4.0 * 9 + 0.5, {50e3, 10.0, 2.0}, true});  // 0.5 s after the last: a split plot
  d.add(1, {50.0, {50e3, 10.0, 2.0}, true});                   // older
  EXPECT_EQ(d.estimate().range.samples, before);
  d.prune(1000.0, 60.0);  // the track is forgotten, its samples (t < 140 s) are within the 1200 s window
  EXPECT_EQ(d.tracks(), 0u);
  EXPECT_EQ(d.estimate().range.samples, before);
  d.prune(1400.0, 60.0);  // now they are older than the window
  EXPECT_EQ(d.estimate().range.samples, 0u);
}
