// radreg-sim: plays a scenario onto DDS (radar plots at beam time, ADS-B at its period), in real
// time or faster, or writes the samples to a file, or sends them as ASTERIX over UDP (CAT048
// plots, CAT021 ADS-B: --asterix). Exits when the scenario is done.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>

#include "common/args.hpp"
#include "asterix/encoder.hpp"
#include "asterix/time_of_day.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_file.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "geo/frames.hpp"
#include "radregPubSubTypes.h"

using namespace radreg;
namespace ax = radreg::asterix;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void usage() {
  std::cerr << "usage: radreg-sim --scenario FILE [--speed X | --asap] [--domain N] [--profiles XML]\n"
               "                  [--wait-readers N] [--out FILE | --asterix ADDR:PORT [--sac N --sic N]] [--max-rate N]\n"
               "  --speed X         play X times faster than real time (default 1)\n"
               "  --asap            as fast as the readers keep up (reliable, paced by --max-rate)\n"
               "  --max-rate N      at most N samples/s in total (default 20000)\n"
               "  --wait-readers N  wait until N readers match each topic before playing (default 1)\n"
               "  --out FILE        write the samples as JSON lines instead of publishing\n"
               "  --asterix ADDR:PORT  send ASTERIX over UDP instead of DDS: plots as CAT048, ADS-B as\n"
               "                    CAT021 (I010 from --sac N --sic N, default 0/1; the scenario's k-th radar\n"
               "                    has SIC N + k); paced like DDS\n"
               "  Every radar's plots are played merged in time order with the shared ADS-B.\n";
}

// --- ASTERIX output (--asterix) ---------------------------------------------------------------

/// CAT048 target report of a simulated plot: I010, I140, I020 (TYP: single Mode S roll-call when
/// the plot has an address, single SSR when it has Mode C, else single PSR), I040, and when the
/// plot has them I161 (track number), I070, I090 (Mode C), I220 (Mode S address); and, when the
/// elevation is measured, I110 = the height of the measured position (range, azimuth, elevation
/// through the site's WGS-84 frame), so that the measured elevation survives the trip: the height
/// is written as above MSL with a geoid undulation of 0 (MSL = ellipsoid), which is what a bridge
/// configured with geoid_undulation_m = 0 assumes. A 2-D radar's plot has no I110.
ax::cat048::Record to_cat048(const RadarPlot& p, const RadarFrame& frame, ax::DataSourceId src) {
  ax::cat048::Record r;
  r.data_source = src;
  r.time_of_day_s = p.time - ax::utc_midnight(p.time);
  ax::cat048::TargetReportDescriptor d;
  d.typ = p.has_address ? 5 : p.has_mode_c ? 2 : 1;
  r.descriptor = d;
  r.polar = ax::cat048::PolarPosition{p.polar.range_m / ax::kMetresPerNm, p.polar.azimuth_deg};
  if (p.has_track_number) r.track_number = static_cast<std::uint16_t>(p.track_number & 0xFFF);
  if (p.has_mode_3a) r.mode_3a = ax::cat048::Mode3A{false, false, false, static_cast<std::uint16_t>(p.mode_3a & 0xFFF)};
  if (p.has_mode_c && std::isfinite(p.mode_c_height_m)) {
    ax::cat048::FlightLevel fl;
    fl.fl = p.mode_c_height_m / (ax::kFeetPerFlightLevel * ax::kMetresPerFoot);
    r.flight_level = fl;
  }
  if (p.has_address) r.aircraft_address = p.address & 0xFFFFFFu;
  if (p.elevation_source == ElevationSource::kMeasured)
    r.height_3d_ft = frame.polar_to_geodetic(p.polar).height_m / ax::kMetresPerFoot;
  return r;
}

/// Callsign in the 6-bit character set of I021/170 (A-Z, 0-9, space), at most 8 characters.
std::string asterix_callsign(const std::string& cs) {
  std::string out;
  for (char c : cs) {
    if (out.size() == 8) break;
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    out += ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) ? c : ' ';
  }
  return out;
}

