#include <iostream>

#include "sections.hpp"

namespace radreg::bench {
namespace {

struct RateOutcome {
  double rate = 0, achieved = 0;
  std::uint64_t published = 0, received_daemon = 0, lost = 0, adsb = 0;
  double first_p50 = NAN, last_p50 = NAN, p99 = NAN;
  bool ok = false;
  std::string why;
};

RateOutcome sustained(Env& env, Bench& b, double rate, double duration_s) {
  Traffic tr(single_radar_traffic());
  b.matcher.reset(&tr);
  Daemon d(env, b, tr.config().sites);
  std::uint64_t j = 0, m = 0;
  const auto w = stream(b, tr, j, 2 * static_cast<std::uint64_t>(tr.config().tracks), 2000.0, m);  // warm-up
  j += w.plots;
  drain(b, std::chrono::seconds(10));
  const std::uint64_t before = b.matcher.size();
  const StreamResult s = stream(b, tr, j, static_cast<std::uint64_t>(rate * duration_s), rate, m);
  drain(b, std::chrono::seconds(30));
  const std::uint64_t published = b.matcher.size();
  b.wait_counter(Counter::kPlotReceived, published, std::chrono::seconds(3));
  RateOutcome o;
  o.rate = rate;
  o.achieved = s.achieved;
  o.published = published - before;
  o.adsb = s.adsb;
  o.received_daemon = b.counter(Counter::kPlotReceived) - before;
  const LatencyFigures f = figures(b, s);
  o.lost = f.lost;
  o.first_p50 = f.first_p50;
  o.last_p50 = f.last_p50;
  o.p99 = f.total.p99;
  const bool late = !(f.last_p50 <= 2.0 * f.first_p50 + 2000.0);  // a backlog grows by ms per s
  if (!d.running()) o.why = "radregd died";
  else if (s.achieved < 0.97 * rate) o.why = "publisher behind (" + fmt(s.achieved, 0) + "/s)";
  else if (o.received_daemon < o.published) o.why = "radregd lost input";
  else if (o.lost > 0) o.why = "FilteredTracks missing";
  else if (late) o.why = "latency growing";
  o.ok = o.why.empty();
  d.stop();
  b.matcher.detach();
  return o;
}

}  // namespace

void section_throughput(Env& env, Bench& b) {
  const double dur = env.opt.duration_s > 0 ? env.opt.duration_s : env.opt.quick ? 10.0 : 60.0;
  std::cout << "\n== sustained throughput: paced plots for " << fmt(dur, 0)
            << " s per rate (1 radar, 1000 tracks, ADS-B for 100); pass = nothing lost and p50(last 10 %) <= "
               "2 x p50(first 10 %) + 2 ms\n";
  std::cout << "  " << pad("target/s", 9) << rpad("achieved", 9) << rpad("ADS-B/s", 8) << rpad("published", 11)
            << rpad("radregd rx", 11) << rpad("lost", 8) << rpad("p50 first", 10) << rpad("p50 last", 10) << rpad("p99", 10)
            << "   verdict\n";
  double best = 0;
  auto row = [&](double rate) {
    RateOutcome o;
    try {
      o = sustained(env, b, rate, dur);
    } catch (const std::exception& e) {
      std::cout << "  " << fmt(rate, 0) << ": " << e.what() << "\n";
      g_problem = true;
      return false;
    }
    std::cout << "  " << pad(fmt(o.rate, 0), 9) << rpad(fmt(o.achieved, 0), 9)
              << rpad(fmt(static_cast<double>(o.adsb) / dur, 0), 8) << rpad(std::to_string(o.published), 11)
              << rpad(std::to_string(o.received_daemon), 11) << rpad(std::to_string(o.lost), 8) << rpad(us(o.first_p50), 10)
              << rpad(us(o.last_p50), 10) << rpad(us(o.p99), 10) << "   " << (o.ok ? "ok" : "FAIL: " + o.why) << std::endl;
    if (o.ok) best = std::max(best, rate);
    return o.ok;
  };
  const std::vector<double> rates{5000, 10000, 20000, 30000, 40000, 50000, 60000, 80000};
  double failed = 0;
  for (double rate : rates)
    if (!row(rate)) {
      failed = rate;
      break;
    }
  // one bisection step between the last rate kept and the first one lost
  if (failed > 0 && failed - best >= 5000) row(std::round((best + failed) / 2 / 1000) * 1000);
  std::cout << "  highest sustained rate: " << (best > 0 ? fmt(best, 0) + " plots/s" : "none of the rates tried") << "\n";
}

}  // namespace radreg::bench
