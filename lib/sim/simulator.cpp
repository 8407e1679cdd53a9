#include "sim/simulator.hpp"

#include <GeographicLib/Geocentric.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>
#include <string>

#include "geo/correction.hpp"
#include "geo/refraction.hpp"
#include "types/random.hpp"
#include "types/units.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kModeCStepM = 25.0 * units::kMetresPerFoot;  // Mode C resolution, 25 ft

bool in_coverage(const ScenarioRadar& radar, const Vec3& enu) {
  const Polar p = enu_to_polar(enu);
  return p.range_m <= radar.max_range_m && p.elevation_deg >= 0.0;
}

/// The Rng stream of `purpose` for radar index k: the name itself for the first radar (the
/// streams of every scenario before several radars existed), "<purpose>/radar<k>" after it.
std::string stream(const char* purpose, std::size_t k) {
  return k == 0 ? std::string(purpose) : std::string(purpose) + "/radar" + std::to_string(k);
}

/// Fisher-Yates, as the simulator has always shuffled.
void shuffle(std::vector<std::size_t>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.index(i)]);
}

/// ECEF position (m) of g and the rotation from g's local east-north-up frame to ECEF.
Mat3 local_frame(const Geodetic& g, Vec3& ecef) {
  std::vector<double> m(9);
  double x, y, z;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_deg, g.lon_deg, g.height_m, x, y, z, m);
  ecef = Vec3(x, y, z);
  return (Mat3() << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]).finished();
}

/// Time in the coverage of any radar: intervals whose two ends are both covered.
double coverage_s(const Flight& f, const std::vector<ScenarioRadar>& radars, const std::vector<RadarFrame>& frames) {
  double s = 0.0;
  bool prev = false;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    bool cov = false;
    for (std::size_t k = 0; k < radars.size() && !cov; ++k)
      cov = in_coverage(radars[k], frames[k].geodetic_to_enu(f.points[i].position));
    if (i > 0 && cov && prev) s += f.points[i].time - f.points[i - 1].time;
    prev = cov;
  }
  return s;
}

/// A flight's radar track number as a function of time (one radar).
struct TrackNumberTimeline {
  TrackNumber initial = 0;
  std::vector<std::pair<Time, TrackNumber>> changes;  // (from time, number), increasing
  TrackNumber at(Time t) const {
    TrackNumber n = initial;
    for (const auto& [from, num] : changes) {
      if (from > t) break;
      n = num;
    }
    return n;
  }
};

std::vector<TrackNumberTimeline> track_numbers(const Scenario& sc, std::size_t k, const std::vector<TruthPath>& paths,
                                               std::size_t n) {
  const ScenarioRadar& radar = sc.radars[k];
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  Rng rng_tn(sc.seed, stream("track-numbers", k));
  shuffle(perm, rng_tn);
  std::vector<TrackNumberTimeline> tl(n);
  for (std::size_t i = 0; i < n; ++i) tl[i].initial = static_cast<TrackNumber>(1000 + perm[i]);
  if (radar.track_numbers != TrackNumbering::kUnstable) return tl;
  struct Change {
    Time t;
    std::size_t flight;
  };
  std::vector<Change> changes;
  Rng rng(sc.seed, stream("track-number-changes", k));
  for (std::size_t i = 0; i < n; ++i) {
    for (Time t = paths[i].t_begin();;) {
      t += rng.exponential(radar.track_number_lifetime_s);
      if (!(t < paths[i].t_end())) break;
      changes.push_back({t, i});
    }
  }
  std::stable_sort(changes.begin(), changes.end(), [](const Change& a, const Change& b) {
    return a.t != b.t ? a.t < b.t : a.flight < b.flight;
  });
  for (std::size_t j = 0; j < changes.size(); ++j)
    tl[changes[j].flight].changes.emplace_back(changes[j].t, static_cast<TrackNumber>(1000 + n + j));
  return tl;
}

