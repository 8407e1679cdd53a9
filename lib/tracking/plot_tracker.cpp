#include "tracking/plot_tracker.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace radreg {
namespace {
// Cheap, exact pre-gate: NIS = νᵀS⁻¹ν ≥ |ν|²/λ_max(S) ≥ |ν|²/trace(S), so a track with
// |ν|² > gate·trace(S) cannot pass the gate. trace(S) of the CV prediction over dt:
// trace(P_pp + dt(P_pv + P_vp) + dt² P_vv + Q_pp) + trace(R).
bool may_gate(const CvFilter& f, Time t, const Vec3& z, double trace_r, double gate) {
  const double dt = t - f.time();
  const State6& x = f.state();
  const Cov6& p = f.covariance();
  const Vec3 nu = z - (x.head<3>() + dt * x.tail<3>());
  const CvConfig& c = f.config();
  const double dt3 = dt * dt * dt / 3.0;
  const double tr = p.topLeftCorner<3, 3>().trace() + 2.0 * dt * p.topRightCorner<3, 3>().trace() +
                    dt * dt * p.bottomRightCorner<3, 3>().trace() +
                    (2.0 * c.q_horizontal + c.q_vertical) * dt3 + trace_r;
  return nu.squaredNorm() <= gate * tr;
}
}  // namespace

PlotTracker::PlotTracker(const PlotTrackerConfig& cfg)
    : cfg_(cfg), initiator_(cfg.confirm), deleter_(cfg.deleter) {
  if (!(cfg_.scan_period_s > 0.0)) throw std::invalid_argument("PlotTracker: scan_period_s > 0");
  if (!(cfg_.miss_slack >= 0.0)) throw std::invalid_argument("PlotTracker: miss_slack >= 0");
  if (!(cfg_.gate_nis > 0.0)) throw std::invalid_argument("PlotTracker: gate_nis > 0");
  next_number_ = cfg_.first_track_number == 0 ? 1 : cfg_.first_track_number;
}

void PlotTracker::advance(Time t) {
  for (ManagedTrack& tr : tracks_) {
    while (t > tr.deadline) {
      tr.history.record(false);
      tr.deadline += cfg_.scan_period_s;
    }
  }
  auto doomed = [&](const ManagedTrack& tr) {
    if (tr.status == TrackStatus::kTentative) return initiator_.fails(tr.history);
    // The deleter judges the covariance the track would have now.
    Cov6 p = tr.filter.covariance();
    if (cfg_.deleter.max_position_sigma_m > 0.0 && t > tr.filter.time()) {
      CvFilter f = tr.filter;
      f.predict(t);
      p = f.covariance();
    }
    return deleter_.deletes(tr.history, p);
  };
  for (const ManagedTrack& tr : tracks_)
    if (tr.status == TrackStatus::kConfirmed && doomed(tr)) deleted_.push_back(tr.number);
  std::erase_if(tracks_, doomed);
}

PlotResult PlotTracker::process(Time t, const Polar& z, const MeasurementNoise& noise) {
  advance(t);
  const double open_after = cfg_.scan_period_s * cfg_.duplicate_fraction;
  int best_conf = -1, best_tent = -1;
  double nis_conf = std::numeric_limits<double>::infinity(), nis_tent = nis_conf;
  bool gated_recent = false;
  const ConvertedMeasurement m = convert_measurement(z, noise);
  const double trace_r = m.R.trace();
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i) {
    const ManagedTrack& tr = tracks_[i];
    if (t < tr.filter.time()) continue;  // cannot update with an older plot
    if (!may_gate(tr.filter, t, m.z, trace_r, cfg_.gate_nis)) continue;
    const double nis = tr.filter.nis(t, z, noise);
    if (nis < 0.0 || nis > cfg_.gate_nis) continue;
    if (t - tr.last_hit < open_after) {
      gated_recent = true;
      continue;
    }
    if (tr.status == TrackStatus::kConfirmed) {
      if (nis < nis_conf) nis_conf = nis, best_conf = i;
    } else if (nis < nis_tent) {
      nis_tent = nis, best_tent = i;
    }
  }
  PlotResult res;
  const int chosen = best_conf >= 0 ? best_conf : best_tent;
  if (chosen < 0) {
    if (gated_recent) {
      res.kind = PlotResult::Kind::kDuplicate;
      return res;
    }
    ManagedTrack tr;
    tr.id = next_id_++;
    tr.filter = CvFilter(cfg_.filter);
    tr.filter.init(t, z, noise);
    tr.history.record(true);
    tr.first_hit = tr.last_hit = t;
    tr.deadline = t + cfg_.scan_period_s * (1.0 + cfg_.miss_slack);
    res.kind = PlotResult::Kind::kNewTrack;
    res.track_id = tr.id;
    // 1-of-N confirms on the first plot.
    if (initiator_.confirms(tr.history)) {
      tr.status = TrackStatus::kConfirmed;
      tr.number = allocate_number();
      res.number = tr.number;
      res.confirmed_now = true;
    }
    tracks_.push_back(tr);
    return res;
  }
  ManagedTrack& tr = tracks_[chosen];
  res.nis = tr.filter.update(t, z, noise);
  tr.history.record(true);
  tr.last_hit = t;
  tr.deadline = t + cfg_.scan_period_s * (1.0 + cfg_.miss_slack);
  res.track_id = tr.id;
  if (tr.status == TrackStatus::kConfirmed) {
    res.kind = PlotResult::Kind::kConfirmedTrack;
  } else {
    res.kind = PlotResult::Kind::kTentativeTrack;
    if (initiator_.confirms(tr.history)) {
      tr.status = TrackStatus::kConfirmed;
      tr.number = allocate_number();
      res.confirmed_now = true;
    }
  }
  res.number = tr.number;
  return res;
}

TrackNumber PlotTracker::allocate_number() {
  const TrackNumber n = next_number_;
  next_number_ = next_number_ == std::numeric_limits<TrackNumber>::max() ? 1 : next_number_ + 1;
  return n;
}

int PlotTracker::confirmed_count() const {
  return static_cast<int>(std::count_if(tracks_.begin(), tracks_.end(), [](const ManagedTrack& t) {
    return t.status == TrackStatus::kConfirmed;
  }));
}

int PlotTracker::tentative_count() const {
  return static_cast<int>(tracks_.size()) - confirmed_count();
}

const ManagedTrack* PlotTracker::find(TrackNumber number) const {
  for (const ManagedTrack& t : tracks_)
    if (t.status == TrackStatus::kConfirmed && t.number == number) return &t;
  return nullptr;
}

std::vector<TrackNumber> PlotTracker::take_deleted() {
  std::vector<TrackNumber> out;
  out.swap(deleted_);
  return out;
}

}  // namespace radreg
