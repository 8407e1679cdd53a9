#include "data_clock.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace radreg {

double DataClock::Source::median() const {
  std::array<double, kPerSource> s = times;
  for (std::size_t i = 1; i < n; ++i)  // insertion sort of at most kPerSource values
    for (std::size_t j = i; j > 0 && s[j] < s[j - 1]; --j) std::swap(s[j], s[j - 1]);
  return s[(n - 1) / 2];
}

bool DataClock::ready() const {
  std::lock_guard lk(mu_);
  return ready_;
}

double DataClock::now() const {
  std::lock_guard lk(mu_);
  return clock_;
}

std::size_t DataClock::sources() const {
  std::lock_guard lk(mu_);
  return sources_.size();
}

void DataClock::note(std::uint64_t source, double t) {
  if (!std::isfinite(t)) return;
  std::lock_guard lk(mu_);
  auto [it, fresh] = sources_.try_emplace(source);
  Source& s = it->second;
  s.times[s.next] = t;
  s.next = (s.next + 1) % kPerSource;
  s.n = std::min(s.n + 1, kPerSource);
  s.last_seq = ++seq_;
  // the median over sources costs O(sources): taken every sources/8 samples (when the sources
  // speak in turn, a fraction of a second of lag), at every sample while there are few
  if (fresh || ++since_refresh_ >= std::max<std::size_t>(1, sources_.size() / 8)) refresh_locked();
}

void DataClock::refresh_locked() {
  since_refresh_ = 0;
  const std::uint64_t silent_after = std::max<std::uint64_t>(256, 4 * sources_.size());
  std::erase_if(sources_, [&](const auto& e) { return seq_ - e.second.last_seq > 4 * silent_after; });
  while (sources_.size() > cfg_.max_sources) {
    auto quietest = std::min_element(sources_.begin(), sources_.end(),
                                     [](const auto& a, const auto& b) { return a.second.last_seq < b.second.last_seq; });
    sources_.erase(quietest);
  }
  scratch_.clear();
  for (const auto& [k, s] : sources_)
    if (seq_ - s.last_seq <= silent_after) scratch_.push_back(s.median());
  if (scratch_.empty()) return;
  const auto mid = scratch_.begin() + static_cast<std::ptrdiff_t>((scratch_.size() - 1) / 2);
  std::nth_element(scratch_.begin(), mid, scratch_.end());
  clock_ = *mid;
  ready_ = true;
}

}  // namespace radreg
