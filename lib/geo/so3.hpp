// Rotations as the Lie group SO(3), the one home of the small rotation maths (manif's vocabulary):
//   hat(ω)   the skew matrix [ω]×, so that hat(ω)·x = ω × x;
//   exp(ω)   the rotation of the rotation vector ω (axis × angle, radians);
//   log(R)   its inverse, a rotation vector with angle in [0, π];
//   jr(ω)    the right Jacobian: exp(ω + δ) ≈ exp(ω)·exp(jr(ω)·δ) for a small δ;
//   distance_deg(a, b)  the angle of a⁻¹·b.
// Perturbations in radreg are left ones unless said otherwise: R = exp(δω)·R̂ (registration's
// covariances are of δω, radians).
#pragma once

#include <Eigen/Core>

namespace radreg::so3 {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// [ω]×.
Mat3 hat(const Vec3& w);
/// Rotation matrix of a rotation vector (radians); first order I + [ω]× below 1e-12 rad.
Mat3 exp(const Vec3& w);
/// Rotation vector (radians, angle in [0, π]) of a proper rotation matrix.
Vec3 log(const Mat3& r);
/// Right Jacobian of exp at ω (see above); identity at ω = 0.
Mat3 jr(const Vec3& w);
/// Angle (degrees) of a⁻¹·b: how far apart two rotations are.
double distance_deg(const Mat3& a, const Mat3& b);
/// log(r) in degrees: the rotation vector axis × angle as an engineer reads it.
Vec3 log_deg(const Mat3& r);

}  // namespace radreg::so3
