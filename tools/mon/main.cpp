// radreg-mon: a terminal monitor of running radregd instances, over DDS (DaemonStatus and
// BiasEstimate). A live table per radar: bias, its age and version, tracks, associations,
// rejected samples by reason, hot-path latency. `--once --json` prints one snapshot for scripts;
// `--format openmetrics|prometheus` prints metrics for Prometheus or node-exporter (metrics.hpp).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/args.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "dds/reader.hpp"
#include "dds/status.hpp"
#include "mon/metrics.hpp"
#include "radregPubSubTypes.h"

namespace rd = radreg::dds;
using radreg::BiasEstimate;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct State {
  std::mutex mu;
  std::map<std::string, radreg::msg::DaemonStatus> status;  // by instance
  std::map<std::uint32_t, BiasEstimate> bias;                // by sensor
};

nlohmann::json snapshot(State& st) {
  std::lock_guard lk(st.mu);
  nlohmann::json j;
  j["instances"] = nlohmann::json::array();
  for (const auto& [name, s] : st.status) {
    nlohmann::json i{{"instance", name}, {"time_unix_s", s.time_unix_s()}, {"uptime_s", s.uptime_s()},
                     {"queue_depth", s.queue_depth()},
                     {"latency_us", {{"p50", s.latency_p50_us()}, {"p99", s.latency_p99_us()}, {"max", s.latency_max_us()}}}};
    for (const auto& c : s.counters()) i["counters"][c.name().to_string()] = c.value();
    i["sensors"] = nlohmann::json::array();
    for (const auto& ss : s.sensors()) {
      nlohmann::json r{{"sensor", ss.sensor_id()}, {"bias_version", ss.bias_version()}, {"bias_age_s", ss.bias_age_s()},
                       {"bias_stale", ss.bias_stale()}, {"adsb_traffic", ss.adsb_traffic()}, {"tracks", ss.tracks()},
                       {"associated_tracks", ss.associated_tracks()}, {"mean_tmp", ss.mean_tmp()}};
      const auto b = st.bias.find(ss.sensor_id());
      if (b != st.bias.end()) {
        const auto& e = b->second;
        r["bias"] = {{"method", e.method}, {"model", static_cast<int>(e.bias.model)},
                     {"translation_m", {e.bias.rigid.translation_m.x(), e.bias.rigid.translation_m.y(), e.bias.rigid.translation_m.z()}},
                     {"polar", {e.bias.polar.range_offset_m, e.bias.polar.range_gain, e.bias.polar.azimuth_offset_deg,
                                e.bias.polar.elevation_offset_deg, e.bias.polar.time_offset_s}},
                     {"residual_before_m", e.residual_before_m}, {"residual_after_m", e.residual_after_m},
                     {"tracks_used", e.tracks_used}, {"points_used", e.points_used}};
      }
      i["sensors"].push_back(r);
    }
    j["instances"].push_back(i);
  }
  return j;
}

std::string table(const nlohmann::json& j) {
  std::ostringstream os;
  os << std::fixed;
  for (const auto& i : j["instances"]) {
    os << "radregd instance " << i["instance"].get<std::string>() << "   up " << std::setprecision(0)
       << i["uptime_s"].get<double>() << " s   hot-path latency p50 " << std::setprecision(0)
       << i["latency_us"]["p50"].get<double>() << " us, p99 " << i["latency_us"]["p99"].get<double>() << " us, max "
       << i["latency_us"]["max"].get<double>() << " us\n\n";
    os << std::left << std::setw(8) << "sensor" << std::setw(6) << "bias" << std::setw(11) << "age s" << std::setw(7)
       << "stale" << std::setw(6) << "adsb" << std::setw(8) << "tracks" << std::setw(7) << "assoc" << std::setw(7) << "TMP"
       << "model / parameters\n";
    for (const auto& s : i["sensors"]) {
      os << std::left << std::setw(8) << s["sensor"].get<int>() << std::setw(6)
         << ("v" + std::to_string(s["bias_version"].get<int>())) << std::setw(11) << std::setprecision(0)
         << s["bias_age_s"].get<double>() << std::setw(7) << (s["bias_stale"].get<bool>() ? "STALE" : "ok") << std::setw(6)
         << (s["adsb_traffic"].get<bool>() ? "yes" : "NO") << std::setw(8) << s["tracks"].get<int>() << std::setw(7)
         << s["associated_tracks"].get<int>() << std::setw(7) << std::setprecision(2) << s["mean_tmp"].get<double>();
      if (s.contains("bias")) {
        const auto& b = s["bias"];
        if (b["model"] == 1)
          os << "rigid t=[" << std::setprecision(0) << b["translation_m"][0].get<double>() << ","
             << b["translation_m"][1].get<double>() << "," << b["translation_m"][2].get<double>() << "] m";
        else if (b["model"] == 2)
          os << "polar r" << std::setprecision(1) << b["polar"][0].get<double>() << "m az" << std::setprecision(3)
             << b["polar"][2].get<double>() << " el" << b["polar"][3].get<double>();
        os << "  resid " << std::setprecision(0) << b["residual_before_m"].get<double>() << "->"
           << b["residual_after_m"].get<double>() << " m";
      }
      os << "\n";
    }
    os << "\ninput:";
    for (const auto& [name, v] : i["counters"].items())
      if (v.get<std::uint64_t>() > 0 || rd::is_received_counter(name)) os << "  " << name << "=" << v;
    os << "\n\n";
  }
  if (j["instances"].empty()) os << "waiting for a radregd on this domain...\n";
  return os.str();
}

