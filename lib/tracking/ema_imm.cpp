#include "tracking/ema_imm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace radreg {

EmaImmFilter::EmaImmFilter(const EmaImmConfig& cfg)
    : ImmCore(cfg.init_speed_sigma_mps, cfg.init_vertical_speed_sigma_mps),
      half_width_(cfg.half_width),
      augment_(cfg.expected_model),
      q_cv_(cfg.q_cv_horizontal),
      q_turn_(cfg.q_turn_horizontal),
      q_v_(cfg.q_vertical),
      p_stay_(cfg.p_stay) {
  const int g = static_cast<int>(cfg.turn_rate_grid_dps.size());
  if (g < 1 || g > kMaxGrid) throw std::invalid_argument("EmaImmFilter: grid size 1..64");
  for (int i = 1; i < g; ++i)
    if (!(cfg.turn_rate_grid_dps[i] > cfg.turn_rate_grid_dps[i - 1]))
      throw std::invalid_argument("EmaImmFilter: grid must be strictly increasing");
  if (half_width_ < 0 || 2 * half_width_ + 2 > kMaxImmModels)
    throw std::invalid_argument("EmaImmFilter: half_width too large");
  if (!(p_stay_ > 0.0 && p_stay_ <= 1.0)) throw std::invalid_argument("EmaImmFilter: p_stay");
  grid_size_ = g;
  for (int i = 0; i < g; ++i) grid_[i] = cfg.turn_rate_grid_dps[i];
  int best = 0;
  for (int i = 1; i < g; ++i)
    if (std::abs(grid_[i] - cfg.initial_centre_dps) < std::abs(grid_[best] - cfg.initial_centre_dps))
      best = i;
  initial_centre_ = best;
  set_group(initial_centre_);
}

// Lays out a fresh group around `centre` (used at construction and init): uniform probabilities.
void EmaImmFilter::set_group(int centre) {
  centre_ = centre;
  const int lo = std::max(0, centre - half_width_), hi = std::min(grid_size_ - 1, centre + half_width_);
  int n = 0;
  for (int gi = lo; gi <= hi; ++gi, ++n) {
    ImmMode& m = bank_.mode(n);
    m.model = MotionModel{grid_[gi], grid_[gi] == 0.0 ? q_cv_ : q_turn_, q_v_};
    grid_index_[n] = gi;
  }
  if (augment_) {
    ImmMode& m = bank_.mode(n);
    m.model = MotionModel{grid_[centre], q_turn_, q_v_};
    grid_index_[n] = -1;
    ++n;
  }
  bank_.resize(n);
  for (int i = 0; i < n; ++i) bank_.mode(i).probability = 1.0 / n;
}

void EmaImmFilter::init(Time t, const Polar& z, const MeasurementNoise& noise) {
  set_group(initial_centre_);
  start(t, z, noise);
  switches_ = 0;
}

void EmaImmFilter::predict(Time t) { advance(t, uniform_transition(bank_.size(), p_stay_)); }

double EmaImmFilter::update(const Polar& z, const MeasurementNoise& noise) {
  const double nis = correct(z, noise);
  if (nis >= 0.0) adapt();  // not after a rejected update
  return nis;
}

double EmaImmFilter::update(Time t, const Polar& z, const MeasurementNoise& noise) {
  if (!initialized() || t < time()) return kRejected;
  predict(t);
  return update(z, noise);
}

void EmaImmFilter::adapt() {
  const int n = bank_.size();
  // Step 2: switch when one boundary model has both the largest likelihood and probability.
  int j_lik = 0, j_prob = 0;
  for (int i = 1; i < n; ++i) {
    if (bank_.mode(i).log_likelihood > bank_.mode(j_lik).log_likelihood) j_lik = i;
    if (bank_.mode(i).probability > bank_.mode(j_prob).probability) j_prob = i;
  }
  const int gj = grid_index_[j_lik];
  if (j_lik == j_prob && gj >= 0 && gj != centre_) {
    const ImmMode winner = bank_.mode(j_lik);
    const int lo = std::max(0, gj - half_width_), hi = std::min(grid_size_ - 1, gj + half_width_);
    std::array<ImmMode, kMaxImmModels> modes{};
    std::array<int, kMaxImmModels> index{};
    double dropped = 0.0;
    for (int i = 0; i < n; ++i)
      if (grid_index_[i] >= 0 && (grid_index_[i] < lo || grid_index_[i] > hi))
        dropped += bank_.mode(i).probability;
    int m = 0, entering = 0;
    for (int g = lo; g <= hi; ++g, ++m) {
      index[m] = g;
      int found = -1;
      for (int i = 0; i < n; ++i)
        if (grid_index_[i] == g) found = i;
      if (found >= 0) {
        modes[m] = bank_.mode(found);
      } else {
        modes[m] = winner;
        modes[m].model = MotionModel{grid_[g], grid_[g] == 0.0 ? q_cv_ : q_turn_, q_v_};
        modes[m].probability = -1.0;  // set below
        ++entering;
      }
    }
    for (int i = 0; i < n; ++i)
      if (grid_index_[i] < 0) {
        modes[m] = bank_.mode(i);
        index[m] = -1;
        ++m;
      }
    double total = 0.0;
    for (int i = 0; i < m; ++i) {
      if (modes[i].probability < 0.0) modes[i].probability = dropped / entering;
      total += modes[i].probability;
    }
    bank_.resize(m);
    for (int i = 0; i < m; ++i) {
      bank_.mode(i) = modes[i];
      bank_.mode(i).probability /= total;
      grid_index_[i] = index[i];
    }
    centre_ = gj;
    ++switches_;
  }
  // Step 3: the expected model becomes the probability-weighted mix of the active turn rates.
  if (augment_) {
    const double w = mean_turn_rate_dps();
    for (int i = 0; i < bank_.size(); ++i)
      if (grid_index_[i] < 0) bank_.mode(i).model.turn_rate_dps = w;
  }
}

double EmaImmFilter::expected_turn_rate_dps() const {
  for (int i = 0; i < bank_.size(); ++i)
    if (grid_index_[i] < 0) return bank_.mode(i).model.turn_rate_dps;
  return mean_turn_rate_dps();
}

double EmaImmFilter::mean_turn_rate_dps() const {
  double w = 0.0, s = 0.0;
  for (int i = 0; i < bank_.size(); ++i) {
    w += bank_.mode(i).probability * bank_.mode(i).model.turn_rate_dps;
    s += bank_.mode(i).probability;
  }
  return s > 0.0 ? w / s : 0.0;
}

}  // namespace radreg
