#include <iostream>
#include <thread>

#include "sections.hpp"

namespace radreg::bench {

void section_daemon(Env& env, Bench& b, const std::optional<DdsFigures>& dds_fig) {
  const double phase_s = env.opt.quick ? 4.0 : 10.0;
  Traffic tr(single_radar_traffic());
  std::cout << "\n== radregd in the loop: plot published -> its FilteredTrack received (1 radar, " << tr.config().tracks
            << " tracks, ADS-B for " << tr.adsb_aircraft() << " of them every " << tr.config().adsb_period_s
            << " s; " << fmt(phase_s, 0) << " s per rate)\n";
  b.matcher.reset(&tr);
  Daemon d(env, b, tr.config().sites);
  std::uint64_t j = 0, m = 0;
  // warm-up: two scans of every track at 2000 plots/s (track initiation, first associations)
  {
    const auto w = stream(b, tr, j, 2 * static_cast<std::uint64_t>(tr.config().tracks), 2000.0, m);
    j += w.plots;
    drain(b, std::chrono::seconds(10));
  }
  std::cout << "  " << pad("plots/s", 9) << rpad("ADS-B/s", 8) << rpad("p50", 9) << rpad("p99", 9) << rpad("max", 9)
            << rpad("p50/DDS", 9) << rpad("p99/DDS", 9) << rpad("in p50", 9) << rpad("hot p50", 9) << rpad("hot p99", 9)
            << rpad("lost", 6) << rpad("attempts", 10) << rpad("biases", 8) << rpad("assoc", 7) << "\n";
  for (double rate : kDaemonRates) {
    const std::uint64_t attempts0 = b.counter(Counter::kBiasAttempts);
    std::size_t nb0 = 0;
    b.biases(&nb0);
    b.take_daemon_latency();
    const auto n = static_cast<std::uint64_t>(rate * phase_s);
    const StreamResult s = stream(b, tr, j, n, rate, m);
    j += s.plots;
    drain(b, std::chrono::seconds(30));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));  // a status or two after the phase
    const LatencyFigures f = figures(b, s);
    const auto hot = b.take_daemon_latency();
    std::vector<double> h50, h99;
    for (const auto& h : hot) {
      h50.push_back(h[0]);
      h99.push_back(h[1]);
    }
    std::size_t nb = 0;
    b.biases(&nb);
    const auto st = b.status();
    std::uint32_t assoc = 0;
    if (st)
      for (const auto& ss : st->sensors()) assoc += ss.associated_tracks();
    const double r50 = dds_fig ? f.total.p50 / dds_fig->at(rate).p50 : NAN;
    const double r99 = dds_fig ? f.total.p99 / dds_fig->at(rate).p99 : NAN;
    std::cout << "  " << pad(fmt(s.achieved, 0), 9) << rpad(fmt(static_cast<double>(s.adsb) / s.seconds, 0), 8)
              << rpad(us(f.total.p50), 9) << rpad(us(f.total.p99), 9) << rpad(us(f.total.max), 9) << rpad(fmt(r50, 1) + "x", 9)
              << rpad(fmt(r99, 1) + "x", 9) << rpad(us(f.in.p50), 9) << rpad(us(quantiles(h50).p50), 9)
              << rpad(us(quantiles(h99).max), 9) << rpad(std::to_string(f.lost), 6)
              << rpad("+" + std::to_string(b.counter(Counter::kBiasAttempts) - attempts0), 10)
              << rpad("+" + std::to_string(nb - nb0), 8) << rpad(std::to_string(assoc), 7) << "\n";
  }
  const std::uint64_t published = b.matcher.size();
  auto named = [&](Counter c) { return std::string(counter_name(c)) + " " + std::to_string(b.counter(c)); };
  std::cout << "  radregd counters: " << named(Counter::kPlotReceived) << " of " << published << " published, "
            << named(Counter::kPlotAccepted) << ", " << named(Counter::kAdsbReceived) << " of " << m << ", "
            << named(Counter::kTrackPublished) << ", " << named(Counter::kBiasAttempts) << ", "
            << named(Counter::kBiasPublished) << "\n";
  for (const auto& [id, bs] : b.biases())
    std::cout << "  last BiasEstimate of radar " << id << ": v" << bs.version << " " << bs.method << ", " << bs.points_used
              << " pairs from " << bs.tracks_used << " tracks, residual " << fmt(bs.residual_before_m, 0) << " -> " << fmt(bs.residual_after_m, 0)
              << " m\n";
  std::cout << "  (p50/DDS, p99/DDS: against the bare round trip paced at the same rate, back to back from "
            << fmt(kBackToBackRate, 0) << "/s; in p50: publish -> radregd's listener, from "
               "FilteredTrack.plot_received_unix_s; hot p50/p99: radregd's own DaemonStatus latency, median of the "
               "per-period p50 / largest per-period p99)\n";
  d.stop();
  b.matcher.detach();
}

}  // namespace radreg::bench
