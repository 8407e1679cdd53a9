// Association time per radar scan at 100 and 500 targets (goal: <= 1 ms per scan at 500).
// Scene: targets on straight random tracks within 150 km of the radar at 1-12 km, 120-260 m/s,
// 10 % non-cooperative; radar plots every 4 s (150 m noise, (250, -300, 350) m offset), ADS-B
// at 1 Hz. Each iteration is one scan in steady state (windows full, after a 2-minute warm-up):
//   BM_AssociateScan       add_scan(plots of the scan) + take_matched_pairs()
//   BM_AssociateScanIngest the same plus add_adsb() of the scan's ADS-B reports (~4 per flight)
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "association/associator.hpp"
#include "../unit/association/scene.hpp"

using namespace radreg;
using namespace radreg::testing;

namespace {

struct Prepared {
  Scene scene;
  std::vector<std::pair<std::size_t, std::size_t>> plot_range, adsb_range;  // per scan
};

const Prepared& prepared(int n) {
  static std::map<int, Prepared> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SceneTarget> targets;
  for (int i = 0; i < n; ++i) {
    const double r = 150e3 * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
    const double hdg = 2 * M_PI * u(rng), speed = 120.0 + 140.0 * u(rng);
    const Eigen::Vector3d p0(r * std::sin(a), r * std::cos(a), 1000.0 + 11000.0 * u(rng));
    const Eigen::Vector3d v(speed * std::sin(hdg), speed * std::cos(hdg), 0.0);
    const bool coop = u(rng) > 0.1;
    targets.emplace_back(static_cast<TrackNumber>(i + 1),
                         coop ? std::optional<Icao24>(0x400000u + static_cast<Icao24>(i)) : std::nullopt,
                         straight(p0, v));
  }
  SceneConfig c;
  c.duration_s = 480.0;
  c.seed = 7;
  Prepared p;
  p.scene = make_scene(targets, c);
  std::size_t pi = 0, ai = 0;
  const auto& sc = p.scene;
  for (double end = c.t0 + c.scan_period_s; pi < sc.plots.size(); end += c.scan_period_s) {
    const std::size_t a0 = ai, p0 = pi;
    while (ai < sc.adsb.size() && sc.adsb[ai].time <= end) ++ai;
    while (pi < sc.plots.size() && sc.plots[pi].time <= end) ++pi;
    p.adsb_range.emplace_back(a0, ai);
    p.plot_range.emplace_back(p0, pi);
  }
  return cache.emplace(n, std::move(p)).first->second;
}

template <bool kIngest>
void run(benchmark::State& state) {
  const Prepared& p = prepared(static_cast<int>(state.range(0)));
  const RadarFrame frame(SceneConfig{}.site);
  const std::size_t warm = 30;  // 2 minutes: TMP windows (80 s) full, associations made
  std::unique_ptr<Associator> a;
  std::size_t k = 0, plots = 0, scans = 0;
  auto feed_adsb = [&](std::size_t s) {
    for (std::size_t i = p.adsb_range[s].first; i < p.adsb_range[s].second; ++i) a->add_adsb(p.scene.adsb[i]);
  };
  auto scan = [&](std::size_t s) {
    return std::span(p.scene.plots.data() + p.plot_range[s].first,
                     p.plot_range[s].second - p.plot_range[s].first);
  };
  auto reset = [&] {
    a = std::make_unique<Associator>(frame, AssociatorConfig{});
    for (k = 0; k < warm; ++k) {
      feed_adsb(k);
      a->add_scan(scan(k));
      a->take_matched_pairs();
    }
  };
  reset();
  for (auto _ : state) {
    if (k == p.plot_range.size()) {
      state.PauseTiming();
      reset();
      state.ResumeTiming();
    }
    if constexpr (kIngest) {
      feed_adsb(k);
    } else {
      state.PauseTiming();
      feed_adsb(k);
      state.ResumeTiming();
    }
    auto ev = a->add_scan(scan(k));
    auto pairs = a->take_matched_pairs();
    benchmark::DoNotOptimize(ev.data());
    benchmark::DoNotOptimize(pairs.data());
    plots += scan(k).size();
    ++scans;
    ++k;
  }
  const auto st = a->stats();
  state.counters["plots_per_scan"] = static_cast<double>(plots) / static_cast<double>(scans);
  state.counters["clustered_share"] =
      static_cast<double>(st.clusterings) / static_cast<double>(std::max<std::size_t>(st.plots_processed, 1));
  state.counters["associated_tracks"] = 0;
  for (const auto& s : a->states()) state.counters["associated_tracks"] += s.associated ? 1 : 0;
}

void BM_AssociateScan(benchmark::State& state) { run<false>(state); }
void BM_AssociateScanIngest(benchmark::State& state) { run<true>(state); }

}  // namespace

BENCHMARK(BM_AssociateScan)->Arg(100)->Arg(500)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AssociateScanIngest)->Arg(100)->Arg(500)->Unit(benchmark::kMicrosecond);
