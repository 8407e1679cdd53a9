// The radar's systematic error ("bias") in the two models radreg estimates, and how a bias is
// applied to a measurement (geo/correction.hpp). This is the contract between registration (which estimates a bias),
// tracking (which filters corrected measurements) and the daemon (which publishes them).
//
// Formulation of the paper's bias term b (method.md §2.2, open point): the paper adds b to the
// state transition; radreg applies the inverse bias to each measurement before the filter update
// (`correct` in geo/correction.hpp). For a rigid bias this is the same correction, keeps the filter linear in its state,
// and lets one filter serve every bias model.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "types/samples.hpp"

namespace radreg {

/// Rigid (paper §2.1) bias in the radar-centred ENU frame: measured = R · true + t (metres).
struct RigidBias {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
};

/// Polar bias in the radar's own terms:
///   range_measured = range_gain · range_true + range_offset_m
///   azimuth_measured = azimuth_true + azimuth_offset_deg
///   elevation_measured = elevation_true + elevation_offset_deg
///   time_reported = time_true + time_offset_s
struct PolarBias {
  double range_offset_m = 0.0;
  double range_gain = 1.0;
  double azimuth_offset_deg = 0.0;
  double elevation_offset_deg = 0.0;
  double time_offset_s = 0.0;
};

/// Index of each polar bias parameter in vectors, matrices and arrays (BiasEstimate, the
/// estimator, DDS, recordings): always in this order.
enum PolarParam : int {
  kRangeOffset = 0,      ///< r₀, metres
  kRangeGain = 1,        ///< g, dimensionless
  kAzimuthOffset = 2,    ///< α₀, degrees
  kElevationOffset = 3,  ///< ε₀, degrees
  kTimeOffset = 4,       ///< Δt, seconds
};
inline constexpr int kPolarParams = 5;
/// Per-parameter values of the polar model, indexed by PolarParam.
template <class T>
using PolarArray = std::array<T, kPolarParams>;
/// Name and unit of each parameter, indexed by PolarParam ("range_offset", "m"), for messages,
/// recordings and reports.
inline constexpr const char* kPolarParamNames[kPolarParams] = {"range_offset", "range_gain", "azimuth_offset",
                                                               "elevation_offset", "time_offset"};
inline constexpr const char* kPolarParamUnits[kPolarParams] = {"m", "", "deg", "deg", "s"};

enum class BiasModel { kNone = 0, kRigid = 1, kPolar = 2 };

/// The bias currently applied to one radar's measurements.
struct Bias {
  BiasModel model = BiasModel::kNone;
  RigidBias rigid;
  PolarBias polar;
};

/// A published bias estimate of one sensor (the BiasEstimate topic's value type).
/// A flight left out of the bias window by the ADS-B integrity checks (registration/adsb_integrity.hpp).
struct ExcludedFlight {
  Icao24 icao24 = 0;
  std::string reason;        ///< IntegrityReason name: "nacp", "jump", "mean_residual", ...
  std::uint32_t pairs = 0;   ///< its matched pairs in the window
};

struct BiasEstimate {
  SensorId sensor = 0;
  std::uint32_t version = 0;          ///< increases with every accepted estimate (0 = none yet)
  Time computed = 0.0;                ///< data time at which it was computed
  Time valid_from = 0.0;              ///< data window used
  Time valid_to = 0.0;
  std::string method;                 ///< estimator name
  Bias bias;                          ///< the model applied, with both models' parameters
  /// covariance of the rigid fit, [rotation vector (rad), translation (m)]
  Eigen::Matrix<double, 6, 6> rigid_cov = Eigen::Matrix<double, 6, 6>::Zero();
  /// square root of the Cramér-Rao bound of the rigid fit, same order (not on DDS)
  std::array<double, 6> rigid_sqrt_crlb{};
  /// polar parameters, indexed by PolarParam (units: m, 1, deg, deg, s)
  PolarArray<double> polar_sigma{};
  PolarArray<double> polar_sqrt_crlb{};
  PolarArray<bool> polar_held{};
  std::uint32_t tracks_used = 0;
  std::uint32_t points_used = 0;
  double residual_before_m = 0.0;     ///< RMS 3-D radar - ADS-B distance before correction
  double residual_after_m = 0.0;      ///< after correction
  std::vector<ExcludedFlight> excluded_flights;  ///< flights the integrity checks left out of the window
};

}  // namespace radreg
