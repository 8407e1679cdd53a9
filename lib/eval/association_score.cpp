#include "eval/association_score.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace radreg {

namespace {

double ratio(std::size_t num, std::size_t den) {
  return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
}

/// ADS-B report times per flight index, sorted.
std::vector<std::vector<Time>> adsb_times(const SimOutput& sim) {
  std::vector<std::vector<Time>> t(sim.flights.size());
  for (const auto& a : sim.adsb)
    if (a.flight < t.size()) t[a.flight].push_back(a.report.time);
  for (auto& v : t) std::sort(v.begin(), v.end());
  return t;
}

bool has_report_near(const std::vector<Time>& times, Time t, double window) {
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it != times.end() && std::abs(*it - t) < window) return true;
  return it != times.begin() && std::abs(*std::prev(it) - t) < window;
}

}  // namespace

AssociationScore score_association(const SimOutput& sim,
                                   std::span<const std::optional<Icao24>> decisions,
                                   const AssociationScoreConfig& config) {
  const std::vector<SimPlot>& plots = sim.radars.at(0).plots;  // the first radar only
  if (decisions.size() != plots.size())
    throw std::invalid_argument("score_association: one decision per plot is required");
  const auto times = adsb_times(sim);

  AssociationScore s;
  std::map<TrackNumber, TrackAssociationScore> tracks;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const SimPlot& p = plots[i];
    if (!p.plot.has_track_number) continue;
    if (p.flight >= sim.flights.size())
      throw std::invalid_argument("score_association: plot with an unknown flight");
    const SimFlight& f = sim.flights[p.flight];
    auto [it, fresh] = tracks.try_emplace(p.plot.track_number);
    TrackAssociationScore& tr = it->second;
    if (fresh) {
      tr.track = p.plot.track_number;
      tr.flight = p.flight;
      tr.icao24 = f.icao24;
      tr.cooperative = f.cooperative;
      tr.first_plot = tr.last_plot = p.plot.time;
    }
    tr.first_plot = std::min(tr.first_plot, p.plot.time);
    tr.last_plot = std::max(tr.last_plot, p.plot.time);
    ++tr.plots;
    ++s.plots;
    const bool with_adsb =
        f.cooperative && has_report_near(times[p.flight], p.plot.time, config.gate_window_s);
    if (with_adsb) {
      ++tr.plots_with_adsb;
      ++s.plots_with_adsb;
    }
    const auto& d = decisions[i];
    if (!d) continue;
    ++tr.associated_plots;
    ++s.associated_plots;
    if (!std::binary_search(tr.flights.begin(), tr.flights.end(), *d))
      tr.flights.insert(std::lower_bound(tr.flights.begin(), tr.flights.end(), *d), *d);
    if (f.cooperative && *d == f.icao24) {
      ++tr.correct_plots;
      ++s.correct_plots;
      if (with_adsb) {
        ++tr.correct_plots_with_adsb;
        ++s.correct_plots_with_adsb;
      }
      if (!tr.first_correct || p.plot.time < *tr.first_correct) tr.first_correct = p.plot.time;
    } else {
      ++tr.wrong_plots;
      if (!f.cooperative) ++s.noncoop_associated_plots;
    }
  }

  for (auto& [num, tr] : tracks) {
    const SimFlight& f = sim.flights[tr.flight];
    ++s.tracks;
    (tr.cooperative ? s.cooperative_tracks : s.noncooperative_tracks)++;
    if (tr.associated_plots > 0) ++s.tracks_associated;
    s.associations += tr.flights.size();
    const bool correct_pair =
        tr.cooperative && std::binary_search(tr.flights.begin(), tr.flights.end(), f.icao24);
    if (correct_pair) ++s.correct_associations;
    if (!tr.cooperative && tr.associated_plots > 0) ++s.noncoop_tracks_associated;
    if (tr.cooperative) {
      tr.eligible = tr.plots_with_adsb >= static_cast<std::size_t>(std::max(config.min_plots, 0));
      if (!tr.eligible) ++s.short_tracks;
    }
    if (tr.eligible) {
      ++s.eligible_tracks;
      tr.recalled = tr.correct_plots > 0;
      tr.majority = static_cast<double>(tr.correct_plots_with_adsb) >=
                    config.majority_fraction * static_cast<double>(tr.plots_with_adsb);
      if (tr.recalled) ++s.recalled_tracks;
      if (tr.majority) ++s.majority_tracks;
    }
    s.per_track.push_back(tr);
  }

  s.plot_precision = ratio(s.correct_plots, s.associated_plots);
  s.plot_recall = ratio(s.correct_plots_with_adsb, s.plots_with_adsb);
  s.track_precision = ratio(s.correct_associations, s.associations);
  s.track_recall = ratio(s.recalled_tracks, s.eligible_tracks);
  s.track_majority_recall = ratio(s.majority_tracks, s.eligible_tracks);
  return s;
}

std::vector<std::optional<Icao24>> plot_decisions(const SimOutput& sim,
                                                  const AssociationTimeline& timeline) {
  const std::vector<SimPlot>& plots = sim.radars.at(0).plots;  // the first radar only
  std::vector<std::optional<Icao24>> d(plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const RadarPlot& p = plots[i].plot;
    if (p.has_track_number) d[i] = timeline.flight_at(p.track_number, p.time);
  }
  return d;
}

AssociationScore score_association(const SimOutput& sim, const AssociationTimeline& timeline,
                                   const AssociationScoreConfig& config) {
  const auto d = plot_decisions(sim, timeline);
  AssociationScore s = score_association(sim, std::span<const std::optional<Icao24>>(d), config);
  for (const auto& tr : s.per_track) {
    const SimFlight& f = sim.flights[tr.flight];
    for (const auto& iv : timeline.intervals(tr.track)) {
      ++s.intervals;
      if (!f.cooperative || iv.icao24 != f.icao24) ++s.wrong_intervals;
    }
  }
  return s;
}

}  // namespace radreg
