// The 4/3-earth refraction model (geo/refraction.hpp) against the format's formula, its R/(8a)
// approximation, its inverse, and its limits (k = 1: none; k → ∞: straight lines over a flat earth).
#include "geo/refraction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace radreg;

namespace {

constexpr double kA = 6371000.0;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The format's formula, literally (shared/docs/scenarios.md, radar.refraction).
double literal(double R, double eps_deg, double k) {
  const double h = std::sqrt(R * R + kA * kA + 2.0 * R * kA * std::sin(eps_deg * kDeg)) - kA;
  const double ka = k * kA;
  return std::asin(((h + ka) * (h + ka) - R * R - ka * ka) / (2.0 * R * ka)) / kDeg;
}

}  // namespace

TEST(Refraction, IsTheFormatsFormula) {
  for (double R : {5e3, 5e4, 1e5, 2.5e5, 4.6e5})
    for (double e : {0.0, 0.3, 1.0, 5.0, 20.0, 60.0}) {
      // the literal form loses ~1e-9 deg to cancellation at short range; ours keeps 1e-12
      EXPECT_NEAR(apparent_elevation_deg(R, e), literal(R, e, 4.0 / 3.0), 1e-8) << R << " " << e;
      EXPECT_GT(apparent_elevation_deg(R, e), e) << R << " " << e;  // targets look higher
    }
}

TEST(Refraction, GrowsAsRangeOverEightEarthRadii) {
  // ε' − ε ≈ R / (8a) at low elevation: 0.11° at 100 km, 0.28° at 250 km
  for (double R : {1e5, 2.5e5}) {
    const double approx = R / (8.0 * kA) / kDeg;
    const double d = apparent_elevation_deg(R, 0.5) - 0.5;
    EXPECT_NEAR(d, approx, 0.01 * approx) << R;
  }
  EXPECT_NEAR(apparent_elevation_deg(1e5, 0.0), 0.112, 0.001);
  EXPECT_NEAR(apparent_elevation_deg(2.5e5, 0.0), 0.281, 0.001);
  // more exactly R cos ε / (8a): half as much at 60°
  for (double e : {10.0, 30.0, 60.0, 80.0}) {
    const double approx = 1e5 * std::cos(e * kDeg) / (8.0 * kA) / kDeg;
    EXPECT_NEAR(apparent_elevation_deg(1e5, e) - e, approx, 0.02 * approx) << e;
  }
}

TEST(Refraction, InverseUndoesForward) {
  for (double R : {1e3, 3e4, 1e5, 2.5e5, 4.6e5})
    for (double e : {-0.5, 0.0, 0.2, 2.0, 10.0, 45.0, 85.0}) {
      const double app = apparent_elevation_deg(R, e);
      EXPECT_NEAR(true_elevation_deg(R, app), e, 1e-10) << R << " " << e;
      EXPECT_NEAR(apparent_elevation_deg(R, true_elevation_deg(R, e)), e, 1e-10) << R << " " << e;
    }
}

TEST(Refraction, LimitsOfTheEffectiveRadius) {
  // k = 1: the effective earth is the earth, rays are straight: no change
  const EffectiveEarth none{1.0, kA};
  for (double R : {1e4, 2e5})
    for (double e : {0.0, 3.0, 40.0}) EXPECT_NEAR(apparent_elevation_deg(R, e, none), e, 1e-11);
  // k → ∞: a flat effective earth, the ray a straight line to the target's height h over the
  // sphere: ε' = asin(h / R), and ε' − ε ≈ R/(2a) (four times the 4/3 value)
  const EffectiveEarth flat{1e9, kA};
  for (double R : {1e4, 1e5, 2.5e5})
    for (double e : {0.0, 3.0, 40.0}) {
      const double h = height_over_sphere(R, e, kA);
      EXPECT_NEAR(apparent_elevation_deg(R, e, flat), std::asin(h / R) / kDeg, 1e-6) << R << " " << e;
    }
  EXPECT_NEAR(apparent_elevation_deg(1e5, 0.0, flat), 1e5 / (2.0 * kA) / kDeg, 1e-3);
  EXPECT_NEAR(true_elevation_deg(1e5, apparent_elevation_deg(1e5, 2.0, flat), flat), 2.0, 1e-6);
}

TEST(Refraction, HeightOverTheSphere) {
  // straight up: h = R; horizontal: h = sqrt(R² + a²) − a ≈ R²/(2a)
  EXPECT_NEAR(height_over_sphere(1e4, 90.0, kA), 1e4, 1e-6);
  EXPECT_NEAR(height_over_sphere(1e5, 0.0, kA), std::sqrt(1e10 + kA * kA) - kA, 1e-6);
  EXPECT_NEAR(elevation_for_height(1e5, height_over_sphere(1e5, 1.5, kA), kA), 1.5, 1e-11);
}
