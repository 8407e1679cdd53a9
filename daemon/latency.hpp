// Hot-path latency of one status period (plot received -> FilteredTrack written), in
// microseconds: a log-spaced histogram of relaxed atomic counters, so that recording takes no lock
// and allocates nothing; quantiles are read to within one bin (2.9 %).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace radreg {

class LatencyHistogram {
 public:
  static constexpr double kMinUs = 1.0;         ///< the first bin holds everything below
  static constexpr int kBinsPerDecade = 80;
  static constexpr int kDecades = 7;            ///< up to 10 s; the last bin holds everything above
  static constexpr int kBins = kBinsPerDecade * kDecades;

  /// Records one latency (any thread, lock-free).
  void add(double us);
  /// p50, p99 and max of the samples since the last call, then resets; zeros if none. The
  /// quantiles are the upper edges of their bins (at most the max); the max is exact.
  std::array<double, 3> take();

  /// The bin of a latency and a bin's upper edge (exposed for tests).
  static int bin_of(double us);
  static double upper_edge(int bin);

 private:
  std::array<std::atomic<std::uint32_t>, kBins> bins_{};
  std::atomic<double> max_{0.0};
};

}  // namespace radreg
