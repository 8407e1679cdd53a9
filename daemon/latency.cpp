#include "latency.hpp"

#include <algorithm>
#include <cmath>

namespace radreg {

int LatencyHistogram::bin_of(double us) {
  if (!(us > kMinUs)) return 0;  // also NaN
  const int b = static_cast<int>(std::log10(us / kMinUs) * kBinsPerDecade);
  return b >= kBins ? kBins - 1 : b;
}

double LatencyHistogram::upper_edge(int bin) {
  return kMinUs * std::pow(10.0, static_cast<double>(bin + 1) / kBinsPerDecade);
}

void LatencyHistogram::add(double us) {
  bins_[static_cast<std::size_t>(bin_of(us))].fetch_add(1, std::memory_order_relaxed);
  double m = max_.load(std::memory_order_relaxed);
  while (us > m && !max_.compare_exchange_weak(m, us, std::memory_order_relaxed)) {
  }
}

std::array<double, 3> LatencyHistogram::take() {
  std::array<std::uint32_t, kBins> n{};
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n.size(); ++i) total += n[i] = bins_[i].exchange(0, std::memory_order_relaxed);
  const double mx = max_.exchange(0.0, std::memory_order_relaxed);
  if (total == 0) return {0.0, 0.0, 0.0};
  auto quantile = [&](double q) {
    // the smallest bin whose cumulative count reaches q of the total
    const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total)));
    std::uint64_t c = 0;
    for (int i = 0; i < kBins; ++i) {
      c += n[static_cast<std::size_t>(i)];
      if (c >= need && c > 0) return upper_edge(i);
    }
    return upper_edge(kBins - 1);
  };
  // a bin's upper edge may lie above the largest sample in it
  return {std::min(quantile(0.5), mx), std::min(quantile(0.99), mx), mx};
}

}  // namespace radreg
