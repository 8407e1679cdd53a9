// The textbook two-model IMM radreg-eval's `reference` uses (tools/eval/reference.hpp): CV with
// low q and CV with high q in ImmFilter. On a straight + turning target it beats each of its
// models where that model is wrong: the low-q CV in the turn, the high-q CV on the straight legs.
// And its converted-measurement interface is the polar one's.
#include "tracking/imm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "test_util.hpp"
#include "tracking/kalman.hpp"

namespace radreg {
namespace {

const MeasurementNoise kNoise{40.0, 0.1, 0.15};
constexpr double kT = 4.0;
constexpr double kQLow = 0.1, kQHigh = 100.0;
// straight 300 s, a 3 deg/s turn for 60 s (~10.5 m/s^2 at 200 m/s), straight 400 s
constexpr double kTurnFrom = 300.0, kTurnTo = 360.0;

State6 start_state() {
  State6 x;
  x << -40e3, 60e3, 8000.0, 200.0, 0.0, 0.0;
  return x;
}

ImmConfig two_cv() {
  ImmConfig c;
  c.models = {MotionModel{0.0, kQLow, kQLow}, MotionModel{0.0, kQHigh, kQHigh}};
  c.p_stay = 0.95;
  return c;
}

CvFilter cv(double q) {
  CvConfig c;
  c.q_horizontal = c.q_vertical = q;
  return CvFilter(c);
}

struct SegmentRms {
  double straight = 0.0;  // position RMS on the straight legs (after 60 s, and from 200 s after the turn)
  double turn = 0.0;      // position RMS inside the turn and 20 s after
};

template <class Filter>
SegmentRms rms(const Filter& proto, const std::vector<State6>& truth, int runs) {
  double ss = 0, st = 0;
  int ns = 0, nt = 0;
  for (int r = 0; r < runs; ++r) {
    std::mt19937_64 rng(900 + r);
    Filter f = proto;
    test::run_filter(f, truth, kT, kNoise, rng, [&](std::size_t k, const Filter& g, const State6& x) {
      const double t = kT * static_cast<double>(k);
      const double e2 = (g.position() - x.head<3>()).squaredNorm();
      if (t > kTurnFrom && t <= kTurnTo + 20.0) st += e2, ++nt;
      else if ((t >= 60.0 && t <= kTurnFrom) || t >= kTurnTo + 200.0) ss += e2, ++ns;
    });
  }
  return {std::sqrt(ss / ns), std::sqrt(st / nt)};
}

TEST(TwoModelImm, BeatsEachOfItsModelsWhereThatModelIsWrong) {
  const std::vector<State6> truth =
      test::fly(start_state(), {{kTurnFrom, 0.0}, {kTurnTo - kTurnFrom, 3.0}, {400.0, 0.0}}, kT);
  constexpr int kRuns = 30;
  const SegmentRms imm = rms(ImmFilter(two_cv()), truth, kRuns);
  const SegmentRms low = rms(cv(kQLow), truth, kRuns);
  const SegmentRms high = rms(cv(kQHigh), truth, kRuns);
  // in the turn the low-q CV lags; on the straight legs the high-q CV follows the noise
  EXPECT_LT(imm.turn, 0.8 * low.turn) << "IMM " << imm.turn << " m, CV low q " << low.turn << " m";
  EXPECT_LT(imm.straight, 0.9 * high.straight) << "IMM " << imm.straight << " m, CV high q " << high.straight << " m";
  // and each single model is where it should be: the low q is better straight, the high q in the turn
  EXPECT_LT(low.straight, high.straight);
  EXPECT_LT(high.turn, low.turn);
  std::cout << "position RMS straight / turn: IMM " << imm.straight << " / " << imm.turn << " m, CV low q " << low.straight
            << " / " << low.turn << " m, CV high q " << high.straight << " / " << high.turn << " m\n";
}

TEST(TwoModelImm, ConvertedMeasurementInterfaceIsThePolarOne) {
  const std::vector<State6> truth = test::fly(start_state(), {{200.0, 0.0}, {40.0, 2.0}}, kT);
  std::mt19937_64 rng(5);
  ImmFilter a(two_cv()), b(two_cv());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Time t = 1.6e9 + kT * static_cast<double>(k);
    const Polar z = test::measure(truth[k].head<3>(), kNoise, rng);
    const ConvertedMeasurement m = convert_measurement(z, kNoise);
    if (k == 0) {
      a.init(t, z, kNoise);
      b.init(t, m);
      continue;
    }
    const double na = a.update(t, z, kNoise), nb = b.update(t, m);
    EXPECT_NEAR(na, nb, 1e-9);
    EXPECT_LT((a.state() - b.state()).norm(), 1e-6);
  }
  EXPECT_EQ(b.update(1.0, convert_measurement(Polar{}, kNoise)), kRejected);  // out of order
}

}  // namespace
}  // namespace radreg
