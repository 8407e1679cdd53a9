// The hand-written Jacobians of lib/geo against finite differences (tests/support/finite_diff.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "finite_diff.hpp"
#include "geo/frames.hpp"
#include "geo/so3.hpp"

using namespace radreg;
using radreg::test::check_jacobian;

TEST(Jacobian, PolarToEnuAtManyGeometries) {
  for (double r : {800.0, 50e3, 250e3})
    for (double az : {0.5, 47.0, 181.0, 359.5})
      for (double el : {-2.0, 0.3, 8.0, 60.0}) {
        const Polar p{r, az, el};
        auto f = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
          return polar_to_enu({x[0], x[1] * 180.0 / M_PI, x[2] * 180.0 / M_PI});
        };
        const Eigen::VectorXd x = Eigen::Vector3d(r, az * M_PI / 180.0, el * M_PI / 180.0);
        const auto c = check_jacobian(f, x, polar_to_enu_jacobian(p), Eigen::Vector3d(1e-3, 1e-8, 1e-8));
        EXPECT_LT(c.max_abs_error, 1e-4 * (1.0 + r / 1e3)) << c.report;
      }
}

TEST(Jacobian, So3RightJacobianOfExp) {
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-8, -2e-8, 3e-9),
                                  Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(0.8, 0.3, -1.1),
                                  Eigen::Vector3d(2.5, 0.1, 0.4)}) {
    // exp(w + δ) = exp(w)·exp(jr(w)·δ):  δ ↦ log(exp(w)ᵀ·exp(w + δ)) has Jacobian jr(w) at 0
    auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return so3::log(so3::exp(w).transpose() * so3::exp(w + Eigen::Vector3d(d)));
    };
    const auto c = check_jacobian(f, Eigen::Vector3d::Zero(), so3::jr(w), 1e-6);
    EXPECT_LT(c.max_abs_error, 1e-8) << c.report;
  }
}

TEST(So3, HatExpLogAgree) {
  const Eigen::Vector3d w(0.3, -0.2, 0.5), x(1.0, 2.0, -3.0);
  EXPECT_LT((so3::hat(w) * x - w.cross(x)).norm(), 1e-15);
  EXPECT_LT((so3::log(so3::exp(w)) - w).norm(), 1e-12);
  const Eigen::Matrix3d r = so3::exp(w);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(so3::distance_deg(Eigen::Matrix3d::Identity(), r), w.norm() * 180.0 / M_PI, 1e-9);
  EXPECT_LT((so3::log_deg(r) - w * 180.0 / M_PI).norm(), 1e-9);
  // below 1e-12 rad exp is I + [w]x
  const Eigen::Vector3d tiny(1e-13, 0, 0);
  EXPECT_EQ(so3::exp(tiny), Eigen::Matrix3d::Identity() + so3::hat(tiny));
}
