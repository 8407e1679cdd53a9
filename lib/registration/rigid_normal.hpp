// The normal equations of the rigid bias refinement (rigid_estimator.cpp): one pair's linearised
// model is  e ≈ J·[δω; δt],  J = rigid_point_jacobian(d) = [−[d]×, I]  (3 × 6), the derivative of
// x ↦ exp(δω)·d + δt at zero (d: the ADS-B point relative to the rotation centre, metres; δω
// radians, δt metres), and RigidNormal6 accumulates Σ Jᵀ diag(w) J and Σ Jᵀ diag(w) e with the
// entries written out (the hot loop of the refit). Both are checked against finite differences
// and against the matrix product in tests/unit/registration/jacobian_test.cpp.
#pragma once

#include <Eigen/Core>

#include "geo/so3.hpp"

namespace radreg {

/// d/d[δω; δt] of exp(δω)·d + δt at δω = 0, δt = 0.
inline Eigen::Matrix<double, 3, 6> rigid_point_jacobian(const Eigen::Vector3d& d) {
  Eigen::Matrix<double, 3, 6> j;
  j.leftCols<3>() = -so3::hat(d);
  j.rightCols<3>().setIdentity();
  return j;
}

// Normal equations Σ Jᵀ diag(w) J, Σ Jᵀ diag(w) e for J = [−[d]×, I] (3×6), w per ENU axis,
// accumulated in scalars. Row k of J: (0, d_z, −d_y, 1, 0, 0), (−d_z, 0, d_x, 0, 1, 0),
// (d_y, −d_x, 0, 0, 0, 1).
struct RigidNormal6 {
  double h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0;
  double h04 = 0, h05 = 0, h13 = 0, h15 = 0, h23 = 0, h24 = 0;
  double w0 = 0, w1 = 0, w2 = 0;
  double g0 = 0, g1 = 0, g2 = 0, g3 = 0, g4 = 0, g5 = 0;

  void add(const Eigen::Vector3d& d, const Eigen::Vector3d& w, const Eigen::Vector3d& e) {
    const double dx = d.x(), dy = d.y(), dz = d.z(), a = w.x(), b = w.y(), c = w.z();
    h00 += b * dz * dz + c * dy * dy;
    h01 -= c * dx * dy;
    h02 -= b * dx * dz;
    h11 += a * dz * dz + c * dx * dx;
    h12 -= a * dy * dz;
    h22 += a * dy * dy + b * dx * dx;
    h04 -= b * dz;
    h05 += c * dy;
    h13 += a * dz;
    h15 -= c * dx;
    h23 -= a * dy;
    h24 += b * dx;
    w0 += a;
    w1 += b;
    w2 += c;
    const double ae = a * e.x(), be = b * e.y(), ce = c * e.z();
    g0 += -be * dz + ce * dy;
    g1 += ae * dz - ce * dx;
    g2 += -ae * dy + be * dx;
    g3 += ae;
    g4 += be;
    g5 += ce;
  }
  Eigen::Matrix<double, 6, 6> h() const {
    Eigen::Matrix<double, 6, 6> m;
    m << h00, h01, h02, 0.0, h04, h05,
         h01, h11, h12, h13, 0.0, h15,
         h02, h12, h22, h23, h24, 0.0,
         0.0, h13, h23, w0, 0.0, 0.0,
         h04, 0.0, h24, 0.0, w1, 0.0,
         h05, h15, 0.0, 0.0, 0.0, w2;
    return m;
  }
  Eigen::Matrix<double, 6, 1> g() const {
    Eigen::Matrix<double, 6, 1> v;
    v << g0, g1, g2, g3, g4, g5;
    return v;
  }
};

}  // namespace radreg
