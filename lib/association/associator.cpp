#include "association/associator.hpp"

#include <algorithm>
#include <cmath>

namespace radreg {
namespace {

bool plot_order(const RadarPlot& a, const RadarPlot& b) {
  if (a.time != b.time) return a.time < b.time;
  if (a.track_number != b.track_number) return a.track_number < b.track_number;
  return a.polar.range_m < b.polar.range_m;
}

// The sync needs the ADS-B around every plot that can still be processed: retention is raised
// to cover the longest a plot can wait (a retention <= 0, keep everything, is left alone).
AssociatorConfig adjusted(AssociatorConfig c) {
  const double need =
      4 * c.gate.scan_period_s + c.adsb_lateness_s + c.max_wait_s + 10.0;
  if (c.adsb.retention_s > 0.0 && c.adsb.retention_s < need) c.adsb.retention_s = need;
  return c;
}

}  // namespace

Associator::Associator(const RadarFrame& frame, AssociatorConfig config)
    : frame_(frame), config_(adjusted(config)), adsb_(frame, config_.adsb), gate_(config_.gate) {}

void Associator::add_adsb(const AdsbReport& report) {
  if (auto p = adsb_.add(report)) {
    gate_.insert(*p);
    expire_gate();
  }
}

void Associator::expire_gate() {
  const double period = config_.gate.scan_period_s;
  // Points no pending plot can gate any more...
  const Time need = pending_.empty() ? processed_until_ : pending_.front().time;
  Time cutoff = need - period;
  // ... and in any case nothing older than the longest a plot can wait (bounded memory).
  const Time floor = adsb_.latest_time() -
                     (2 * period + config_.adsb_lateness_s + config_.max_wait_s + 1.0);
  if (!std::isfinite(cutoff) || cutoff < floor) cutoff = floor;
  if (std::isfinite(cutoff)) gate_.expire(cutoff);
}

std::vector<AssociationEvent> Associator::add_scan(std::span<const RadarPlot> plots) {
  const std::size_t old = pending_.size();
  for (const RadarPlot& p : plots) {
    ++stats_.plots_received;
    if (!std::isfinite(p.time)) continue;
    latest_radar_ = std::max(latest_radar_, p.time);
    pending_.push_back(p);
  }
  const auto mid = pending_.begin() + static_cast<std::ptrdiff_t>(old);
  std::sort(mid, pending_.end(), plot_order);
  std::inplace_merge(pending_.begin(), mid, pending_.end(), plot_order);
  return process(false);
}

std::vector<AssociationEvent> Associator::flush() { return process(true); }

std::vector<AssociationEvent> Associator::process(bool all) {
  std::vector<AssociationEvent> events;
  const double period = config_.gate.scan_period_s;
  const Time ready = all ? std::numeric_limits<double>::infinity()
                         : std::max(adsb_.latest_time() - period - config_.adsb_lateness_s,
                                    latest_radar_ - period - config_.max_wait_s);
  std::size_t n = 0;
  for (; n < pending_.size() && pending_[n].time <= ready; ++n) {
    const RadarPlot& p = pending_[n];
    gate_.expire(p.time - period);
    process_plot(p, events);
    processed_until_ = std::max(processed_until_, p.time);
    if (processed_until_ - last_sweep_ >= period) {
      last_sweep_ = processed_until_;
      sweep_timeouts(processed_until_, events);
    }
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
  return events;
}

void Associator::process_plot(const RadarPlot& p, std::vector<AssociationEvent>& events) {
  ++stats_.plots_processed;
  if (!p.has_track_number) {
    ++stats_.plots_without_track;
    return;
  }
  const Eigen::Vector3d enu = polar_to_enu(p.polar);
  const RadarHeight h = radar_height(p, enu, frame_, config_.gate);
  gated_.clear();
  gate_.query(p.time, enu, h, gated_);
  Vote v = vote(enu, gated_, config_.cluster);
  if (v.flights_in_gate >= 2) ++stats_.clusterings;
  if (p.has_address) v = address_vote(p, v);
  switch (v.kind) {
    case VoteKind::kVote: ++stats_.votes; break;
    case VoteKind::kAmbiguous: ++stats_.ambiguous; break;
    case VoteKind::kNoCandidate: ++stats_.no_candidate; break;
  }

  auto [it, fresh] = tracks_.try_emplace(p.track_number, config_.tmp);
  Track& tr = it->second;
  if (!resets_.empty()) {
    const auto r = resets_.find(p.track_number);
    if (r != resets_.end() && p.time >= r->second.front()) {
      // every reset due by this plot: the votes so far may be another aircraft's
      if (tr.flight) end(p.track_number, tr, p.time, AssociationEndReason::kIdentityUncertain, events);
      tr.window = TrackMatchWindow(config_.tmp);
      auto& due = r->second;
      due.erase(due.begin(), std::upper_bound(due.begin(), due.end(), p.time));
      if (due.empty()) resets_.erase(r);
    }
  }
  tr.last_seen = fresh ? p.time : std::max(tr.last_seen, p.time);
  tr.window.add(p.time, v);
  decide(p.track_number, tr, p.time, events);

  if (config_.emit_matched_pairs && tr.flight &&
      (!config_.pairs_require_vote || (v.kind == VoteKind::kVote && v.icao24 == *tr.flight))) {
    // Knots up to what a plot waits for, so pairs do not depend on when it was processed.
    const Time horizon = p.time + config_.gate.scan_period_s + config_.adsb_lateness_s;
    if (const auto s = adsb_.sync(*tr.flight, p.time, horizon)) {
      MatchedPair m;
      m.sensor = p.sensor;
      m.track_number = p.track_number;
      m.icao24 = *tr.flight;
      m.time = p.time;
      m.radar = p.polar;
      m.adsb_enu_m = s->position_m;
      m.adsb_vel_enu_mps = s->velocity_mps;
      pairs_.push_back(m);
      ++stats_.pairs_emitted;
    } else {
      ++stats_.pairs_unsynced;
    }
  }
}

void Associator::decide(TrackNumber id, Track& tr, Time t, std::vector<AssociationEvent>& events) {
  const TrackMatchWindow& w = tr.window;
  auto best = w.best(tr.flight);
  if (tr.flight) {
    const Icao24 j0 = *tr.flight;
    const bool other_leads = best && best->icao24 != j0 && best->votes > w.votes(j0);
    const bool other_wins = other_leads && w.meets(best->icao24);  // only possible if threshold < 0.5
    // Every plot of the window ambiguous (a formation, a long crossing): no evidence either way,
    // the association holds (TMP is 0 / 0 there, not a fall below the threshold).
    const bool no_evidence = w.plots() > 0 && w.denominator() == 0 && w.no_candidate() == 0;
    if ((!w.reaches_threshold(j0) && !no_evidence) || other_wins) {
      end(id, tr, t,
          other_leads ? AssociationEndReason::kOtherFlightWins
                      : AssociationEndReason::kTmpBelowThreshold,
          events);
    }
  }
  if (!tr.flight && best && w.meets(best->icao24)) {
    const Icao24 j = best->icao24;
    auto own = owner_.find(j);
    if (own == owner_.end()) {
      start(id, tr, j, t, events);
    } else if (own->second != id) {
      const TrackNumber other_id = own->second;
      Track& other = tracks_.at(other_id);
      if (best->tmp > other.window.tmp(j) + 1e-9) {
        end(other_id, other, t, AssociationEndReason::kFlightTakenByOtherTrack, events);
        start(id, tr, j, t, events);
      }
    }
  }
}

void Associator::end(TrackNumber id, Track& tr, Time t, AssociationEndReason why,
                     std::vector<AssociationEvent>& events) {
  if (!tr.flight) return;
  const Icao24 j = *tr.flight;
  events.push_back({AssociationEventKind::kEnded, why, id, j, t, tr.window.tmp(j),
                    tr.window.votes(j), tr.window.denominator()});
  owner_.erase(j);
  tr.flight.reset();
}

Vote Associator::address_vote(const RadarPlot& p, Vote v) {
  // A Mode S reply names the aircraft: among the gated flights only that address can get the
  // vote — validated by the gate (its ADS-B must be there) and by the TMP over the window.
  bool in_gate = false;
  for (const auto& g : gated_) in_gate = in_gate || g.icao24 == p.address;
  if (in_gate) {
    if (v.kind == VoteKind::kVote && v.icao24 == p.address) {
      ++stats_.address_agreements;
      return v;
    }
    if (v.kind == VoteKind::kVote) ++stats_.address_disagreements;  // the clustering chose another flight
    else ++stats_.address_decided;                                    // the clustering could not choose
    v.kind = VoteKind::kVote;
    v.icao24 = p.address;
    return v;
  }
  // the address's ADS-B is not in the gate: a lying position, a garbled address or a jump: no
  // vote by address; and a vote for another flight contradicts the reply: no vote at all
  if (!adsb_.points(p.address, p.time - config_.gate.scan_period_s, p.time + config_.gate.scan_period_s).empty())
    ++stats_.address_out_of_gate;
  if (v.kind == VoteKind::kVote) {
    ++stats_.address_disagreements;
    v.kind = VoteKind::kAmbiguous;
    v.icao24 = 0;
  }
  return v;
}

void Associator::identity_reset(TrackNumber track, Time t) {
  auto& due = resets_[track];
  due.insert(std::upper_bound(due.begin(), due.end(), t), t);
}

void Associator::start(TrackNumber id, Track& tr, Icao24 j, Time t,
                       std::vector<AssociationEvent>& events) {
  tr.flight = j;
  tr.since = t;
  owner_[j] = id;
  events.push_back({AssociationEventKind::kStarted, AssociationEndReason::kNone, id, j, t,
                    tr.window.tmp(j), tr.window.votes(j), tr.window.denominator()});
}

void Associator::sweep_timeouts(Time now, std::vector<AssociationEvent>& events) {
  std::vector<TrackNumber> dead;
  for (const auto& [id, tr] : tracks_) {
    if (now - tr.last_seen > config_.track_timeout_s) dead.push_back(id);
  }
  std::sort(dead.begin(), dead.end());
  for (TrackNumber id : dead) {
    Track& tr = tracks_.at(id);
    end(id, tr, tr.last_seen + config_.track_timeout_s, AssociationEndReason::kTrackTimeout, events);
    tracks_.erase(id);
    resets_.erase(id);
  }
}

std::optional<Icao24> Associator::flight_of(TrackNumber track) const {
  auto it = tracks_.find(track);
  if (it == tracks_.end()) return std::nullopt;
  return it->second.flight;
}

std::optional<TrackNumber> Associator::track_of(Icao24 icao24) const {
  auto it = owner_.find(icao24);
  if (it == owner_.end()) return std::nullopt;
  return it->second;
}

std::optional<TrackAssociationState> Associator::state(TrackNumber track) const {
  auto it = tracks_.find(track);
  if (it == tracks_.end()) return std::nullopt;
  const Track& tr = it->second;
  const TrackMatchWindow& w = tr.window;
  TrackAssociationState s;
  s.track = track;
  s.associated = tr.flight.has_value();
  if (tr.flight) {
    s.icao24 = *tr.flight;
    s.associated_since = tr.since;
    s.tmp = w.tmp(*tr.flight);
  }
  if (auto b = w.best(tr.flight)) {
    s.has_best = true;
    s.best_icao24 = b->icao24;
    s.best_tmp = b->tmp;
    s.best_votes = b->votes;
  }
  s.window_plots = w.plots();
  s.denominator = w.denominator();
  s.ambiguous = w.ambiguous();
  s.no_candidate = w.no_candidate();
  s.last_plot_time = tr.last_seen;
  return s;
}

std::vector<TrackAssociationState> Associator::states() const {
  std::vector<TrackNumber> ids;
  ids.reserve(tracks_.size());
  for (const auto& [id, tr] : tracks_) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  std::vector<TrackAssociationState> out;
  out.reserve(ids.size());
  for (TrackNumber id : ids) out.push_back(*state(id));
  return out;
}

std::vector<MatchedPair> Associator::take_matched_pairs() {
  std::vector<MatchedPair> out;
  out.swap(pairs_);
  return out;
}

AssociatorStats Associator::stats() const {
  AssociatorStats s = stats_;
  s.pending_plots = pending_.size();
  s.gate_points = gate_.size();
  s.adsb_flights = adsb_.flight_count();
  s.tracks = tracks_.size();
  return s;
}

RecordingAssociation associate_recording(const RadarFrame& frame, const AssociatorConfig& config,
                                         std::span<const RadarPlot> plots,
                                         std::span<const AdsbReport> reports, double batch_s) {
  std::vector<const RadarPlot*> ps;
  for (const auto& p : plots) ps.push_back(&p);
  std::stable_sort(ps.begin(), ps.end(),
                   [](const RadarPlot* a, const RadarPlot* b) { return a->time < b->time; });
  std::vector<const AdsbReport*> rs;
  for (const auto& r : reports) rs.push_back(&r);
  std::stable_sort(rs.begin(), rs.end(),
                   [](const AdsbReport* a, const AdsbReport* b) { return a->time < b->time; });

  Associator a(frame, config);
  RecordingAssociation out;
  auto keep = [&](std::vector<AssociationEvent> ev) {
    out.events.insert(out.events.end(), ev.begin(), ev.end());
    auto pr = a.take_matched_pairs();
    out.pairs.insert(out.pairs.end(), pr.begin(), pr.end());
  };
  std::size_t ri = 0;
  std::vector<RadarPlot> batch;
  for (std::size_t i = 0; i < ps.size();) {
    const Time t0 = ps[i]->time;
    batch.clear();
    while (i < ps.size() && ps[i]->time < t0 + batch_s) batch.push_back(*ps[i++]);
    const Time t1 = batch.back().time;  // the batch arrives with its last plot
    while (ri < rs.size() && rs[ri]->time <= t1) a.add_adsb(*rs[ri++]);
    keep(a.add_scan(batch));
  }
  while (ri < rs.size()) a.add_adsb(*rs[ri++]);
  keep(a.add_scan({}));
  keep(a.flush());
  out.final_states = a.states();
  out.stats = a.stats();
  return out;
}

}  // namespace radreg
