#include "tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>


namespace radreg {

namespace {
// Cheap, exact pre-gate: NIS = νᵀS⁻¹ν ≥ |ν|²/trace(S), so a track with |ν|² > gate·trace(S)
// cannot pass the gate. trace(S) of the CV prediction over dt:
// trace(P_pp + dt(P_pv + P_vp) + dt² P_vv + Q_pp) + trace(R).
bool may_gate(const CvFilter& f, Time t, const Vec3& z, double trace_r, double gate) {
  const double dt = t - f.time();
  const State6& x = f.state();
  const Cov6& p = f.covariance();
  const Vec3 nu = z - (x.head<3>() + dt * x.tail<3>());
  const CvConfig& c = f.config();
  const double dt3 = dt * dt * dt / 3.0;
  const double tr = p.topLeftCorner<3, 3>().trace() + 2.0 * dt * p.topRightCorner<3, 3>().trace() +
                    dt * dt * p.bottomRightCorner<3, 3>().trace() + (2.0 * c.q_horizontal + c.q_vertical) * dt3 +
                    trace_r;
  return nu.squaredNorm() <= gate * tr;
}
}  // namespace

Tracker::Tracker(const TrackerConfig& cfg)
    : cfg_(cfg), timeout_(cfg.track_timeout_s), initiator_(cfg.own.confirm),
      miss_deleter_(DeleterConfig{cfg.own.max_misses, 0.0}), next_own_(cfg.own.first_own_number) {
  if (!(cfg_.scan_period_s > 0.0)) throw std::invalid_argument("Tracker: scan_period_s > 0");
  if (cfg_.own.first_own_number == 0) throw std::invalid_argument("Tracker: first_own_number > 0");
}

Tracker::Slot Tracker::allocate() {
  Slot s;
  if (!free_.empty()) {
    s = free_.back();
    free_.pop_back();
  } else {
    s = static_cast<Slot>(slots_.size());
    slots_.emplace_back(Track{0, NumberOwner::kRadar, false, 0, false, CvFilter(cfg_.association),
                              TrackFilter(cfg_.filter), {}, 0.0, 0.0, 0.0, false, 0, 0,
                              -std::numeric_limits<double>::infinity()});
    used_.push_back(false);
  }
  used_[s] = true;
  active_.push_back(s);
  ++live_;
  return s;
}

void Tracker::release(Slot s) {
  Track& tr = slots_[s];
  if (tr.numbered) {
    const auto it = by_radar_.find(tr.radar_number);
    if (it != by_radar_.end() && it->second == s) {
      by_radar_.erase(it);
      retired_[tr.radar_number] = tr.last_update;
    }
  }
  if (tr.confirmed) {
    const auto it = by_output_.find(tr.number);
    if (it != by_output_.end() && it->second == s) by_output_.erase(it);
    deleted_.push_back(tr.number);
  } else {
    --tentative_;
  }
  used_[s] = false;
  free_.push_back(s);
  --live_;
}

void Tracker::start(Track& tr, const Measurement& m, const RadarPlot& plot) {
  tr.gate = CvFilter(cfg_.association);
  tr.gate.init(m.time, m.polar, m.noise);
  tr.filter = TrackFilter(cfg_.filter);
  tr.filter.init(m);
  tr.hits = HitHistory{};
  tr.hits.record(true);
  tr.first_update = tr.last_update = m.time;
  tr.deadline = m.time + cfg_.scan_period_s * (1.0 + cfg_.own.miss_slack);
  tr.has_address = plot.has_address;
  tr.address = plot.has_address ? plot.address : 0;
  tr.plots = 1;
  tr.identity_doubt = -std::numeric_limits<double>::infinity();
}

bool Tracker::update(Track& tr, const Measurement& m, const RadarPlot& plot) {
  if (!tr.filter.update(m)) return false;
  tr.gate.update(m.time, m.polar, m.noise);
  if (tr.plots > 0 && m.time - tr.last_update >= cfg_.scan_period_s * cfg_.own.duplicate_fraction) tr.hits.record(true);
  tr.last_update = m.time;
  tr.deadline = m.time + cfg_.scan_period_s * (1.0 + cfg_.own.miss_slack);
  if (plot.has_address) {
    if (tr.has_address && tr.address != plot.address) ++stats_.address_conflicts;
    tr.has_address = true;
    tr.address = plot.address;
  }
  ++tr.plots;
  return true;
}

double Tracker::gate_nis(const Track& tr, const Measurement& m, const ConvertedMeasurement& c, double gate) const {
  if (!tr.gate.initialized() || m.time < tr.gate.time()) return -1.0;
  if (!may_gate(tr.gate, m.time, c.z, c.R.trace(), gate)) return -1.0;
  const double nis = tr.gate.nis(m.time, m.polar, m.noise);
  return nis >= 0.0 && nis <= gate ? nis : -1.0;
}

TrackNumber Tracker::allocate_own_number() {
  for (;;) {
    const TrackNumber n = next_own_;
    next_own_ = next_own_ == std::numeric_limits<TrackNumber>::max() ? cfg_.own.first_own_number : next_own_ + 1;
    if (!by_output_.count(n)) return n;
  }
}

void Tracker::advance(Time t) {
  // At most ten sweeps per scan of data time: misses are counted per scan anyway.
  if (t - last_advance_ < 0.1 * cfg_.scan_period_s) return;
  last_advance_ = t;
  // a provisional continuity whose new number went quiet before it was verified is no evidence
  const double verify_window = (cfg_.renumber.verify_plots + 3.0) * cfg_.scan_period_s;
  for (std::size_t k = 0; k < pending_.size();) {
    if (t - pending_[k].first.time > verify_window) undo(k);
    else ++k;
  }
  if (t - last_retired_sweep_ > timeout_.timeout_s()) {
    std::erase_if(retired_, [&](const auto& e) { return t - e.second > 2.0 * timeout_.timeout_s(); });
    last_retired_sweep_ = t;
  }
  for (std::size_t i = 0; i < active_.size();) {
    const Slot s = active_[i];
    Track& tr = slots_[s];
    bool doomed = false;
    if (tr.numbered) {
      if (timeout_.deletes(tr.last_update, t)) {
        doomed = true;
        ++stats_.numbered_deleted;
      }
    } else {
      while (t > tr.deadline) {
        tr.hits.record(false);
        tr.deadline += cfg_.scan_period_s;
      }
      if (!tr.confirmed && initiator_.fails(tr.hits)) {
        doomed = true;
        ++stats_.tentative_failed;
      } else if (tr.confirmed && miss_deleter_.deletes(tr.hits, tr.gate.covariance())) {
        doomed = true;
        ++stats_.own_deleted;
      }
    }
    if (doomed) {
      std::erase_if(pending_, [s](const PendingLink& p) { return p.slot == s; });
      release(s);
      active_[i] = active_.back();
      active_.pop_back();
    } else {
      ++i;
    }
  }
}

Tracker::Slot Tracker::continuity(const RadarPlot& plot, const Measurement& m) {
  if (!cfg_.renumber.enabled) return kNone;
  const ConvertedMeasurement c = convert_measurement(m.polar, m.noise);
  const double lo = cfg_.renumber.min_silence_scans * cfg_.scan_period_s;
  const double hi = cfg_.renumber.max_silence_scans * cfg_.scan_period_s;
  Slot best = kNone;
  double best_nis = std::numeric_limits<double>::infinity();
  for (Slot s : active_) {
    const Track& tr = slots_[s];
    if (!tr.numbered) continue;
    // the same Mode S address is the aircraft: a short track, and a wide (plausibility) gate
    const bool same_address = plot.has_address && tr.has_address && plot.address == tr.address;
    if (plot.has_address && tr.has_address && !same_address) continue;
    if (!same_address && tr.plots < cfg_.renumber.min_plots) continue;
    const double silence = m.time - tr.last_update;
    if (silence < lo || silence > hi) continue;
    const double nis = gate_nis(tr, m, c, same_address ? cfg_.renumber.address_gate_nis : cfg_.renumber.gate_nis);
    if (nis < 0.0) continue;
    const double key = same_address ? nis - 1e6 : nis;  // the address decides, then the smallest NIS
    if (key < best_nis) best_nis = key, best = s;
  }
  return best;
}

void Tracker::undo(std::size_t k) {
  PendingLink link = std::move(pending_[k]);
  pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(k));
  ++stats_.renumber_undone;
  // the old track gets back its state and its radar number
  Track& tr = slots_[link.slot];
  by_radar_.erase(link.new_number);
  tr = link.before;
  by_radar_[link.old_number] = link.slot;
  // the new number gets a track of its own, started from its first plot
  const Slot s = allocate();
  Track& nt = slots_[s];
  start(nt, link.first, link.first_plot);
  nt.numbered = true;
  nt.confirmed = true;
  nt.radar_number = link.new_number;
  if (by_output_.count(link.new_number) || link.new_number >= cfg_.own.first_own_number) {
    nt.number = allocate_own_number();
    nt.owner = NumberOwner::kRadreg;
  } else {
    nt.number = link.new_number;
    nt.owner = NumberOwner::kRadar;
  }
  by_radar_[link.new_number] = s;
  by_output_[nt.number] = s;
}

