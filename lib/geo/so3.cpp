#include "geo/so3.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "types/units.hpp"

namespace radreg::so3 {

Mat3 hat(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Mat3 exp(const Vec3& omega) {
  const double angle = omega.norm();
  if (angle < 1e-12) return Mat3::Identity() + hat(omega);  // exact to 1e-24
  return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

Vec3 log(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

Mat3 jr(const Vec3& w) {
  const double t = w.norm();
  const Mat3 W = hat(w);
  if (t < 1e-6) return Mat3::Identity() - 0.5 * W + W * W / 6.0;
  return Mat3::Identity() - (1.0 - std::cos(t)) / (t * t) * W + (t - std::sin(t)) / (t * t * t) * W * W;
}

double distance_deg(const Mat3& a, const Mat3& b) { return log(a.transpose() * b).norm() * units::kDegPerRad; }

Vec3 log_deg(const Mat3& r) { return log(r) * units::kDegPerRad; }

}  // namespace radreg::so3
