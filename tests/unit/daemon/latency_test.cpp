// The hot path's lock-free latency histogram: quantiles within one bin, reset on take, threads.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "latency.hpp"

using radreg::LatencyHistogram;

TEST(LatencyHistogram, QuantilesAreWithinOneBinOfTheExactOnes) {
  LatencyHistogram h;
  std::mt19937 rng(7);
  std::lognormal_distribution<double> d(std::log(150.0), 0.6);
  std::vector<double> v(20000);
  for (auto& x : v) h.add(x = d(rng));
  std::sort(v.begin(), v.end());
  const auto q = h.take();
  const double bin = std::pow(10.0, 1.0 / LatencyHistogram::kBinsPerDecade);  // ratio of one bin
  const double p50 = v[v.size() / 2 - 1], p99 = v[v.size() * 99 / 100 - 1];
  EXPECT_GE(q[0], p50);
  EXPECT_LE(q[0], p50 * bin * 1.0001);
  EXPECT_GE(q[1], p99);
  EXPECT_LE(q[1], p99 * bin * 1.0001);
  EXPECT_DOUBLE_EQ(q[2], v.back());
}

TEST(LatencyHistogram, TakeResetsAndExtremesLandInTheEndBins) {
  LatencyHistogram h;
  EXPECT_EQ(h.take(), (std::array<double, 3>{0, 0, 0}));
  h.add(0.2);
  EXPECT_EQ(LatencyHistogram::bin_of(0.2), 0);
  EXPECT_EQ(LatencyHistogram::bin_of(std::nan("")), 0);
  EXPECT_EQ(LatencyHistogram::bin_of(1e12), LatencyHistogram::kBins - 1);
  const auto q = h.take();
  EXPECT_DOUBLE_EQ(q[0], 0.2);  // capped at the max
  EXPECT_DOUBLE_EQ(q[2], 0.2);
  EXPECT_EQ(h.take()[2], 0.0);
  h.add(5e7);  // 50 s: beyond the last bin, still counted and the max exact
  const auto big = h.take();
  EXPECT_DOUBLE_EQ(big[2], 5e7);
  EXPECT_NEAR(big[0], LatencyHistogram::upper_edge(LatencyHistogram::kBins - 1), 1.0);
}

TEST(LatencyHistogram, CountsEverySampleFromSeveralThreads) {
  LatencyHistogram h;
  std::vector<std::thread> ts;
  for (int k = 0; k < 4; ++k)
    ts.emplace_back([&h, k] {
      for (int i = 0; i < 10000; ++i) h.add(k < 2 ? 100.0 : 1000.0);
    });
  for (auto& t : ts) t.join();
  const auto q = h.take();
  // half the samples at 100 us: the median is in 100's bin, p99 in 1000's
  EXPECT_NEAR(q[0], 100.0, 3.0);
  EXPECT_NEAR(q[1], 1000.0, 30.0);
  EXPECT_DOUBLE_EQ(q[2], 1000.0);
}
