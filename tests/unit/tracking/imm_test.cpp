// IMM and EMA-IMM: accuracy on turning tracks against a CV filter and against each other, mode
// probabilities and the expected model following the true turn rate, NEES on straight tracks.
#include "tracking/imm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "test_util.hpp"
#include "tracking/ema_imm.hpp"
#include "tracking/kalman.hpp"

namespace radreg {
namespace {

const MeasurementNoise kNoise{40.0, 0.1, 0.15};
constexpr double kT = 4.0;

State6 start_state() {
  State6 x;
  x << -40e3, 80e3, 8000.0, 200.0, 0.0, 0.0;  // ~90 km north-north-west of the radar, flying east
  return x;
}

std::vector<State6> turning_track(double rate_dps, double turn_s = 60.0) {
  return test::fly(start_state(), {{100.0, 0.0}, {turn_s, rate_dps}, {100.0, 0.0}}, kT);
}

struct Errors {
  double rms_all = 0.0;   // position, every step from step 3
  double rms_turn = 0.0;  // position, steps inside the turn and 20 s after
};

template <class Filter>
Errors mc_errors(const std::vector<State6>& truth, int runs, double turn_from_s, double turn_to_s,
                 Filter proto) {
  double se_all = 0.0, se_turn = 0.0;
  int n_all = 0, n_turn = 0;
  for (int r = 0; r < runs; ++r) {
    std::mt19937_64 rng(500 + r);
    Filter f = proto;
    test::run_filter(f, truth, kT, kNoise, rng, [&](std::size_t k, const Filter& g, const State6& x) {
      if (k < 3) return;
      const double e2 = (g.position() - x.head<3>()).squaredNorm();
      se_all += e2;
      ++n_all;
      const double t = kT * k;
      if (t > turn_from_s && t <= turn_to_s + 20.0) {
        se_turn += e2;
        ++n_turn;
      }
    });
  }
  return {std::sqrt(se_all / n_all), std::sqrt(se_turn / n_turn)};
}

/// Average NEES per step over runs on CWNA truths with spectral density q (nearly straight).
template <class Filter>
std::vector<double> mean_nees(Filter proto, double q, int runs, int steps) {
  std::vector<double> mean(steps, 0.0);
  for (int r = 0; r < runs; ++r) {
    std::mt19937_64 rng(900 + r);
    State6 x = start_state();
    std::vector<State6> truth{x};
    for (int k = 1; k < steps; ++k) truth.push_back(x = test::cwna_step(x, kT, q, 0.1, rng));
    Filter f = proto;
    test::run_filter(f, truth, kT, kNoise, rng, [&](std::size_t k, const Filter& g, const State6& t) {
      mean[k] += test::nees(t, g.state(), g.covariance()) / runs;
    });
  }
  return mean;
}

struct NeesSummary {
  double inside = 0.0, above = 0.0, grand_mean = 0.0;  // fractions of steps, mean over steps
};

NeesSummary summarise(const std::vector<double>& mean, int runs, int first) {
  const double lo = test::chi2_quantile(6.0 * runs, -1.959964) / runs;
  const double hi = test::chi2_quantile(6.0 * runs, 1.959964) / runs;
  NeesSummary s;
  const int n = static_cast<int>(mean.size()) - first;
  for (int k = first; k < static_cast<int>(mean.size()); ++k) {
    s.inside += (mean[k] >= lo && mean[k] <= hi) / double(n);
    s.above += (mean[k] > hi) / double(n);
    s.grand_mean += mean[k] / n;
  }
  return s;
}

/// Mode statistics of one filter type along a track, averaged over runs.
struct ModeStats {
  double expected_rate_turn = 0.0;      // mean expected turn rate, 24 s into the turn → its end
  double expected_rate_straight = 0.0;  // same on the straight legs (after settling)
  double p_turn_sign = 0.0;             // Σ μ of models turning the right way (|ω| > 0.5) in turn
  double p_straight = 0.0;              // Σ μ of models with |ω| < 0.5 on the straight legs
  double centre_end_of_turn = 0.0;      // EMA: centre at the end of the turn (mean over runs)
};

template <class Filter, class Expected>
ModeStats mode_stats(double rate, int runs, Filter proto, Expected expected) {
  const auto truth = turning_track(rate);
  ModeStats m;
  int nt = 0, ns = 0;
  for (int r = 0; r < runs; ++r) {
    std::mt19937_64 rng(700 + r);
    Filter f = proto;
    test::run_filter(f, truth, kT, kNoise, rng, [&](std::size_t k, const Filter& h, const State6&) {
      const double t = kT * k;
      double ps = 0.0, pc = 0.0;
      for (int i = 0; i < h.model_count(); ++i) {
        const double w = h.mode(i).model.turn_rate_dps;
        if (w * rate > 0.0 && std::abs(w) > 0.5) ps += h.mode(i).probability;
        if (std::abs(w) < 0.5) pc += h.mode(i).probability;
      }
      if (t >= 124.0 && t <= 160.0) {
        m.expected_rate_turn += expected(h);
        m.p_turn_sign += ps;
        ++nt;
      }
      if ((t >= 40.0 && t <= 100.0) || (t >= 200.0 && t <= 260.0)) {
        m.expected_rate_straight += expected(h);
        m.p_straight += pc;
        ++ns;
      }
      if constexpr (std::is_same_v<Filter, EmaImmFilter>) {
        if (t == 160.0) m.centre_end_of_turn += h.centre_turn_rate_dps() / runs;
      }
    });
  }
  m.expected_rate_turn /= nt;
  m.p_turn_sign /= nt;
  m.expected_rate_straight /= ns;
  m.p_straight /= ns;
  return m;
}

// --- fixed-structure IMM ------------------------------------------------------------------------

TEST(Imm, BeatsConstantVelocityOnATurningTrack) {
  for (double rate : {3.0, -3.0}) {
    const auto truth = turning_track(rate);  // 100 s straight, 60 s at ±3 °/s, 100 s straight
    const Errors cv = mc_errors(truth, 20, 100, 160, CvFilter{});
    const Errors imm = mc_errors(truth, 20, 100, 160, ImmFilter{});
    EXPECT_LT(imm.rms_all, 0.5 * cv.rms_all) << "rate " << rate << ": " << imm.rms_all << " vs CV "
                                             << cv.rms_all;
    EXPECT_LT(imm.rms_turn, 0.3 * cv.rms_turn) << imm.rms_turn << " vs CV " << cv.rms_turn;
    // Better than a single raw measurement (cross-range σ ≈ 157 m at ~90 km) even in the turn.
    EXPECT_LT(imm.rms_turn, 150.0);
  }
}

TEST(Imm, NeesOnStraightTracks) {
  constexpr int kRuns = 50, kSteps = 100, kFirst = 5;
  // Truth: CWNA with q = 1 m²/s³ (the CvFilter default; the IMM's CV model has 0.5, its turn
  // models 2): the per-step average NEES is inside the two-sided 95 % χ² bounds.
  const NeesSummary a = summarise(mean_nees(ImmFilter{}, 1.0, kRuns, kSteps), kRuns, kFirst);
  EXPECT_GE(a.inside, 0.85);
  EXPECT_NEAR(a.grand_mean, 6.0, 0.6);
  // Quieter truth (q = 0.5, the CV model's own): the IMM is conservative (the turn models widen
  // its covariance) but never overconfident.
  const NeesSummary b = summarise(mean_nees(ImmFilter{}, 0.5, kRuns, kSteps), kRuns, kFirst);
  EXPECT_LE(b.above, 0.05);
  EXPECT_GT(b.grand_mean, 4.5);
  EXPECT_LT(b.grand_mean, 6.5);
}

TEST(Imm, ModeProbabilitiesFollowTheManoeuvre) {
  auto expected = [](const ImmFilter& f) { return f.expected_turn_rate_dps(); };
  for (double rate : {3.0, -3.0}) {
    const ModeStats m = mode_stats(rate, 20, ImmFilter{}, expected);
    EXPECT_GT(m.p_turn_sign, 0.9) << rate;
    EXPECT_GT(m.p_straight, 0.85) << rate;
    EXPECT_NEAR(m.expected_rate_turn, rate, 0.4);
    EXPECT_NEAR(m.expected_rate_straight, 0.0, 0.2);
  }
}

TEST(Imm, SingleCvModelIsTheCvFilter) {
  ImmConfig cfg;
  cfg.models = {MotionModel{0.0, 1.0, 0.1}};
  ImmFilter imm(cfg);
  CvFilter cv(CvConfig{1.0, 0.1});
  std::mt19937_64 rng(11);
  const auto truth = turning_track(3.0);
  std::vector<State6> cv_states;
  std::mt19937_64 rng_copy = rng;
  test::run_filter(cv, truth, kT, kNoise, rng, [&](std::size_t, const CvFilter& f, const State6&) {
    cv_states.push_back(f.state());
  });
  test::run_filter(imm, truth, kT, kNoise, rng_copy,
                   [&](std::size_t k, const ImmFilter& f, const State6&) {
                     EXPECT_LT((f.state() - cv_states[k]).norm(), 1e-6) << k;
                     EXPECT_DOUBLE_EQ(f.mode(0).probability, 1.0);
                   });
}

TEST(Imm, RejectsOutOfOrderAndBadConfig) {
  ImmFilter f;
  EXPECT_LT(f.update(0.0, Polar{50e3, 10.0, 2.0}, kNoise), 0.0);  // not initialised
  std::mt19937_64 rng(5);
  const auto truth = turning_track(3.0);
  for (int k = 0; k < 10; ++k) {
    const Polar z = test::measure(truth[k].head<3>(), kNoise, rng);
    if (k == 0) f.init(kT * k, z, kNoise);
    else ASSERT_GE(f.update(kT * k, z, kNoise), 0.0);
  }
  const State6 x = f.state();
  const ModeVector mu = f.mode_probabilities();
  f.predict(f.time() - 1.0);
  EXPECT_LT(f.update(test::measure(truth[9].head<3>(), kNoise, rng), kNoise), 0.0);
  EXPECT_LT(f.update(f.time() - 1.0, test::measure(truth[9].head<3>(), kNoise, rng), kNoise), 0.0);
  EXPECT_EQ((f.state() - x).norm(), 0.0);
  EXPECT_EQ((f.mode_probabilities() - mu).norm(), 0.0);
  EXPECT_GE(f.update(f.time() + kT, test::measure(truth[10].head<3>(), kNoise, rng), kNoise), 0.0);

  ImmConfig bad;
  bad.transition = ModeMatrix::Constant(5, 5, 0.3);  // rows sum to 1.5
  EXPECT_THROW(ImmFilter{bad}, std::invalid_argument);
  ImmConfig none;
  none.models.clear();
  EXPECT_THROW(ImmFilter{none}, std::invalid_argument);
  ImmConfig prior;
  prior.initial_probabilities = {0.5, 0.5};
  EXPECT_THROW(ImmFilter{prior}, std::invalid_argument);
}

// --- EMA-IMM ------------------------------------------------------------------------------------
// The EMA mechanism (the expected model following the turn rate, the sliding group) is tested
// with the paper's process noise (q_cv 0.5, q_turn 2, q_v 0.1): small turn-model noise is what
// lets the models tell turn rates apart. radreg's defaults (ema_imm.hpp: 0.1 / 200 / 0.03,
// chosen on realistic trajectories) trade that discrimination for accuracy on real aircraft.
EmaImmConfig paper_q() {
  EmaImmConfig c;
  c.q_cv_horizontal = 0.5;
  c.q_turn_horizontal = 2.0;
  c.q_vertical = 0.1;
  return c;
}

TEST(EmaImm, ExpectedModelTracksTheTrueTurnRate) {
  auto expected = [](const EmaImmFilter& f) { return f.expected_turn_rate_dps(); };
  // 2.25 lies between grid points; 5 lies outside the fixed IMM's set.
  for (double rate : {3.0, -3.0, 2.25, 5.0}) {
    const ModeStats m = mode_stats(rate, 20, EmaImmFilter{paper_q()}, expected);
    EXPECT_NEAR(m.expected_rate_turn, rate, 0.3) << rate;
    EXPECT_NEAR(m.expected_rate_straight, 0.0, 0.2) << rate;
    EXPECT_GT(m.p_turn_sign, 0.9) << rate;
    EXPECT_GT(m.p_straight, 0.85) << rate;
    // The group's centre has moved to the grid (step 1.5 °/s) next to the true rate.
    EXPECT_NEAR(m.centre_end_of_turn, rate, 0.76) << rate;
  }
}

TEST(EmaImm, AccuracyOnTurnsVersusFixedImm) {
  for (double rate : {3.0, -3.0, 2.25, 1.0}) {
    const auto truth = turning_track(rate);
    const Errors imm = mc_errors(truth, 20, 100, 160, ImmFilter{});
    const Errors ema = mc_errors(truth, 20, 100, 160, EmaImmFilter{paper_q()});
    // Rates the fixed set holds (or nearly): same accuracy within 10 %.
    EXPECT_LT(ema.rms_turn, 1.10 * imm.rms_turn) << rate << ": " << ema.rms_turn << " vs " << imm.rms_turn;
    EXPECT_LT(ema.rms_all, 1.05 * imm.rms_all) << rate;
  }
  // A rate outside the fixed set: the variable structure follows it, the fixed IMM cannot.
  const auto truth = turning_track(5.0);
  const Errors imm = mc_errors(truth, 20, 100, 160, ImmFilter{});
  const Errors ema = mc_errors(truth, 20, 100, 160, EmaImmFilter{paper_q()});
  EXPECT_LT(ema.rms_turn, 0.7 * imm.rms_turn) << ema.rms_turn << " vs " << imm.rms_turn;
  // Straight flight: no loss.
  const auto straight = test::fly(start_state(), {{400.0, 0.0}}, kT);
  const Errors imm_s = mc_errors(straight, 20, 0, 400, ImmFilter{});
  const Errors ema_s = mc_errors(straight, 20, 0, 400, EmaImmFilter{});
  EXPECT_LT(ema_s.rms_all, 1.05 * imm_s.rms_all);
}

TEST(EmaImm, NotOverconfidentOnStraightTracks) {
  constexpr int kRuns = 50, kSteps = 100, kFirst = 5;
  // (the synthetic truth's random accelerations, q = 1 and 0.5 m²/s³, match the paper's q)
  const NeesSummary a = summarise(mean_nees(EmaImmFilter{paper_q()}, 1.0, kRuns, kSteps), kRuns, kFirst);
  EXPECT_GE(a.inside, 0.75);
  EXPECT_LE(a.above, 0.05);
  EXPECT_NEAR(a.grand_mean, 6.0, 0.75);
  const NeesSummary b = summarise(mean_nees(EmaImmFilter{paper_q()}, 0.5, kRuns, kSteps), kRuns, kFirst);
  EXPECT_LE(b.above, 0.05);
  EXPECT_GT(b.grand_mean, 4.5);
}

TEST(EmaImm, GroupStructure) {
  EmaImmFilter f;
  f.init(0.0, Polar{90e3, 330.0, 5.0}, kNoise);
  ASSERT_EQ(f.model_count(), 4);  // centre ± 1 grid step + the expected model
  EXPECT_EQ(f.mode(0).model.turn_rate_dps, -1.5);
  EXPECT_EQ(f.mode(1).model.turn_rate_dps, 0.0);
  EXPECT_EQ(f.mode(2).model.turn_rate_dps, 1.5);
  EXPECT_EQ(f.grid_index(3), -1);
  EXPECT_EQ(f.centre_turn_rate_dps(), 0.0);
  // Along a 5 °/s turn the group slides up to the grid's end, keeping kMax models or fewer.
  std::mt19937_64 rng(2);
  const auto truth = turning_track(5.0, 120.0);
  EmaImmFilter g;
  int max_models = 0;
  test::run_filter(g, truth, kT, kNoise, rng, [&](std::size_t k, const EmaImmFilter& h, const State6&) {
    max_models = std::max(max_models, h.model_count());
    double total = 0.0;
    for (int i = 0; i < h.model_count(); ++i) total += h.mode(i).probability;
    EXPECT_NEAR(total, 1.0, 1e-9) << k;
    for (int i = 1; i + 1 < h.model_count(); ++i)  // grid models in increasing rate
      EXPECT_LT(h.mode(i - 1).model.turn_rate_dps, h.mode(i).model.turn_rate_dps);
  });
  EXPECT_LE(max_models, 4);
  EXPECT_GE(g.switch_count(), 4);  // 0 → 1.5 → 3 → 4.5 (→ 6) and back down to 0
  EXPECT_EQ(g.centre_turn_rate_dps(), 0.0);
  // The grid must increase.
  EmaImmConfig bad;
  bad.turn_rate_grid_dps = {0.0, 1.0, 1.0};
  EXPECT_THROW(EmaImmFilter{bad}, std::invalid_argument);
}

TEST(EmaImm, RejectsOutOfOrder) {
  EmaImmFilter f;
  std::mt19937_64 rng(9);
  const auto truth = turning_track(3.0);
  for (int k = 0; k < 5; ++k) {
    const Polar z = test::measure(truth[k].head<3>(), kNoise, rng);
    if (k == 0) f.init(kT * k, z, kNoise);
    else ASSERT_GE(f.update(kT * k, z, kNoise), 0.0);
  }
  const State6 x = f.state();
  EXPECT_LT(f.update(f.time() - 0.5, test::measure(truth[4].head<3>(), kNoise, rng), kNoise), 0.0);
  f.predict(f.time() - 0.5);
  EXPECT_LT(f.update(test::measure(truth[4].head<3>(), kNoise, rng), kNoise), 0.0);
  EXPECT_EQ((f.state() - x).norm(), 0.0);
}

}  // namespace
}  // namespace radreg