void usage() {
  std::cerr << "usage: radreg-mon [--domain N] [--profiles XML] [--once] [--format table|json|openmetrics|prometheus]\n"
               "                  [--json] [--timeout S]\n"
               "  --once          print one snapshot and exit (3 when no radregd answered within --timeout)\n"
               "  --format F      table (default), json (= --json), openmetrics (OpenMetrics 1.0 text) or\n"
               "                  prometheus (text format 0.0.4, for node-exporter's textfile collector)\n";
}

std::string render(const nlohmann::json& j, const std::string& format, bool live) {
  if (format == "json") return live ? j.dump() : j.dump(2);
  if (format == "openmetrics") return radreg::mon::format_metrics(j, radreg::mon::MetricsFormat::kOpenMetrics);
  if (format == "prometheus") return radreg::mon::format_metrics(j, radreg::mon::MetricsFormat::kPrometheus);
  return table(j);
}
}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  std::string profiles;
  bool once = false;
  std::string format = "table";
  double timeout = 10;
  if (const int rc = radreg::parse_arguments("radreg-mon", usage, [&] {
        for (radreg::Args a(argc, argv); a.next();) {
          if (a.is("--domain")) domain = a.int_value();
          else if (a.is("--profiles")) profiles = a.value();
          else if (a.is("--once")) once = true;
          else if (a.is("--json")) format = "json";
          else if (a.is("--format")) format = a.value();
          else if (a.is("--timeout")) timeout = a.double_value();
          else throw radreg::UsageError("unknown option " + a.flag());
        }
        if (format != "table" && format != "json" && format != "openmetrics" && format != "prometheus")
          throw radreg::UsageError("--format: table, json, openmetrics or prometheus, not " + format);
      });
      rc >= 0)
    return rc;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    State st;
    rd::NodeOptions o;
    o.domain_id = domain;
    o.profiles_file = profiles;
    o.name = "radreg-mon";
    rd::Node node(o);
    auto* ts = node.topic(rd::kTopicDaemonStatus, rd::fdds::TypeSupport(new radreg::msg::DaemonStatusPubSubType()));
    auto* tb = node.topic(rd::kTopicBiasEstimate, rd::fdds::TypeSupport(new radreg::msg::BiasEstimatePubSubType()));
    auto ls = rd::make_listener<radreg::msg::DaemonStatus>([&](const radreg::msg::DaemonStatus& m) {
      std::lock_guard lk(st.mu);
      st.status[m.instance().to_string()] = m;
    });
    auto lb = rd::make_listener<radreg::msg::BiasEstimate>([&](const radreg::msg::BiasEstimate& m) {
      std::lock_guard lk(st.mu);
      st.bias[m.sensor_id()] = rd::from_msg(m);
    });
    node.reader(ts, rd::Stream::kState, ls.get());
    node.reader(tb, rd::Stream::kState, lb.get());
    if (once) {
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
      for (;;) {
        {
          std::lock_guard lk(st.mu);
          if (!st.status.empty()) break;
        }
        if (std::chrono::steady_clock::now() > end || g_stop) {
          std::cerr << "radreg-mon: no DaemonStatus on domain " << domain << " within " << timeout << " s\n";
          return 3;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the transient-local biases arrive
      const auto j = snapshot(st);
      std::cout << render(j, format, false) << std::flush;
      if (format == "json" || format == "table") std::cout << std::endl;
      return 0;
    }
    while (!g_stop) {
      const auto j = snapshot(st);
      if (format == "table") std::cout << "\033[H\033[2J" << table(j) << std::flush;
      else std::cout << render(j, format, true) << (format == "json" ? "\n" : "") << std::flush;
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-mon: " << e.what() << "\n";
    return 1;
  }
}
