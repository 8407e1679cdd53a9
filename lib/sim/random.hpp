// Deterministic random numbers for the simulator: the same seed gives the same stream, bit for
// bit, on every platform (the standard library's distributions are implementation-defined).
#pragma once

#include <cstdint>
#include <string_view>

namespace radreg {

/// xoshiro256** seeded through splitmix64, with Box-Muller normals.
class Rng {
 public:
  /// A stream for one purpose: streams with different `purpose` strings are independent, so
  /// adding a new use of randomness never changes the draws of the others.
  Rng(std::uint64_t seed, std::string_view purpose);

  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal N(0, 1).
  double normal();
  double normal(double sigma) { return sigma * normal(); }
  /// Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
  bool have_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace radreg
