#include "registration/limits.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <charconv>

#include "types/units.hpp"

namespace radreg {
namespace {
std::string num(double v) {
  char b[48];
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 6);
  return std::string(b, r.ptr);
}
}  // namespace

std::optional<std::string> check_bias(const Bias& b, const BiasLimits& l) {
  const int model = static_cast<int>(b.model);
  if (model < 0 || model > 2) return "unknown bias model " + std::to_string(model);
  const Eigen::Matrix3d& R = b.rigid.rotation;
  if (!R.allFinite()) return std::string("rigid rotation is not finite");
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6) return std::string("rigid rotation is not orthonormal");
  if (R.determinant() < 0.0) return std::string("rigid rotation is a reflection (det -1)");
  const double angle_deg = Eigen::AngleAxisd(R).angle() * units::kDegPerRad;
  if (angle_deg > l.max_rotation_deg) return "rigid rotation " + num(angle_deg) + " deg exceeds " + num(l.max_rotation_deg) + " deg";
  const Eigen::Vector3d& t = b.rigid.translation_m;
  if (!t.allFinite()) return std::string("rigid translation is not finite");
  if (t.cwiseAbs().maxCoeff() > l.max_translation_m)
    return "rigid translation " + num(t.cwiseAbs().maxCoeff()) + " m exceeds " + num(l.max_translation_m) + " m";
  const PolarBias& p = b.polar;
  auto bad = [](double v, double lim) { return !std::isfinite(v) || std::abs(v) > lim; };
  if (bad(p.range_offset_m, l.max_range_offset_m)) return "polar range offset " + num(p.range_offset_m) + " m out of limits";
  if (bad(p.range_gain - 1.0, l.max_gain_error)) return "polar range gain " + num(p.range_gain) + " out of limits";
  if (bad(p.azimuth_offset_deg, l.max_azimuth_offset_deg)) return "polar azimuth offset " + num(p.azimuth_offset_deg) + " deg out of limits";
  if (bad(p.elevation_offset_deg, l.max_elevation_offset_deg))
    return "polar elevation offset " + num(p.elevation_offset_deg) + " deg out of limits";
  if (bad(p.time_offset_s, l.max_time_offset_s)) return "polar time offset " + num(p.time_offset_s) + " s out of limits";
  return std::nullopt;
}

}  // namespace radreg
