// Rigid transform primitives: exp/log, Kabsch, regularised Gauss–Newton refinement.
#include "registration/rigid_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "types/random.hpp"

using namespace radreg;

namespace {
std::vector<Vec3> random_points(Rng& rng, std::size_t n, double spread) {
  std::vector<Vec3> p(n);
  for (auto& x : p) x = Vec3(rng.normal(), rng.normal(), rng.normal()) * spread + Vec3(8e4, 5e4, 9e3);
  return p;
}
}  // namespace

TEST(RigidFit, RotationExpLogRoundTrip) {
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    const Vec3 w = Vec3(rng.normal(), rng.normal(), rng.normal()) * (k < 50 ? 1e-3 : 1.0);
    const Mat3 r = so3::exp(w);
    EXPECT_NEAR((r.transpose() * r - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((so3::log(r) - w).norm(), 0.0, 1e-9 * (1.0 + w.norm()));
  }
  EXPECT_NEAR(so3::distance_deg(Mat3::Identity(), so3::exp(Vec3(0, 0, 0.01))), 0.5729578, 1e-6);
}

TEST(RigidFit, KabschRecoversExactTransform) {
  Rng rng(4);
  const RigidTransform truth{so3::exp(Vec3(0.01, -0.02, 0.03)), Vec3(200, -150, 400)};
  const auto from = random_points(rng, 50, 20000.0);
  std::vector<Vec3> to;
  for (const Vec3& x : from) to.push_back(truth.apply(x));
  const RigidTransform est = kabsch(from, to);
  EXPECT_LT(so3::distance_deg(est.rotation, truth.rotation), 1e-9);
  EXPECT_LT((est.translation_m - truth.translation_m).norm(), 1e-5);
  // Three points suffice.
  const RigidTransform est3 = kabsch(std::span(from).first(3), std::span(to).first(3));
  EXPECT_LT(so3::distance_deg(est3.rotation, truth.rotation), 1e-8);
}

TEST(RigidFit, RefineWithoutPriorConvergesToKabsch) {
  Rng rng(5);
  const RigidTransform truth{so3::exp(Vec3(0.002, 0.004, -0.003)), Vec3(300, 100, -50)};
  const auto from = random_points(rng, 200, 15000.0);
  std::vector<Vec3> to;
  for (const Vec3& x : from) to.push_back(truth.apply(x) + Vec3(rng.normal(), rng.normal(), rng.normal()) * 50.0);
  const RigidTransform k = kabsch(from, to);
  const RigidTransform g = refine_rigid(from, to, RigidTransform{}, 0.0, 4);
  EXPECT_LT(so3::distance_deg(k.rotation, g.rotation), 1e-7);
  EXPECT_LT((k.translation_m - g.translation_m).norm(), 1e-3);
  // The noisy fit is close to the truth.
  EXPECT_LT(so3::distance_deg(g.rotation, truth.rotation), 0.02);
}

TEST(RigidFit, RotationPriorHoldsTheUnobservableRotationOfALine) {
  // A straight line of points: rotation about the line is unconstrained by the data. Kabsch
  // fits noise there; the regularised refit keeps it near zero and still finds the offset.
  Rng rng(6);
  const Vec3 t(200, 200, 400);
  std::vector<Vec3> from, to;
  for (int i = 0; i < 200; ++i) {
    const Vec3 x = Vec3(60e3, 40e3, 9e3) + Vec3(0.6, 0.8, 0.0) * (i * 900.0);
    from.push_back(x);
    to.push_back(x + t + Vec3(rng.normal(), rng.normal(), rng.normal()) * 100.0);
  }
  const double lambda = 100.0 * 100.0 / std::pow(1.0 * 3.14159 / 180.0, 2);  // σ 100 m, 1° prior
  const RigidTransform g = refine_rigid(from, to, RigidTransform{}, lambda, 4);
  EXPECT_LT(so3::distance_deg(g.rotation, Mat3::Identity()), 0.05);
  EXPECT_LT((g.translation_m - t).norm(), 60.0);
  const RigidTransform k = kabsch(from, to);
  // Kabsch's rotation about the line is noise-driven: far larger than the regularised one.
  EXPECT_GT(so3::distance_deg(k.rotation, Mat3::Identity()),
            so3::distance_deg(g.rotation, Mat3::Identity()));
}