TrackUpdate Tracker::on_numbered(const RadarPlot& plot, const Measurement& m) {
  TrackUpdate u;
  // a provisional continuity is verified by the new number's next plots, undone by a plot out
  // of the gate or by the old number coming back
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    PendingLink& p = pending_[k];
    if (plot.track_number == p.old_number) {
      undo(k);
      break;
    }
    if (plot.track_number == p.new_number) {
      const Track& tr = slots_[p.slot];
      const ConvertedMeasurement c = convert_measurement(m.polar, m.noise);
      const bool same_address = plot.has_address && tr.has_address && plot.address == tr.address;
      if (m.time > tr.last_update &&
          gate_nis(tr, m, c, same_address ? cfg_.renumber.address_gate_nis : cfg_.renumber.gate_nis) < 0.0) {
        undo(k);
      } else if (++p.verified >= cfg_.renumber.verify_plots) {
        ++stats_.renumbered;
        pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(k));
      }
      break;
    }
  }
  auto it = by_radar_.find(plot.track_number);
  if (it == by_radar_.end()) {
    // a number never seen (or long forgotten) may be the radar renumbering a known aircraft
    const auto ret = retired_.find(plot.track_number);
    const bool returning = ret != retired_.end();
    if (returning) retired_.erase(ret);
    const Slot cont = returning ? kNone : continuity(plot, m);
    if (cont != kNone) {
      Track& tr = slots_[cont];
      if (m.time <= tr.filter.time()) return u;
      PendingLink link{cont, tr.radar_number, plot.track_number, tr, plot, m, 0};
      if (!update(tr, m, plot)) return u;
      // a number that is itself still provisional, renumbered again: the earlier link stands
      for (std::size_t k = 0; k < pending_.size(); ++k)
        if (pending_[k].slot == cont) {
          ++stats_.renumbered;
          pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(k));
          break;
        }
      pending_.push_back(std::move(link));
      by_radar_.erase(tr.radar_number);
      tr.radar_number = plot.track_number;
      by_radar_[plot.track_number] = cont;

      u.outcome = TrackOutcome::kRenumbered;
      u.track = &tr;
      return u;
    }
    if (confirmed_count() >= cfg_.max_tracks) {
      ++stats_.track_capped;
      u.outcome = TrackOutcome::kCapped;
      return u;
    }
    const Slot s = allocate();
    Track& tr = slots_[s];
    start(tr, m, plot);
    tr.numbered = true;
    tr.confirmed = true;
    tr.radar_number = plot.track_number;
    // the radar's number, unless another live output track holds it (a renumbered chain, or a
    // number in radreg's own range): then one of radreg's
    if (by_output_.count(plot.track_number) || plot.track_number >= cfg_.own.first_own_number) {
      tr.number = allocate_own_number();
      tr.owner = NumberOwner::kRadreg;
    } else {
      tr.number = plot.track_number;
      tr.owner = NumberOwner::kRadar;
    }
    by_radar_[plot.track_number] = s;
    by_output_[tr.number] = s;
    u.outcome = TrackOutcome::kStarted;
    u.track = &tr;
    return u;
  }
  Track& tr = slots_[it->second];
  // a track more than two scans ahead of its own radar's next plot was set there by a plot with
  // a future time stamp (forged or broken): start it again from this plot rather than refuse
  // every honest plot until the wall clock catches up (a plot two scans late is not a radar's)
  const bool from_the_future = tr.filter.initialized() && tr.filter.time() - m.time > 2.0 * cfg_.scan_period_s;
  if (from_the_future) ++stats_.time_resets;
  if (!from_the_future && tr.filter.initialized() && m.time <= tr.filter.time()) return u;  // kOutOfOrder
  if (from_the_future || timeout_.deletes(tr.last_update, m.time)) {
    const TrackNumber number = tr.number;
    const NumberOwner owner = tr.owner;
    start(tr, m, plot);
    tr.number = number;
    tr.owner = owner;
    u.outcome = TrackOutcome::kStarted;
  } else if (update(tr, m, plot)) {
    u.outcome = TrackOutcome::kUpdated;
  } else {
    return u;  // kOutOfOrder
  }
  u.track = &tr;
  return u;
}

