#include "eval/error_model_report.hpp"

#include <algorithm>
#include <cmath>

namespace radreg {

namespace {

/// Linear interpolation between order statistics of sorted data, q in [0, 1].
double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return 0.0;
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= s.size()) return s.back();
  const double f = pos - static_cast<double>(i);
  return s[i] + f * (s[i + 1] - s[i]);
}

}  // namespace

Histogram make_histogram(std::span<const double> x, const HistogramConfig& config) {
  std::vector<double> s;
  s.reserve(x.size());
  for (double v : x)
    if (std::isfinite(v)) s.push_back(v);
  std::sort(s.begin(), s.end());
  Histogram h;
  h.n = s.size();
  if (s.empty()) return h;

  double lo = quantile_sorted(s, config.quantile), hi = quantile_sorted(s, 1.0 - config.quantile);
  const double span = hi - lo;
  lo = std::max(s.front(), lo - config.widen * span);
  hi = std::min(s.back(), hi + config.widen * span);
  if (!(hi > lo)) {  // one distinct value (or all the spread in the clipped tails)
    lo = s[s.size() / 2] - 0.5;
    hi = lo + 1.0;
  }
  int bins = config.bins;
  if (bins <= 0) {
    const double iqr = quantile_sorted(s, 0.75) - quantile_sorted(s, 0.25);
    const double w = 2.0 * iqr / std::cbrt(static_cast<double>(s.size()));
    const double want = w > 0.0 ? std::ceil((hi - lo) / w) : static_cast<double>(config.min_bins);
    bins = static_cast<int>(std::clamp(want, static_cast<double>(std::max(1, config.min_bins)),
                                       static_cast<double>(std::max(1, config.max_bins))));
  }
  h.lo = lo;
  h.hi = hi;
  h.width = (hi - lo) / bins;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  for (double v : s) {
    if (v < lo) {
      ++h.below;
    } else if (v > hi) {
      ++h.above;
    } else {
      const auto b = std::min(static_cast<std::size_t>((v - lo) / h.width), h.counts.size() - 1);
      ++h.counts[b];
    }
  }
  h.density.resize(h.counts.size());
  for (std::size_t i = 0; i < h.counts.size(); ++i)
    h.density[i] = static_cast<double>(h.counts[i]) / (static_cast<double>(h.n) * h.width);
  return h;
}

AxisErrorModel axis_error_model(ResidualComponent axis, std::vector<double> values,
                                const ErrorModelReportConfig& config) {
  AxisErrorModel m;
  m.axis = axis;
  switch (axis) {
    case ResidualComponent::kRange: m.name = "range"; m.unit = "m"; break;
    case ResidualComponent::kAzimuth: m.name = "azimuth"; m.unit = "deg"; break;
    case ResidualComponent::kElevation: m.name = "elevation"; m.unit = "deg"; break;
  }
  m.values = std::move(values);
  m.summary = robust_summary(m.values);
  m.gmm = select_gmm(m.values, config.gmm);
  m.histogram = make_histogram(m.values, config.histogram);
  return m;
}

ErrorModelReport error_model_report(std::span<const MatchedPair> pairs,
                                    const ErrorModelReportConfig& config) {
  const std::vector<PolarResidual> r = residuals(pairs);
  ErrorModelReport rep;
  rep.pairs = pairs.size();
  rep.range = axis_error_model(ResidualComponent::kRange, component(r, ResidualComponent::kRange), config);
  rep.azimuth =
      axis_error_model(ResidualComponent::kAzimuth, component(r, ResidualComponent::kAzimuth), config);
  rep.elevation = axis_error_model(ResidualComponent::kElevation,
                                   component(r, ResidualComponent::kElevation), config);
  return rep;
}

}  // namespace radreg
