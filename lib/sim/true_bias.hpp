// The true systematic error of a simulated radar as a function of time (shared/docs/scenarios.md,
// "Bias that changes"): the simulator distorts each plot with it at the plot's true time, and the
// evaluator scores an estimate against it at the estimate's time.
//
// Exact rule (polar model): at time t each parameter is its base value, replaced by the value of
// the latest step at or before t (start + at_s <= t) that names it, plus drift_per_hour ×
// (t − start) / 3600 — the drift runs from the scenario's start (traffic.start_unix_s), through
// the steps. range_gain has no drift. A rigid (Cartesian) bias is constant.
#pragma once

#include <optional>
#include <vector>

#include "types/bias.hpp"
#include "types/samples.hpp"

namespace radreg {

/// Linear drift of the polar bias parameters, per hour of scenario time (0: none).
struct PolarDrift {
  double range_offset_m = 0.0;        ///< m per hour
  double azimuth_offset_deg = 0.0;    ///< deg per hour
  double elevation_offset_deg = 0.0;  ///< deg per hour
  double time_offset_s = 0.0;         ///< s per hour
  bool any() const {
    return range_offset_m != 0.0 || azimuth_offset_deg != 0.0 || elevation_offset_deg != 0.0 || time_offset_s != 0.0;
  }
};

/// A step of the polar bias: from start + at_s on, each parameter it names takes the new value.
struct PolarStep {
  double at_s = 0.0;  ///< seconds after traffic.start_unix_s
  std::optional<double> range_offset_m, range_gain, azimuth_offset_deg, elevation_offset_deg, time_offset_s;
};

class TrueBias {
 public:
  /// No systematic error (BiasModel::kNone).
  TrueBias() = default;
  /// A bias constant in time (rigid or polar).
  explicit TrueBias(const Bias& constant) : base_(constant) {}
  /// A polar bias with drift and steps; `steps` sorted by at_s (strictly increasing).
  TrueBias(const PolarBias& base, const PolarDrift& drift_per_hour, std::vector<PolarStep> steps, Time start_unix_s);

  /// The bias at time t (s, Unix), by the rule above.
  Bias at(Time t) const;

  BiasModel model() const { return base_.model; }
  /// True when at(t) is the same for every t (no drift, no steps).
  bool constant() const { return !drift_.any() && steps_.empty(); }
  /// The base value (at start, before any step or drift).
  const Bias& base() const { return base_; }
  const PolarDrift& drift_per_hour() const { return drift_; }
  const std::vector<PolarStep>& steps() const { return steps_; }
  /// The absolute times (s, Unix) at which a step takes effect, increasing.
  std::vector<Time> step_times() const;
  Time start() const { return start_; }

 private:
  Bias base_;
  PolarDrift drift_;
  std::vector<PolarStep> steps_;
  Time start_ = 0.0;
};

}  // namespace radreg
