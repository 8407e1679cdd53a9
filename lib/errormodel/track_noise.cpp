#include "errormodel/track_noise.hpp"

#include <cmath>
#include <vector>

#include "errormodel/robust.hpp"
#include "geo/frames.hpp"

namespace radreg {

double normalised_third_difference(const double (&t)[4], const double (&z)[4]) {
  // c_i = 1 / Π_{j≠i}(t_i − t_j), relative to t0 for conditioning
  double num = 0.0, den = 0.0;
  for (int i = 0; i < 4; ++i) {
    double prod = 1.0;
    for (int j = 0; j < 4; ++j)
      if (j != i) prod *= t[i] - t[j];
    const double c = 1.0 / prod;
    num += c * z[i];
    den += c * c;
  }
  return num / std::sqrt(den);
}

TrackNoiseEstimator::TrackNoiseEstimator(const TrackNoiseConfig& cfg) : cfg_(cfg) {}

void TrackNoiseEstimator::push(std::deque<Sample>& w, Time t, double u) {
  if (!std::isfinite(u)) return;
  w.push_back({t, u});
  while (w.size() > cfg_.window) w.pop_front();
}

void TrackNoiseEstimator::add(TrackNumber track, const TrackNoisePlot& p) {
  if (!std::isfinite(p.time) || !std::isfinite(p.polar.range_m) || !std::isfinite(p.polar.azimuth_deg)) return;
  History& h = tracks_[track];
  const double T = cfg_.scan_period_s;
  if (h.n > 0) {
    const double gap = p.time - h.p[h.n - 1].time;
    if (gap <= 0.0 || gap < cfg_.min_gap_scans * T) return;  // out of order, duplicate or split plot
  }
  if (h.n == 3 && p.time - h.p[0].time <= cfg_.max_span_scans * T) {
    const double t[4] = {0.0, h.p[1].time - h.p[0].time, h.p[2].time - h.p[0].time, p.time - h.p[0].time};
    const double r[4] = {h.p[0].polar.range_m, h.p[1].polar.range_m, h.p[2].polar.range_m, p.polar.range_m};
    // azimuth unwrapped around the first plot's (0/360)
    const double a0 = h.p[0].polar.azimuth_deg;
    const double a[4] = {0.0, wrap_180(h.p[1].polar.azimuth_deg - a0), wrap_180(h.p[2].polar.azimuth_deg - a0),
                         wrap_180(p.polar.azimuth_deg - a0)};
    push(range_, p.time, normalised_third_difference(t, r));
    push(azimuth_, p.time, normalised_third_difference(t, a));
    if (h.p[0].elevation_measured && h.p[1].elevation_measured && h.p[2].elevation_measured && p.elevation_measured) {
      const double e[4] = {h.p[0].polar.elevation_deg, h.p[1].polar.elevation_deg, h.p[2].polar.elevation_deg,
                           p.polar.elevation_deg};
      push(elevation_, p.time, normalised_third_difference(t, e));
    }
  }
  if (h.n < 3) {
    h.p[h.n++] = p;
  } else {
    h.p[0] = h.p[1];
    h.p[1] = h.p[2];
    h.p[2] = p;
  }
}

void TrackNoiseEstimator::prune(Time now, double track_max_age_s) {
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (it->second.n == 0 || it->second.p[it->second.n - 1].time < now - track_max_age_s) it = tracks_.erase(it);
    else ++it;
  }
  // samples arrive roughly in time order (per track exactly): drop from the front
  for (auto* w : {&range_, &azimuth_, &elevation_})
    while (!w->empty() && w->front().time < now - cfg_.window_s) w->pop_front();
}

AxisNoise TrackNoiseEstimator::axis(const std::deque<Sample>& w) const {
  AxisNoise a;
  a.samples = w.size();
  a.valid = a.samples >= cfg_.min_samples && a.samples > 0;
  if (a.samples > 0) {
    std::vector<double> v;
    v.reserve(w.size());
    for (const Sample& s : w) v.push_back(s.u);
    a.sigma = clipped_sigma_about(v, 0.0);
  }
  return a;
}

TrackNoiseEstimate TrackNoiseEstimator::estimate() const {
  return {axis(range_), axis(azimuth_), axis(elevation_)};
}

}  // namespace radreg
