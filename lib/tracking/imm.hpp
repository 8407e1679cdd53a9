// Interacting multiple model (IMM) filter, fixed structure (paper §2.2; Blom & Bar-Shalom):
// a set of motion models (tracking/motion_model.hpp: constant velocity and coordinated turns at
// fixed rates, nearly-coordinated in the horizontal plane with CV in the vertical), mode switching
// by a homogeneous Markov chain, mixing, per-model Kalman filters, model likelihoods and mode
// probabilities, and the moment-matched combined estimate.
//
// Measurement interface: exactly CvFilter's (tracking/kalman.hpp) — polar measurement + noise,
// converted-measurement form (tracking/measurement.hpp), bias already removed by correct()
// (geo/correction.hpp). Same time rules: predict(t) to an earlier time rejects the next update
// (kRejected), predict(t == time()) is a no-op (no mixing: no mode switch happens in zero time, so a
// second plot at the same time is a sequential update of every model).
//
// One cycle (predict(t) then update(z)):
//   1. predicted mode probabilities  c_j = Σ_i π_ij μ_i
//   2. mixing                         μ_i|j = π_ij μ_i / c_j,  x0_j = Σ_i μ_i|j x_i,
//                                     P0_j = Σ_i μ_i|j (P_i + (x_i − x0_j)(x_i − x0_j)ᵀ)
//   3. per-model prediction over dt with model j, from (x0_j, P0_j)
//   4. per-model update, likelihood Λ_j = N(ν_j; 0, S_j)
//   5. mode probabilities            μ_j = Λ_j c_j / Σ_n Λ_n c_n   (computed in logs)
//   6. combined estimate             x = Σ μ_j x_j, P = Σ μ_j (P_j + (x_j − x)(x_j − x)ᵀ)
// π is the per-update transition matrix, π_ij = P(model j now | model i at the previous update).
// Fixed-size storage (at most kMaxImmModels models): no heap allocation after construction.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

#include "tracking/kalman.hpp"
#include "tracking/motion_model.hpp"

namespace radreg {

inline constexpr int kMaxImmModels = 10;
using ModeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxImmModels, 1>;
using ModeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxImmModels,
                                 kMaxImmModels>;

/// π with p_stay on the diagonal and (1 − p_stay)/(n − 1) everywhere else.
ModeMatrix uniform_transition(int n, double p_stay);

/// The default model set: CV plus coordinated turns at ±1.5 and ±3 °/s.
std::vector<MotionModel> default_imm_models();

struct ImmConfig {
  std::vector<MotionModel> models = default_imm_models();
  /// Diagonal of π when `transition` is empty (uniform_transition).
  double p_stay = 0.95;
  /// Optional explicit π (n × n, rows sum to 1), overrides p_stay.
  ModeMatrix transition;
  /// Optional initial mode probabilities (n, sum to 1); default: uniform.
  std::vector<double> initial_probabilities;
  double init_speed_sigma_mps = 150.0;         ///< as CvConfig
  double init_vertical_speed_sigma_mps = 20.0; ///< as CvConfig
};

/// One model of an IMM: its motion model, its filter state and its mode probability.
struct ImmMode {
  MotionModel model;
  State6 x = State6::Zero();
  Cov6 P = Cov6::Identity();
  double probability = 0.0;     ///< μ, after the last update (c_j after a predict)
  double log_likelihood = 0.0;  ///< log Λ of the last update
  double nis = 0.0;             ///< NIS of the last update against this model
};

/// The IMM machinery on a set of at most kMaxImmModels modes, shared by ImmFilter and
/// EmaImmFilter (tracking/ema_imm.hpp). Plain value type, no allocation.
class ImmBank {
 public:
  int size() const { return n_; }
  void resize(int n) { n_ = n; }
  ImmMode& mode(int i) { return modes_[i]; }
  const ImmMode& mode(int i) const { return modes_[i]; }

  /// Every mode at (x, P); probabilities are left as they are.
  void init_all(const State6& x, const Cov6& P);
  /// Steps 1–3 over dt > 0 with transition matrix pi (size n × n).
  void mix_and_predict(const ModeMatrix& pi, double dt);
  /// Steps 4–5. Returns the NIS of the combined prediction (computed before the update).
  double update(const ConvertedMeasurement& m);
  /// Step 6 into (x, P).
  void combine(State6& x, Cov6& P) const;

 private:
  int n_ = 0;
  std::array<ImmMode, kMaxImmModels> modes_{};
};

/// What ImmFilter and EmaImmFilter share: the bank, the combined estimate and CvFilter's time
/// rules (predict to an earlier time rejects the next update; predict to time() is a no-op).
/// The derived filters choose π per cycle and, for EMA-IMM, adapt the set after an update.
class ImmCore {
 public:
  bool initialized() const { return initialized_; }
  Time time() const { return t_; }
  /// Combined (moment-matched) state and covariance.
  const State6& state() const { return x_; }
  const Cov6& covariance() const { return P_; }
  Vec3 position() const { return x_.head<3>(); }
  Vec3 velocity() const { return x_.tail<3>(); }
  int model_count() const { return bank_.size(); }
  const ImmMode& mode(int i) const { return bank_.mode(i); }

 protected:
  ImmCore(double init_speed_sigma_mps, double init_vertical_speed_sigma_mps)
      : init_speed_sigma_(init_speed_sigma_mps), init_vspeed_sigma_(init_vertical_speed_sigma_mps) {}
  /// Every model starts as CvFilter::init does: position z, velocity 0 with the init sigmas.
  void start(Time t, const Polar& z, const MeasurementNoise& noise);
  /// The same from an already converted measurement (any ENU covariance).
  void start(Time t, const ConvertedMeasurement& m);
  /// Mixing and prediction to t with transition matrix pi.
  void advance(Time t, const ModeMatrix& pi);
  /// The update; returns the NIS, or kRejected (state untouched).
  double correct(const Polar& z, const MeasurementNoise& noise);
  double correct(const ConvertedMeasurement& m);

  ImmBank bank_;

 private:
  double init_speed_sigma_, init_vspeed_sigma_;
  bool initialized_ = false;
  bool reject_next_ = false;
  Time t_ = 0.0;
  State6 x_ = State6::Zero();
  Cov6 P_ = Cov6::Identity();
};

class ImmFilter : public ImmCore {
 public:
  /// Throws std::invalid_argument on an empty or too large model set or a malformed π / prior.
  explicit ImmFilter(const ImmConfig& cfg = {});

  /// Every model starts as CvFilter::init does, with the prior mode probabilities.
  void init(Time t, const Polar& z, const MeasurementNoise& noise);
  void predict(Time t) { advance(t, pi_); }
  /// Returns the NIS of the measurement against the combined prediction, or kRejected.
  double update(const Polar& z, const MeasurementNoise& noise) { return correct(z, noise); }
  double update(Time t, const Polar& z, const MeasurementNoise& noise);
  void init(const Measurement& m) { init(m.time, m.polar, m.noise); }
  double update(const Measurement& m) { return update(m.time, m.polar, m.noise); }
  /// The same with a measurement already in ENU with its full covariance (a radar whose noise is
  /// Cartesian, or correlated: radreg-eval's reference, which is given the scenario's exact noise).
  void init(Time t, const ConvertedMeasurement& m);
  double update(Time t, const ConvertedMeasurement& m);

  ModeVector mode_probabilities() const;
  /// Σ μ_j ω_j over the set, degrees per second.
  double expected_turn_rate_dps() const;

 private:
  ModeMatrix pi_;
  ModeVector prior_;
};

}  // namespace radreg
