// The "none" filter: the corrected plot itself, as a track state (position = the converted
// measurement, its covariance = R, velocity zero). The baselines with no filter use it, so that
// every method goes through the same tracker.
#pragma once

#include "tracking/kalman.hpp"
#include "tracking/measurement.hpp"

namespace radreg {

class PassThroughFilter {
 public:
  bool initialized() const { return init_; }
  Time time() const { return t_; }
  void init(const Measurement& m) {
    const ConvertedMeasurement c = convert_measurement(m.polar, m.noise);
    init_ = true;
    t_ = m.time;
    p_ = c.z;
    P_.setZero();
    P_.topLeftCorner<3, 3>() = c.R;
  }
  /// kRejected for a plot older than the last one.
  double update(const Measurement& m) {
    if (m.time < t_) return kRejected;
    init(m);
    return 0.0;
  }
  Vec3 position() const { return p_; }
  Vec3 velocity() const { return Vec3::Zero(); }
  Cov6 covariance() const { return P_; }

 private:
  bool init_ = false;
  Time t_ = 0.0;
  Vec3 p_ = Vec3::Zero();
  Cov6 P_ = Cov6::Zero();
};

}  // namespace radreg
