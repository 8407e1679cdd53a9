// A radar's random measurement noise learnt from its own tracks, without ADS-B: the robust
// spread of third differences of consecutive plots of one track, per polar axis (range m,
// azimuth deg, elevation deg).
//
// Why third differences: over a few scans an aircraft's polar coordinates are close to a
// quadratic in time (constant velocity is a quadratic in range/azimuth/elevation up to the
// geometry's curvature; a constant acceleration is one), and the third divided difference of a
// quadratic is 0, so what is left is noise. For four plots of one track at times t0..t3 and a
// coordinate z,
//
//   u = Σ c_i z_i / sqrt(Σ c_i²),   c_i = 1 / Π_{j≠i} (t_i − t_j)
//
// has variance σ² for white noise of σ whatever the spacing (at equal spacing c ∝ (−1, 3, −3, 1):
// the variance of the plain difference is 20σ²), and is 0 for a quadratic. σ is estimated as the
// 3-sigma clipped standard deviation of the window's u about 0, started from their MAD sigma and
// iterated (errormodel/robust.hpp: clipped_sigma_about), so that clutter plots mis-assigned to a
// track and other gross errors (each spoils the four quadruples it is in), the start and end of
// manoeuvres and the geometry near the site, which make a minority of large u, do not move it,
// while the estimate keeps nearly the efficiency of a standard deviation (the plain MAD loses
// 2/3 of it, and a 12 % share of spoiled quadruples moves it by 15 %).
//
// Irregular spacing: the normalisation above is exact for any spacing, but the leakage of a
// manoeuvre grows as the cube of the span; a quadruple spanning more than `max_span_scans` scan
// periods (more than one missed plot) is skipped, and so is a plot closer than `min_gap_scans`
// scan periods to the previous one of its track (a duplicate or split plot). Azimuth is unwrapped
// around 0/360 before differencing. Elevations that were not measured (derived from Mode C, or
// absent) feed neither the elevation samples nor anything else of the elevation axis: a
// quadruple gives an elevation sample only if its four plots have a measured elevation.
//
// Overlapping quadruples are correlated (lag-1 correlation −0.75, lag 2 0.3, lag 3 −0.05): the
// variance of a second-moment estimate from n of them is that of n / 2.31 independent samples
// (1 + 2Σρ² = 2.31); `effective_samples` gives that count, for weighing this estimate against
// another (e.g. the ADS-B pairs').
#pragma once

#include <cstddef>
#include <deque>
#include <unordered_map>

#include "types/samples.hpp"

namespace radreg {

struct TrackNoiseConfig {
  double scan_period_s = 4.0;       ///< the radar's nominal scan period (known to a deployment)
  double max_span_scans = 4.5;      ///< a quadruple spanning more is skipped (one missed plot tolerated)
  double min_gap_scans = 0.5;       ///< a plot closer to the previous one of its track is ignored
  double window_s = 1200.0;         ///< samples older than the newest plot − this are dropped
  std::size_t window = 200000;      ///< at most this many samples kept per axis (the newest)
  std::size_t min_samples = 100;    ///< fewer samples on an axis: no estimate for it (±11 % at 100)
};

/// One plot of a confirmed track, as the estimator needs it.
struct TrackNoisePlot {
  Time time = 0.0;
  Polar polar;
  bool elevation_measured = true;  ///< false: the elevation is from Mode C or absent
};

/// The estimate of one axis.
struct AxisNoise {
  double sigma = 0.0;      ///< clipped sigma of the samples (m or deg); meaningful when valid
  std::size_t samples = 0; ///< samples in the window
  bool valid = false;      ///< samples ≥ min_samples
  /// The number of independent samples the window is worth (samples / 2.31, see the top).
  double effective_samples() const { return static_cast<double>(samples) / kOverlapFactor; }
  static constexpr double kOverlapFactor = 2.31;
};

struct TrackNoiseEstimate {
  AxisNoise range, azimuth, elevation;
};

/// The normalised third divided difference u of four values at four distinct times (see the top).
double normalised_third_difference(const double (&t)[4], const double (&z)[4]);

class TrackNoiseEstimator {
 public:
  explicit TrackNoiseEstimator(const TrackNoiseConfig& cfg = {});

  /// A plot of confirmed track `track`; each track's plots must come in time order (an older or
  /// equal time than the track's last is ignored).
  void add(TrackNumber track, const TrackNoisePlot& p);
  /// Forgets the tracks whose last plot is older than `now − track_max_age_s` (bounds the
  /// memory) and the samples older than `now − window_s`.
  void prune(Time now, double track_max_age_s);
  /// The estimate from the samples of the window, per axis.
  TrackNoiseEstimate estimate() const;

  std::size_t tracks() const { return tracks_.size(); }
  const TrackNoiseConfig& config() const { return cfg_; }

 private:
  struct History {
    TrackNoisePlot p[3];  ///< the last three plots, oldest first
    int n = 0;            ///< how many of them are set
  };
  struct Sample {
    Time time;
    double u;
  };
  void push(std::deque<Sample>& w, Time t, double u);
  AxisNoise axis(const std::deque<Sample>& w) const;

  TrackNoiseConfig cfg_;
  std::unordered_map<TrackNumber, History> tracks_;
  std::deque<Sample> range_, azimuth_, elevation_;
};

}  // namespace radreg
