// Atmospheric refraction of a radar's elevation by the effective-earth model (shared/docs/
// scenarios.md, radar.refraction): a ray that bends with the atmosphere over the earth of radius
// a is a straight ray over an earth of radius k·a. For a target at true slant range R (m) and
// true elevation ε (the straight-line elevation, radreg's convention in types/samples.hpp):
//     h  = sqrt(R² + a² + 2·R·a·sin ε) − a                  height over the sphere of radius a
//     ε' = asin(((h + k·a)² − R² − (k·a)²) / (2·R·k·a))     apparent elevation (what the radar
//                                                            measures, before its bias and noise)
// Both lines are one map applied with two radii: the height reached at range R and elevation e
// over a sphere of radius ρ, and back the elevation that reaches height h at range R over ρ. The
// inverse (apparent → true) applies them with the radii swapped. Range and azimuth are unchanged.
// ε' > ε for k > 1 (the ray bends down, the target looks higher), by about R/(8a) for k = 4/3
// (0.11° at 100 km, 0.28° at 250 km); k = 1 is no refraction (ε' = ε); k → ∞ a flat effective
// earth, where the apparent elevation is that of a straight line to height h: asin(h/R).
// Elevations in degrees, distances in metres; pure computation.
#pragma once

namespace radreg {

/// The effective-earth refraction model: k and the earth radius a (m).
struct EffectiveEarth {
  double k = 4.0 / 3.0;               ///< effective-radius factor (1: no refraction)
  double earth_radius_m = 6371000.0;  ///< a, m
};

/// Height (m) over a sphere of radius `radius_m` reached at slant range `range_m` and elevation
/// `elevation_deg` from a point on its surface: sqrt(R² + ρ² + 2Rρ sin e) − ρ (in a form that
/// keeps its precision when R ≪ ρ).
double height_over_sphere(double range_m, double elevation_deg, double radius_m);

/// The elevation (deg) at which a straight line from a point on a sphere of radius `radius_m`
/// reaches height `height_m` over it at slant range `range_m`:
/// asin(((h + ρ)² − R² − ρ²) / (2Rρ)), the argument clamped to [−1, 1].
double elevation_for_height(double range_m, double height_m, double radius_m);

/// True → apparent elevation (deg) of a target at slant range `range_m` (the formula above).
double apparent_elevation_deg(double range_m, double true_elevation_deg, const EffectiveEarth& model = {});

/// Apparent → true elevation (deg): the inverse of apparent_elevation_deg at the same range.
double true_elevation_deg(double range_m, double apparent_elevation_deg, const EffectiveEarth& model = {});

}  // namespace radreg
