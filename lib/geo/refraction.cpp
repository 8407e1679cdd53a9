#include "geo/refraction.hpp"

#include <algorithm>
#include <cmath>

#include "types/units.hpp"

namespace radreg {

double height_over_sphere(double range_m, double elevation_deg, double radius_m) {
  const double R = range_m, rho = radius_m;
  const double q = R * R + 2.0 * R * rho * std::sin(units::deg2rad(elevation_deg));
  // sqrt(ρ² + q) − ρ = q / (sqrt(ρ² + q) + ρ): no cancellation when q ≪ ρ²
  return q / (std::sqrt(rho * rho + q) + rho);
}

double elevation_for_height(double range_m, double height_m, double radius_m) {
  const double R = range_m, h = height_m, rho = radius_m;
  // ((h + ρ)² − R² − ρ²) / (2Rρ) = (h (h + 2ρ) − R²) / (2Rρ)
  const double s = (h * (h + 2.0 * rho) - R * R) / (2.0 * R * rho);
  return units::rad2deg(std::asin(std::clamp(s, -1.0, 1.0)));
}

double apparent_elevation_deg(double range_m, double true_elevation_deg, const EffectiveEarth& m) {
  const double h = height_over_sphere(range_m, true_elevation_deg, m.earth_radius_m);
  return elevation_for_height(range_m, h, m.k * m.earth_radius_m);
}

double true_elevation_deg(double range_m, double apparent_elevation_deg, const EffectiveEarth& m) {
  const double h = height_over_sphere(range_m, apparent_elevation_deg, m.k * m.earth_radius_m);
  return elevation_for_height(range_m, h, m.earth_radius_m);
}

}  // namespace radreg
