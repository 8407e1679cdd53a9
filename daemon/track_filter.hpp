// The filter of one radar track, chosen by config (filter.model): the paper's EMA-IMM (default),
// a fixed IMM, a constant-velocity Kalman filter, the α-β baseline, or none (the corrected plot
// itself). One interface for the engine: init/update with a corrected polar measurement.
#pragma once

#include <string>
#include <variant>

#include "tracking/alpha_beta.hpp"
#include "tracking/ema_imm.hpp"
#include "tracking/imm.hpp"
#include "tracking/kalman.hpp"

namespace radreg {

enum class FilterModel { kEmaImm, kImm, kCv, kAlphaBeta, kNone };

/// "ema-imm", "imm", "cv", "alpha-beta", "none"; false if unknown.
bool parse_filter_model(const std::string& s, FilterModel& out);
const char* filter_model_name(FilterModel m);

struct FilterSettings {
  FilterModel model = FilterModel::kEmaImm;
  CvConfig cv;
  EmaImmConfig ema;
  ImmConfig imm;
  AlphaBetaGains alpha_beta;
};

class TrackFilter {
 public:
  explicit TrackFilter(const FilterSettings& s);
  bool initialized() const;
  Time time() const;
  void init(Time t, const Polar& z, const MeasurementNoise& n);
  /// Returns false when the measurement was rejected (out of order).
  bool update(Time t, const Polar& z, const MeasurementNoise& n);
  Vec3 position() const;
  Vec3 velocity() const;
  Cov6 covariance() const;

 private:
  struct Raw {
    bool init = false;
    Time t = 0.0;
    Vec3 p = Vec3::Zero();
    Cov6 P = Cov6::Zero();
  };
  std::variant<EmaImmFilter, ImmFilter, CvFilter, AlphaBetaFilter, Raw> f_;
};

}  // namespace radreg
