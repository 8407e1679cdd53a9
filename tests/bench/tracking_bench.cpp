// Per-plot cost of the tracking filters: predict + update of one plot on a track already running
// (4 s period, ~90 km, 40 m / 0.1° / 0.15°), for CV, IMM (5 models), EMA-IMM (4 active models)
// and α-β. Also the PlotTracker's cost per plot in a scan with 50 targets.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "geo/frames.hpp"
#include "tracking/alpha_beta.hpp"
#include "tracking/ema_imm.hpp"
#include "tracking/imm.hpp"
#include "tracking/kalman.hpp"
#include "tracking/plot_tracker.hpp"

namespace {

using namespace radreg;

const MeasurementNoise kNoise{40.0, 0.1, 0.15};
constexpr double kT = 4.0;

// A circuit of straight legs and 3 °/s turns, precomputed measurements (cycled).
std::vector<Polar> plots(int n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Polar> out;
  double e = -40e3, nn = 80e3, ve = 200.0, vn = 0.0;
  const double w = 3.0 * 3.14159265358979 / 180.0;
  for (int k = 0; k < n; ++k) {
    const bool turning = (k / 15) % 2 == 1;
    if (turning) {
      const double s = std::sin(w * kT), c = std::cos(w * kT);
      e += (s * ve - (1 - c) * vn) / w;
      nn += ((1 - c) * ve + s * vn) / w;
      const double ve2 = c * ve - s * vn;
      vn = s * ve + c * vn;
      ve = ve2;
    } else {
      e += ve * kT;
      nn += vn * kT;
    }
    Polar p = enu_to_polar(Vec3(e, nn, 8000.0));
    p.range_m += 40.0 * g(rng);
    p.azimuth_deg = wrap_360(p.azimuth_deg + 0.1 * g(rng));
    p.elevation_deg += 0.15 * g(rng);
    out.push_back(p);
  }
  return out;
}

template <class Filter>
void run(benchmark::State& state, Filter f) {
  const std::vector<Polar> z = plots(600);
  Time t = 0.0;
  f.init(t, z[0], kNoise);
  std::size_t k = 1;
  for (auto _ : state) {
    t += kT;
    benchmark::DoNotOptimize(f.update(t, z[k], kNoise));
    if (++k == z.size()) {  // restart the circuit (outside the steady state only once per 600)
      state.PauseTiming();
      k = 1;
      f.init(t, z[0], kNoise);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CvUpdate(benchmark::State& s) { run(s, CvFilter{}); }
void BM_ImmUpdate(benchmark::State& s) { run(s, ImmFilter{}); }
void BM_EmaImmUpdate(benchmark::State& s) { run(s, EmaImmFilter{}); }

void BM_AlphaBetaUpdate(benchmark::State& state) {
  const std::vector<Polar> z = plots(600);
  AlphaBetaFilter f(alpha_beta_gains(0.5, 0.1, kT, Vec3(150.0, 150.0, 250.0)));
  Time t = 0.0;
  f.init(t, z[0]);
  std::size_t k = 1;
  for (auto _ : state) {
    t += kT;
    benchmark::DoNotOptimize(f.update(t, z[k]));
    if (++k == z.size()) k = 1;
  }
  state.SetItemsProcessed(state.iterations());
}

// 50 targets on parallel tracks 5 km apart plus 20 clutter plots per scan: cost per plot.
void BM_PlotTrackerPerPlot(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  PlotTracker tracker;
  int scan = 0;
  std::size_t plots_done = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::pair<Time, Polar>> scan_plots;
    for (int i = 0; i < 50; ++i) {
      const Time t = kT * scan;
      const Vec3 p(-120e3 + 5e3 * i, -60e3 + 220.0 * t, 9000.0);
      Polar z = enu_to_polar(p);
      z.range_m += 40.0 * g(rng);
      z.azimuth_deg = wrap_360(z.azimuth_deg + 0.1 * g(rng));
      z.elevation_deg += 0.15 * g(rng);
      scan_plots.push_back({t + kT * z.azimuth_deg / 360.0, z});
    }
    for (int c = 0; c < 20; ++c) {
      Polar z{20e3 + 130e3 * u(rng), 360.0 * u(rng), 10.0 * u(rng)};
      scan_plots.push_back({kT * scan + kT * z.azimuth_deg / 360.0, z});
    }
    std::sort(scan_plots.begin(), scan_plots.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    state.ResumeTiming();
    for (const auto& [t, z] : scan_plots) benchmark::DoNotOptimize(tracker.process(t, z, kNoise));
    plots_done += scan_plots.size();
    ++scan;
    if (scan == 60) {  // keep targets in coverage
      state.PauseTiming();
      tracker = PlotTracker{};
      scan = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(plots_done));
}

BENCHMARK(BM_CvUpdate);
BENCHMARK(BM_ImmUpdate);
BENCHMARK(BM_EmaImmUpdate);
BENCHMARK(BM_AlphaBetaUpdate);
BENCHMARK(BM_PlotTrackerPerPlot)->Unit(benchmark::kMicrosecond);

}  // namespace