/// CAT021 report of a simulated ADS-B report: I010, I040, I071/I073, I131, I140, I145, I080,
/// I170, I090, I157, I160 (each when the report has the value).
ax::cat021::Record to_cat021(const AdsbReport& a, ax::DataSourceId src) {
  ax::cat021::Record r;
  r.data_source = src;
  r.descriptor = ax::cat021::TargetReportDescriptor{};
  const double tod = a.time - ax::utc_midnight(a.time);
  r.toa_position_s = tod;
  r.tomr_position_s = tod;
  r.position_hr = ax::cat021::Position{a.position.lat_deg, a.position.lon_deg};
  r.geometric_height_ft = a.position.height_m / ax::kMetresPerFoot;
  if (std::isfinite(a.baro_height_m)) r.flight_level = a.baro_height_m / (ax::kFeetPerFlightLevel * ax::kMetresPerFoot);
  r.target_address = a.icao24 & 0xFFFFFFu;
  const std::string cs = asterix_callsign(a.callsign);
  if (!cs.empty()) r.target_id = cs;
  ax::cat021::QualityIndicators q;
  q.nacp = static_cast<std::uint8_t>(a.nacp & 0x0F);
  q.nucp_nic = static_cast<std::uint8_t>(a.nic & 0x0F);
  r.quality = q;
  if (std::isfinite(a.vel_up_mps)) r.geo_vertical_rate = ax::cat021::VerticalRate{false, a.vel_up_mps * 60.0 / ax::kMetresPerFoot};
  if (std::isfinite(a.vel_east_mps) && std::isfinite(a.vel_north_mps)) {
    ax::cat021::GroundVector g;
    g.ground_speed_nm_s = std::hypot(a.vel_east_mps, a.vel_north_mps) / ax::kMetresPerNm;
    g.track_angle_deg = wrap_360(std::atan2(a.vel_east_mps, a.vel_north_mps) * 180.0 / M_PI);
    r.ground_vector = g;
  }
  return r;
}

