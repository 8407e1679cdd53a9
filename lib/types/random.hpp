// Deterministic random numbers for every randomised part of radreg (the simulator, RANSAC samples,
// the genetic algorithm). Self-contained (xoshiro256** seeded through splitmix64, Box–Muller
// normals) so that a fixed seed gives bit-identical results with every standard library, unlike
// the implementation-defined std:: distributions. A value type: no global state.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace radreg {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (auto& s : s_) s = splitmix64(z);
  }
  /// A stream for one purpose: streams with different `purpose` strings are independent, so
  /// adding a new use of randomness never changes the draws of the others.
  Rng(std::uint64_t seed, std::string_view purpose) : Rng(seed ^ fnv1a(purpose)) {}

  /// Uniform 64-bit integer.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n), n > 0 (rejection sampling, exactly uniform).
  std::size_t index(std::size_t n) {
    const auto range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    std::uint64_t x = next();
    while (x >= limit) x = next();
    return static_cast<std::size_t>(x % range);
  }

  /// Standard normal (Box–Muller; the second value of each pair is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double rad = std::sqrt(-2.0 * std::log(u1));
    spare_ = rad * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return rad * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

  /// Exponential with the given mean (> 0): −mean · ln(1 − u), u uniform in [0, 1).
  double exponential(double mean) { return -mean * std::log1p(-uniform()); }

  /// Poisson with the given mean (>= 0). Knuth's product of uniforms on pieces of mean <= 16
  /// (a sum of independent Poisson counts is Poisson with the summed mean), so e^−mean never
  /// underflows. Cost grows with the mean.
  std::uint64_t poisson(double mean) {
    std::uint64_t n = 0;
    while (mean > 0.0) {
      const double m = mean < 16.0 ? mean : 16.0;
      mean -= m;
      const double limit = std::exp(-m);
      for (double p = uniform(); p > limit; p *= uniform()) ++n;
    }
    return n;
  }

 private:
  static std::uint64_t fnv1a(std::string_view s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    return h;
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& z) {
    z += 0x9e3779b97f4a7c15ULL;
    std::uint64_t x = z;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }

  std::uint64_t s_[4] = {};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace radreg
