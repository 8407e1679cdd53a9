#include "sim/truth_path.hpp"

#include <utility>

namespace radreg {
namespace {

bool same_site(const RadarFrame& a, const RadarFrame& b) {
  return a.site().lat_deg == b.site().lat_deg && a.site().lon_deg == b.site().lon_deg &&
         a.site().height_m == b.site().height_m;
}

}  // namespace

TruthPath::TruthPath(const RadarFrame& frame, const Flight& flight, double tolerance_m) : frame_(frame) {
  std::vector<double> t;
  std::vector<Vec3> p;
  t.reserve(flight.points.size());
  p.reserve(flight.points.size());
  for (const auto& pt : flight.points) {
    t.push_back(pt.time);
    p.push_back(frame.geodetic_to_enu(pt.position));
  }
  *this = TruthPath(frame, std::move(t), std::move(p), tolerance_m);
}

TruthPath::TruthPath(const RadarFrame& frame, std::vector<double> t, std::vector<Vec3> enu, double tolerance_m)
    : frame_(frame), tolerance_m_(tolerance_m) {
  if (t.empty()) return;
  if (tolerance_m > 0.0) {
    SmoothingFit fit = smoothing_spline_within(t, enu, tolerance_m);
    spline_ = std::move(fit.spline);
    lambda_ = fit.lambda;
    rms_m_ = fit.rms_m;
  } else {
    spline_ = natural_spline(t, enu);  // the interpolating spline: exactly the truth of old
  }
  source_ = std::move(enu);
}

Vec3 TruthPath::position(const RadarFrame& frame, Time t) const {
  const Vec3 p = position(t);
  if (same_site(frame, frame_)) return p;
  return frame.ecef_to_enu(frame_.enu_to_ecef(p));
}

Vec3 TruthPath::velocity(const RadarFrame& frame, Time t) const {
  const Vec3 v = velocity(t);
  if (same_site(frame, frame_)) return v;
  return frame.enu_to_ecef_rotation().transpose() * (frame_.enu_to_ecef_rotation() * v);
}

}  // namespace radreg
