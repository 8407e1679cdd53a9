// Synthetic multi-flight scenes for the association tests and benchmark: true trajectories in a
// radar's ENU frame, radar plots once a scan (when the beam passes the target's azimuth) with a
// fixed offset and Gaussian noise, ADS-B every adsb_period_s with small noise (cooperative
// targets only). Deterministic for a given seed.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "geo/frames.hpp"
#include "types/samples.hpp"

namespace radreg::testing {

/// ENU position (m) of a target at s seconds after the scene start.
using Trajectory = std::function<Eigen::Vector3d(double s)>;

/// Straight flight: position p0 at s = 0, constant velocity v (m/s).
inline Trajectory straight(Eigen::Vector3d p0, Eigen::Vector3d v) {
  return [p0, v](double s) { return Eigen::Vector3d(p0 + s * v); };
}

/// Horizontal speed `speed` on heading `heading_deg` (clockwise from north), climbing at vz;
/// a coordinated turn at `rate_deg_s` (positive = right) between s = turn_begin and turn_end.
inline Trajectory turning(Eigen::Vector3d p0, double heading_deg, double speed, double vz,
                          double turn_begin, double turn_end, double rate_deg_s) {
  return [=](double s) {
    const double d2r = M_PI / 180.0;
    auto dir = [&](double h) { return Eigen::Vector2d(std::sin(h * d2r), std::cos(h * d2r)); };
    Eigen::Vector2d xy = p0.head<2>();
    const double s1 = std::min(s, turn_begin);
    xy += speed * s1 * dir(heading_deg);
    double h = heading_deg;
    if (s > turn_begin) {
      const double dt = std::min(s, turn_end) - turn_begin, w = rate_deg_s * d2r;
      // Integral of speed * (sin h(t), cos h(t)) with h(t) = h0 + w t (heading in radians).
      const double h0 = heading_deg * d2r, h1 = h0 + w * dt;
      xy += speed / w * Eigen::Vector2d(std::cos(h0) - std::cos(h1), std::sin(h1) - std::sin(h0));
      h = heading_deg + rate_deg_s * dt;
      if (s > turn_end) xy += speed * (s - turn_end) * dir(h);
    }
    return Eigen::Vector3d(xy.x(), xy.y(), p0.z() + vz * s);
  };
}

struct SceneTarget {
  SceneTarget() = default;
  SceneTarget(TrackNumber t, std::optional<Icao24> f, Trajectory traj)
      : track(t), icao24(f), enu(std::move(traj)) {}
  TrackNumber track = 0;
  std::optional<Icao24> icao24;  ///< std::nullopt: non-cooperative (no ADS-B)
  Trajectory enu;
  double begin_s = 0.0, end_s = 1e9;  ///< life of the target (s after the scene start)
  /// Radar track switches to this trajectory from switch_s on (a radar tracker's swap).
  Trajectory swap_to;
  std::optional<Icao24> swap_icao24;  ///< flight (if any) of the swap_to trajectory
  double switch_s = 1e9;
  double adsb_end_s = 1e9;  ///< ADS-B stops at this time (the flight "leaves" ADS-B)
  bool radar = true;        ///< false: ADS-B only, the radar has no track of it
};

struct SceneConfig {
  double t0 = 1533117600.0;
  double duration_s = 1800.0;
  double scan_period_s = 4.0;
  double adsb_period_s = 1.0;
  Eigen::Vector3d radar_offset_m{250.0, -300.0, 350.0};  ///< fixed ENU offset of the plots
  Eigen::Vector3d radar_sigma_m{150.0, 150.0, 200.0};    ///< plot noise per ENU axis
  double adsb_sigma_m = 5.0;
  double max_range_m = 250000.0;
  std::uint32_t seed = 1;
  Geodetic site{47.4820, 8.3970, 866.0};
};

struct Scene {
  std::vector<RadarPlot> plots;    ///< in time order
  std::vector<AdsbReport> adsb;    ///< in time order
  std::map<TrackNumber, std::optional<Icao24>> truth;  ///< flight of each radar track
  /// Truth at a plot's time (handles swaps): the flight the plot really measures.
  std::map<std::pair<TrackNumber, double>, std::optional<Icao24>> plot_truth;
};

inline Scene make_scene(const std::vector<SceneTarget>& targets, const SceneConfig& c) {
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const RadarFrame frame(c.site);
  Scene sc;
  for (const auto& tg : targets) {
    if (tg.radar) sc.truth[tg.track] = tg.icao24;
    const double phase = u(rng);
    for (double s = tg.begin_s; tg.icao24 && s <= std::min(tg.end_s, tg.adsb_end_s) && s <= c.duration_s;
         s += c.adsb_period_s) {
      const double sa = s + phase * c.adsb_period_s;
      if (sa > tg.end_s || sa > c.duration_s || sa > tg.adsb_end_s) break;
      Eigen::Vector3d p = tg.enu(sa);
      p += c.adsb_sigma_m * Eigen::Vector3d(g(rng), g(rng), g(rng));
      AdsbReport r;
      r.icao24 = *tg.icao24;
      r.time = c.t0 + sa;
      r.position = frame.enu_to_geodetic(p);
      sc.adsb.push_back(r);
    }
    const auto scans = static_cast<int>(c.duration_s / c.scan_period_s);
    for (int k = 0; tg.radar && k < scans; ++k) {
      const double scan0 = k * c.scan_period_s;
      const bool swapped = tg.swap_to && scan0 >= tg.switch_s;
      const Trajectory& f = swapped ? tg.swap_to : tg.enu;
      const double az = enu_to_polar(f(scan0)).azimuth_deg;
      const double s = scan0 + c.scan_period_s * az / 360.0;
      if (s < tg.begin_s || s > tg.end_s || s > c.duration_s) continue;
      const Eigen::Vector3d truth = f(s);
      if (truth.norm() > c.max_range_m) continue;
      const Eigen::Vector3d m = truth + c.radar_offset_m +
                                c.radar_sigma_m.cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng)));
      RadarPlot p;
      p.sensor = 1;
      p.has_track_number = true;
      p.track_number = tg.track;
      p.time = c.t0 + s;
      p.polar = enu_to_polar(m);
      sc.plots.push_back(p);
      sc.plot_truth[{tg.track, p.time}] = swapped ? tg.swap_icao24 : tg.icao24;
    }
  }
  std::stable_sort(sc.plots.begin(), sc.plots.end(),
                   [](const RadarPlot& a, const RadarPlot& b) { return a.time < b.time; });
  std::stable_sort(sc.adsb.begin(), sc.adsb.end(),
                   [](const AdsbReport& a, const AdsbReport& b) { return a.time < b.time; });
  return sc;
}

}  // namespace radreg::testing
