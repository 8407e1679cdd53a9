#include <iostream>
#include <thread>

#include "sections.hpp"

namespace radreg::bench {

void section_memory(Env& env, Bench& b) {
  // paced below the sustained rate so that radregd takes everything (the window fills with all of it)
  const double window_s = env.opt.quick ? 120.0 : 1200.0;
  const double data_s = window_s + 120.0;
  const double rate = 4000.0;
  TrafficConfig c;
  for (int r = 0; r < 10; ++r) c.sites.push_back(Geodetic{46.3 + 1.4 * (r / 5), 6.2 + 2.0 * (r % 5), 500.0});
  c.tracks = 4000;
  c.adsb_every = 4;
  c.adsb_period_s = 2.0;
  c.seed = 11;
  c.lifetime_s = std::max(1200.0, data_s + 300.0);
  c.no_end_s = data_s;  // no track ends during the run: 4000 live tracks
  Traffic tr(c);
  const auto n = static_cast<std::uint64_t>(data_s * tr.plot_data_rate());
  std::cout << "\n== memory: radregd with " << c.tracks << " tracks over " << c.sites.size() << " radars, ADS-B for "
            << tr.adsb_aircraft() << ", bias window " << fmt(window_s, 0) << " s filled (" << fmt(data_s, 0) << " s of data, "
            << n << " plots at " << fmt(rate, 0) << "/s)\n";
  b.matcher.reset(&tr);
  Daemon d(env, b, c.sites, "\"window_s\": " + fmt(window_s, 0));
  const ProcMem idle = proc_mem(d.pid());
  std::uint64_t m = 0;
  const StreamResult s = stream(b, tr, 0, n, rate, m);
  drain(b, std::chrono::seconds(60));
  b.wait_counter(Counter::kPlotReceived, s.plots, std::chrono::seconds(3));
  // let the worker finish a recompute on the full window
  std::this_thread::sleep_for(std::chrono::seconds(env.opt.quick ? 3 : 8));
  const ProcMem full = proc_mem(d.pid());
  const LatencyFigures f = figures(b, s);
  std::size_t tracks = 0, assoc = 0;
  if (const auto st = b.status())
    for (const auto& ss : st->sensors()) {
      tracks += ss.tracks();
      assoc += ss.associated_tracks();
    }
  std::uint64_t points = 0;
  double span = 0;
  const auto bs = b.biases();
  std::string ids;
  for (const auto& [id, x] : bs) {
    points += x.points_used;
    span = std::max(span, x.valid_to - x.valid_from);
    ids += (ids.empty() ? "" : ",") + std::to_string(id);
  }
  std::cout << "  radregd VmHWM (peak RSS): " << fmt(full.hwm_mb, 1) << " MiB (VmRSS now " << fmt(full.rss_mb, 1)
            << " MiB; after start-up, before data: " << fmt(idle.hwm_mb, 1) << " MiB)\n";
  std::cout << "  live tracks " << tracks << ", associated " << assoc << "; last BiasEstimates: " << bs.size() << " radars ("
            << ids << "), " << points << " pairs in all, longest window " << fmt(span, 0) << " s; "
            << counter_name(Counter::kPlotReceived) << " " << b.counter(Counter::kPlotReceived) << " of " << s.plots << ", "
            << counter_name(Counter::kAdsbReceived) << " " << b.counter(Counter::kAdsbReceived) << " of " << s.adsb
            << ", FilteredTracks lost " << f.lost << ", achieved " << fmt(s.achieved, 0) << " plots/s, p50 "
            << us(f.total.p50) << " p99 " << us(f.total.p99) << "\n";
  d.stop();
  b.matcher.detach();
}

}  // namespace radreg::bench
