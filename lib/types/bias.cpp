#include "types/bias.hpp"

#include <cmath>
#include <numbers>

namespace radreg {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Local copies of the two polar <-> ENU formulas to keep types/ free of other areas; the
// geometry is the one documented in types/samples.hpp (and tested in geo/).
Eigen::Vector3d to_enu(const Polar& p) {
  const double az = p.azimuth_deg * kDeg, el = p.elevation_deg * kDeg;
  const double h = p.range_m * std::cos(el);
  return {h * std::sin(az), h * std::cos(az), p.range_m * std::sin(el)};
}
Polar to_polar(const Eigen::Vector3d& e) {
  Polar p;
  p.range_m = e.norm();
  double az = std::atan2(e.x(), e.y()) / kDeg;
  if (az < 0) az += 360.0;
  if (az >= 360.0) az -= 360.0;
  p.azimuth_deg = az;
  p.elevation_deg = std::atan2(e.z(), std::hypot(e.x(), e.y())) / kDeg;
  return p;
}
double wrap360(double d) {
  d = std::fmod(d, 360.0);
  if (d < 0) d += 360.0;
  if (d >= 360.0) d -= 360.0;
  return d;
}
}  // namespace

Corrected correct(const Bias& bias, Time time, const Polar& m) {
  Corrected c{time, m};
  switch (bias.model) {
    case BiasModel::kNone:
      break;
    case BiasModel::kRigid: {
      const Eigen::Vector3d e = bias.rigid.rotation.transpose() * (to_enu(m) - bias.rigid.translation_m);
      c.polar = to_polar(e);
      break;
    }
    case BiasModel::kPolar: {
      const PolarBias& b = bias.polar;
      c.time = time - b.time_offset_s;
      c.polar.range_m = (m.range_m - b.range_offset_m) / b.range_gain;
      c.polar.azimuth_deg = wrap360(m.azimuth_deg - b.azimuth_offset_deg);
      c.polar.elevation_deg = m.elevation_deg - b.elevation_offset_deg;
      break;
    }
  }
  return c;
}

}  // namespace radreg
