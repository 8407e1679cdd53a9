#include "association/gate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radreg {

RadarHeight radar_height(const RadarPlot& plot, const Eigen::Vector3d& enu_m,
                         const RadarFrame& frame, const GateConfig& c) {
  RadarHeight h;
  const bool mode_c = plot.has_mode_c && std::isfinite(plot.mode_c_height_m);
  const bool use_mode_c = c.height_source == RadarHeightSource::kModeC ||
                          (c.height_source == RadarHeightSource::kModeCIfPresent && mode_c);
  if (use_mode_c) {
    if (!mode_c) return h;  // kModeC asked for but absent: no height test
    h.valid = true;
    h.barometric = true;
    h.height_m = plot.mode_c_height_m;
    h.limit_m = c.h_lim_mode_c_m;
    return h;
  }
  if (!enu_m.allFinite()) return h;
  h.valid = true;
  h.height_m = frame.enu_to_geodetic(enu_m).height_m;
  h.limit_m = c.h_lim_m + plot.polar.range_m * std::tan(c.h_lim_elevation_deg * std::numbers::pi / 180.0);
  return h;
}

bool height_gate(const RadarHeight& h, const AdsbPoint& a, const GateConfig& c) {
  if (!h.valid) return true;
  if (!h.barometric) return std::abs(h.height_m - a.height_m) < h.limit_m;
  if (std::isfinite(a.baro_height_m)) return std::abs(h.height_m - a.baro_height_m) < h.limit_m;
  const double lim =
      h.limit_m + c.baro_geometric_margin_m + c.baro_geometric_margin_fraction * std::abs(h.height_m);
  return std::abs(h.height_m - a.height_m) < lim;
}

CoarseGate::CoarseGate(const GateConfig& config)
    : config_(config), cell_(std::max(config.horizontal_radius_m, 1.0)) {}

std::int64_t CoarseGate::key(double e, double n) const {
  const auto ce = static_cast<std::int64_t>(std::floor(e / cell_));
  const auto cn = static_cast<std::int64_t>(std::floor(n / cell_));
  return (ce << 32) ^ (cn & 0xffffffffLL);
}

void CoarseGate::insert(const AdsbPoint& p) {
  if (!p.enu_m.allFinite() || !std::isfinite(p.time)) return;
  std::uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
    pool_[slot] = p;
  } else {
    slot = static_cast<std::uint32_t>(pool_.size());
    pool_.push_back(p);
  }
  fifo_.push_back(slot);
  cells_[key(p.enu_m.x(), p.enu_m.y())].push_back(slot);
}

void CoarseGate::expire(Time cutoff) {
  while (!fifo_.empty() && pool_[fifo_.front()].time < cutoff) {
    const std::uint32_t slot = fifo_.front();
    fifo_.pop_front();
    const AdsbPoint& p = pool_[slot];
    auto it = cells_.find(key(p.enu_m.x(), p.enu_m.y()));
    if (it != cells_.end()) {
      auto& v = it->second;
      auto pos = std::find(v.begin(), v.end(), slot);
      if (pos != v.end()) {
        *pos = v.back();
        v.pop_back();
      }
      if (v.empty()) cells_.erase(it);
    }
    free_.push_back(slot);
  }
}

void CoarseGate::query(Time t, const Eigen::Vector3d& enu_m, const RadarHeight& h,
                       std::vector<AdsbPoint>& out) const {
  const auto ce = static_cast<std::int64_t>(std::floor(enu_m.x() / cell_));
  const auto cn = static_cast<std::int64_t>(std::floor(enu_m.y() / cell_));
  const double r2 = config_.horizontal_radius_m * config_.horizontal_radius_m;
  for (std::int64_t de = -1; de <= 1; ++de) {
    for (std::int64_t dn = -1; dn <= 1; ++dn) {
      auto it = cells_.find(((ce + de) << 32) ^ ((cn + dn) & 0xffffffffLL));
      if (it == cells_.end()) continue;
      for (std::uint32_t slot : it->second) {
        const AdsbPoint& a = pool_[slot];
        if (!time_gate(t, a.time, config_)) continue;
        if ((a.enu_m.head<2>() - enu_m.head<2>()).squaredNorm() >= r2) continue;
        if (!height_gate(h, a, config_)) continue;
        out.push_back(a);
      }
    }
  }
}

}  // namespace radreg
