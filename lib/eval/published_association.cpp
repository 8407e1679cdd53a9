#include "eval/published_association.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

namespace radreg {

PublishedAssociationScore score_published_association(const SimOutput& sim, const std::vector<ScoredState>& states,
                                                      double settle_s, std::size_t min_states) {
  PublishedAssociationScore s;
  auto own_flight = [&](std::size_t truth, Icao24& out) {
    if (truth >= sim.flights.size()) return false;
    const SimFlight& f = sim.flights[truth];
    if (f.ghost || !f.cooperative) return false;
    out = f.icao24;
    return true;
  };
  std::unordered_map<TrackNumber, Time> first;
  for (const auto& st : states) {
    auto [it, fresh] = first.try_emplace(st.track, st.time);
    if (!fresh && st.time < it->second) it->second = st.time;
  }
  std::map<TrackNumber, std::map<std::size_t, std::size_t>> truths_of;  // track -> truth -> states
  std::map<std::pair<TrackNumber, Icao24>, std::map<std::size_t, std::size_t>> pair_truths;  // pair -> truth -> states
  std::map<std::pair<TrackNumber, Icao24>, std::pair<Time, Time>> pair_span;
  std::map<std::size_t, std::size_t> scored_of;                         // truth -> scored states
  std::set<std::size_t> recalled;
  for (const auto& st : states) {
    ++s.states;
    ++truths_of[st.track][st.truth];
    Icao24 own = 0;
    const bool has_own = own_flight(st.truth, own);
    if (st.associated) {
      ++s.associated;
      ++pair_truths[{st.track, st.icao24}][st.truth];
      auto [span, fresh_span] = pair_span.try_emplace({st.track, st.icao24}, st.time, st.time);
      span->second.first = std::min(span->second.first, st.time);
      span->second.second = std::max(span->second.second, st.time);
      if (has_own && st.icao24 == own) {
        ++s.correct;
        recalled.insert(st.truth);
      }
    }
    if (st.time - first[st.track] < settle_s) continue;
    if (has_own) {
      ++s.cooperative_states;
      ++scored_of[st.truth];
      if (st.associated && st.icao24 == own) ++s.correct_cooperative;
    }
  }
  s.state_precision = s.associated ? static_cast<double>(s.correct) / static_cast<double>(s.associated) : 1.0;
  s.state_recall = s.cooperative_states ? static_cast<double>(s.correct_cooperative) / static_cast<double>(s.cooperative_states) : 0.0;
  auto majority_of = [](const std::map<std::size_t, std::size_t>& counts) {
    std::size_t majority = kNoTruth, best = 0;
    for (const auto& [truth, n] : counts)
      if (n > best) best = n, majority = truth;
    return majority;
  };
  std::set<TrackNumber> associated_tracks;
  for (const auto& [pair, counts] : pair_truths) {
    ++s.pairs;
    Icao24 own = 0;
    const std::size_t majority = majority_of(counts);
    if (own_flight(majority, own) && pair.second == own) {
      ++s.correct_pairs;
    } else {
      std::size_t n = 0;
      for (const auto& [truth, k] : counts) n += k;
      const auto& span = pair_span.at(pair);
      s.wrong_pairs.push_back({pair.first, pair.second, majority, n, span.first, span.second});
    }
    associated_tracks.insert(pair.first);
  }
  for (TrackNumber track : associated_tracks) {
    const std::size_t majority = majority_of(truths_of[track]);
    if (majority == kNoTruth) ++s.false_associated;
    else if (majority < sim.flights.size() && !sim.flights[majority].cooperative) ++s.non_cooperative_associated;
  }
  s.track_precision = s.pairs ? static_cast<double>(s.correct_pairs) / static_cast<double>(s.pairs) : 1.0;
  for (const auto& [truth, n] : scored_of) {
    if (n < min_states) continue;
    ++s.eligible_truths;
    if (recalled.count(truth)) ++s.recalled_truths;
  }
  s.track_recall = s.eligible_truths ? static_cast<double>(s.recalled_truths) / static_cast<double>(s.eligible_truths) : 0.0;
  return s;
}

}  // namespace radreg
