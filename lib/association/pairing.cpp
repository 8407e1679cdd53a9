#include "association/pairing.hpp"

#include <algorithm>

namespace radreg {

void AssociationTimeline::apply(const AssociationEvent& e) {
  auto& v = by_track_[e.track];
  if (e.kind == AssociationEventKind::kStarted) {
    if (!v.empty() && v.back().end == std::numeric_limits<double>::infinity()) v.back().end = e.time;
    v.push_back({e.icao24, e.time});
  } else if (!v.empty() && v.back().icao24 == e.icao24 &&
             v.back().end == std::numeric_limits<double>::infinity()) {
    v.back().end = e.time;
  }
}

void AssociationTimeline::apply(std::span<const AssociationEvent> events) {
  for (const auto& e : events) apply(e);
}

std::optional<Icao24> AssociationTimeline::flight_at(TrackNumber track, Time t) const {
  auto it = by_track_.find(track);
  if (it == by_track_.end()) return std::nullopt;
  const auto& v = it->second;
  // Last interval beginning at or before t.
  auto pos = std::upper_bound(v.begin(), v.end(), t,
                              [](Time x, const Interval& iv) { return x < iv.begin; });
  if (pos == v.begin()) return std::nullopt;
  const Interval& iv = *(pos - 1);
  if (t < iv.end) return iv.icao24;
  return std::nullopt;
}

const std::vector<AssociationTimeline::Interval>& AssociationTimeline::intervals(
    TrackNumber track) const {
  static const std::vector<Interval> kEmpty;
  auto it = by_track_.find(track);
  return it == by_track_.end() ? kEmpty : it->second;
}

std::vector<TrackNumber> AssociationTimeline::tracks() const {
  std::vector<TrackNumber> out;
  for (const auto& [id, v] : by_track_) {
    if (!v.empty()) out.push_back(id);
  }
  return out;
}

std::vector<MatchedPair> matched_pairs(std::span<const RadarPlot> plots,
                                       const AssociationTimeline& timeline,
                                       const AdsbHistory& adsb, Time t0, Time t1) {
  std::vector<MatchedPair> out;
  for (const RadarPlot& p : plots) {
    if (!p.has_track_number || p.time < t0 || p.time > t1) continue;
    const auto f = timeline.flight_at(p.track_number, p.time);
    if (!f) continue;
    const auto s = adsb.sync(*f, p.time);
    if (!s) continue;
    MatchedPair m;
    m.sensor = p.sensor;
    m.track_number = p.track_number;
    m.icao24 = *f;
    m.time = p.time;
    m.radar = p.polar;
    m.adsb_enu_m = s->position_m;
    m.adsb_vel_enu_mps = s->velocity_mps;
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(), [](const MatchedPair& a, const MatchedPair& b) {
    return a.time != b.time ? a.time < b.time : a.track_number < b.track_number;
  });
  return out;
}

}  // namespace radreg
