// Per-plot cost of the tracking filters: predict + update of one plot on a track already running
// (4 s period, ~90 km, 40 m / 0.1° / 0.15°), for CV, IMM (5 models), EMA-IMM (4 active models)
// and α-β. Also radreg's own tracker per plot at 500 targets and 50 false plots per scan.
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
#include "tracking/tracker.hpp"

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
// radreg's own tracking (tracking/tracker.hpp) on plots without numbers: 500 targets on straight
// legs over the coverage and 50 false plots per scan, 20 scans, fed plot by plot in time order;
// the time per plot (gating against every track, M-of-N, two filter updates per plot).
void BM_OwnTrackerPerPlot(benchmark::State& state) {
  const int targets = static_cast<int>(state.range(0)), clutter = static_cast<int>(state.range(1));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  struct P {
    Time t;
    Polar z;
  };
  std::vector<Vec3> p0(static_cast<std::size_t>(targets)), v(static_cast<std::size_t>(targets));
  for (int i = 0; i < targets; ++i) {
    const double r = 20e3 + 200e3 * u(rng), a = 2.0 * 3.14159265358979 * u(rng), h = 250.0 * (0.5 + u(rng));
    p0[static_cast<std::size_t>(i)] = Vec3(r * std::sin(a), r * std::cos(a), 3000.0 + 9000.0 * u(rng));
    const double b = 2.0 * 3.14159265358979 * u(rng);
    v[static_cast<std::size_t>(i)] = Vec3(h * std::sin(b), h * std::cos(b), 0.0);
  }
  std::vector<P> plots;
  const int scans = 20;
  for (int scan = 0; scan < scans; ++scan) {
    const Time t0 = kT * scan;
    for (int i = 0; i < targets; ++i) {
      const Vec3 p = p0[static_cast<std::size_t>(i)] + v[static_cast<std::size_t>(i)] * t0;
      Polar z = enu_to_polar(p);
      z.range_m += 40.0 * g(rng);
      z.azimuth_deg = wrap_360(z.azimuth_deg + 0.1 * g(rng));
      z.elevation_deg += 0.15 * g(rng);
      plots.push_back({t0 + kT * z.azimuth_deg / 360.0, z});
    }
    for (int c = 0; c < clutter; ++c) {
      const Polar z{1e3 + 220e3 * u(rng), 360.0 * u(rng), 8.0 * u(rng)};
      plots.push_back({t0 + kT * z.azimuth_deg / 360.0, z});
    }
  }
  std::sort(plots.begin(), plots.end(), [](const P& a, const P& b) { return a.t < b.t; });
  TrackerConfig cfg;
  cfg.scan_period_s = kT;
  cfg.numbering = NumberingPolicy::kOwn;
  const RadarPlot untracked;
  std::size_t done = 0, confirmed = 0;
  for (auto _ : state) {
    Tracker tracker(cfg);
    for (const P& p : plots) benchmark::DoNotOptimize(tracker.on_plot(untracked, Measurement{p.t, p.z, kNoise}));
    done += plots.size();
    confirmed = tracker.confirmed_count();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(done));
  state.counters["us_per_plot"] = benchmark::Counter(static_cast<double>(done), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["confirmed_tracks"] = static_cast<double>(confirmed);
}

BENCHMARK(BM_CvUpdate);
BENCHMARK(BM_ImmUpdate);
BENCHMARK(BM_EmaImmUpdate);
BENCHMARK(BM_AlphaBetaUpdate);
BENCHMARK(BM_OwnTrackerPerPlot)->Args({500, 50})->Args({50, 30})->Unit(benchmark::kMillisecond);

}  // namespace
