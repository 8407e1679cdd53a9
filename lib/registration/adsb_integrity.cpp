#include "registration/adsb_integrity.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "errormodel/robust.hpp"
#include "registration/residuals.hpp"
#include "types/units.hpp"

namespace radreg {

namespace {
constexpr std::size_t idx(IntegrityReason r) { return static_cast<std::size_t>(r); }
}  // namespace

bool AdsbReportMonitor::consistent(const Point& from, const Point& to) const {
  const double dt = std::max(0.0, to.time - from.time);
  return (to.ecef - from.ecef).norm() <= cfg_.max_speed_mps * dt + cfg_.jump_tolerance_m;
}

IntegrityReason AdsbReportMonitor::add(const AdsbReport& r) {
  FlightState& st = flights_[r.icao24];
  st.heard = std::max(st.heard, r.time);
  IntegrityReason out = IntegrityReason::kNone;
  auto flag = [&](IntegrityReason why) {
    st.flagged_at[idx(why)] = std::max(st.flagged_at[idx(why)], r.time);
    if (out == IntegrityReason::kNone) out = why;
  };
  const bool nacp_known = r.nacp != 0 || !cfg_.accept_unknown_quality;
  const bool nic_known = r.nic != 0 || !cfg_.accept_unknown_quality;
  if (nacp_known && r.nacp < cfg_.min_nacp) flag(IntegrityReason::kNacp);
  if (nic_known && r.nic < cfg_.min_nic) flag(IntegrityReason::kNic);

  Point p;
  p.time = r.time;
  p.ecef = geodetic_to_ecef(r.position);
  p.height_m = r.position.height_m;
  p.valid = true;
  if (!st.last.valid) {
    st.last = p;
    return out;
  }
  if (p.time < st.last.time - 1e-3) {  // older than the flight's newest report: not used for the state
    flag(IntegrityReason::kTimeBackwards);
    return out;
  }
  if (consistent(st.last, p)) {
    const double dt = std::max(0.0, p.time - st.last.time);
    if (std::abs(p.height_m - st.last.height_m) > cfg_.max_climb_mps * dt + cfg_.climb_tolerance_m)
      flag(IntegrityReason::kClimb);
    st.last = p;
    return out;
  }
  if (st.other.valid && p.time - st.other.time <= cfg_.duplicate_window_s && consistent(st.other, p)) {
    flag(IntegrityReason::kDuplicate);  // back at the other place: two aircraft under one address
    st.other = p;
    return out;
  }
  flag(IntegrityReason::kJump);
  st.other = st.last;
  st.last = p;
  return out;
}

IntegrityReason AdsbReportMonitor::flagged_since(Icao24 icao, Time since) const {
  const auto it = flights_.find(icao);
  if (it == flights_.end()) return IntegrityReason::kNone;
  for (std::size_t k = 1; k < it->second.flagged_at.size(); ++k)
    if (it->second.flagged_at[k] > 0.0 && it->second.flagged_at[k] >= since) return static_cast<IntegrityReason>(k);
  return IntegrityReason::kNone;
}

void AdsbReportMonitor::prune(Time before) {
  std::erase_if(flights_, [&](const auto& kv) { return kv.second.heard < before; });
}

ConsistencyReport flight_consistency(std::span<const MatchedPair> pairs, const Bias& bias, const ResidualScale& scale,
                                     const AdsbIntegrityConfig& cfg) {
  ConsistencyReport rep;
  // normalised polar residuals of every pair, grouped by flight
  std::unordered_map<Icao24, std::array<std::vector<double>, 3>> by_flight;
  const double s_az = units::deg2rad(std::max(1e-6, scale.azimuth_deg));
  const double s_el = units::deg2rad(std::max(1e-6, scale.elevation_deg));
  const double s_r = std::max(1e-3, scale.range_m);
  for (const MatchedPair& p : pairs) {
    const Vec3 e = corrected_residual_enu(p, bias);
    const Vec3& a = p.adsb_enu_m;
    const double rng = a.norm();
    const double horiz = std::hypot(a.x(), a.y());
    if (!e.allFinite() || rng < 1.0 || horiz < 1.0) continue;
    const Vec3 u_r = a / rng;
    const Vec3 u_a(a.y() / horiz, -a.x() / horiz, 0.0);  // clockwise from north: east of north is +
    const Vec3 u_e = u_a.cross(u_r).normalized();        // up, perpendicular to the line of sight
    auto& v = by_flight[p.icao24];
    v[0].push_back(e.dot(u_r) / s_r);
    v[1].push_back(e.dot(u_a) / horiz / s_az);
    v[2].push_back(e.dot(u_e) / rng / s_el);
  }
  rep.flights.reserve(by_flight.size());
  for (auto& [icao, v] : by_flight) {
    FlightConsistency f;
    f.icao24 = icao;
    f.pairs = v[0].size();
    for (int k = 0; k < 3; ++k) {
      const RobustSummary s = robust_summary(v[static_cast<std::size_t>(k)]);
      f.mean[static_cast<std::size_t>(k)] = s.clipped_n > 0 ? s.clipped_mean : s.median;
      f.sigma[static_cast<std::size_t>(k)] = s.clipped_sigma;
    }
    f.tested = f.pairs >= cfg.min_pairs;
    rep.flights.push_back(f);
  }
  std::sort(rep.flights.begin(), rep.flights.end(), [](const auto& x, const auto& y) { return x.icao24 < y.icao24; });
  std::vector<FlightConsistency*> tested;
  for (auto& f : rep.flights)
    if (f.tested) tested.push_back(&f);
  rep.tested = tested.size();
  if (tested.size() < std::max<std::size_t>(cfg.min_flights, 3)) {
    for (auto& f : rep.flights) f.tested = false;
    rep.tested = 0;
    return rep;
  }
  std::array<double, 3> centre{};
  std::vector<double> means, sigmas, sampling;
  for (std::size_t k = 0; k < 3; ++k) {
    means.clear();
    sigmas.clear();
    for (const auto* f : tested) means.push_back(f->mean[k]), sigmas.push_back(f->sigma[k]);
    centre[k] = median(means);
    rep.pooled_sigma[k] = std::max(1e-6, median(sigmas));
    sampling.clear();
    for (const auto* f : tested) sampling.push_back(rep.pooled_sigma[k] * rep.pooled_sigma[k] / static_cast<double>(f->pairs));
    const double scatter = mad_sigma(means);
    rep.between_sigma[k] = std::sqrt(std::max(0.0, scatter * scatter - median(sampling)));
  }
  // the spreads: log sigma per axis, whose sampling variance is about 1 / (2ν) (ν = 0.8 (n − 1):
  // the clipped sigma is about 80 % efficient), and whose between-flight scatter τ_s (e.g. a
  // cartesian noise seen in polar terms varies with range) is estimated like the means'
  auto nu_of = [](const FlightConsistency* f) { return std::max(1.0, 0.8 * (static_cast<double>(f->pairs) - 1.0)); };
  std::array<double, 3> log_centre{}, log_between{};
  for (std::size_t k = 0; k < 3; ++k) {
    means.clear();
    sampling.clear();
    for (const auto* f : tested) {
      means.push_back(std::log(std::max(1e-9, f->sigma[k])));
      sampling.push_back(1.0 / (2.0 * nu_of(f)));
    }
    log_centre[k] = median(means);
    const double scatter = mad_sigma(means);
    log_between[k] = std::sqrt(std::max(0.0, scatter * scatter - median(sampling)));
  }
  for (auto* f : tested) {
    f->mean_stat = 0.0;
    f->spread_ratio = 0.0;
    const double nu = nu_of(f);
    for (std::size_t k = 0; k < 3; ++k) {
      const double s = std::max(f->sigma[k], rep.pooled_sigma[k]);
      const double var = s * s / static_cast<double>(f->pairs) + rep.between_sigma[k] * rep.between_sigma[k];
      const double z = (f->mean[k] - centre[k]) / std::sqrt(var);
      f->mean_stat += z * z;
      const double ratio = f->sigma[k] / rep.pooled_sigma[k];
      const double zs = (std::log(std::max(1e-9, f->sigma[k])) - log_centre[k]) /
                        std::sqrt(1.0 / (2.0 * nu) + log_between[k] * log_between[k]);
      if (k == 0 || zs > f->spread_stat) f->spread_stat = zs, f->spread_ratio = ratio;
    }
    if (f->mean_stat > cfg.mean_chi2) f->reason = IntegrityReason::kMeanResidual;
    else if (f->spread_stat > cfg.spread_z && f->spread_ratio > cfg.spread_min_ratio) f->reason = IntegrityReason::kSpread;
  }
  return rep;
}

}  // namespace radreg