TrackUpdate Tracker::on_own(const RadarPlot& plot, const Measurement& m) {
  TrackUpdate u;
  const ConvertedMeasurement c = convert_measurement(m.polar, m.noise);
  const double open_after = cfg_.scan_period_s * cfg_.own.duplicate_fraction;
  const double gate = cfg_.own.gate_nis;
  Slot best_conf = kNone, best_tent = kNone;
  double nis_conf = std::numeric_limits<double>::infinity(), nis_tent = nis_conf;
  bool gated_recent = false;
  gated_confirmed_.clear();
  for (Slot s : active_) {
    const Track& tr = slots_[s];
    if (tr.numbered) continue;
    if (plot.has_address && tr.has_address && plot.address != tr.address) continue;
    const double nis = gate_nis(tr, m, c, gate);
    if (nis < 0.0) continue;
    if (tr.confirmed) gated_confirmed_.push_back(s);
    if (m.time - tr.last_update < open_after) {
      gated_recent = true;
      continue;
    }
    // the same Mode S address wins over a smaller NIS
    const double key = (plot.has_address && tr.has_address) ? nis - 1e6 : nis;
    if (tr.confirmed) {
      if (key < nis_conf) nis_conf = key, best_conf = s;
    } else if (key < nis_tent) {
      nis_tent = key, best_tent = s;
    }
  }
  if (gated_confirmed_.size() >= 2) {
    // a plot two confirmed tracks could take (a crossing, close traffic): from here the tracks
    // may have swapped aircraft — whatever the assignment, their associations start afresh
    ++stats_.identity_doubts;
    for (Slot s : gated_confirmed_) {
      Track& tr = slots_[s];
      tr.identity_doubt = m.time;
      doubts_.emplace_back(tr.number, m.time);
    }
  }
  Slot chosen = best_conf != kNone ? best_conf : best_tent;
  bool manoeuvre = false;
  if (best_conf == kNone && !gated_recent) {
    // the manoeuvre gate: a confirmed track not hit this scan, with far more process noise
    const double qm = cfg_.own.manoeuvre_q;
    double best = std::numeric_limits<double>::infinity();
    Slot found = kNone;
    for (Slot s : active_) {
      const Track& tr = slots_[s];
      if (tr.numbered || !tr.confirmed || m.time - tr.last_update < open_after || m.time < tr.gate.time()) continue;
      if (plot.has_address && tr.has_address && plot.address != tr.address) continue;
      if (!may_gate(tr.gate, m.time, c.z, c.R.trace() + 3.0 * qm * std::pow(m.time - tr.gate.time(), 3) / 3.0, gate)) continue;
      const double nis = tr.gate.nis_with_extra_noise(m.time, m.polar, m.noise, qm, 0.1 * qm);
      if (nis >= 0.0 && nis <= gate && nis < best) best = nis, found = s;
    }
    if (found != kNone) {
      chosen = found;
      manoeuvre = true;
      ++stats_.manoeuvre_gated;
      // outside every normal gate: a manoeuvre, or another aircraft where this one's plots end
      // (a track that jumps to a new aircraft would carry the old one's association)
      Track& tr = slots_[found];
      if (!(plot.has_address && tr.has_address)) {  // (the same address: the same aircraft)
        tr.identity_doubt = m.time;
        doubts_.emplace_back(tr.number, m.time);
      }
    }
  }
  if (chosen == kNone) {
    if (gated_recent) {
      ++stats_.duplicates;
      u.outcome = TrackOutcome::kDuplicate;
      return u;
    }
    if (tentative_ >= cfg_.own.max_tentative) {
      ++stats_.capped;
      u.outcome = TrackOutcome::kCapped;
      return u;
    }
    const Slot s = allocate();
    Track& tr = slots_[s];
    start(tr, m, plot);
    tr.numbered = false;
    tr.confirmed = false;
    tr.owner = NumberOwner::kRadreg;
    tr.number = 0;
    ++tentative_;
    ++stats_.tentative_started;
    u.outcome = TrackOutcome::kTentative;
    u.track = &tr;
    return u;
  }
  Track& tr = slots_[chosen];
  if (manoeuvre) {
    const double dt = m.time - tr.gate.time();
    tr.gate.predict(m.time);
    tr.gate.add_process_noise(dt, cfg_.own.manoeuvre_q, 0.1 * cfg_.own.manoeuvre_q);
  }
  if (!update(tr, m, plot)) return u;  // kOutOfOrder
  u.track = &tr;
  if (tr.confirmed) {
    u.outcome = TrackOutcome::kUpdated;
    return u;
  }
  u.outcome = TrackOutcome::kTentative;
  if (initiator_.confirms(tr.hits)) {
    // an aircraft, not clutter that happened to line up: its speed is plausible
    if (tr.gate.velocity().head<2>().norm() > cfg_.own.max_speed_mps) return u;
    if (confirmed_count() >= cfg_.max_tracks) {  // stays tentative (and may fail) while the bound bites
      ++stats_.track_capped;
      return u;
    }
    tr.confirmed = true;
    tr.number = allocate_own_number();
    by_output_[tr.number] = chosen;
    --tentative_;
    ++stats_.confirmed;
    u.outcome = TrackOutcome::kConfirmed;
  }
  return u;
}

TrackUpdate Tracker::on_plot(const RadarPlot& plot, const Measurement& m) {
  advance(m.time);
  const bool numbered =
      plot.has_track_number && (cfg_.numbering == NumberingPolicy::kRadar || cfg_.numbering == NumberingPolicy::kAuto);
  return numbered ? on_numbered(plot, m) : on_own(plot, m);
}

const Track* Tracker::find(TrackNumber number) const {
  const auto it = by_output_.find(number);
  return it == by_output_.end() ? nullptr : &slots_[it->second];
}

}  // namespace radreg
