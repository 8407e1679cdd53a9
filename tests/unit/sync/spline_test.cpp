#include "sync/spline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace radreg;

namespace {

// A cubic in each coordinate, with a large time origin like real radreg Times.
constexpr double kT0 = 1533117600.0;
Eigen::Vector3d cubic(double t) {
  const double s = t - kT0;
  return {3.0 + 2.0 * s - 0.5 * s * s + 0.01 * s * s * s,
          -100.0 + 230.0 * s + 0.2 * s * s - 0.003 * s * s * s,
          9000.0 - 5.0 * s + 0.001 * s * s * s};
}
Eigen::Vector3d cubic_velocity(double t) {
  const double s = t - kT0;
  return {2.0 - s + 0.03 * s * s, 230.0 + 0.4 * s - 0.009 * s * s, -5.0 + 0.003 * s * s};
}

std::vector<TimedPosition> sample(const std::vector<double>& offsets) {
  std::vector<TimedPosition> v;
  for (double o : offsets) v.push_back({kT0 + o, cubic(kT0 + o)});
  return v;
}

}  // namespace

TEST(TrackSpline, ReproducesACubicExactly) {
  // Uneven spacing, as ADS-B reports arrive.
  const auto knots = sample({0.0, 0.7, 1.9, 2.5, 4.0, 4.6, 6.1, 7.0, 8.8, 9.5});
  const TrackSpline s(knots);
  ASSERT_EQ(s.knot_count(), knots.size());
  for (double o = 0.0; o <= 9.5; o += 0.05) {
    const auto v = s.at(kT0 + o);
    ASSERT_TRUE(v.has_value()) << o;
    // Rounding only: positions ~1e4 m, times ~1.5e9 s (differences exact to ~2e-7 s).
    EXPECT_LT((v->position_m - cubic(kT0 + o)).norm(), 1e-6) << o;
    EXPECT_LT((v->velocity_mps - cubic_velocity(kT0 + o)).norm(), 1e-6) << o;
  }
}

TEST(TrackSpline, FourKnotsIsTheInterpolatingCubic) {
  const auto knots = sample({0.0, 1.0, 3.0, 3.5});
  const TrackSpline s(knots);
  for (double o : {0.3, 1.5, 2.9, 3.4}) {
    EXPECT_LT((s.at(kT0 + o)->position_m - cubic(kT0 + o)).norm(), 1e-6);
  }
}

TEST(TrackSpline, TwoKnotsLineThreeKnotsParabola) {
  std::vector<TimedPosition> two{{10.0, {0, 0, 0}}, {12.0, {4, -2, 6}}};
  const TrackSpline line(two);
  const auto v = line.at(11.5);
  ASSERT_TRUE(v);
  EXPECT_LT((v->position_m - Eigen::Vector3d(3, -1.5, 4.5)).norm(), 1e-12);
  EXPECT_LT((v->velocity_mps - Eigen::Vector3d(2, -1, 3)).norm(), 1e-12);

  auto para = [](double t) { return Eigen::Vector3d(t * t, 1 - t, 2 * t * t - t); };
  std::vector<TimedPosition> three{{0.0, para(0.0)}, {1.0, para(1.0)}, {3.0, para(3.0)}};
  const TrackSpline p(three);
  for (double t : {0.25, 2.0, 2.75}) {
    EXPECT_LT((p.at(t)->position_m - para(t)).norm(), 1e-12);
    EXPECT_LT((p.at(t)->velocity_mps - Eigen::Vector3d(2 * t, -1, 4 * t - 1)).norm(), 1e-12);
  }
}

TEST(TrackSpline, NeverExtrapolates) {
  const auto knots = sample({0, 1, 2, 3, 4});
  const TrackSpline s(knots);
  EXPECT_FALSE(s.at(kT0 - 1e-3));
  EXPECT_FALSE(s.at(kT0 + 4.001));
  EXPECT_TRUE(s.at(kT0));        // first knot
  EXPECT_TRUE(s.at(kT0 + 4.0));  // last knot
  EXPECT_LT((s.at(kT0 + 4.0)->position_m - cubic(kT0 + 4.0)).norm(), 1e-6);
  EXPECT_FALSE(s.at(std::nan("")));
  EXPECT_FALSE(TrackSpline().at(kT0));
}

