#include "sync/adsb_history.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace radreg {

AdsbHistory::AdsbHistory(const RadarFrame& frame, AdsbHistoryConfig config)
    : frame_(frame), config_(config) {}

void AdsbHistory::Flight::trim(Time cutoff) {
  while (head < pts.size() && pts[head].time < cutoff) ++head;
  if (head > 32 && head * 2 > pts.size()) {
    pts.erase(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(head));
    head = 0;
  }
}

std::optional<AdsbPoint> AdsbHistory::add(const AdsbReport& r) {
  if (!std::isfinite(r.time) || !std::isfinite(r.position.lat_deg) ||
      !std::isfinite(r.position.lon_deg) || !std::isfinite(r.position.height_m)) {
    return std::nullopt;
  }
  AdsbPoint p;
  p.icao24 = r.icao24;
  p.time = r.time;
  p.enu_m = frame_.geodetic_to_enu(r.position);
  p.height_m = r.position.height_m;
  p.baro_height_m = r.baro_height_m;
  add(p);
  return p;
}

void AdsbHistory::add(const AdsbPoint& p) {
  Flight& f = flights_[p.icao24];
  if (f.pts.size() == f.head || p.time >= f.pts.back().time) {
    f.pts.push_back(p);
  } else {
    auto pos = std::upper_bound(
        f.pts.begin() + static_cast<std::ptrdiff_t>(f.head), f.pts.end(), p.time,
        [](Time t, const AdsbPoint& q) { return t < q.time; });
    f.pts.insert(pos, p);
  }
  latest_ = std::max(latest_, p.time);
  if (config_.retention_s > 0.0) {
    const Time cutoff = latest_ - config_.retention_s;
    f.trim(cutoff);
    // Flights that stopped reporting are only trimmed by a sweep, every quarter retention.
    if (latest_ - last_sweep_ > 0.25 * config_.retention_s) {
      last_sweep_ = latest_;
      prune(cutoff);
    }
  }
}

namespace {

// Index of the first point with time > v (want_greater) or >= v, searched backwards from the
// end: radar times are close to the newest reports, so this touches a few recent, cached points
// instead of a binary search through the whole history; long searches fall back to bisection.
std::size_t bound_from_end(std::span<const AdsbPoint> pts, Time v, bool want_greater) {
  std::size_t i = pts.size();
  for (int steps = 0; i > 0 && steps < 16; ++steps) {
    const Time x = pts[i - 1].time;
    if (want_greater ? x <= v : x < v) return i;
    --i;
  }
  if (i == 0) return 0;
  const auto end = pts.begin() + static_cast<std::ptrdiff_t>(i);
  const auto it = want_greater
                      ? std::upper_bound(pts.begin(), end, v,
                                         [](Time a, const AdsbPoint& q) { return a < q.time; })
                      : std::lower_bound(pts.begin(), end, v,
                                         [](const AdsbPoint& q, Time a) { return q.time < a; });
  return static_cast<std::size_t>(it - pts.begin());
}

}  // namespace

std::optional<SplineState> AdsbHistory::sync(Icao24 icao24, Time t, Time max_knot_time) const {
  auto it = flights_.find(icao24);
  if (it == flights_.end()) return std::nullopt;
  auto pts = it->second.live();
  if (max_knot_time < std::numeric_limits<double>::infinity()) {
    pts = pts.first(bound_from_end(pts, max_knot_time, true));
  }
  if (pts.size() < 2 || !(t >= pts.front().time) || !(t <= pts.back().time)) return std::nullopt;
  const std::size_t idx = bound_from_end(pts, t, false);
  const std::size_t k = std::max<std::size_t>(config_.sync_knots_each_side, 2);
  const std::size_t lo = idx > k ? idx - k : 0;
  const std::size_t hi = std::min(pts.size(), idx + k);
  if (hi - lo <= 32) {
    std::array<TimedPosition, 32> knots;
    for (std::size_t i = lo; i < hi; ++i) knots[i - lo] = {pts[i].time, pts[i].enu_m};
    return interpolate(std::span(knots.data(), hi - lo), t, config_.spline);
  }
  std::vector<TimedPosition> knots;
  knots.reserve(hi - lo);
  for (std::size_t i = lo; i < hi; ++i) knots.push_back({pts[i].time, pts[i].enu_m});
  return TrackSpline(knots, config_.spline).at(t);
}

std::span<const AdsbPoint> AdsbHistory::points(Icao24 icao24) const {
  auto it = flights_.find(icao24);
  if (it == flights_.end()) return {};
  return it->second.live();
}

std::span<const AdsbPoint> AdsbHistory::points(Icao24 icao24, Time t0, Time t1) const {
  const auto pts = points(icao24);
  auto lo = std::lower_bound(pts.begin(), pts.end(), t0,
                             [](const AdsbPoint& q, Time v) { return q.time < v; });
  auto hi = std::upper_bound(lo, pts.end(), t1,
                             [](Time v, const AdsbPoint& q) { return v < q.time; });
  return {lo, hi};
}

std::vector<Icao24> AdsbHistory::flights() const {
  std::vector<Icao24> out;
  out.reserve(flights_.size());
  for (const auto& [id, f] : flights_) {
    if (f.pts.size() > f.head) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void AdsbHistory::prune(Time cutoff) {
  for (auto it = flights_.begin(); it != flights_.end();) {
    it->second.trim(cutoff);
    if (it->second.head == it->second.pts.size()) {
      it = flights_.erase(it);
    } else {
      ++it;
    }
  }
}

std::size_t AdsbHistory::point_count() const {
  std::size_t n = 0;
  for (const auto& [id, f] : flights_) n += f.pts.size() - f.head;
  return n;
}

}  // namespace radreg