/// The radar's plots of the real flights and its false alarms.
SimRadar simulate_radar(const Scenario& sc, std::size_t k, const RadarFrame& frame, const std::vector<TruthPath>& paths,
                        const std::vector<SimFlight>& flights, std::size_t n) {
  const ScenarioRadar& radar = sc.radars[k];
  SimRadar out;
  out.radar = radar;
  const Time t0 = sc.traffic.start_unix_s, t1 = t0 + sc.traffic.duration_s;

  // The systematic error.
  Mat3 rot = Mat3::Identity();
  Vec3 offset = Vec3::Zero(), sigma = Vec3::Zero();
  if (radar.cartesian) {
    Rng rng_rot(sc.seed, stream("rotation", k));
    Vec3 axis;
    do {
      axis = Vec3(rng_rot.normal(), rng_rot.normal(), rng_rot.normal());
    } while (axis.norm() < 1e-9);
    const double angle = rng_rot.uniform(radar.cartesian->rotation_deg[0], radar.cartesian->rotation_deg[1]);
    rot = Eigen::AngleAxisd(angle * kDeg, axis.normalized()).toRotationMatrix();
    offset = Vec3(radar.cartesian->offset_m[0], radar.cartesian->offset_m[1], radar.cartesian->offset_m[2]);
    sigma = Vec3(radar.cartesian->noise_sigma_m[0], radar.cartesian->noise_sigma_m[1], radar.cartesian->noise_sigma_m[2]);
    Bias b;
    b.model = BiasModel::kRigid;
    b.rigid.rotation = rot;
    b.rigid.translation_m = offset;
    out.bias = TrueBias(b);
  } else if (radar.polar) {
    const auto& pe = *radar.polar;
    out.bias = TrueBias(PolarBias{pe.range_offset_m, pe.range_gain, pe.azimuth_offset_deg, pe.elevation_offset_deg,
                                  pe.time_offset_s},
                        pe.drift_per_hour, pe.steps, t0);
  }

  const std::vector<TrackNumberTimeline> numbers = track_numbers(sc, k, paths, n);
  const EffectiveEarth earth{};  // k = 4/3, a = 6 371 000 m, as the format says

  // Plots: one per scan when the beam passes the target.
  const double T = radar.scan_period_s;
  Rng rng_det(sc.seed, stream("detection", k));
  Rng rng_noise(sc.seed, stream("radar-noise", k));
  for (std::size_t i = 0; i < n; ++i) {
    const TruthPath& path = paths[i];
    const long k0 = static_cast<long>(std::floor((path.t_begin() - t0) / T)) - 1;
    const long k1 = static_cast<long>(std::ceil((path.t_end() - t0) / T)) + 1;
    Time last = -1e300;
    for (long s = std::max(0L, k0); s <= k1; ++s) {
      const Time scan_start = t0 + static_cast<double>(s) * T;
      Time t = scan_start + 0.5 * T;
      for (int it = 0; it < 8; ++it) {
        const Time tc = std::clamp(t, path.t_begin(), path.t_end());
        t = scan_start + enu_to_polar(path.position(frame, tc)).azimuth_deg / 360.0 * T;
      }
      if (!path.covers(t) || t > t1 || t - last < 0.5 * T) continue;
      const Vec3 truth = path.position(frame, t);
      // the beam must really point at the target (not at a clamped end of its path)
      const double beam_deg = (t - scan_start) / T * 360.0;
      if (std::abs(wrap_180(beam_deg - enu_to_polar(truth).azimuth_deg)) > 1e-3) continue;  // time ulp ≈ 2e-5°
      if (!in_coverage(radar, truth)) continue;
      if (rng_det.uniform() >= radar.detection_probability) continue;
      last = t;
      SimPlot sp;
      sp.flight = i;
      sp.true_time = t;
      sp.true_enu = truth;
      sp.true_polar = enu_to_polar(truth);
      RadarPlot& rp = sp.plot;
      rp.sensor = radar.id;
      if (radar.track_numbers != TrackNumbering::kNone) {
        rp.has_track_number = true;
        rp.track_number = numbers[i].at(t);
      }
      // what the antenna sees before its bias and noise: the apparent (refracted) elevation
      Polar seen = sp.true_polar;
      if (radar.refraction == Refraction::kFourThirdsEarth)
        seen.elevation_deg = apparent_elevation_deg(seen.range_m, seen.elevation_deg, earth);
      if (radar.cartesian) {
        const Vec3 noise(rng_noise.normal(0.0, sigma.x()), rng_noise.normal(0.0, sigma.y()), rng_noise.normal(0.0, sigma.z()));
        const Vec3 p = radar.refraction == Refraction::kNone ? truth : polar_to_enu(seen);
        rp.polar = enu_to_polar(rot * p + offset + noise);
        rp.time = t;
      } else if (radar.polar) {
        const auto& pe = *radar.polar;
        const Corrected d = distort(out.bias.at(t), t, seen);
        rp.time = d.time;
        rp.polar.range_m = d.polar.range_m + rng_noise.normal(0.0, pe.range_sigma_m);
        rp.polar.azimuth_deg = wrap_360(d.polar.azimuth_deg + rng_noise.normal(0.0, pe.azimuth_sigma_deg));
        rp.polar.elevation_deg = d.polar.elevation_deg + rng_noise.normal(0.0, pe.elevation_sigma_deg);
      } else {
        rp.polar = seen;
        rp.time = t;
      }
      if (radar.elevation == ElevationMeasurement::kNone) {
        rp.polar.elevation_deg = 0.0;
        rp.elevation_source = ElevationSource::kNone;
      }
      if (radar.mode_s && flights[i].cooperative) {
        rp.has_address = true;
        rp.address = flights[i].icao24;
      }
      if (radar.mode_c) {
        const double h = path.geodetic(t).height_m;  // the truth's height above the ellipsoid
        rp.has_mode_c = true;
        rp.mode_c_height_m = std::round((h - radar.pressure_altitude_offset_m) / kModeCStepM) * kModeCStepM;
      }
      out.plots.push_back(sp);
    }
  }

  // False alarms: a Poisson number per scan, uniform in range, azimuth and elevation.
  if (radar.false_alarms_per_scan > 0.0) {
    Rng rng_fa(sc.seed, stream("false-alarms", k));
    for (long s = 0;; ++s) {
      const Time scan_start = t0 + static_cast<double>(s) * T;
      if (scan_start > t1) break;
      const std::uint64_t count = rng_fa.poisson(radar.false_alarms_per_scan);
      for (std::uint64_t j = 0; j < count; ++j) {
        Polar p;
        p.range_m = radar.max_range_m * (1.0 - rng_fa.uniform());  // (0, max]
        p.azimuth_deg = 360.0 * rng_fa.uniform();                  // [0, 360)
        p.elevation_deg = radar.false_alarm_max_elevation_deg * rng_fa.uniform();
        const Time t = scan_start + p.azimuth_deg / 360.0 * T;
        if (t > t1) continue;
        SimPlot sp;
        sp.false_alarm = true;
        RadarPlot& rp = sp.plot;
        rp.sensor = radar.id;
        rp.time = t;
        if (radar.elevation == ElevationMeasurement::kNone) {
          p.elevation_deg = 0.0;
          rp.elevation_source = ElevationSource::kNone;
        }
        rp.polar = p;
        sp.true_time = t;
        sp.true_polar = p;
        sp.true_enu = polar_to_enu(p);
        out.plots.push_back(sp);
      }
    }
  }

  std::stable_sort(out.plots.begin(), out.plots.end(), [](const SimPlot& a, const SimPlot& b) {
    if (a.plot.time != b.plot.time) return a.plot.time < b.plot.time;
    if (a.plot.track_number != b.plot.track_number) return a.plot.track_number < b.plot.track_number;
    return a.flight < b.flight;
  });
  return out;
}

}  // namespace