TEST(TrackSpline, NeverBridgesAGap) {
  SplineConfig cfg;
  cfg.max_gap_s = 5.0;
  // Run A: 0..4, gap of 5.5 s, run B: 9.5..13, gap of exactly 5 s (allowed), then 18.
  const auto knots = sample({0, 1, 2, 3, 4, 9.5, 10.5, 11.5, 13.0, 18.0, 30.0});
  const TrackSpline s(knots, cfg);
  EXPECT_EQ(s.run_count(), 3u);  // [0..4], [9.5..18], [30]
  EXPECT_TRUE(s.at(kT0 + 4.0));
  EXPECT_FALSE(s.at(kT0 + 4.01));
  EXPECT_FALSE(s.at(kT0 + 7.0));
  EXPECT_FALSE(s.at(kT0 + 9.49));
  EXPECT_TRUE(s.at(kT0 + 9.5));
  EXPECT_TRUE(s.at(kT0 + 15.0));  // a gap of exactly max_gap_s is bridged
  EXPECT_TRUE(s.at(kT0 + 18.0));
  EXPECT_FALSE(s.at(kT0 + 24.0));
  // A run of a single knot has no value, not even at its own time (no velocity).
  EXPECT_FALSE(s.at(kT0 + 30.0));
  // Each run is its own spline: run A (5 knots of a cubic) is still exact.
  EXPECT_LT((s.at(kT0 + 2.5)->position_m - cubic(kT0 + 2.5)).norm(), 1e-6);
}

TEST(TrackSpline, UnsortedInputAndDuplicates) {
  auto knots = sample({0, 1, 2, 3, 4, 5, 6, 7});
  std::mt19937 rng(7);
  auto shuffled = knots;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const TrackSpline a(knots), b(shuffled);
  for (double o = 0.0; o <= 7.0; o += 0.1) {
    EXPECT_EQ(a.at(kT0 + o)->position_m, b.at(kT0 + o)->position_m);
  }

  // Duplicate time stamps: the two reports at t = 3 are averaged into one knot.
  auto dup = knots;
  TimedPosition extra = dup[3];
  extra.position_m += Eigen::Vector3d(10.0, -20.0, 4.0);
  dup[3].position_m -= Eigen::Vector3d(10.0, -20.0, 4.0);
  dup.push_back(extra);
  std::shuffle(dup.begin(), dup.end(), rng);
  const TrackSpline d(dup);
  EXPECT_EQ(d.knot_count(), knots.size());
  EXPECT_LT((d.at(kT0 + 3.0)->position_m - cubic(kT0 + 3.0)).norm(), 1e-6);
  // Same knots as the clean spline: same values everywhere.
  EXPECT_LT((d.at(kT0 + 5.5)->position_m - a.at(kT0 + 5.5)->position_m).norm(), 1e-6);

  // Near-duplicates within the tolerance merge too (mean time, mean position).
  SplineConfig cfg;
  cfg.duplicate_tolerance_s = 0.05;
  std::vector<TimedPosition> near{
      {0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {1.04, {1.08, 0, 0}}, {2.0, {2, 0, 0}}};
  const TrackSpline n(near, cfg);
  EXPECT_EQ(n.knot_count(), 3u);
  EXPECT_NEAR(n.knot_times()[1], 1.02, 1e-12);
  EXPECT_NEAR(n.at(1.02)->position_m.x(), 1.04, 1e-12);
}

TEST(TrackSpline, NonFiniteSamplesAreIgnored) {
  auto knots = sample({0, 1, 2, 3});
  knots.push_back({kT0 + 1.5, Eigen::Vector3d(std::nan(""), 0, 0)});
  knots.push_back({std::nan(""), Eigen::Vector3d::Zero()});
  const TrackSpline s(knots);
  EXPECT_EQ(s.knot_count(), 4u);
  EXPECT_LT((s.at(kT0 + 1.5)->position_m - cubic(kT0 + 1.5)).norm(), 1e-6);
}

TEST(TrackSpline, OneShotInterpolateEqualsTheSpline) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SplineConfig cfg;
  cfg.max_gap_s = 2.5;
  cfg.duplicate_tolerance_s = 0.05;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<TimedPosition> v;
    double t = kT0;
    const int n = 1 + trial % 30;
    for (int i = 0; i < n; ++i) {
      t += u(rng) < 0.1 ? 0.0 : (u(rng) < 0.15 ? 3.0 : 0.5 + u(rng));  // duplicates and gaps
      v.push_back({t, Eigen::Vector3d(1e4 * u(rng), 1e4 * u(rng), 1e3 * u(rng))});
    }
    std::shuffle(v.begin(), v.end(), rng);
    const TrackSpline s(v, cfg);
    for (double x = kT0 - 0.5; x <= t + 0.5; x += 0.173) {
      const auto a = s.at(x), b = interpolate(v, x, cfg);
      ASSERT_EQ(a.has_value(), b.has_value()) << trial << " " << x - kT0;
      if (a) {
        EXPECT_EQ(a->position_m, b->position_m);
        EXPECT_EQ(a->velocity_mps, b->velocity_mps);
      }
    }
    for (const auto& k : s.knot_times()) {  // exactly on the knots, too
      const auto a = s.at(k), b = interpolate(v, k, cfg);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        EXPECT_EQ(a->position_m, b->position_m);
      }
    }
  }
}
