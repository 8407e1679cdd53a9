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

enum class BiasModel { kNone = 0, kRigid = 1, kPolar = 2 };

/// The bias currently applied to one radar's measurements.
struct Bias {
  BiasModel model = BiasModel::kNone;
  RigidBias rigid;
  PolarBias polar;
};

}  // namespace radreg
