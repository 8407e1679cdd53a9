// Frames and conversions: WGS-84 geodetic <-> ECEF <-> radar-centred ENU <-> polar (range,
// azimuth, elevation). All ellipsoidal geometry goes through GeographicLib (Geocentric,
// LocalCartesian); the polar <-> ENU step is exact straight-line geometry in the site's frame.
// Conventions (units, signs, frames): see types/samples.hpp.
#pragma once

#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>

#include "types/samples.hpp"

namespace radreg {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// ENU position (metres) of a polar measurement. Exact, no approximation.
Vec3 polar_to_enu(const Polar& p);
/// Polar measurement of an ENU position (metres). Azimuth is wrapped into [0, 360).
Polar enu_to_polar(const Vec3& enu);
/// Jacobian d(enu)/d(range_m, azimuth_rad, elevation_rad) at p (angles in radians here).
Mat3 polar_to_enu_jacobian(const Polar& p);

/// Wrap an angle in degrees into [0, 360).
double wrap_360(double deg);
/// Wrap an angle difference in degrees into [-180, 180).
double wrap_180(double deg);

/// WGS-84 geodetic <-> Earth-centred Earth-fixed (metres).
Vec3 geodetic_to_ecef(const Geodetic& g);
Geodetic ecef_to_geodetic(const Vec3& ecef);

/// The local frame of one radar site: ENU with origin at the antenna.
class RadarFrame {
 public:
  explicit RadarFrame(const Geodetic& site);

  const Geodetic& site() const { return site_; }

  Vec3 geodetic_to_enu(const Geodetic& g) const;
  Geodetic enu_to_geodetic(const Vec3& enu) const;
  Vec3 ecef_to_enu(const Vec3& ecef) const;
  Vec3 enu_to_ecef(const Vec3& enu) const;
  /// Rotation taking ENU vectors of this frame to ECEF vectors.
  Mat3 enu_to_ecef_rotation() const { return rot_; }

  Polar geodetic_to_polar(const Geodetic& g) const { return enu_to_polar(geodetic_to_enu(g)); }
  Geodetic polar_to_geodetic(const Polar& p) const { return enu_to_geodetic(polar_to_enu(p)); }

 private:
  Geodetic site_;
  GeographicLib::LocalCartesian lc_;
  Vec3 origin_ecef_;
  Mat3 rot_;
};

}  // namespace radreg
