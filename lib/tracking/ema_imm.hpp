// EMA-IMM: variable-structure IMM with expected-mode augmentation (the paper's §2.2 filter; Li,
// Jilkov & Ru, "Multiple-model estimation with variable structure, part V: expected-mode
// augmentation"). radreg's reading of the paper (method.md §2.2), stated so it can be tested:
//
//   * Total model set: coordinated-turn models (tracking/motion_model.hpp) on a grid of turn rates
//     (default −6…+6 °/s in steps of 1.5; ω = 0 is the CV model).
//   * Active model group: a centre grid model m^i and its boundary models, the grid neighbours
//     within `half_width` (default 1: centre ± one step), plus the expected model m^a. The active
//     set M_k = E_k ∪ (M_{k−1} − E_{k−1}): each step the expected model is replaced by a new one.
//   * Each step (predict(t) + update(z)): IMM cycle over the active set (tracking/imm.hpp) with
//     π = uniform_transition(n, p_stay); then
//       (1) likelihoods Λ^l and mode probabilities u^l (paper eq. 2–3);
//       (2) if one boundary model has both the largest Λ and the largest u (eq. 4–5), the centre
//           switches to it and the new model group is initialised: grid models kept keep their
//           estimate and probability; grid models entering take the new centre's estimate and
//           share equally the probability of the models that left;
//       (3) the expected model becomes the probability-weighted mix of the active turn rates,
//           ω^a = Σ_{m^i ∈ M_k} ω^i u^i (eq. 6); it keeps the estimate and probability of the
//           expected model it replaces (the IMM mixing of the next step re-initialises it).
//   * The paper's bias term b of eq. (7) is applied to each measurement before it reaches the
//     filter (correct() in geo/correction.hpp; see types/bias.hpp): no b in the transition here.
//
// Measurement interface and time rules: as CvFilter / ImmFilter. No heap allocation per update.
#pragma once

#include <array>
#include <vector>

#include "tracking/imm.hpp"

namespace radreg {

struct EmaImmConfig {
  /// Turn rates of the total model set, degrees per second, strictly increasing.
  std::vector<double> turn_rate_grid_dps = {-6.0, -4.5, -3.0, -1.5, 0.0, 1.5, 3.0, 4.5, 6.0};
  int half_width = 1;              ///< boundary models on each side of the centre
  double initial_centre_dps = 0.0; ///< the group starts centred on the grid point nearest this
  bool expected_model = true;      ///< false: variable-structure IMM without augmentation
  // Process noise: one set for every radar and scenario, chosen on the oracle (true bias) over
  // paper-s2, primary-polar and primary-clutter — steady MAE range/elev/azim with 0.5/2/0.1:
  // 54.6/0.0294/0.0441, 33.7/0.0492/0.0691, 32.8/0.0499/0.0637; with 0.1/200/0.03: 47.1/0.0284/
  // 0.0430, 27.7/0.0466/0.0549, 29.9/0.0473/0.0566 (better on every axis of every scenario). A
  // quiet straight-flight model and wide turn models: the mixture carries the manoeuvres.
  double q_cv_horizontal = 0.1;    ///< q (m²/s³) of the ω = 0 grid model
  double q_turn_horizontal = 200.0;///< q of the other grid models and of the expected model
  double q_vertical = 0.03;        ///< q of every model on the up axis
  double p_stay = 0.95;            ///< diagonal of the per-update transition matrix
  double init_speed_sigma_mps = 150.0;
  double init_vertical_speed_sigma_mps = 20.0;
};

class EmaImmFilter : public ImmCore {
 public:
  /// Throws std::invalid_argument on a malformed grid or a group too large for kMaxImmModels.
  explicit EmaImmFilter(const EmaImmConfig& cfg = {});

  void init(Time t, const Polar& z, const MeasurementNoise& noise);
  void predict(Time t);
  /// NIS against the combined prediction, or kRejected (same rules as CvFilter).
  double update(const Polar& z, const MeasurementNoise& noise);
  double update(Time t, const Polar& z, const MeasurementNoise& noise);
  void init(const Measurement& m) { init(m.time, m.polar, m.noise); }
  double update(const Measurement& m) { return update(m.time, m.polar, m.noise); }

  /// The active models (model_count(), mode(i)) are the group's grid models in increasing turn
  /// rate, then the expected model.
  /// Grid index of active model i, or −1 for the expected model.
  int grid_index(int i) const { return grid_index_[i]; }
  double centre_turn_rate_dps() const { return grid_[centre_]; }
  /// ω^a of the expected model (eq. 6), degrees per second.
  double expected_turn_rate_dps() const;
  /// Σ u ω over the active set after the last update (equals ω^a when the augmentation is on).
  double mean_turn_rate_dps() const;
  /// Number of centre switches since init.
  int switch_count() const { return switches_; }

 private:
  void set_group(int centre);
  void adapt();

  static constexpr int kMaxGrid = 64;
  std::array<double, kMaxGrid> grid_{};
  int grid_size_ = 0;
  int half_width_ = 1;
  int initial_centre_ = 0;
  bool augment_ = true;
  double q_cv_ = 0.1, q_turn_ = 200.0, q_v_ = 0.03, p_stay_ = 0.95;

  std::array<int, kMaxImmModels> grid_index_{};
  int centre_ = 0;
  int switches_ = 0;
};

}  // namespace radreg
