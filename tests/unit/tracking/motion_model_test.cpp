// Motion models: CT transition against the closed-form turn, process noise against a numerical
// integral of the continuous-time noise, ω → 0 continuity with the CV model.
#include "tracking/motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_util.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(MotionModel, ZeroTurnRateIsConstantVelocity) {
  const MotionModel cv{0.0, 1.3, 0.2};
  EXPECT_EQ((transition_matrix(cv, 4.0) - cv_transition(4.0)).norm(), 0.0);
  EXPECT_LT((process_noise(cv, 4.0) - cv_process_noise(4.0, 1.3, 0.2)).norm(), 1e-12);
}

TEST(MotionModel, CoordinatedTurnKeepsSpeedAndTurnsLeftForPositiveRate) {
  State6 x;
  x << 1000.0, 2000.0, 5000.0, 0.0, 200.0, 3.0;  // flying north
  const MotionModel ct{3.0, 1.0, 0.1};
  const State6 y = transition_matrix(ct, 10.0) * x;
  EXPECT_NEAR(y.segment<2>(3).norm(), 200.0, 1e-9);
  EXPECT_LT(y(3), 0.0);  // left turn from north: velocity gains a west component
  EXPECT_NEAR(std::atan2(y(4), y(3)) - std::atan2(x(4), x(3)), 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(y(2), 5030.0, 1e-9);
  const State6 ref = test::turn_step(x, 10.0, 3.0 * kDeg);
  EXPECT_LT((y - ref).norm(), 1e-9);
  // A quarter turn ends at (x − r, y + r) with r = v/ω.
  const MotionModel quarter{9.0, 1.0, 0.1};
  const State6 q = transition_matrix(quarter, 10.0) * x;
  const double r = 200.0 / (9.0 * kDeg);
  EXPECT_NEAR(q(0), 1000.0 - r, 1e-6);
  EXPECT_NEAR(q(1), 2000.0 + r, 1e-6);
}

TEST(MotionModel, SmallTurnRatesMatchTheExactFormulas) {
  // |ω·T| < 0.1 rad goes through Taylor series. There the exact expressions in long double
  // (64-bit mantissa) are accurate to < 1e-12 relative for ω·T > 3e-3: compare.
  const double dt = 4.0, qh = 2.0;
  // 1.432394 °/s is the branch threshold at dt = 4 s: both sides are checked (continuity).
  for (double rate : {0.14, -0.12, 0.05, 1.0, -1.432390, 1.432398, 3.0}) {
    const MotionModel m{rate, qh, 0.1};
    const long double w = static_cast<long double>(rate) * std::numbers::pi_v<long double> / 180;
    const long double a = w * dt, s = std::sin(a), c = std::cos(a);
    const Cov6 f = transition_matrix(m, dt);
    EXPECT_NEAR(f(0, 3), double(s / w), 4e-14);
    EXPECT_NEAR(f(0, 4), double(-(1 - c) / w), 4e-14);
    EXPECT_NEAR(f(3, 4), double(-s), 1e-15);
    EXPECT_NEAR(f(3, 3), double(c), 1e-15);
    const Cov6 q = process_noise(m, dt);
    const double pp = double(qh * 2 * (a - s) / (w * w * w)), pv = double(qh * (1 - c) / (w * w));
    const double anti = double(qh * (a - s) / (w * w));
    EXPECT_NEAR(q(0, 0), pp, 1e-12 * pp);
    EXPECT_NEAR(q(0, 3), pv, 1e-12 * pv);
    EXPECT_NEAR(q(0, 4), anti, 1e-12 * std::abs(anti)) << rate;
    EXPECT_NEAR(q(1, 3), -anti, 1e-12 * std::abs(anti));
  }
  // Sign symmetry: ±ω mirror the cross terms only.
  const Cov6 fp = transition_matrix(MotionModel{1e-6, qh, 0.1}, dt);
  const Cov6 fm = transition_matrix(MotionModel{-1e-6, qh, 0.1}, dt);
  EXPECT_NEAR(fp(0, 4), -fm(0, 4), 1e-20);
  EXPECT_EQ(fp(0, 3), fm(0, 3));
}

TEST(MotionModel, ProcessNoiseIsTheIntegralOfTheContinuousNoise) {
  for (double rate : {0.0, 1.5, -3.0, 6.0}) {
    const MotionModel m{rate, 2.5, 0.3};
    const double dt = 6.0;
    Cov6 qc = Cov6::Zero();
    qc(3, 3) = qc(4, 4) = m.q_horizontal;
    qc(5, 5) = m.q_vertical;
    // Q = ∫₀ᵀ F(τ) Qc F(τ)ᵀ dτ, Simpson's rule.
    const int n = 2000;
    Cov6 q = Cov6::Zero();
    for (int i = 0; i <= n; ++i) {
      const double tau = dt * i / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const Cov6 f = transition_matrix(m, tau);
      q += w * f * qc * f.transpose();
    }
    q *= dt / (3.0 * n);
    const Cov6 exact = process_noise(m, dt);
    EXPECT_LT((q - exact).norm(), 1e-9 * exact.norm()) << "rate " << rate;
    EXPECT_LT((exact - exact.transpose()).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace radreg

// The transition matrix is the Jacobian of the motion's flow: checked with the generic
// finite-difference helper against an independent RK4 integration of ẋ = [v; Ω v] (Ω the turn).
#include "finite_diff.hpp"

namespace radreg {
namespace {
State6 flow_rk4(const State6& x0, double dt, double w_rad) {
  auto deriv = [w_rad](const State6& s) {
    State6 d;
    d << s(3), s(4), s(5), -w_rad * s(4), w_rad * s(3), 0.0;
    return d;
  };
  State6 x = x0;
  const int n = 2000;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const State6 k1 = deriv(x), k2 = deriv(x + 0.5 * h * k1), k3 = deriv(x + 0.5 * h * k2), k4 = deriv(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}
}  // namespace

TEST(Jacobian, TransitionMatrixIsTheFlowsJacobian) {
  State6 x;
  x << 12e3, -30e3, 9e3, 180.0, -120.0, 4.0;
  for (double rate : {0.0, 0.7, -3.0, 6.0}) {
    const MotionModel m{rate, 1.0, 0.1};
    auto f = [&](const Eigen::VectorXd& s) -> Eigen::VectorXd { return flow_rk4(State6(s), 8.0, rate * kDeg); };
    const auto c = test::check_jacobian(f, Eigen::VectorXd(x), transition_matrix(m, 8.0), 1.0);
    EXPECT_LT(c.max_abs_error, 1e-7) << c.report;
  }
}

}  // namespace radreg
