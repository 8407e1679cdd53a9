#include "errormodel/robust.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace radreg {
namespace {

std::vector<double> finite_sorted(std::span<const double> x) {
  std::vector<double> v;
  v.reserve(x.size());
  for (double d : x) {
    if (std::isfinite(d)) v.push_back(d);
  }
  std::sort(v.begin(), v.end());
  return v;
}

// Quantile q of sorted v by linear interpolation between order statistics (type 7).
double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  const double f = pos - static_cast<double>(i);
  return v[i] + f * (v[i + 1] - v[i]);
}

constexpr double kTruncated3 = 0.986581;           // sd of N(0,1) truncated to [-3, 3]

}  // namespace

double median(std::span<const double> x) { return quantile_sorted(finite_sorted(x), 0.5); }

double mad_sigma(std::span<const double> x) { return robust_summary(x).mad_sigma; }

double median_inplace(std::vector<double>& v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double d) { return !std::isfinite(d); }), v.end());
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double hi = *mid;
  const double lo = *std::max_element(v.begin(), mid);
  return 0.5 * (lo + hi);
}

double mad_sigma(std::span<const double> x, std::vector<double>& s) {
  s.assign(x.begin(), x.end());
  const double med = median_inplace(s);
  if (s.empty()) return 0.0;
  for (double& v : s) v = std::abs(v - med);
  return kMadToSigma * median_inplace(s);
}

RobustSummary robust_summary(std::span<const double> x) {
  RobustSummary s;
  const std::vector<double> v = finite_sorted(x);
  s.n = v.size();
  if (v.empty()) return s;
  s.median = quantile_sorted(v, 0.5);
  s.q25 = quantile_sorted(v, 0.25);
  s.q75 = quantile_sorted(v, 0.75);
  std::vector<double> dev(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) dev[i] = std::abs(v[i] - s.median);
  std::sort(dev.begin(), dev.end());
  s.mad = quantile_sorted(dev, 0.5);
  s.mad_sigma = kMadToSigma * s.mad;

  double sum = 0.0;
  for (double d : v) sum += d;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double d : v) ss += (d - s.mean) * (d - s.mean);
  s.stddev = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;

  const double lim = 3.0 * s.mad_sigma;
  double cs = 0.0;
  std::size_t cn = 0;
  for (double d : v) {
    if (std::abs(d - s.median) <= lim) {
      cs += d;
      ++cn;
    }
  }
  s.clipped_n = cn;
  s.clipped_mean = cn ? cs / static_cast<double>(cn) : s.median;
  double css = 0.0;
  for (double d : v) {
    if (std::abs(d - s.median) <= lim) css += (d - s.clipped_mean) * (d - s.clipped_mean);
  }
  s.clipped_sigma = cn > 1 ? std::sqrt(css / static_cast<double>(cn - 1)) / kTruncated3 : 0.0;
  return s;
}

double clipped_sigma_about(std::span<const double> x, double centre, int iterations) {
  std::vector<double> d;
  d.reserve(x.size());
  for (const double v : x)
    if (std::isfinite(v)) d.push_back(std::abs(v - centre));
  if (d.empty()) return 0.0;
  double sigma = kMadToSigma * median_inplace(d);
  for (int it = 0; it < iterations && sigma > 0.0; ++it) {
    const double lim = 3.0 * sigma;
    double ss = 0.0;
    std::size_t n = 0;
    for (const double a : d)
      if (a <= lim) ss += a * a, ++n;
    if (n < 2) break;
    sigma = std::sqrt(ss / static_cast<double>(n)) / kTruncated3;
  }
  return sigma;
}

}  // namespace radreg