SimOutput simulate(const Scenario& sc, const std::vector<Flight>& all_flights) {
  if (sc.radars.empty()) throw ScenarioError("radar: the scenario has no radar");
  SimOutput out;
  std::vector<RadarFrame> frames;
  for (const auto& r : sc.radars) frames.emplace_back(r.site);
  const RadarFrame& frame = frames.front();  // the frame of the truth
  const Time t0 = sc.traffic.start_unix_s, t1 = t0 + sc.traffic.duration_s;
  const double tolerance = sc.traffic.truth_tolerance_m;

  // 1. Candidate flights: points inside the slice, time in coverage.
  struct Candidate {
    const Flight* flight;
    Flight sliced;
    double coverage_s;
  };
  std::vector<Candidate> cands;
  std::set<Icao24> addresses_seen;  // every address in the slice (ghosts get fresh ones)
  for (const auto& f : all_flights) {
    Candidate c{&f, Flight{f.icao24, f.callsign, {}}, 0.0};
    for (const auto& p : f.points)
      if (p.time >= t0 && p.time <= t1) c.sliced.points.push_back(p);
    if (!c.sliced.points.empty()) addresses_seen.insert(f.icao24);
    if (c.sliced.points.size() < 2) continue;
    c.coverage_s = coverage_s(c.sliced, sc.radars, frames);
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

  // 2. The non-cooperative share (the same for every radar).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  Rng rng_nc(sc.seed, "non-cooperative");
  shuffle(order, rng_nc);
  const std::size_t n_noncoop =
      static_cast<std::size_t>(std::llround(sc.traffic.non_cooperative_share * static_cast<double>(n)));
  std::vector<bool> coop(n, true);
  for (std::size_t k = 0; k < n_noncoop && k < n; ++k) coop[order[k]] = false;

  out.paths.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    SimFlight f;
    f.icao24 = cands[i].sliced.icao24;
    f.callsign = cands[i].sliced.callsign;
    f.cooperative = coop[i];
    f.time_in_coverage_s = cands[i].coverage_s;
    out.flights.push_back(std::move(f));
    out.paths.emplace_back(frame, cands[i].sliced, tolerance);
  }

  // 3. ADS-B faults: consecutive blocks of one shuffle of the cooperative flights.
  std::vector<std::pair<std::size_t, std::size_t>> ghosts;  // (source flight, fault index)
  if (!sc.adsb_faults.empty()) {
    std::vector<std::size_t> pool;
    for (std::size_t i = 0; i < n; ++i)
      if (coop[i]) pool.push_back(i);
    Rng rng_f(sc.seed, "adsb-faults");
    shuffle(pool, rng_f);
    std::size_t next = 0;
    for (std::size_t f = 0; f < sc.adsb_faults.size(); ++f) {
      const AdsbFault& fault = sc.adsb_faults[f];
      const auto need = static_cast<std::size_t>(std::max(fault.flights, 0));
      if (next + need > pool.size())
        throw ScenarioError("adsb_faults[" + std::to_string(f) + "].flights: " + std::to_string(next + need) +
                            " distinct cooperative flights needed by the faults up to this one, the scenario has " +
                            std::to_string(pool.size()));
      for (std::size_t j = 0; j < need; ++j) {
        const std::size_t i = pool[next++];
        if (fault.kind == AdsbFaultKind::kGhost) {
          ghosts.emplace_back(i, f);
        } else {
          out.flights[i].fault = fault.kind;
          out.flights[i].fault_index = f;
        }
      }
    }
  }
  // Ghosts: the source's points shifted in each point's local frame, a fresh address.
  Rng rng_addr(sc.seed, "ghost-addresses");
  for (const auto& [src, f] : ghosts) {
    const AdsbFault& fault = sc.adsb_faults[f];
    const Vec3 shift(fault.shift_m[0], fault.shift_m[1], fault.shift_m[2]);
    Flight g{0, cands[src].sliced.callsign, {}};
    do {
      g.icao24 = static_cast<Icao24>(1 + rng_addr.index(0xFFFFFF));  // 1 .. 0xFFFFFF
    } while (!addresses_seen.insert(g.icao24).second);
    for (const auto& p : cands[src].sliced.points) {
      Vec3 ecef;
      const Mat3 local_to_ecef = local_frame(p.position, ecef);
      TrajectoryPoint q = p;
      q.position = ecef_to_geodetic(ecef + local_to_ecef * shift);
      q.baro_altitude_m = q.position.height_m;
      g.points.push_back(q);
    }
    SimFlight sf;
    sf.icao24 = g.icao24;
    sf.callsign = g.callsign;
    sf.cooperative = true;
    sf.ghost = true;
    sf.ghost_of = src;
    sf.fault = AdsbFaultKind::kGhost;
    sf.fault_index = f;
    sf.time_in_coverage_s = coverage_s(g, sc.radars, frames);
    out.flights.push_back(std::move(sf));
    out.paths.emplace_back(frame, g, tolerance);
  }

  // 4. Each radar's plots.
  for (std::size_t k = 0; k < sc.radars.size(); ++k)
    out.radars.push_back(simulate_radar(sc, k, frames[k], out.paths, out.flights, n));

  // 5. ADS-B reports of the cooperative flights and the ghosts.
  const double P = sc.traffic.adsb_period_s;
  const Mat3 enu_to_ecef = frame.enu_to_ecef_rotation();
  auto reports = [&](std::size_t i, Rng& rng) {
    const TruthPath& path = out.paths[i];
    const SimFlight& fl = out.flights[i];
    const AdsbFault* fault = fl.fault_index < sc.adsb_faults.size() && !fl.ghost ? &sc.adsb_faults[fl.fault_index] : nullptr;
    const AdsbFaultKind kind = fault ? fault->kind : AdsbFaultKind::kNone;
    const double hs = kind == AdsbFaultKind::kDegraded ? fault->horizontal_sigma_m : sc.adsb_error.horizontal_sigma_m;
    const double vs = sc.adsb_error.vertical_sigma_m;
    for (long k = static_cast<long>(std::ceil((path.t_begin() - t0) / P));; ++k) {
      const Time t = t0 + static_cast<double>(k) * P;
      if (t > path.t_end() || t > t1) break;
      const Vec3 enu = path.position(t);
      const Geodetic g = frame.enu_to_geodetic(enu);
      // noise and velocity in the aircraft's own local frame
      Vec3 ecef;
      const Mat3 local_to_ecef = local_frame(g, ecef);
      Vec3 err(rng.normal(0.0, hs), rng.normal(0.0, hs), rng.normal(0.0, vs));
      if (kind == AdsbFaultKind::kPositionOffset) err += Vec3(fault->offset_m[0], fault->offset_m[1], fault->offset_m[2]);
      Geodetic noisy = ecef_to_geodetic(ecef + local_to_ecef * err);
      const Vec3 v_local = local_to_ecef.transpose() * (enu_to_ecef * path.velocity(t));
      SimAdsb a;
      a.flight = i;
      AdsbReport& r = a.report;
      r.icao24 = fl.icao24;
      r.callsign = fl.callsign;
      r.time = t;
      r.baro_height_m = g.height_m;  // the truth's height is the file's (barometric) altitude
      if (kind == AdsbFaultKind::kTimeOffset) r.time = t + fault->offset_s;
      if (kind == AdsbFaultKind::kBaroAsGeometric) {
        noisy.height_m = g.height_m - fault->baro_offset_m;  // the pressure altitude, in both fields
        r.baro_height_m = noisy.height_m;
      }
      r.position = noisy;
      r.vel_east_mps = v_local.x();
      r.vel_north_mps = v_local.y();
      r.vel_up_mps = v_local.z();
      r.nacp = static_cast<std::uint8_t>(kind == AdsbFaultKind::kDegraded ? fault->nacp : sc.adsb_error.nacp);
      r.nic = 8;
      out.adsb.push_back(std::move(a));
    }
  };
  Rng rng_adsb(sc.seed, "adsb-noise");
  for (std::size_t i = 0; i < n; ++i)
    if (coop[i]) reports(i, rng_adsb);
  Rng rng_ghost(sc.seed, "ghost-adsb-noise");
  for (std::size_t i = n; i < out.flights.size(); ++i) reports(i, rng_ghost);
  std::stable_sort(out.adsb.begin(), out.adsb.end(), [](const SimAdsb& a, const SimAdsb& b) {
    if (a.report.time != b.report.time) return a.report.time < b.report.time;
    return a.report.icao24 < b.report.icao24;
  });
  return out;
}

}  // namespace radreg
