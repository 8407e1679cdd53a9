// Synthetic matched pairs for registration tests and benchmarks: straight and turning flights
// 30–200 km from the radar, one plot per scan, biased and noisy radar plots generated with the
// library's own forward model (geo/correction.hpp: distort, geo/frames.hpp: polar_to_enu /
// enu_to_polar), ADS-B with its own small noise, synced at the radar's reported time.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "geo/correction.hpp"
#include "geo/frames.hpp"
#include "types/random.hpp"
#include "registration/rigid_fit.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg::synth {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class ErrorModel { kCartesian, kPolar };
enum class Geometry { kMixed, kConstantRange, kHovering };

struct Config {
  std::size_t tracks = 20;
  std::size_t points = 200;        ///< plots per track (fewer if it leaves the coverage)
  double scan_s = 4.0;
  double min_range_m = 30e3, max_range_m = 200e3;
  double turning_share = 0.5;
  double adsb_h_sigma_m = 5.0, adsb_v_sigma_m = 8.0;
  Time t0 = 1.5e9;
  std::uint64_t seed = 1;
  Geometry geometry = Geometry::kMixed;
  double constant_range_m = 100e3;

  ErrorModel model = ErrorModel::kCartesian;
  RigidBias rigid;                 ///< cartesian model: measured = R·true + t + N(0, diag σ²)
  Vec3 cartesian_sigma_m{50.0, 50.0, 50.0};
  PolarBias polar;                 ///< polar model (via distort) + polar noise
  double range_sigma_m = 40.0, azimuth_sigma_deg = 0.1, elevation_sigma_deg = 0.15;
};

struct Data {
  std::vector<MatchedPair> pairs;
  Bias truth;
};

/// A rotation of `angle_deg` about a random axis through the site, with offset `t`.
inline RigidBias random_rigid(Rng& rng, double angle_deg, const Vec3& t) {
  Vec3 axis(rng.normal(), rng.normal(), rng.normal());
  axis.normalize();
  return {so3::exp(axis * angle_deg * kDeg), t};
}

/// Paper scenario 2-like rigid bias: 0.3° about a random axis, [200, 200, 400] m.
inline RigidBias paper_rigid(std::uint64_t seed) {
  Rng rng(seed ^ 0x5eedULL);
  return random_rigid(rng, 0.3, Vec3(200.0, 200.0, 400.0));
}

/// Primary-polar-scenario-like bias (time offset added so that it is exercised).
inline PolarBias primary_polar() {
  PolarBias b;
  b.range_offset_m = 45.0;
  b.range_gain = 1.0003;
  b.azimuth_offset_deg = 0.16;
  b.elevation_offset_deg = 0.21;
  b.time_offset_s = 0.4;
  return b;
}

namespace detail {

// A piecewise trajectory: straight, optionally a constant-rate turn, straight again; or a
// circle about the site; or a fixed point. ENU metres, heading clockwise from north.
struct Trajectory {
  Geometry geometry = Geometry::kMixed;
  Vec3 p0 = Vec3::Zero();
  double heading0 = 0.0, speed = 0.0, vz = 0.0, ts = 0.0;
  double t1 = 1e300, t2 = 1e300, omega = 0.0;  // turn between t1 and t2, rad/s
  double radius = 0.0, phi0 = 0.0, dir = 1.0;   // circle

  void state(double t, Vec3& p, Vec3& v) const {
    if (geometry == Geometry::kHovering) {
      p = p0;
      v.setZero();
      return;
    }
    if (geometry == Geometry::kConstantRange) {
      const double w = dir * speed / radius;
      const double phi = phi0 + w * (t - ts);
      p = Vec3(radius * std::sin(phi), radius * std::cos(phi), p0.z());
      v = Vec3(radius * w * std::cos(phi), -radius * w * std::sin(phi), 0.0);
      return;
    }
    auto u = [](double h) { return Vec3(std::sin(h), std::cos(h), 0.0); };
    const double z = p0.z() + vz * (t - ts);
    if (t <= t1) {
      p = p0 + speed * (t - ts) * u(heading0);
      p.z() = z;
      v = speed * u(heading0);
      v.z() = vz;
      return;
    }
    const Vec3 p1 = p0 + speed * (t1 - ts) * u(heading0);
    const double tt = std::min(t, t2);
    const double h = heading0 + omega * (tt - t1);
    Vec3 pt = p1 + Vec3(speed * (std::cos(heading0) - std::cos(h)) / omega,
                        speed * (std::sin(h) - std::sin(heading0)) / omega, 0.0);
    if (t > t2) pt += speed * (t - t2) * u(h);
    p = pt;
    p.z() = z;
    v = speed * u(h);
    v.z() = vz;
  }
};

}  // namespace detail

