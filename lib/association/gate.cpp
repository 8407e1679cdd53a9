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
    : config_(config), cell_(2.0 * std::max(config.horizontal_radius_m, 1.0)) {}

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
  auto& cell = cells_[key(p.enu_m.x(), p.enu_m.y())];
  cell.push_back(slot);
  fifo_.push_back({slot, &cell});
}

void CoarseGate::expire(Time cutoff) {
  while (!fifo_.empty() && pool_[fifo_.front().slot].time < cutoff) {
    const auto [slot, cell] = fifo_.front();
    fifo_.pop_front();
    auto pos = std::find(cell->begin(), cell->end(), slot);
    if (pos != cell->end()) {
      *pos = cell->back();
      cell->pop_back();
    }
    free_.push_back(slot);
    // Empty cells are kept for reuse (flights keep passing through them) and swept now and
    // then, so that the map stays bounded by the cells in recent use.
    if (++expired_since_sweep_ > 4096) {
      expired_since_sweep_ = 0;
      for (auto c = cells_.begin(); c != cells_.end();) c = c->second.empty() ? cells_.erase(c) : std::next(c);
    }
  }
}

void CoarseGate::query(Time t, const Eigen::Vector3d& enu_m, const RadarHeight& h,
                       std::vector<AdsbPoint>& out) const {
  // Cells are twice the radius wide, so the disc around the point overlaps at most the 2 x 2
  // cells on the side of the point's cell it is nearest to.
  const double fe = enu_m.x() / cell_, fn = enu_m.y() / cell_;
  const auto ce = static_cast<std::int64_t>(std::floor(fe));
  const auto cn = static_cast<std::int64_t>(std::floor(fn));
  const std::int64_t e0 = fe - static_cast<double>(ce) < 0.5 ? ce - 1 : ce;
  const std::int64_t n0 = fn - static_cast<double>(cn) < 0.5 ? cn - 1 : cn;
  const double r2 = config_.horizontal_radius_m * config_.horizontal_radius_m;
  for (std::int64_t e = e0; e <= e0 + 1; ++e) {
    for (std::int64_t n = n0; n <= n0 + 1; ++n) {
      auto it = cells_.find((e << 32) ^ (n & 0xffffffffLL));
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
