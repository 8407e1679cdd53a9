#include "geo/frames.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

using namespace radreg;

TEST(Frames, PolarEnuRoundTrip) {
  for (double az : {0.0, 12.5, 90.0, 179.9, 270.0, 359.99}) {
    for (double el : {-2.0, 0.0, 0.5, 10.0, 45.0}) {
      for (double r : {100.0, 55000.0, 249000.0}) {
        const Polar p{r, az, el};
        const Polar q = enu_to_polar(polar_to_enu(p));
        EXPECT_NEAR(q.range_m, r, 1e-8 * r);
        EXPECT_NEAR(wrap_180(q.azimuth_deg - az), 0.0, 1e-10);
        EXPECT_NEAR(q.elevation_deg, el, 1e-10);
      }
    }
  }
}

TEST(Frames, AzimuthIsClockwiseFromNorth) {
  EXPECT_NEAR(enu_to_polar(Vec3(0, 1000, 0)).azimuth_deg, 0.0, 1e-12);
  EXPECT_NEAR(enu_to_polar(Vec3(1000, 0, 0)).azimuth_deg, 90.0, 1e-12);
  EXPECT_NEAR(enu_to_polar(Vec3(0, -1000, 0)).azimuth_deg, 180.0, 1e-12);
  EXPECT_NEAR(enu_to_polar(Vec3(-1000, 0, 0)).azimuth_deg, 270.0, 1e-12);
  EXPECT_NEAR(enu_to_polar(Vec3(1000, 0, 1000)).elevation_deg, 45.0, 1e-12);
}

TEST(Frames, WrapAngles) {
  EXPECT_DOUBLE_EQ(wrap_360(-1.0), 359.0);
  EXPECT_DOUBLE_EQ(wrap_360(720.5), 0.5);
  EXPECT_LT(wrap_360(-1e-17), 360.0);
  EXPECT_DOUBLE_EQ(wrap_180(359.0), -1.0);
  EXPECT_DOUBLE_EQ(wrap_180(181.0), -179.0);
}

TEST(Frames, JacobianMatchesFiniteDifferences) {
  const Polar p{80000.0, 37.0, 3.0};
  const Mat3 j = polar_to_enu_jacobian(p);
  const double h[3] = {1e-3, 1e-7, 1e-7};
  for (int k = 0; k < 3; ++k) {
    Polar a = p, b = p;
    const double step = k == 0 ? h[0] : h[k] * 180.0 / M_PI;
    if (k == 0) { a.range_m += step; b.range_m -= step; }
    if (k == 1) { a.azimuth_deg += step; b.azimuth_deg -= step; }
    if (k == 2) { a.elevation_deg += step; b.elevation_deg -= step; }
    const Vec3 fd = (polar_to_enu(a) - polar_to_enu(b)) / (2 * h[k]);
    EXPECT_LT((fd - j.col(k)).norm(), 1e-5 * (1 + j.col(k).norm())) << "column " << k;
  }
}

// Known point: WGS-84 ECEF of (0 N, 0 E, 0 m) is (a, 0, 0); of the north pole is (0, 0, b).
TEST(Frames, EcefKnownPoints) {
  const Vec3 eq = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(eq.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(eq.y(), 0.0, 1e-6);
  EXPECT_NEAR(eq.z(), 0.0, 1e-6);
  const Vec3 np = geodetic_to_ecef({90.0, 0.0, 0.0});
  EXPECT_NEAR(np.z(), 6356752.314245, 1e-5);
  // Zurich-ish point, round trip
  const Geodetic g{47.482, 8.397, 866.0};
  const Geodetic r = ecef_to_geodetic(geodetic_to_ecef(g));
  EXPECT_NEAR(r.lat_deg, g.lat_deg, 1e-11);
  EXPECT_NEAR(r.lon_deg, g.lon_deg, 1e-11);
  EXPECT_NEAR(r.height_m, g.height_m, 1e-6);
}

TEST(Frames, EnuOfSiteAndAxes) {
  const Geodetic site{47.482, 8.397, 866.0};
  RadarFrame f(site);
  EXPECT_LT(f.geodetic_to_enu(site).norm(), 1e-6);
  // A point straight north on the same ellipsoid height: mostly +y, slightly below the plane
  // because of the Earth's curvature (the true ellipsoidal geometry, not a flat earth).
  const Vec3 n = f.geodetic_to_enu({48.382, 8.397, 866.0});
  EXPECT_NEAR(n.x(), 0.0, 1e-6);
  EXPECT_NEAR(n.y(), 100000.0, 300.0);
  EXPECT_LT(n.z(), -700.0);  // curvature drop ~ d^2 / 2R ≈ 785 m at 100 km
  EXPECT_GT(n.z(), -900.0);
  // Polar/geodetic round trip at 200 km
  const Polar p{200000.0, 123.0, 1.5};
  const Polar q = f.geodetic_to_polar(f.polar_to_geodetic(p));
  EXPECT_NEAR(q.range_m, p.range_m, 1e-5);
  EXPECT_NEAR(q.azimuth_deg, p.azimuth_deg, 1e-9);
  EXPECT_NEAR(q.elevation_deg, p.elevation_deg, 1e-9);
  // ECEF <-> ENU consistency with GeographicLib's LocalCartesian
  const Vec3 e(12345.0, -54321.0, 8000.0);
  EXPECT_LT((f.ecef_to_enu(f.enu_to_ecef(e)) - e).norm(), 1e-6);
  EXPECT_LT((f.geodetic_to_enu(ecef_to_geodetic(f.enu_to_ecef(e))) - e).norm(), 1e-6);
  const Mat3 r = f.enu_to_ecef_rotation();
  EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-12);
}

#include "geo/correction.hpp"

TEST(Correction, CorrectUndoesDistortForBothModels) {
  Bias rigid;
  rigid.model = BiasModel::kRigid;
  rigid.rigid.rotation = Eigen::AngleAxisd(0.3 * M_PI / 180, Vec3(0.2, 0.5, 1).normalized()).toRotationMatrix();
  rigid.rigid.translation_m = Vec3(200, 200, 400);
  Bias polar;
  polar.model = BiasModel::kPolar;
  polar.polar = {45.0, 1.0003, 0.16, 0.21, 0.5};
  const Polar truth{95000.0, 359.95, 2.0};
  for (const Bias& b : {rigid, polar}) {
    const Corrected d = distort(b, 1000.0, truth);
    const Corrected c = correct(b, d.time, d.polar);
    EXPECT_NEAR(c.time, 1000.0, 1e-9);
    EXPECT_NEAR(c.polar.range_m, truth.range_m, 1e-6);
    EXPECT_NEAR(wrap_180(c.polar.azimuth_deg - truth.azimuth_deg), 0.0, 1e-9);
    EXPECT_NEAR(c.polar.elevation_deg, truth.elevation_deg, 1e-9);
  }
  // the polar model really moves the measurement by its offsets
  const Corrected d = distort(polar, 0.0, truth);
  EXPECT_NEAR(d.polar.range_m, 1.0003 * 95000 + 45, 1e-6);
  EXPECT_NEAR(d.polar.azimuth_deg, 0.11, 1e-9);  // wrapped across north
}
