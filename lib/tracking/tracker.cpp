#include "tracking/tracker.hpp"

namespace radreg {

Tracker::Tracker(const TrackerConfig& cfg)
    : cfg_(cfg), deleter_(cfg.track_timeout_s), initiator_(deleter_) {}

TrackUpdate Tracker::on_numbered(TrackNumber number, const Measurement& m) {
  auto it = tracks_.find(number);
  if (it == tracks_.end()) it = tracks_.emplace(number, Track{number, TrackFilter(cfg_.filter), 0.0}).first;
  Track& tr = it->second;
  TrackUpdate u;
  if (tr.filter.initialized() && m.time <= tr.filter.time()) return u;  // kOutOfOrder
  if (initiator_.starts(tr.filter.initialized(), tr.last_update, m.time)) {
    tr.filter = TrackFilter(cfg_.filter);
    tr.filter.init(m);
    u.outcome = TrackOutcome::kStarted;
  } else if (tr.filter.update(m)) {
    u.outcome = TrackOutcome::kUpdated;
  } else {
    return u;  // kOutOfOrder
  }
  tr.last_update = m.time;
  sweep(m.time);
  u.track = &tracks_.at(number);
  return u;
}

void Tracker::sweep(Time now) {
  if (now - last_sweep_ <= deleter_.timeout_s()) return;
  for (auto t = tracks_.begin(); t != tracks_.end();) {
    if (deleter_.deletes(t->second.last_update, now)) {
      deleted_.push_back(t->first);
      t = tracks_.erase(t);
    } else {
      ++t;
    }
  }
  last_sweep_ = now;
}

const Track* Tracker::find(TrackNumber number) const {
  const auto it = tracks_.find(number);
  return it == tracks_.end() ? nullptr : &it->second;
}

std::vector<TrackNumber> Tracker::take_deleted() {
  std::vector<TrackNumber> out;
  out.swap(deleted_);
  return out;
}

}  // namespace radreg
