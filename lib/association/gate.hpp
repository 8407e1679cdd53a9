// Coarse gate of the association (method.md §1.2 step 1): for a radar point at time T_r with
// height H_r keep the ADS-B points with |T_r - T_a| < t_period (the scan period) and
// |H_r - H_a| < H_lim.
//
// radreg adds a horizontal radius around the radar point. It is the "local neighbourhood" that
// keeps clustering cheap: K-Medoids with K = number of flights puts a flight that is far from
// every other point into its own cluster, so dropping far flights (and decrementing K) leaves the
// cluster of the radar point unchanged. The radius must exceed the radar's total horizontal
// error (offset + noise + rotation error x range: 0.3 deg at 250 km is 1.3 km) — default 3 km —
// and it also stops a non-cooperative target from being forced into the cluster of a far flight
// when K = 1.
//
// Height H_r, configurable (`height_source`):
//   * kElevation: the plot's geometric height above the ellipsoid from its polar measurement
//     (3-D radar), compared with the ADS-B geometric (GNSS) height. The radar's height error
//     grows with range (elevation error x range), so H_lim = h_lim_m + range x tan(h_lim_elevation_deg):
//     defaults 600 m + 0.75 deg (1.9 km at 100 km, 3.9 km at 250 km) cover a 0.2 deg elevation
//     bias plus 3 sigma of 0.15 deg noise.
//   * kModeC: the Mode C pressure altitude, compared with the ADS-B barometric altitude when the
//     report has one (same kind of measurement: H_lim = h_lim_mode_c_m, default 300 m ≈ 1000 ft,
//     far above Mode C's 100 ft quantisation). When the ADS-B report has only the geometric
//     height, pressure and geometric altitude differ by the QNH effect (±30 hPa ≈ ±250 m) and
//     the temperature effect (altitude x ISA deviation / T, ≈ 7 % for ±20 K), so the limit is
//     widened by baro_geometric_margin_m + baro_geometric_margin_fraction x |H_r|
//     (defaults 300 m + 7 %: 1.0 km more at FL330).
//   * kModeCIfPresent (default): Mode C when the plot carries it, else the elevation height.
// Plots with neither usable height skip the height test (time and radius only).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "geo/frames.hpp"
#include "sync/adsb_history.hpp"
#include "types/samples.hpp"

namespace radreg {

enum class RadarHeightSource { kElevation, kModeC, kModeCIfPresent };

struct GateConfig {
  double scan_period_s = 4.0;             ///< t_period: |T_r - T_a| < scan_period_s
  double horizontal_radius_m = 3000.0;    ///< ADS-B point within this horizontal distance (ENU)
  RadarHeightSource height_source = RadarHeightSource::kModeCIfPresent;
  double h_lim_m = 600.0;                 ///< elevation-derived height: fixed part of H_lim
  double h_lim_elevation_deg = 0.75;      ///< elevation-derived height: H_lim grows range x tan(.)
  double h_lim_mode_c_m = 300.0;          ///< Mode C vs ADS-B barometric altitude
  double baro_geometric_margin_m = 300.0; ///< added when Mode C meets a geometric ADS-B height
  double baro_geometric_margin_fraction = 0.07;  ///< ... plus this fraction of |H_r|
};

/// The height of a radar plot as used by the gate.
struct RadarHeight {
  bool valid = false;       ///< false: no usable height, the height test is skipped
  bool barometric = false;  ///< true: Mode C pressure altitude; false: geometric (ellipsoid)
  double height_m = 0.0;
  double limit_m = 0.0;     ///< H_lim for this plot (before any baro/geometric margin)
};

/// H_r and its H_lim for one plot. `enu_m` is the plot's ENU position (polar_to_enu(plot.polar)).
RadarHeight radar_height(const RadarPlot& plot, const Eigen::Vector3d& enu_m,
                         const RadarFrame& frame, const GateConfig& config);

/// |T_r - T_a| < scan period.
inline bool time_gate(Time radar, Time adsb, const GateConfig& c) {
  return std::abs(radar - adsb) < c.scan_period_s;
}
/// |H_r - H_a| < H_lim, choosing the ADS-B height that matches H_r's kind (see above).
bool height_gate(const RadarHeight& h, const AdsbPoint& a, const GateConfig& c);

/// The recent ADS-B points, indexed by a uniform horizontal grid (cell = 2 x radius) so a
/// gate query visits 2 x 2 cells. Points are expired in insertion order once older than a cutoff
/// the caller gives (memory bounded by the ADS-B rate times the gate's time span).
class CoarseGate {
 public:
  explicit CoarseGate(const GateConfig& config);

  void insert(const AdsbPoint& p);
  /// Drops the points with time < cutoff, oldest insertions first (a late report is dropped once
  /// the insertions before it are).
  void expire(Time cutoff);
  /// Appends to `out` every stored ADS-B point passing the gate of a plot at time t, ENU
  /// position enu_m, height h.
  void query(Time t, const Eigen::Vector3d& enu_m, const RadarHeight& h,
             std::vector<AdsbPoint>& out) const;

  std::size_t size() const { return fifo_.size(); }
  const GateConfig& config() const { return config_; }

 private:
  std::int64_t key(double e, double n) const;

  GateConfig config_;
  double cell_;
  std::vector<AdsbPoint> pool_;
  std::vector<std::uint32_t> free_;
  struct Queued {
    std::uint32_t slot;
    std::vector<std::uint32_t>* cell;  // stable: map nodes; only empty cells are ever erased
  };
  std::deque<Queued> fifo_;  // in insertion order
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
  std::size_t expired_since_sweep_ = 0;
};

}  // namespace radreg
