#include "sim/simulator.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "geo/correction.hpp"
#include "types/random.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool in_coverage(const ScenarioRadar& radar, const Vec3& enu) {
  const Polar p = enu_to_polar(enu);
  return p.range_m <= radar.max_range_m && p.elevation_deg >= 0.0;
}

}  // namespace

TruthPath::TruthPath(const RadarFrame& frame, const Flight& flight) {
  const std::size_t n = flight.points.size();
  t_.reserve(n);
  p_.reserve(n);
  for (const auto& pt : flight.points) {
    t_.push_back(pt.time);
    p_.push_back(frame.geodetic_to_enu(pt.position));
  }
  m_.assign(n, Vec3::Zero());
  if (n < 3) return;  // linear between two points (second derivatives zero)
  // Natural cubic spline: tridiagonal system for the second derivatives (Thomas algorithm).
  std::vector<double> c(n, 0.0);
  std::vector<Vec3> d(n, Vec3::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    const Vec3 r = (p_[i + 1] - p_[i]) / h1 - (p_[i] - p_[i - 1]) / h0;
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
}

Vec3 TruthPath::position(Time t) const {
  if (t_.size() == 1) return p_[0];
  std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  i = std::clamp<std::size_t>(i, 1, t_.size() - 1) - 1;
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  return a * p_[i] + b * p_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * (h * h / 6.0);
}

Vec3 TruthPath::velocity(Time t) const {
  if (t_.size() == 1) return Vec3::Zero();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  i = std::clamp<std::size_t>(i, 1, t_.size() - 1) - 1;
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  return (p_[i + 1] - p_[i]) / h + ((1.0 - 3.0 * a * a) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * (h / 6.0);
}

SimOutput simulate(const Scenario& sc, const std::vector<Flight>& all_flights) {
  SimOutput out;
  const RadarFrame frame(sc.radar.site);
  const Time t0 = sc.traffic.start_unix_s, t1 = t0 + sc.traffic.duration_s;

  // 1. Candidate flights: points inside the slice, time in coverage.
  struct Candidate {
    const Flight* flight;
    Flight sliced;
    double coverage_s;
  };
  std::vector<Candidate> cands;
  for (const auto& f : all_flights) {
    Candidate c{&f, Flight{f.icao24, f.callsign, {}}, 0.0};
    for (const auto& p : f.points)
      if (p.time >= t0 && p.time <= t1) c.sliced.points.push_back(p);
    if (c.sliced.points.size() < 2) continue;
    bool prev = false;
    for (std::size_t i = 0; i < c.sliced.points.size(); ++i) {
      const bool cov = in_coverage(sc.radar, frame.geodetic_to_enu(c.sliced.points[i].position));
      if (i > 0 && cov && prev) c.coverage_s += c.sliced.points[i].time - c.sliced.points[i - 1].time;
      prev = cov;
    }
    if (c.coverage_s > 0.0) cands.push_back(std::move(c));
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    if (a.coverage_s != b.coverage_s) return a.coverage_s > b.coverage_s;
    if (a.sliced.icao24 != b.sliced.icao24) return a.sliced.icao24 < b.sliced.icao24;
    if (a.sliced.callsign != b.sliced.callsign) return a.sliced.callsign < b.sliced.callsign;
    return a.sliced.points.front().time < b.sliced.points.front().time;
  });
  if (sc.traffic.max_tracks > 0 && cands.size() > static_cast<std::size_t>(sc.traffic.max_tracks))
    cands.resize(static_cast<std::size_t>(sc.traffic.max_tracks));
  const std::size_t n = cands.size();

  // 2. Track numbers (a seeded permutation) and the non-cooperative share.
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  Rng rng_tn(sc.seed, "track-numbers");
  for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng_tn.index(i)]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  Rng rng_nc(sc.seed, "non-cooperative");
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng_nc.index(i)]);
  const std::size_t n_noncoop =
      static_cast<std::size_t>(std::llround(sc.traffic.non_cooperative_share * static_cast<double>(n)));
  std::vector<bool> coop(n, true);
  for (std::size_t k = 0; k < n_noncoop && k < n; ++k) coop[order[k]] = false;

  std::vector<TruthPath> paths;
  paths.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.flights.push_back({cands[i].sliced.icao24, cands[i].sliced.callsign,
                           static_cast<TrackNumber>(1000 + perm[i]), coop[i], cands[i].coverage_s});
    paths.emplace_back(frame, cands[i].sliced);
  }

  // 3. The systematic error.
  Mat3 rot = Mat3::Identity();
  Vec3 offset = Vec3::Zero(), sigma = Vec3::Zero();
  if (sc.cartesian) {
    Rng rng_rot(sc.seed, "rotation");
    Vec3 axis;
    do {
      axis = Vec3(rng_rot.normal(), rng_rot.normal(), rng_rot.normal());
    } while (axis.norm() < 1e-9);
    const double angle = rng_rot.uniform(sc.cartesian->rotation_deg[0], sc.cartesian->rotation_deg[1]);
    rot = Eigen::AngleAxisd(angle * kDeg, axis.normalized()).toRotationMatrix();
    offset = Vec3(sc.cartesian->offset_m[0], sc.cartesian->offset_m[1], sc.cartesian->offset_m[2]);
    sigma = Vec3(sc.cartesian->noise_sigma_m[0], sc.cartesian->noise_sigma_m[1], sc.cartesian->noise_sigma_m[2]);
    out.true_bias.model = BiasModel::kRigid;
    out.true_bias.rigid.rotation = rot;
    out.true_bias.rigid.translation_m = offset;
  } else if (sc.polar) {
    const auto& pe = *sc.polar;
    out.true_bias.model = BiasModel::kPolar;
    out.true_bias.polar = {pe.range_offset_m, pe.range_gain, pe.azimuth_offset_deg, pe.elevation_offset_deg,
                           pe.time_offset_s};
  }

  // 4. Radar plots: one per scan when the beam passes the target.
  const double T = sc.radar.scan_period_s;
  Rng rng_det(sc.seed, "detection");
  Rng rng_noise(sc.seed, "radar-noise");
  for (std::size_t i = 0; i < n; ++i) {
    const TruthPath& path = paths[i];
    const long k0 = static_cast<long>(std::floor((path.t_begin() - t0) / T)) - 1;
    const long k1 = static_cast<long>(std::ceil((path.t_end() - t0) / T)) + 1;
    Time last = -1e300;
    for (long k = std::max(0L, k0); k <= k1; ++k) {
      const Time scan_start = t0 + static_cast<double>(k) * T;
      Time t = scan_start + 0.5 * T;
      for (int it = 0; it < 8; ++it) {
        const Time tc = std::clamp(t, path.t_begin(), path.t_end());
        t = scan_start + enu_to_polar(path.position(tc)).azimuth_deg / 360.0 * T;
      }
      if (!path.covers(t) || t > t1 || t - last < 0.5 * T) continue;
      const Vec3 truth = path.position(t);
      // the beam must really point at the target (not at a clamped end of its path)
      const double beam_deg = (t - scan_start) / T * 360.0;
      if (std::abs(wrap_180(beam_deg - enu_to_polar(truth).azimuth_deg)) > 1e-3) continue;  // time ulp ≈ 2e-5°
      if (!in_coverage(sc.radar, truth)) continue;
      if (rng_det.uniform() >= sc.radar.detection_probability) continue;
      last = t;
      SimPlot sp;
      sp.flight = i;
      sp.true_time = t;
      sp.true_enu = truth;
      sp.true_polar = enu_to_polar(truth);
      RadarPlot& rp = sp.plot;
      rp.sensor = sc.radar.id;
      rp.has_track_number = true;
      rp.track_number = out.flights[i].track_number;
      if (sc.cartesian) {
        const Vec3 noise(rng_noise.normal(0.0, sigma.x()), rng_noise.normal(0.0, sigma.y()), rng_noise.normal(0.0, sigma.z()));
        rp.polar = enu_to_polar(rot * truth + offset + noise);
        rp.time = t;
      } else if (sc.polar) {
        const auto& pe = *sc.polar;
        const Corrected d = distort(out.true_bias, t, sp.true_polar);
        rp.time = d.time;
        rp.polar.range_m = d.polar.range_m + rng_noise.normal(0.0, pe.range_sigma_m);
        rp.polar.azimuth_deg = wrap_360(d.polar.azimuth_deg + rng_noise.normal(0.0, pe.azimuth_sigma_deg));
        rp.polar.elevation_deg = d.polar.elevation_deg + rng_noise.normal(0.0, pe.elevation_sigma_deg);
      } else {
        rp.polar = sp.true_polar;
        rp.time = t;
      }
      out.plots.push_back(sp);
    }
  }
  std::stable_sort(out.plots.begin(), out.plots.end(), [](const SimPlot& a, const SimPlot& b) {
    if (a.plot.time != b.plot.time) return a.plot.time < b.plot.time;
    return a.plot.track_number < b.plot.track_number;
  });

  // 5. ADS-B reports of the cooperative flights.
  Rng rng_adsb(sc.seed, "adsb-noise");
  const double P = sc.traffic.adsb_period_s;
  const auto& wgs = GeographicLib::Geocentric::WGS84();
  const Mat3 enu_to_ecef = frame.enu_to_ecef_rotation();
  for (std::size_t i = 0; i < n; ++i) {
    if (!coop[i]) continue;
    const TruthPath& path = paths[i];
    for (long k = static_cast<long>(std::ceil((path.t_begin() - t0) / P));; ++k) {
      const Time t = t0 + static_cast<double>(k) * P;
      if (t > path.t_end() || t > t1) break;
      const Vec3 enu = path.position(t);
      const Geodetic g = frame.enu_to_geodetic(enu);
      // noise and velocity in the aircraft's own local frame
      std::vector<double> m(9);
      double x, y, z;
      wgs.Forward(g.lat_deg, g.lon_deg, g.height_m, x, y, z, m);
      const Mat3 local_to_ecef = (Mat3() << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]).finished();
      const Vec3 err(rng_adsb.normal(0.0, sc.adsb_error.horizontal_sigma_m),
                     rng_adsb.normal(0.0, sc.adsb_error.horizontal_sigma_m),
                     rng_adsb.normal(0.0, sc.adsb_error.vertical_sigma_m));
      const Geodetic noisy = ecef_to_geodetic(Vec3(x, y, z) + local_to_ecef * err);
      const Vec3 v_local = local_to_ecef.transpose() * (enu_to_ecef * path.velocity(t));
      SimAdsb a;
      a.flight = i;
      AdsbReport& r = a.report;
      r.icao24 = out.flights[i].icao24;
      r.callsign = out.flights[i].callsign;
      r.time = t;
      r.position = noisy;
      r.baro_height_m = g.height_m;  // the truth's height is the file's (barometric) altitude
      r.vel_east_mps = v_local.x();
      r.vel_north_mps = v_local.y();
      r.vel_up_mps = v_local.z();
      r.nacp = 9;  // EPU < 30 m
      r.nic = 8;
      out.adsb.push_back(std::move(a));
    }
  }
  std::stable_sort(out.adsb.begin(), out.adsb.end(), [](const SimAdsb& a, const SimAdsb& b) {
    if (a.report.time != b.report.time) return a.report.time < b.report.time;
    return a.report.icao24 < b.report.icao24;
  });
  out.paths = std::move(paths);
  return out;
}

}  // namespace radreg
