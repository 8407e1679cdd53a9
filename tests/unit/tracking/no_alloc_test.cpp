// The per-plot path of the filters allocates nothing on the heap: operator new is replaced in this
// test executable by a counting version (alloc_counter.cpp, test-only global state).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "test_util.hpp"
#include "tracking/alpha_beta.hpp"
#include "tracking/ema_imm.hpp"
#include "tracking/imm.hpp"
#include "tracking/kalman.hpp"

namespace radreg {
namespace test {
long allocation_count();
}
namespace {

template <class Filter>
long allocations_during_updates(Filter& f) {
  const MeasurementNoise noise{40.0, 0.1, 0.15};
  State6 x0;
  x0 << -40e3, 80e3, 8000.0, 200.0, 0.0, 0.0;
  const auto truth = test::fly(x0, {{60.0, 0.0}, {60.0, 3.0}, {60.0, 0.0}, {60.0, -4.5}}, 4.0);
  std::mt19937_64 rng(1);
  std::vector<Polar> z;
  z.reserve(truth.size());
  for (const State6& s : truth) z.push_back(test::measure(s.head<3>(), noise, rng));
  f.init(0.0, z[0], noise);
  const long before = test::allocation_count();
  double sum = 0.0;
  for (std::size_t k = 1; k < z.size(); ++k) sum += f.update(4.0 * k, z[k], noise);
  const long after = test::allocation_count();
  EXPECT_GT(sum, 0.0);
  return after - before;
}

TEST(NoAllocation, FilterUpdates) {
  CvFilter cv;
  EXPECT_EQ(allocations_during_updates(cv), 0);
  ImmFilter imm;
  EXPECT_EQ(allocations_during_updates(imm), 0);
  EmaImmFilter ema;
  EXPECT_EQ(allocations_during_updates(ema), 0);
  EXPECT_GT(ema.switch_count(), 0);  // the structure did adapt along the way
  // The counter works at all.
  const long before = test::allocation_count();
  auto* v = new std::vector<int>(100);
  EXPECT_GT(test::allocation_count(), before);
  delete v;
}

}  // namespace
}  // namespace radreg
