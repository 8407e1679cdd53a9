// Applying a bias estimate (types/bias.hpp) to a radar measurement.
#pragma once

#include "types/bias.hpp"
#include "types/samples.hpp"

namespace radreg {

/// A measurement with the bias removed: the corrected polar measurement and the corrected time.
struct Corrected {
  Time time = 0.0;
  Polar polar;
};

/// Removes `bias` from a measurement taken at (reported) time `time`.
Corrected correct(const Bias& bias, Time time, const Polar& measured);

/// Applies `bias` to a true measurement (the forward model): what the radar would report.
Corrected distort(const Bias& bias, Time true_time, const Polar& truth);

}  // namespace radreg
