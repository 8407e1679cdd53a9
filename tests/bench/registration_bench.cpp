// Bias estimation per 100 tracks (~200 plots each, 4 s scans): the rigid pipeline of paper §2.1
// (RANSAC → ICP per track → GA → ML refit), the polar estimator, the full estimate_bias with model
// choice, and the baselines. Data: tests/unit/registration/synthetic.hpp (paper scenario 2-like
// rigid bias and noise; primary-polar-like polar bias and noise).
#include <benchmark/benchmark.h>

#include "../unit/registration/synthetic.hpp"
#include "registration/kalman_h.hpp"
#include "registration/ml_registration.hpp"
#include "registration/registration.hpp"

using namespace radreg;

namespace {

const synth::Data& cartesian_data() {
  static const synth::Data d = [] {
    synth::Config c;
    c.tracks = 100;
    c.points = 200;
    c.seed = 11;
    c.rigid = synth::paper_rigid(11);
    c.cartesian_sigma_m = Vec3(50.0, 100.0, 100.0);
    return synth::make(c);
  }();
  return d;
}

const synth::Data& polar_data() {
  static const synth::Data d = [] {
    synth::Config c;
    c.tracks = 100;
    c.points = 200;
    c.seed = 12;
    c.model = synth::ErrorModel::kPolar;
    c.polar = synth::primary_polar();
    return synth::make(c);
  }();
  return d;
}

void BM_RigidCandidates(benchmark::State& st) {
  const auto& d = cartesian_data();
  const RigidEstimatorConfig cfg;
  const Prior prior;
  for (auto _ : st) {
    const auto clouds = group_by_track(d.pairs, cfg.min_track_points);
    benchmark::DoNotOptimize(rigid_candidates(clouds, cfg, prior));
  }
  st.counters["pairs"] = static_cast<double>(d.pairs.size());
}
BENCHMARK(BM_RigidCandidates)->Unit(benchmark::kMillisecond);

void BM_RigidPipeline(benchmark::State& st) {
  const auto& d = cartesian_data();
  const RigidEstimatorConfig cfg;
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(fit_rigid_bias(d.pairs, cfg, prior));
  st.counters["pairs"] = static_cast<double>(d.pairs.size());
}
BENCHMARK(BM_RigidPipeline)->Unit(benchmark::kMillisecond);

void BM_RigidPipelinePaperOnly(benchmark::State& st) {  // no ML refit: the paper's method
  const auto& d = cartesian_data();
  RigidEstimatorConfig cfg;
  cfg.refine = false;
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(fit_rigid_bias(d.pairs, cfg, prior));
}
BENCHMARK(BM_RigidPipelinePaperOnly)->Unit(benchmark::kMillisecond);

void BM_Polar(benchmark::State& st) {
  const auto& d = polar_data();
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(estimate_polar_bias(d.pairs, prior));
  st.counters["pairs"] = static_cast<double>(d.pairs.size());
}
BENCHMARK(BM_Polar)->Unit(benchmark::kMillisecond);

void BM_EstimateBiasCartesian(benchmark::State& st) {
  const auto& d = cartesian_data();
  const RegistrationConfig cfg;
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(estimate_bias(d.pairs, cfg, prior));
}
BENCHMARK(BM_EstimateBiasCartesian)->Unit(benchmark::kMillisecond);

void BM_EstimateBiasPolar(benchmark::State& st) {
  const auto& d = polar_data();
  const RegistrationConfig cfg;
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(estimate_bias(d.pairs, cfg, prior));
}
BENCHMARK(BM_EstimateBiasPolar)->Unit(benchmark::kMillisecond);

void BM_MlPolarBaseline(benchmark::State& st) {
  const auto& d = polar_data();
  for (auto _ : st) benchmark::DoNotOptimize(ml_register_polar(d.pairs));
}
BENCHMARK(BM_MlPolarBaseline)->Unit(benchmark::kMillisecond);

void BM_KalmanHBaseline(benchmark::State& st) {
  const auto& d = cartesian_data();
  const Prior prior;
  for (auto _ : st) benchmark::DoNotOptimize(kalman_h_register(d.pairs, prior));
}
BENCHMARK(BM_KalmanHBaseline)->Unit(benchmark::kMillisecond);

}  // namespace
