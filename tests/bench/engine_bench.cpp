// radregd's hot path without the network: one plot through RadarEngine::on_plot (bias
// correction, EMA-IMM update, geodetic output, inbox) and the DDS type conversions around it, with
// 1000 live tracks and a rigid bias installed. Compare with the daemon-in-the-loop "hot p50" of
// radreg-bench: the rest of that figure is Fast DDS's write.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "dds/adapter.hpp"
#include "engine.hpp"

namespace {

using namespace radreg;

constexpr int kTracks = 1000;
constexpr double kScan = 4.0;

struct Setup {
  DaemonConfig cfg;
  std::unique_ptr<RadarEngine> engine;
  Setup() {
    RadarConfig r;
    r.id = 1;
    r.site = {47.48, 8.40, 866.0};
    r.scan_period_s = kScan;
    cfg.restart.radars = {r};
    engine = std::make_unique<RadarEngine>(r, cfg.restart.filter, cfg.restart.bias);
    auto b = std::make_shared<BiasSnapshot>();
    b->estimate.version = 1;
    b->estimate.bias.model = BiasModel::kRigid;
    b->estimate.bias.rigid.translation_m = Vec3(200.0, 200.0, 400.0);
    b->noise = {60.0, 0.08, 0.1};
    engine->install(b);
  }
};

RadarPlot plot_of(int track, double t) {
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.track_number = static_cast<TrackNumber>(track + 1);
  p.time = t;
  // radial legs at 220 m/s, spread in azimuth and range
  p.polar = {20000.0 + 90.0 * track + 220.0 * (t - 1.7e9), 0.36 * track, 1.0 + 0.002 * track};
  return p;
}

void BM_EngineOnPlot(benchmark::State& state) {
  Setup s;
  FilteredTrack ft;
  Reject rj;
  double t = 1.7e9;
  int k = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    const RadarPlot p = plot_of(k, t + kScan / kTracks * k);
    benchmark::DoNotOptimize(s.engine->on_plot(p, ft, rj));
    if (++k == kTracks) {
      k = 0;
      t += kScan;
      state.PauseTiming();
      s.engine->associate();  // the worker empties the inbox once per scan
      state.ResumeTiming();
    }
    ++n;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_EngineOnPlot);

void BM_AdapterRoundTrip(benchmark::State& state) {
  Setup s;
  FilteredTrack ft;
  Reject rj;
  msg::RadarPlot in = dds::to_msg(plot_of(3, 1.7e9));
  s.engine->on_plot(dds::from_msg(in), ft, rj);
  msg::FilteredTrack out;
  for (auto _ : state) {
    const RadarPlot p = dds::from_msg(in);
    benchmark::DoNotOptimize(p);
    dds::to_msg(ft, 1.7e9, out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AdapterRoundTrip);

}  // namespace