inline Data make(const Config& c) {
  Data out;
  Rng rng(c.seed);
  if (c.model == ErrorModel::kCartesian) {
    out.truth.model = BiasModel::kRigid;
    out.truth.rigid = c.rigid;
  } else {
    out.truth.model = BiasModel::kPolar;
    out.truth.polar = c.polar;
  }
  for (std::size_t k = 0; k < c.tracks; ++k) {
    detail::Trajectory tr;
    tr.geometry = c.geometry;
    tr.ts = c.t0 + rng.uniform(0.0, 400.0);
    tr.speed = rng.uniform(180.0, 250.0);
    const double alt = rng.uniform(6000.0, 11000.0);
    const double dur = static_cast<double>(c.points) * c.scan_s;
    if (c.geometry == Geometry::kConstantRange) {
      // Slant range exactly constant_range_m for every target.
      tr.radius = std::sqrt(c.constant_range_m * c.constant_range_m - alt * alt);
      tr.phi0 = rng.uniform(0.0, 2.0 * std::numbers::pi);
      tr.dir = rng.uniform() < 0.5 ? -1.0 : 1.0;
      tr.p0 = Vec3(0.0, 0.0, alt);
    } else {
      const double r = rng.uniform(c.min_range_m + 0.15 * (c.max_range_m - c.min_range_m),
                                   c.max_range_m - 0.15 * (c.max_range_m - c.min_range_m));
      const double az = rng.uniform(0.0, 2.0 * std::numbers::pi);
      tr.p0 = Vec3(r * std::sin(az), r * std::cos(az), alt);
      tr.heading0 = rng.uniform(0.0, 2.0 * std::numbers::pi);
      tr.vz = rng.uniform() < 0.3 ? rng.uniform(-8.0, 8.0) : 0.0;
      if (rng.uniform() < c.turning_share) {
        tr.t1 = tr.ts + dur * rng.uniform(0.15, 0.4);
        tr.t2 = tr.t1 + dur * rng.uniform(0.2, 0.4);
        tr.omega = (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(0.3, 1.5) * kDeg;
      }
    }
    const TrackNumber tn = static_cast<TrackNumber>(100 + k);
    const Icao24 icao = 0x4b0000u + static_cast<Icao24>(k);
    for (std::size_t i = 0; i < c.points; ++i) {
      const double t_true = tr.ts + static_cast<double>(i) * c.scan_s + rng.uniform(-0.2, 0.2);
      Vec3 p, v;
      tr.state(t_true, p, v);
      const double hr = std::hypot(p.x(), p.y());
      if (hr < c.min_range_m || hr > c.max_range_m) {
        if (c.geometry == Geometry::kMixed) continue;
      }
      MatchedPair mp;
      mp.sensor = 1;
      mp.track_number = tn;
      mp.icao24 = icao;
      if (c.model == ErrorModel::kCartesian) {
        Vec3 m = c.rigid.rotation * p + c.rigid.translation_m;
        for (int a = 0; a < 3; ++a) m[a] += rng.normal() * c.cartesian_sigma_m[a];
        mp.time = t_true;
        mp.radar = enu_to_polar(m);
      } else {
        const Corrected d = distort(out.truth, t_true, enu_to_polar(p));
        mp.time = d.time;
        mp.radar = d.polar;
        mp.radar.range_m += rng.normal() * c.range_sigma_m;
        mp.radar.azimuth_deg = wrap_360(mp.radar.azimuth_deg + rng.normal() * c.azimuth_sigma_deg);
        mp.radar.elevation_deg += rng.normal() * c.elevation_sigma_deg;
      }
      Vec3 pa, va;
      tr.state(mp.time, pa, va);  // ADS-B synced to the reported plot time
      pa += Vec3(rng.normal() * c.adsb_h_sigma_m, rng.normal() * c.adsb_h_sigma_m,
                 rng.normal() * c.adsb_v_sigma_m);
      mp.adsb_enu_m = pa;
      mp.adsb_vel_enu_mps = va;
      out.pairs.push_back(mp);
    }
  }
  return out;
}

/// Largest displacement (m) between two rigid biases over a set of pairs' ADS-B positions:
/// max_i |(R₁ a_i + t₁) − (R₂ a_i + t₂)|.
inline double max_displacement_m(const RigidBias& a, const RigidBias& b,
                                  const std::vector<MatchedPair>& pairs) {
  double m = 0.0;
  for (const MatchedPair& p : pairs)
    m = std::max(m, ((a.rotation * p.adsb_enu_m + a.translation_m) -
                     (b.rotation * p.adsb_enu_m + b.translation_m)).norm());
  return m;
}

}  // namespace radreg::synth
