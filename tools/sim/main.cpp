// radreg-sim: plays a scenario onto DDS (radar plots at beam time, ADS-B at its period), in real
// time or faster, or writes the samples to a file. Exits when the scenario is done.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>

#include "common/json_reader.hpp"
#include "common/scenario_file.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "radregPubSubTypes.h"

using namespace radreg;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void usage() {
  std::cerr << "usage: radreg-sim --scenario FILE [--speed X | --asap] [--domain N] [--profiles XML]\n"
               "                  [--wait-readers N] [--out FILE] [--max-rate N]\n"
               "  --speed X         play X times faster than real time (default 1)\n"
               "  --asap            as fast as the readers keep up (reliable, paced by --max-rate)\n"
               "  --max-rate N      at most N samples/s in total (default 20000)\n"
               "  --wait-readers N  wait until N readers match each topic before playing (default 1)\n"
               "  --out FILE        write the samples as JSON lines instead of publishing\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, profiles, out_path;
  double speed = 1.0, max_rate = 20000.0;
  bool asap = false;
  int domain = 0, wait_readers = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--scenario") scenario_path = next();
    else if (a == "--speed") speed = std::stod(next());
    else if (a == "--asap") asap = true;
    else if (a == "--max-rate") max_rate = std::stod(next());
    else if (a == "--domain") domain = std::stoi(next());
    else if (a == "--profiles") profiles = next();
    else if (a == "--wait-readers") wait_readers = std::stoi(next());
    else if (a == "--out") out_path = next();
    else { usage(); return 2; }
  }
  if (scenario_path.empty() || speed <= 0 || max_rate <= 0) { usage(); return 2; }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    const Scenario sc = load_scenario(scenario_path);
    const SimOutput sim = simulate_file(sc);
    std::cerr << "radreg-sim: " << sc.name << ": " << sim.flights.size() << " flights, " << sim.plots.size()
              << " plots, " << sim.adsb.size() << " ADS-B reports\n";

    // One merged stream in time order.
    struct Ev { double t; bool plot; std::size_t i; };
    std::vector<Ev> evs;
    evs.reserve(sim.plots.size() + sim.adsb.size());
    for (std::size_t i = 0; i < sim.plots.size(); ++i) evs.push_back({sim.plots[i].plot.time, true, i});
    for (std::size_t i = 0; i < sim.adsb.size(); ++i) evs.push_back({sim.adsb[i].report.time, false, i});
    std::stable_sort(evs.begin(), evs.end(), [](const Ev& a, const Ev& b) { return a.t < b.t; });

    if (!out_path.empty()) {
      std::ofstream out(out_path);
      if (!out) throw std::runtime_error(out_path + ": cannot write");
      out << std::setprecision(17);
      for (const Ev& e : evs) {
        if (e.plot) {
          const auto& p = sim.plots[e.i].plot;
          out << "{\"type\":\"plot\",\"sensor\":" << p.sensor << ",\"track\":" << p.track_number << ",\"t\":" << p.time
              << ",\"range_m\":" << p.polar.range_m << ",\"azimuth_deg\":" << p.polar.azimuth_deg
              << ",\"elevation_deg\":" << p.polar.elevation_deg << "}\n";
        } else {
          const auto& a = sim.adsb[e.i].report;
          out << "{\"type\":\"adsb\",\"icao24\":" << a.icao24 << ",\"t\":" << a.time << ",\"lat_deg\":"
              << a.position.lat_deg << ",\"lon_deg\":" << a.position.lon_deg << ",\"height_m\":" << a.position.height_m
              << "}\n";
        }
      }
      std::cerr << "radreg-sim: wrote " << evs.size() << " samples to " << out_path << "\n";
      return 0;
    }

    radreg::dds::NodeOptions o;
    o.domain_id = domain;
    o.profiles_file = profiles;
    o.name = "radreg-sim";
    radreg::dds::Node node(o);
    auto* t_plot = node.topic(radreg::dds::kTopicRadarPlot, radreg::dds::fdds::TypeSupport(new msg::RadarPlotPubSubType()));
    auto* t_adsb = node.topic(radreg::dds::kTopicAdsbReport, radreg::dds::fdds::TypeSupport(new msg::AdsbReportPubSubType()));
    auto* w_plot = node.writer(t_plot, radreg::dds::Stream::kSamples, 5000);
    auto* w_adsb = node.writer(t_adsb, radreg::dds::Stream::kSamples, 5000);
    if (wait_readers > 0) {
      const auto timeout = std::chrono::seconds(30);
      if (!radreg::dds::Node::wait_matched(w_plot, wait_readers, timeout) || !radreg::dds::Node::wait_matched(w_adsb, wait_readers, timeout)) {
        std::cerr << "radreg-sim: no reader matched within 30 s (is radregd running on domain " << domain << "?)\n";
        return 3;
      }
    }
    const auto wall0 = std::chrono::steady_clock::now();
    const double t_first = evs.empty() ? 0.0 : evs.front().t;
    const double min_gap = 1.0 / max_rate;
    std::size_t sent = 0, failed = 0;
    auto next_slot = wall0;
    for (const Ev& e : evs) {
      if (g_stop) break;
      auto due = asap ? next_slot : wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>((e.t - t_first) / speed));
      due = std::max(due, next_slot);
      std::this_thread::sleep_until(due);
      next_slot = due + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(min_gap));
      bool ok;
      if (e.plot) {
        msg::RadarPlot m = radreg::dds::to_msg(sim.plots[e.i].plot);
        ok = w_plot->write(&m);
      } else {
        msg::AdsbReport m = radreg::dds::to_msg(sim.adsb[e.i].report);
        ok = w_adsb->write(&m);
      }
      ok ? ++sent : ++failed;
    }
    w_plot->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    w_adsb->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::cerr << "radreg-sim: published " << sent << " samples in " << std::fixed << std::setprecision(1) << secs
              << " s (" << failed << " write failures)\n";
    return failed == 0 && !g_stop ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "radreg-sim: " << e.what() << "\n";
    return 1;
  }
}
