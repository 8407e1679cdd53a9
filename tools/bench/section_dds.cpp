#include <signal.h>

#include <iostream>
#include <thread>

#include "dds/adapter.hpp"
#include "dds/reader.hpp"
#include "radregPubSubTypes.h"
#include "sections.hpp"

namespace radreg::bench {

namespace fs = std::filesystem;
namespace rdds = radreg::dds;

std::optional<DdsFigures> section_dds(Env& env, Bench& b) {
  std::cout << "\n== bare DDS round trip: RadarPlot ping-pong with a child process (radregd's QoS and profile; "
            << "no data-sharing)\n";
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  Child pong({self, "--pong", "--domain", std::to_string(env.opt.domain), "--profiles", env.opt.profiles,
              "--participant-profile", env.opt.participant_profile},
             (env.tmp / "pong.log").string());
  if (!b.wait_pong_peer(std::chrono::seconds(15))) {
    std::cout << "  the pong process did not match within 15 s (log " << (env.tmp / "pong.log").string() << ")\n";
    return std::nullopt;
  }
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.time = wall_now();
  p.polar = {85000.0, 123.4, 2.5};
  p.has_mode_c = true;
  p.mode_c_height_m = 9000;
  const msg::RadarPlot proto = rdds::to_msg(p);
  DdsFigures f;
  for (int i = 0; i < 300; ++i) b.ping(static_cast<std::uint32_t>(i), proto);  // warm-up
  std::vector<double> rt;
  rt.reserve(static_cast<std::size_t>(env.opt.pingpong_n));
  for (int i = 0; i < env.opt.pingpong_n; ++i) {
    const double x = b.ping(static_cast<std::uint32_t>(1000000 + i), proto);
    if (std::isfinite(x)) rt.push_back(x);
    else ++f.timeouts;
  }
  f.q = quantiles(rt);
  std::cout << "  " << pad("pings/s", 14) << pad("round trips", 14) << rpad("p50", 10) << rpad("p99", 10) << rpad("max", 10)
            << "   timeouts\n";
  auto row = [&](const std::string& label, const Quantiles& q, std::size_t timeouts) {
    std::cout << "  " << pad(label, 14) << pad(std::to_string(q.n), 14) << rpad(us(q.p50), 10) << rpad(us(q.p99), 10)
              << rpad(us(q.max), 10) << "   " << timeouts << "\n";
  };
  row("back to back", f.q, f.timeouts);
  std::uint32_t seq = 2000000;
  for (double rate : kDaemonRates) {
    if (rate >= kBackToBackRate) continue;
    const int n = std::min(env.opt.pingpong_n, env.opt.quick ? 1000 : 2000);
    std::vector<double> v;
    std::size_t timeouts = 0;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    auto next = Clock::now();
    for (int i = 0; i < n; ++i) {
      std::this_thread::sleep_until(next += period);
      const double x = b.ping(seq++, proto);
      if (std::isfinite(x)) v.push_back(x);
      else ++timeouts;
    }
    f.paced[rate] = quantiles(v);
    row(fmt(rate, 0), f.paced[rate], timeouts);
  }
  pong.stop();
  return f;
}

// The child of the ping-pong echoes every Ping as a Pong from the DDS listener thread (as radregd
// answers a plot from its listener thread).
int run_pong(const Options& o) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  rdds::NodeOptions no;
  no.domain_id = o.domain;
  no.profiles_file = o.profiles;
  no.participant_profile = o.participant_profile;
  no.name = "radreg-bench-pong";
  rdds::Node node(no);
  using fdds::TypeSupport;
  auto* tping = node.topic(kTopicPing, TypeSupport(new msg::RadarPlotPubSubType()));
  auto* tpong = node.topic(kTopicPong, TypeSupport(new msg::RadarPlotPubSubType()));
  fdds::DataWriter* w = node.writer(tpong, rdds::Stream::kTracks, 1);
  auto l = rdds::make_listener<msg::RadarPlot>([w](const msg::RadarPlot& m) { w->write(const_cast<msg::RadarPlot*>(&m)); });
  node.reader(tping, rdds::Stream::kSamples, l.get(), 5000);
  int sig = 0;
  sigwait(&set, &sig);
  return 0;
}

}  // namespace radreg::bench
