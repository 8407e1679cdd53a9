#include "daemon_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace radreg::bench {
namespace {

std::string radar_json(int id, const Geodetic& g) {
  std::ostringstream s;
  s << std::setprecision(10) << "{ \"id\": " << id << ", \"name\": \"bench-" << id << "\", \"site\": { \"lat_deg\": " << g.lat_deg
    << ", \"lon_deg\": " << g.lon_deg << ", \"height_m\": " << g.height_m << " }, \"scan_period_s\": 4.0 }";
  return s.str();
}

}  // namespace

Daemon::Daemon(Env& env, Bench& bench, const std::vector<Geodetic>& sites, const std::string& extra_bias) {
  ++env.daemon_runs;
  instance_ = "bench-" + std::to_string(getpid()) + "-" + std::to_string(env.daemon_runs);
  const std::filesystem::path cfg = env.tmp / (instance_ + ".json");
  {
    std::ofstream f(cfg);
    f << "{ \"instance\": \"" << instance_ << "\", \"dds\": { \"domain_id\": " << env.opt.domain
      << ", \"profiles_file\": \"" << env.opt.profiles << "\"";
    if (!env.opt.participant_profile.empty()) f << ", \"participant_profile\": \"" << env.opt.participant_profile << "\"";
    f << " }, \"radars\": [";
    for (std::size_t i = 0; i < sites.size(); ++i) f << (i ? ", " : "") << radar_json(static_cast<int>(i + 1), sites[i]);
    f << "], \"input\": { \"time_reference\": \"data\" }";
    if (!extra_bias.empty()) f << ", \"bias\": { " << extra_bias << " }";
    f << ", \"status_period_s\": 0.25, \"state_dir\": \"\" }\n";
  }
  log_ = (env.tmp / (instance_ + ".log")).string();
  bench.expect_instance(instance_);
  child_ = std::make_unique<Child>(std::vector<std::string>{env.radregd, "--config", cfg.string()}, log_);
  if (child_->pid() <= 0) throw std::runtime_error("cannot start " + env.radregd);
  if (!bench.wait_daemon(std::chrono::seconds(20)))
    throw std::runtime_error("radregd did not come up on DDS within 20 s (log: " + log_ + ")");
  bench_ = &bench;
}

void Daemon::stop() {
  if (!child_) return;
  const auto t0 = Clock::now();
  if (!child_->stop()) {
    std::cout << "  (radregd did not stop within 20 s of SIGTERM: killed; log " << log_ << ")\n";
    g_problem = true;
  } else if (seconds_since(t0) > 2.0) {
    std::cout << "  (radregd took " << fmt(seconds_since(t0), 1) << " s to stop after SIGTERM)\n";
  }
  child_.reset();
  bench_->wait_no_daemon(std::chrono::seconds(5));
}

StreamResult stream(Bench& b, Traffic& tr, std::uint64_t j0, std::uint64_t n, double rate, std::uint64_t& m) {
  tr.prepare(j0 + n);  // simulate now, not while pacing
  StreamResult r;
  r.seq_from = b.matcher.size();
  const auto start = Clock::now() + std::chrono::milliseconds(20);
  const double dt = 1.0 / rate;
  auto due = [&](std::uint64_t k) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(k) * dt));
  };
  // wake at most every 200 us at high rates (the plots then go out in small bursts, as a radar's do)
  const auto quantum = std::chrono::microseconds(rate > 4000 ? 200 : 0);
  auto last_wake = Clock::now();
  Clock::time_point first{}, last{};
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto d = due(k);
    auto now = Clock::now();
    if (now < d) {
      std::this_thread::sleep_until(std::max(d, last_wake + quantum));
      last_wake = Clock::now();
    }
    const std::uint64_t j = j0 + k;
    const Time t = tr.plot_time(j);
    while (tr.adsb_time(m) <= t) {
      b.publish(tr.adsb(m++));
      ++r.adsb;
    }
    const RadarPlot& p = tr.plot(j);
    b.matcher.sent(p);
    b.publish(p);
    if (k == 0) first = Clock::now();
    ++r.plots;
  }
  last = Clock::now();
  tr.release_before(j0 + n, m);
  r.seq_to = b.matcher.size();
  r.seconds = std::chrono::duration<double>(last - first).count();
  r.achieved = r.plots > 1 && r.seconds > 0 ? static_cast<double>(r.plots - 1) / r.seconds : rate;
  return r;
}

void drain(Bench& b, std::chrono::seconds max) {
  const auto end = Clock::now() + max;
  std::size_t last = b.matcher.matched();
  auto last_change = Clock::now();
  while (Clock::now() < end && b.matcher.matched() < b.matcher.size()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::size_t now = b.matcher.matched();
    if (now != last) {
      last = now;
      last_change = Clock::now();
    } else if (Clock::now() - last_change > std::chrono::seconds(3)) {
      break;
    }
  }
}

LatencyFigures figures(Bench& b, const StreamResult& s) {
  std::vector<float> tot, in;
  b.matcher.latencies(s.seq_from, s.seq_to, tot, in);
  LatencyFigures f;
  std::vector<double> t, i, first, last;
  const std::size_t tenth = tot.size() / 10;
  for (std::size_t k = 0; k < tot.size(); ++k) {
    if (!std::isfinite(tot[k])) {
      ++f.lost;
      continue;
    }
    t.push_back(tot[k]);
    i.push_back(in[k]);
    if (k < tenth) first.push_back(tot[k]);
    if (k >= tot.size() - tenth) last.push_back(tot[k]);
  }
  f.total = quantiles(t);
  f.in = quantiles(i);
  f.first_p50 = quantiles(first).p50;
  f.last_p50 = quantiles(last).p50;
  return f;
}

TrafficConfig single_radar_traffic() {
  TrafficConfig c;
  c.sites = {Geodetic{47.4820, 8.3970, 866.0}};
  c.tracks = 1000;
  c.adsb_every = 10;
  c.adsb_period_s = 2.0;
  c.seed = 7;
  return c;
}

}  // namespace radreg::bench
