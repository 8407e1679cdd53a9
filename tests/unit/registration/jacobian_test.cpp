// The hand-written Jacobians of registration against finite differences
// (tests/support/finite_diff.hpp): the polar estimator's model and the rigid refinement's
// linearisation with its unrolled normal equations.
#include <gtest/gtest.h>

#include "finite_diff.hpp"
#include "registration/polar_estimator.hpp"
#include "registration/rigid_normal.hpp"
#include "types/random.hpp"

using namespace radreg;
using radreg::test::check_jacobian;

namespace {
constexpr double kDeg = M_PI / 180.0;

PolarBias from_internal(const Eigen::VectorXd& t) {
  return {t[0], t[1], t[2] / kDeg, t[3] / kDeg, t[4]};
}
Eigen::VectorXd internal(const PolarBias& b) {
  Eigen::VectorXd t(5);
  t << b.range_offset_m, b.range_gain, b.azimuth_offset_deg * kDeg, b.elevation_offset_deg * kDeg, b.time_offset_s;
  return t;
}
}  // namespace

TEST(Jacobian, PolarEstimatorModel) {
  Rng rng(5);
  for (int k = 0; k < 20; ++k) {
    MatchedPair m;
    m.adsb_enu_m = Eigen::Vector3d(rng.uniform(-200e3, 200e3), rng.uniform(-200e3, 200e3), rng.uniform(1e3, 12e3));
    m.adsb_vel_enu_mps = Eigen::Vector3d(rng.uniform(-250, 250), rng.uniform(-250, 250), rng.uniform(-15, 15));
    const PolarBias b{rng.uniform(-300, 300), 1.0 + rng.uniform(-1e-3, 1e-3), rng.uniform(-0.5, 0.5),
                      rng.uniform(-0.5, 0.5), rng.uniform(-2.0, 2.0)};
    auto f = [&](const Eigen::VectorXd& t) -> Eigen::VectorXd {
      const Polar p = predict_polar(m, from_internal(t));
      const Polar p0 = predict_polar(m, b);
      // azimuth differences unwrapped around the reference
      double daz = p.azimuth_deg - p0.azimuth_deg;
      if (daz > 180) daz -= 360;
      if (daz < -180) daz += 360;
      return Eigen::Vector3d(p.range_m, (p0.azimuth_deg + daz) * kDeg, p.elevation_deg * kDeg);
    };
    Eigen::VectorXd step(5);
    step << 1e-3, 1e-8, 1e-9, 1e-9, 1e-5;
    const auto c = check_jacobian(f, internal(b), polar_model_jacobian(m, b), step);
    EXPECT_LT(c.max_rel_error, 1e-5) << c.report;
  }
}

TEST(Jacobian, RigidPointPerturbation) {
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1e3, -2e3, 500.0), Eigen::Vector3d(-150e3, 80e3, 9e3)}) {
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return so3::exp(x.head<3>()) * d + x.tail<3>();
    };
    Eigen::VectorXd step(6);
    step << 1e-6, 1e-6, 1e-6, 1e-3, 1e-3, 1e-3;
    const auto c = check_jacobian(f, Eigen::VectorXd::Zero(6), rigid_point_jacobian(d), step);
    EXPECT_LT(c.max_rel_error, 1e-6) << c.report;
  }
}

TEST(Jacobian, RigidNormalEquationsAreJtWJ) {
  Rng rng(9);
  RigidNormal6 n;
  Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d d(rng.uniform(-1e5, 1e5), rng.uniform(-1e5, 1e5), rng.uniform(0, 1e4));
    const Eigen::Vector3d w(rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0));
    const Eigen::Vector3d e(rng.normal(0, 50), rng.normal(0, 50), rng.normal(0, 80));
    n.add(d, w, e);
    const auto j = rigid_point_jacobian(d);
    h += j.transpose() * w.asDiagonal() * j;
    g += j.transpose() * w.asDiagonal() * e;
  }
  EXPECT_LT((n.h() - h).norm(), 1e-9 * h.norm());
  EXPECT_LT((n.g() - g).norm(), 1e-9 * g.norm());
}
