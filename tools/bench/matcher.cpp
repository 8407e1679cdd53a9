#include "matcher.hpp"

#include <algorithm>
#include <cmath>

#include "stats.hpp"

namespace radreg::bench {

void Matcher::reset(const Traffic* traffic) {
  std::lock_guard lk(mu_);
  traffic_ = traffic;
  rings_.assign(static_cast<std::size_t>(traffic->config().tracks), {});
  heads_.assign(rings_.size(), 0);
  lat_us_.clear();
  in_us_.clear();
  matched_ = unmatched_ = 0;
}

std::size_t Matcher::sent(const RadarPlot& p) {
  std::lock_guard lk(mu_);
  const auto s = static_cast<std::size_t>(traffic_->slot_of_track(p.track_number));
  const std::size_t seq = lat_us_.size();
  lat_us_.push_back(NAN);
  in_us_.push_back(NAN);
  rings_[s][heads_[s]] = Sent{p.track_number, p.time, now_ns(), wall_now(), seq, false};
  heads_[s] = (heads_[s] + 1) % kRing;
  return seq;
}

void Matcher::detach() {
  std::lock_guard lk(mu_);
  traffic_ = nullptr;
}

void Matcher::received(const msg::FilteredTrack& m, std::int64_t recv_ns) {
  std::lock_guard lk(mu_);
  if (!traffic_) return;
  const auto s = static_cast<std::size_t>(traffic_->slot_of_track(m.track_number()));
  if (s >= rings_.size()) return;
  Sent* best = nullptr;
  for (auto& e : rings_[s]) {
    if (e.matched || e.tn != m.track_number() || std::abs(e.time - m.time_unix_s()) > 1.0) continue;
    if (!best || std::abs(e.time - m.time_unix_s()) < std::abs(best->time - m.time_unix_s())) best = &e;
  }
  if (!best) {
    ++unmatched_;
    return;
  }
  best->matched = true;
  lat_us_[best->seq] = static_cast<float>(static_cast<double>(recv_ns - best->send_ns) / 1e3);
  in_us_[best->seq] = static_cast<float>((m.plot_received_unix_s() - best->send_wall) * 1e6);
  ++matched_;
}

std::size_t Matcher::matched() {
  std::lock_guard lk(mu_);
  return matched_;
}
std::size_t Matcher::unmatched() {
  std::lock_guard lk(mu_);
  return unmatched_;
}
std::size_t Matcher::size() {
  std::lock_guard lk(mu_);
  return lat_us_.size();
}

void Matcher::latencies(std::size_t from, std::size_t to, std::vector<float>& total, std::vector<float>& in) {
  std::lock_guard lk(mu_);
  to = std::min(to, lat_us_.size());
  total.assign(lat_us_.begin() + static_cast<std::ptrdiff_t>(from), lat_us_.begin() + static_cast<std::ptrdiff_t>(to));
  in.assign(in_us_.begin() + static_cast<std::ptrdiff_t>(from), in_us_.begin() + static_cast<std::ptrdiff_t>(to));
}

}  // namespace radreg::bench
