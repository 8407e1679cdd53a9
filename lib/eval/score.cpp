#include "eval/score.hpp"

#include <cmath>
#include <limits>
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

MaeScore score_raw(const SimOutput& sim, std::size_t radar, Time t_from) {
  MaeScore s;
  Accumulator all, coop, non;
  for (const auto& p : sim.radars.at(radar).plots) {
    if (p.plot.time < t_from || p.false_alarm || p.flight >= sim.flights.size()) continue;
    all.add(p.plot.polar, p.true_polar);
    (sim.flights[p.flight].cooperative ? coop : non).add(p.plot.polar, p.true_polar);
  }
  s.all = all.mae();
  s.cooperative = coop.mae();
  s.non_cooperative = non.mae();
  return s;
}

MaeScore score_states(const SimOutput& sim, std::size_t radar, const std::vector<ScoredState>& states, double settle_s,
                      Time t_from) {
  MaeScore s;
  s.settle_s = settle_s;
  const RadarFrame frame(sim.radars.at(radar).radar.site);
  std::unordered_map<TrackNumber, Time> first;
  for (const auto& st : states) {
    auto [it, fresh] = first.try_emplace(st.track, st.time);
    if (!fresh && st.time < it->second) it->second = st.time;
  }
  Accumulator all, coop, non, biased, unbiased;
  for (const auto& st : states) {
    if (st.truth >= sim.flights.size()) {
      ++s.false_states;
      continue;
    }
    if (st.time - first[st.track] < settle_s || st.time < t_from) continue;
    const TruthPath& path = sim.paths[st.truth];
    if (!path.covers(st.time)) continue;
    const Polar truth = enu_to_polar(path.position(frame, st.time));
    const Polar est = enu_to_polar(st.enu_m);
    all.add(est, truth);
    (sim.flights[st.truth].cooperative ? coop : non).add(est, truth);
    (st.bias_version > 0 ? biased : unbiased).add(est, truth);
  }
  s.all = all.mae();
  s.cooperative = coop.mae();
  s.non_cooperative = non.mae();
  s.biased = biased.mae();
  s.unbiased = unbiased.mae();
  return s;
}

std::vector<ScoredState> attribute_by_distance(const SimOutput& sim, std::size_t radar,
                                               const std::vector<FilteredTrack>& tracks, double max_distance_m) {
  const RadarFrame frame(sim.radars.at(radar).radar.site);
  const SensorId id = sim.radars.at(radar).radar.id;
  std::vector<ScoredState> out;
  for (const FilteredTrack& t : tracks) {
    if (t.sensor != id) continue;
    ScoredState s{t.track_number, t.time, t.enu_m, t.vel_enu_mps, kNoTruth, t.bias_version, t.associated, t.icao24};
    double best = max_distance_m;
    for (std::size_t f = 0; f < sim.flights.size(); ++f) {
      if (sim.flights[f].ghost || !sim.paths[f].covers(t.time)) continue;
      const double d = (sim.paths[f].position(frame, t.time) - t.enu_m).norm();
      if (d < best) best = d, s.truth = f;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace radreg
