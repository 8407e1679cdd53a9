// The error model of method.md §1.3 as a report (the paper's Fig. 1): the raw residuals
// radar − synced ADS-B of the associated pairs, per polar axis (range m, azimuth deg, elevation
// deg; azimuth wrapped into [-180, 180)), each fitted by a 1-D Gaussian mixture with K chosen by
// BIC (errormodel/gmm.hpp), with a robust summary and a histogram to draw them.
//
// "Raw": the pairs as the association made them (MatchedPair: the radar's biased, noisy
// measurement and the flight's ADS-B synced to the plot time), no bias removed, no filtering,
// wrong associations included if any were made.
//
// Histogram: over [lo, hi] = the 0.5 % and 99.5 % quantiles widened by 10 % of their span on
// each side (so the mixture's tails show), clipped to the data's [min, max]; bins of equal width,
// their number by the Freedman–Diaconis rule (width 2 IQR n^(-1/3)) clamped to
// [min_bins, max_bins], or exactly `bins` when that is > 0. Values outside [lo, hi] are counted
// in `below` / `above`, not in any bin. density[i] = count[i] / (n × width), so the histogram and
// the mixture pdf share one scale (the pdf integrates to 1 over the whole line, the bars to
// (n − below − above) / n).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "errormodel/gmm.hpp"
#include "errormodel/residuals.hpp"
#include "errormodel/robust.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct Histogram {
  double lo = 0.0, hi = 0.0;  ///< range covered by the bins (same unit as the data)
  double width = 0.0;         ///< bin width
  std::vector<std::size_t> counts;
  std::vector<double> density;  ///< counts / (n x width)
  std::size_t below = 0, above = 0;  ///< finite values outside [lo, hi]
  std::size_t n = 0;                 ///< finite values in total

  std::size_t bins() const { return counts.size(); }
  double edge(std::size_t i) const { return lo + width * static_cast<double>(i); }  ///< 0..bins()
  double centre(std::size_t i) const { return lo + width * (static_cast<double>(i) + 0.5); }
};

struct HistogramConfig {
  int bins = 0;          ///< > 0: exactly this many bins; 0: Freedman–Diaconis
  int min_bins = 10;
  int max_bins = 80;
  double quantile = 0.005;  ///< range from this quantile to 1 - this ...
  double widen = 0.10;      ///< ... widened by this share of the span on each side
};

/// Histogram of the finite values of x (see above). Empty (bins() = 0) when x has no finite value;
/// when the range collapses (all values equal) it is the median ± 0.5.
Histogram make_histogram(std::span<const double> x, const HistogramConfig& config = {});

/// One axis of the report.
struct AxisErrorModel {
  ResidualComponent axis = ResidualComponent::kRange;
  std::string name;  ///< "range", "azimuth", "elevation"
  std::string unit;  ///< "m", "deg", "deg"
  std::vector<double> values;  ///< the residuals (radar - ADS-B), pair order
  RobustSummary summary;
  GmmSelection gmm;  ///< gmm.best.mixture: weights, means, sigmas (sorted by mean); gmm.k; BIC per K
  Histogram histogram;
};

struct ErrorModelReport {
  std::size_t pairs = 0;
  AxisErrorModel range, azimuth, elevation;
};

struct ErrorModelReportConfig {
  GmmConfig gmm;  ///< K range (default 1-4), restarts, seed, variance floor
  HistogramConfig histogram;
};

/// Residuals of the pairs, one mixture (K by BIC) and one histogram per axis.
ErrorModelReport error_model_report(std::span<const MatchedPair> pairs,
                                    const ErrorModelReportConfig& config = {});

/// One axis only, from values already extracted (the same fit and histogram as above).
AxisErrorModel axis_error_model(ResidualComponent axis, std::vector<double> values,
                                const ErrorModelReportConfig& config = {});

}  // namespace radreg
