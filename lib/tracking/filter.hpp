// The filter of one track ("updater + predictor" in Stone Soup's vocabulary), chosen by config
// (filter.model): the paper's EMA-IMM (default), a fixed IMM, a constant-velocity Kalman filter,
// the α-β baseline, or none (the corrected plot itself, PassThroughFilter). Every model has the
// same interface — init(Measurement) / update(Measurement) and the state — so the tracker
// (tracking/tracker.hpp) and the daemon need no case for any of them.
#pragma once

#include <variant>

#include "tracking/alpha_beta.hpp"
#include "tracking/ema_imm.hpp"
#include "tracking/imm.hpp"
#include "tracking/kalman.hpp"
#include "tracking/pass_through.hpp"
#include "types/enum_names.hpp"

namespace radreg {

enum class FilterModel { kEmaImm, kImm, kCv, kAlphaBeta, kNone };
inline constexpr EnumName<FilterModel> kFilterModelNames[] = {{FilterModel::kEmaImm, "ema-imm"},
                                                              {FilterModel::kImm, "imm"},
                                                              {FilterModel::kCv, "cv"},
                                                              {FilterModel::kAlphaBeta, "alpha-beta"},
                                                              {FilterModel::kNone, "none"}};

/// Every model's settings; `model` says which is used.
struct FilterSettings {
  FilterModel model = FilterModel::kEmaImm;
  CvConfig cv;
  EmaImmConfig ema;
  ImmConfig imm;
  AlphaBetaGains alpha_beta;
  bool operator==(const FilterSettings&) const;
};

class TrackFilter {
 public:
  explicit TrackFilter(const FilterSettings& s);
  bool initialized() const;
  Time time() const;
  void init(const Measurement& m);
  /// Returns false when the measurement was rejected (older than the filter's time).
  bool update(const Measurement& m);
  Vec3 position() const;
  Vec3 velocity() const;
  /// 6 × 6 covariance of [e n u ve vn vu] (zero for α-β, which has none).
  Cov6 covariance() const;

 private:
  std::variant<EmaImmFilter, ImmFilter, CvFilter, AlphaBetaFilter, PassThroughFilter> f_;
};

}  // namespace radreg
