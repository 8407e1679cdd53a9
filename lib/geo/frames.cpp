#include "geo/frames.hpp"

#include <GeographicLib/Geocentric.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace radreg {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

double wrap_360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  if (w >= 360.0) w -= 360.0;  // fmod of a tiny negative number rounds up to 360
  return w;
}

double wrap_180(double deg) {
  double w = wrap_360(deg + 180.0) - 180.0;
  return w;
}

Vec3 polar_to_enu(const Polar& p) {
  const double az = p.azimuth_deg * kDeg, el = p.elevation_deg * kDeg;
  const double horiz = p.range_m * std::cos(el);
  return {horiz * std::sin(az), horiz * std::cos(az), p.range_m * std::sin(el)};
}

Polar enu_to_polar(const Vec3& enu) {
  Polar p;
  p.range_m = enu.norm();
  const double horiz = std::hypot(enu.x(), enu.y());
  p.azimuth_deg = wrap_360(std::atan2(enu.x(), enu.y()) / kDeg);
  p.elevation_deg = std::atan2(enu.z(), horiz) / kDeg;
  return p;
}

Mat3 polar_to_enu_jacobian(const Polar& p) {
  const double az = p.azimuth_deg * kDeg, el = p.elevation_deg * kDeg, r = p.range_m;
  const double sa = std::sin(az), ca = std::cos(az), se = std::sin(el), ce = std::cos(el);
  Mat3 j;
  // columns: d/d range, d/d azimuth (rad), d/d elevation (rad)
  j << ce * sa, r * ce * ca, -r * se * sa,
       ce * ca, -r * ce * sa, -r * se * ca,
       se, 0.0, r * ce;
  return j;
}

Vec3 geodetic_to_ecef(const Geodetic& g) {
  Vec3 x;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_deg, g.lon_deg, g.height_m, x.x(), x.y(), x.z());
  return x;
}

Geodetic ecef_to_geodetic(const Vec3& ecef) {
  Geodetic g;
  GeographicLib::Geocentric::WGS84().Reverse(ecef.x(), ecef.y(), ecef.z(), g.lat_deg, g.lon_deg,
                                             g.height_m);
  return g;
}

RadarFrame::RadarFrame(const Geodetic& site)
    : site_(site),
      lc_(site.lat_deg, site.lon_deg, site.height_m, GeographicLib::Geocentric::WGS84()) {
  origin_ecef_ = geodetic_to_ecef(site);
  // Geocentric::Forward's rotation matrix M (row-major 3x3) maps local ENU vectors at the
  // point to ECEF vectors.
  std::vector<double> m(9);
  double x, y, z;
  GeographicLib::Geocentric::WGS84().Forward(site.lat_deg, site.lon_deg, site.height_m, x, y, z, m);
  rot_ << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
}

Vec3 RadarFrame::geodetic_to_enu(const Geodetic& g) const {
  Vec3 e;
  lc_.Forward(g.lat_deg, g.lon_deg, g.height_m, e.x(), e.y(), e.z());
  return e;
}

Geodetic RadarFrame::enu_to_geodetic(const Vec3& enu) const {
  Geodetic g;
  lc_.Reverse(enu.x(), enu.y(), enu.z(), g.lat_deg, g.lon_deg, g.height_m);
  return g;
}

Vec3 RadarFrame::ecef_to_enu(const Vec3& ecef) const { return rot_.transpose() * (ecef - origin_ecef_); }

Vec3 RadarFrame::enu_to_ecef(const Vec3& enu) const { return origin_ecef_ + rot_ * enu; }

}  // namespace radreg
