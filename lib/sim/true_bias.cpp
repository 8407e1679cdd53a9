#include "sim/true_bias.hpp"

#include <stdexcept>
#include <utility>

namespace radreg {

TrueBias::TrueBias(const PolarBias& base, const PolarDrift& drift_per_hour, std::vector<PolarStep> steps,
                   Time start_unix_s)
    : drift_(drift_per_hour), steps_(std::move(steps)), start_(start_unix_s) {
  base_.model = BiasModel::kPolar;
  base_.polar = base;
  for (std::size_t i = 1; i < steps_.size(); ++i)
    if (!(steps_[i].at_s > steps_[i - 1].at_s)) throw std::invalid_argument("TrueBias: step times must increase");
}

std::vector<Time> TrueBias::step_times() const {
  std::vector<Time> t;
  t.reserve(steps_.size());
  for (const auto& s : steps_) t.push_back(start_ + s.at_s);
  return t;
}

Bias TrueBias::at(Time t) const {
  if (constant() || base_.model != BiasModel::kPolar) return base_;
  Bias b = base_;
  PolarBias& p = b.polar;
  // the latest step at or before t that names a parameter (steps are in time order)
  for (const auto& s : steps_) {
    if (start_ + s.at_s > t) break;
    if (s.range_offset_m) p.range_offset_m = *s.range_offset_m;
    if (s.range_gain) p.range_gain = *s.range_gain;
    if (s.azimuth_offset_deg) p.azimuth_offset_deg = *s.azimuth_offset_deg;
    if (s.elevation_offset_deg) p.elevation_offset_deg = *s.elevation_offset_deg;
    if (s.time_offset_s) p.time_offset_s = *s.time_offset_s;
  }
  const double hours = (t - start_) / 3600.0;
  if (drift_.range_offset_m != 0.0) p.range_offset_m += drift_.range_offset_m * hours;
  if (drift_.azimuth_offset_deg != 0.0) p.azimuth_offset_deg += drift_.azimuth_offset_deg * hours;
  if (drift_.elevation_offset_deg != 0.0) p.elevation_offset_deg += drift_.elevation_offset_deg * hours;
  if (drift_.time_offset_s != 0.0) p.time_offset_s += drift_.time_offset_s * hours;
  return b;
}

}  // namespace radreg