bool parse_host_port(const std::string& s, sockaddr_in& sa) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string p = s.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos) return false;
  const long port = std::stol(p);
  if (port <= 0 || port > 65535) return false;
  sa = sockaddr_in{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<std::uint16_t>(port));
  return inet_pton(AF_INET, s.substr(0, colon).c_str(), &sa.sin_addr) == 1;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, profiles, out_path, asterix_dest;
  int sac = 0, sic = 1;
  double speed = 1.0, max_rate = 20000.0;
  bool asap = false;
  int domain = 0, wait_readers = 1;
  if (const int rc = parse_arguments("radreg-sim", usage, [&] {
        for (Args a(argc, argv); a.next();) {
          if (a.is("--scenario")) scenario_path = a.value();
          else if (a.is("--speed")) speed = a.double_value();
          else if (a.is("--asap")) asap = true;
          else if (a.is("--max-rate")) max_rate = a.double_value();
          else if (a.is("--domain")) domain = a.int_value();
          else if (a.is("--profiles")) profiles = a.value();
          else if (a.is("--wait-readers")) wait_readers = a.int_value();
          else if (a.is("--out")) out_path = a.value();
          else if (a.is("--asterix")) asterix_dest = a.value();
          else if (a.is("--sac")) sac = a.int_value();
          else if (a.is("--sic")) sic = a.int_value();
          else throw UsageError("unknown option " + a.flag());
        }
      });
      rc >= 0)
    return rc;
  if (scenario_path.empty() || speed <= 0 || max_rate <= 0 || sac < 0 || sac > 255 || sic < 0 || sic > 255 ||
      (!asterix_dest.empty() && !out_path.empty())) { usage(); return 2; }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    const Scenario sc = load_scenario(scenario_path);
    const SimOutput sim = simulate_file(sc);
    std::size_t n_plots = 0;
    for (const auto& r : sim.radars) n_plots += r.plots.size();
    std::cerr << "radreg-sim: " << sc.name << ": " << sim.flights.size() << " flights, " << n_plots << " plots";
    if (sim.radars.size() > 1) std::cerr << " from " << sim.radars.size() << " radars";
    std::cerr << ", " << sim.adsb.size() << " ADS-B reports\n";
    if (!asterix_dest.empty() && sic + static_cast<int>(sim.radars.size()) - 1 > 255)
      throw std::runtime_error("--sic: the scenario's radars need SIC " + std::to_string(sic) + " to " +
                               std::to_string(sic + static_cast<int>(sim.radars.size()) - 1) + ", beyond 255");

    // One merged stream in time order: every radar's plots (in the scenario's order) and ADS-B.
    struct Ev { double t; bool plot; std::size_t radar; std::size_t i; };
    std::vector<Ev> evs;
    evs.reserve(n_plots + sim.adsb.size());
    for (std::size_t k = 0; k < sim.radars.size(); ++k)
      for (std::size_t i = 0; i < sim.radars[k].plots.size(); ++i)
        evs.push_back({sim.radars[k].plots[i].plot.time, true, k, i});
    for (std::size_t i = 0; i < sim.adsb.size(); ++i) evs.push_back({sim.adsb[i].report.time, false, 0, i});
    std::stable_sort(evs.begin(), evs.end(), [](const Ev& a, const Ev& b) { return a.t < b.t; });
    auto plot_of = [&](const Ev& e) -> const RadarPlot& { return sim.radars[e.radar].plots[e.i].plot; };

    if (!out_path.empty()) {
      std::ofstream out(out_path);
      if (!out) throw std::runtime_error(out_path + ": cannot write");
      out << std::setprecision(17);
      for (const Ev& e : evs) {
        if (e.plot) {
          const auto& p = plot_of(e);
          out << "{\"type\":\"plot\",\"sensor\":" << p.sensor;
          if (p.has_track_number) out << ",\"track\":" << p.track_number;
          out << ",\"t\":" << p.time << ",\"range_m\":" << p.polar.range_m << ",\"azimuth_deg\":" << p.polar.azimuth_deg;
          if (p.elevation_source == ElevationSource::kMeasured) out << ",\"elevation_deg\":" << p.polar.elevation_deg;
          if (p.has_address) out << ",\"address\":" << p.address;
          if (p.has_mode_c) out << ",\"mode_c_height_m\":" << p.mode_c_height_m;
          out << "}\n";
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

    if (!asterix_dest.empty()) {
      // One UDP datagram gathers every sample due at the same moment (at most ~1400 octets):
      // a CAT048 block and/or a CAT021 block, each in time order.
      sockaddr_in dest{};
      if (!parse_host_port(asterix_dest, dest)) throw std::runtime_error("--asterix: expected ADDR:PORT, got " + asterix_dest);
      const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
      if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
      std::vector<RadarFrame> frames;
      std::vector<ax::DataSourceId> srcs;
      for (std::size_t k = 0; k < sim.radars.size(); ++k) {
        frames.emplace_back(sim.radars[k].radar.site);
        srcs.push_back({static_cast<std::uint8_t>(sac), static_cast<std::uint8_t>(sic + static_cast<int>(k))});
      }
      const ax::DataSourceId src{static_cast<std::uint8_t>(sac), static_cast<std::uint8_t>(sic)};  // CAT021
      // due times, as in the DDS loop: real time / speed, at most max_rate samples per second
      using Clock = std::chrono::steady_clock;
      const auto wall0 = Clock::now();
      const double t_first = evs.empty() ? 0.0 : evs.front().t;
      const auto gap = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / max_rate));
      std::vector<Clock::time_point> due(evs.size());
      for (std::size_t i = 0; i < evs.size(); ++i) {
        auto d = asap ? wall0 : wall0 + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>((evs[i].t - t_first) / speed));
        due[i] = i == 0 ? d : std::max(d, due[i - 1] + gap);
      }
      std::size_t plots = 0, reports = 0, datagrams = 0, enc_failed = 0, send_failed = 0;
      std::vector<ax::cat048::Record> r48;
      std::vector<ax::cat021::Record> r21;
      std::vector<std::uint8_t> out, one;
      for (std::size_t i = 0; i < evs.size() && !g_stop;) {
        std::this_thread::sleep_until(due[i]);
        r48.clear();
        r21.clear();
        bool plot_first = evs[i].plot;
        std::size_t bytes = 6;
        const auto now = Clock::now();
        for (std::size_t taken = 0; i < evs.size() && (due[i] <= now || taken == 0) && bytes < 1400; ++i, ++taken) {
          one.clear();
          std::optional<ax::EncodeError> err;
          if (evs[i].plot) {
            r48.push_back(to_cat048(plot_of(evs[i]), frames[evs[i].radar], srcs[evs[i].radar]));
            err = ax::encode_record(r48.back(), one);
            if (err) r48.pop_back();
          } else {
            r21.push_back(to_cat021(sim.adsb[evs[i].i].report, src));
            err = ax::encode_record(r21.back(), one);
            if (err) r21.pop_back();
          }
          if (err) {
            if (++enc_failed <= 5) std::cerr << "radreg-sim: cannot encode a sample: " << err->to_string() << "\n";
            continue;
          }
          bytes += one.size();
        }
        out.clear();
        std::optional<ax::EncodeError> e1, e2;
        if (plot_first) {
          if (!r48.empty()) e1 = ax::encode_block(std::span<const ax::cat048::Record>(r48), out);
          if (!r21.empty()) e2 = ax::encode_block(std::span<const ax::cat021::Record>(r21), out);
        } else {
          if (!r21.empty()) e2 = ax::encode_block(std::span<const ax::cat021::Record>(r21), out);
          if (!r48.empty()) e1 = ax::encode_block(std::span<const ax::cat048::Record>(r48), out);
        }
        if (e1 || e2) throw std::runtime_error("ASTERIX block: " + (e1 ? e1 : e2)->to_string());
        if (out.empty()) continue;
        if (sendto(fd, out.data(), out.size(), 0, reinterpret_cast<const sockaddr*>(&dest), sizeof dest) !=
            static_cast<ssize_t>(out.size())) {
          ++send_failed;
          continue;
        }
        ++datagrams;
        plots += r48.size();
        reports += r21.size();
      }
      close(fd);
      const double secs = std::chrono::duration<double>(Clock::now() - wall0).count();
      std::cerr << "radreg-sim: sent " << plots << " CAT048 plots and " << reports << " CAT021 reports in "
                << datagrams << " datagrams to " << asterix_dest << " in " << std::fixed << std::setprecision(1) << secs
                << " s (" << enc_failed << " encode failures, " << send_failed << " send failures)\n";
      return enc_failed == 0 && send_failed == 0 && !g_stop ? 0 : 1;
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
      // The writer sees the match before the reader has matched the writer, and a volatile
      // reader drops what arrives before its own match: give discovery a moment to settle.
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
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
        msg::RadarPlot m = radreg::dds::to_msg(plot_of(e));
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
