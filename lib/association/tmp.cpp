#include "association/tmp.hpp"

#include <algorithm>

namespace radreg {

Vote vote(const Eigen::Vector3d& radar_enu_m, std::vector<AdsbPoint>& gated,
          const ClusterConfig& config) {
  Vote v;
  if (gated.empty()) return v;
  const Icao24 first = gated.front().icao24;
  if (std::all_of(gated.begin(), gated.end(), [&](const AdsbPoint& a) { return a.icao24 == first; })) {
    v.flights_in_gate = 1;  // one cluster holds every point: pure by construction
    v.kind = VoteKind::kVote;
    v.icao24 = first;
    return v;
  }
  std::sort(gated.begin(), gated.end(), [](const AdsbPoint& a, const AdsbPoint& b) {
    if (a.icao24 != b.icao24) return a.icao24 < b.icao24;
    if (a.time != b.time) return a.time < b.time;
    return std::lexicographical_compare(a.enu_m.data(), a.enu_m.data() + 3, b.enu_m.data(),
                                        b.enu_m.data() + 3);
  });
  int k = 1;
  for (std::size_t i = 1; i < gated.size(); ++i) k += gated[i].icao24 != gated[i - 1].icao24;
  v.flights_in_gate = k;
  const auto n = static_cast<Eigen::Index>(gated.size());
  Eigen::Matrix3Xd pts(3, n + 1);
  const Eigen::Vector3d w(1.0, 1.0, config.vertical_weight);
  pts.col(0) = radar_enu_m.cwiseProduct(w);
  for (Eigen::Index i = 0; i < n; ++i) {
    pts.col(i + 1) = gated[static_cast<std::size_t>(i)].enu_m.cwiseProduct(w);
  }
  const KMedoidsResult r = kmedoids(pts, k, config.kmedoids);
  const int mine = r.labels[0];
  bool found = false;
  Icao24 flight = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (r.labels[static_cast<std::size_t>(i + 1)] != mine) continue;
    const Icao24 f = gated[static_cast<std::size_t>(i)].icao24;
    if (!found) {
      found = true;
      flight = f;
    } else if (f != flight) {
      v.kind = VoteKind::kAmbiguous;
      return v;
    }
  }
  if (found) {
    v.kind = VoteKind::kVote;
    v.icao24 = flight;
  }
  return v;
}

TrackMatchWindow::TrackMatchWindow(const TmpConfig& config) : config_(config) {}

void TrackMatchWindow::pop_oldest() {
  const Entry& e = ring_[head_];
  switch (e.kind) {
    case VoteKind::kVote: {
      auto it = std::find_if(counts_.begin(), counts_.end(),
                             [&](const auto& c) { return c.first == e.icao24; });
      if (it != counts_.end() && --it->second == 0) counts_.erase(it);
      --total_votes_;
      break;
    }
    case VoteKind::kAmbiguous: --ambiguous_; break;
    case VoteKind::kNoCandidate: --no_candidate_; break;
  }
  head_ = (head_ + 1) % ring_.size();
  --size_;
}

void TrackMatchWindow::add(Time t, const Vote& v) {
  if (ring_.empty()) ring_.resize(std::max<std::size_t>(config_.max_plots, 1));
  newest_ = std::max(newest_, t);
  while (size_ > 0 && ring_[head_].t <= newest_ - config_.window_s) pop_oldest();
  if (size_ == ring_.size()) pop_oldest();
  ring_[(head_ + size_) % ring_.size()] = {t, v.kind, v.icao24};
  ++size_;
  switch (v.kind) {
    case VoteKind::kVote: {
      auto it = std::find_if(counts_.begin(), counts_.end(),
                             [&](const auto& c) { return c.first == v.icao24; });
      if (it == counts_.end()) {
        counts_.emplace_back(v.icao24, 1);
      } else {
        ++it->second;
      }
      ++total_votes_;
      break;
    }
    case VoteKind::kAmbiguous: ++ambiguous_; break;
    case VoteKind::kNoCandidate: ++no_candidate_; break;
  }
}

int TrackMatchWindow::denominator() const {
  switch (config_.denominator) {
    case TmpDenominator::kVotes: return total_votes_;
    case TmpDenominator::kVotesAndNoCandidate: return total_votes_ + no_candidate_;
    case TmpDenominator::kAllPlots: return static_cast<int>(size_);
  }
  return static_cast<int>(size_);
}

int TrackMatchWindow::votes(Icao24 icao24) const {
  for (const auto& [f, n] : counts_) {
    if (f == icao24) return n;
  }
  return 0;
}

double TrackMatchWindow::tmp(Icao24 icao24) const {
  const int d = denominator();
  return d > 0 ? static_cast<double>(votes(icao24)) / d : 0.0;
}

bool TrackMatchWindow::reaches_threshold(Icao24 icao24) const {
  const int v = votes(icao24), d = denominator();
  if (d <= 0) return false;
  return static_cast<double>(v) >= config_.threshold * d - 1e-9 * d;
}

bool TrackMatchWindow::meets(Icao24 icao24) const {
  return votes(icao24) >= config_.min_votes && reaches_threshold(icao24);
}

std::optional<TrackMatchWindow::Best> TrackMatchWindow::best(std::optional<Icao24> prefer) const {
  if (counts_.empty()) return std::nullopt;
  const std::pair<Icao24, int>* b = nullptr;
  for (const auto& c : counts_) {
    if (!b || c.second > b->second) {
      b = &c;
    } else if (c.second == b->second) {
      const bool c_pref = prefer && c.first == *prefer, b_pref = prefer && b->first == *prefer;
      if (c_pref || (!b_pref && c.first < b->first)) b = &c;
    }
  }
  return Best{b->first, b->second, tmp(b->first)};
}

}  // namespace radreg
