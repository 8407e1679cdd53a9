#include "eval/score.hpp"

#include <cmath>
#include <unordered_map>

namespace radreg {

void Accumulator::add(const Polar& est, const Polar& truth) {
  r += std::abs(est.range_m - truth.range_m);
  a += std::abs(wrap_180(est.azimuth_deg - truth.azimuth_deg));
  e += std::abs(est.elevation_deg - truth.elevation_deg);
  ++n;
}

PolarMae Accumulator::mae() const {
  if (n == 0) return {};
  const double d = static_cast<double>(n);
  return {r / d, a / d, e / d, n};
}

// Radar 0 only (the evaluator of several radars, false alarms and track-number changes is a
// rewrite of its own).
PolarMae score_raw(const SimOutput& sim) {
  Accumulator acc;
  for (const auto& p : sim.radars.at(0).plots)
    if (!p.false_alarm) acc.add(p.plot.polar, p.true_polar);  // clutter has no target to miss
  return acc.mae();
}

TrackScore score_tracks(const SimOutput& sim, const std::vector<FilteredTrack>& tracks, double settle_s, Time t_from) {
  TrackScore s;
  s.settle_s = settle_s;
  Accumulator raw, raw_c, raw_n;
  const std::vector<SimPlot>& plots = sim.radars.at(0).plots;
  for (const auto& p : plots) {
    if (p.plot.time < t_from || p.false_alarm) continue;
    raw.add(p.plot.polar, p.true_polar);
    (sim.flights[p.flight].cooperative ? raw_c : raw_n).add(p.plot.polar, p.true_polar);
  }
  s.raw = raw.mae();
  s.raw_coop = raw_c.mae();
  s.raw_noncoop = raw_n.mae();

  std::unordered_map<TrackNumber, std::size_t> flight_of;
  for (const auto& p : plots)
    if (p.plot.has_track_number && p.flight < sim.flights.size()) flight_of.emplace(p.plot.track_number, p.flight);
  std::unordered_map<TrackNumber, Time> first;
  for (const auto& t : tracks) {
    auto [it, fresh] = first.try_emplace(t.track_number, t.time);
    if (!fresh && t.time < it->second) it->second = t.time;
  }
  Accumulator f, fc, fn, fb, fu;
  for (const auto& t : tracks) {
    const auto it = flight_of.find(t.track_number);
    if (it == flight_of.end()) {
      ++s.unmatched;
      continue;
    }
    if (t.time - first[t.track_number] < settle_s || t.time < t_from) continue;
    const TruthPath& path = sim.paths[it->second];
    if (!path.covers(t.time)) {
      ++s.unmatched;
      continue;
    }
    const Polar truth = enu_to_polar(path.position(t.time));
    const Polar est = enu_to_polar(t.enu_m);
    f.add(est, truth);
    (sim.flights[it->second].cooperative ? fc : fn).add(est, truth);
    (t.bias_version > 0 ? fb : fu).add(est, truth);
  }
  s.filtered = f.mae();
  s.filtered_coop = fc.mae();
  s.filtered_noncoop = fn.mae();
  s.filtered_biased = fb.mae();
  s.filtered_unbiased = fu.mae();
  return s;
}

}  // namespace radreg
