#include "traffic.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/simulator.hpp"

namespace radreg::bench {
namespace {

constexpr double kGridS = 20.0;         ///< trajectory points every 20 s (the lines are straight)
constexpr double kChunkScans = 50.0;    ///< data time simulated at once, in scans
constexpr double kModeCOffsetM = 60.0;  ///< pressure altitude = true height - 60 m

double frac(double x) { return x - std::floor(x); }

Icao24 address(int slot, std::int64_t gen) {
  return 0x800000u | ((static_cast<std::uint32_t>(gen) & 0x7FFu) << 12) | static_cast<std::uint32_t>(slot);
}

}  // namespace

PolarError bench_radar_error() {
  return PolarError{.range_offset_m = 120.0, .range_gain = 1.0 + 2e-4, .azimuth_offset_deg = 0.12,
                    .elevation_offset_deg = 0.08, .time_offset_s = 0.0, .range_sigma_m = 40.0,
                    .azimuth_sigma_deg = 0.06, .elevation_sigma_deg = 0.10, .drift_per_hour = {}, .steps = {}};
}

Traffic::Traffic(TrafficConfig c) : c_(std::move(c)) {
  if (c_.sites.empty() || c_.tracks <= 0 || c_.tracks > 4095) throw std::invalid_argument("Traffic: 1..4095 tracks on >= 1 radar");
  for (const auto& s : c_.sites) frames_.emplace_back(s);
  chunk_s_ = kChunkScans * c_.scan_s;
  if (std::fmod(chunk_s_, c_.adsb_period_s) != 0.0) throw std::invalid_argument("Traffic: the ADS-B period must divide 50 scans");
  const int radars = static_cast<int>(c_.sites.size());
  off_.resize(static_cast<std::size_t>(c_.tracks));
  adsb_slot_.resize(off_.size());
  for (int s = 0; s < c_.tracks; ++s) {
    off_[static_cast<std::size_t>(s)] = (c_.lifetime_s - c_.no_end_s) * frac(0.6180339887 * (s + 1));
    // every adsb_every-th track of each radar (slot s is radar s % radars' track s / radars)
    adsb_slot_[static_cast<std::size_t>(s)] = (s / radars) % c_.adsb_every == 0;
    n_adsb_ += adsb_slot_[static_cast<std::size_t>(s)] ? 1 : 0;
  }
}

std::int64_t Traffic::gen_at(int s, Time t) const {
  return static_cast<std::int64_t>(std::floor((t - c_.t0 + off_[static_cast<std::size_t>(s)]) / c_.lifetime_s));
}

Traffic::Line Traffic::line(int s, std::int64_t gen) const {
  Line l;
  l.slot = s;
  l.gen = gen;
  const double off = off_[static_cast<std::size_t>(s)];
  l.begin = c_.t0 - off + static_cast<double>(gen) * c_.lifetime_s;
  l.end = l.begin + c_.lifetime_s;
  l.tc = l.begin + 0.5 * c_.lifetime_s;
  std::mt19937_64 r(c_.seed * 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(s) << 20) ^ static_cast<std::uint64_t>(gen));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double heading = 2 * std::numbers::pi * u(r);
  const double speed = 140.0 + 100.0 * u(r);
  const double cpa = (u(r) < 0.5 ? -1.0 : 1.0) * (10e3 + 50e3 * u(r));
  const double alt = 5000.0 + 6000.0 * u(r);
  const Vec3 dir(std::sin(heading), std::cos(heading), 0.0), side(std::cos(heading), -std::sin(heading), 0.0);
  l.p0 = cpa * side + Vec3(0, 0, alt);
  l.v = speed * dir;
  return l;
}

void Traffic::next_chunk() {
  const Time a = c_.t0 + static_cast<double>(chunks_) * chunk_s_, b = a + chunk_s_;
  const int radars = static_cast<int>(c_.sites.size());
  std::vector<RadarPlot> plots;
  std::vector<AdsbReport> reports;
  for (int r = 0; r < radars; ++r) {
    Scenario sc;
    sc.name = "radreg-bench";
    sc.seed = c_.seed * 0x9E3779B97F4A7C15ULL ^ (chunks_ << 8) ^ static_cast<std::uint64_t>(r);
    ScenarioRadar radar;
    radar.id = static_cast<SensorId>(r + 1);
    radar.site = c_.sites[static_cast<std::size_t>(r)];
    radar.scan_period_s = c_.scan_s;
    radar.mode_c = true;
    radar.pressure_altitude_offset_m = kModeCOffsetM;
    radar.polar = c_.error;
    sc.radars = {radar};
    sc.traffic.start_unix_s = a;
    sc.traffic.duration_s = chunk_s_;
    sc.traffic.adsb_period_s = c_.adsb_period_s;
    sc.adsb_error.nacp = 9;
    // the straight lines of this radar's slots that fly in [a, b], as trajectories
    const RadarFrame& frame = frames_[static_cast<std::size_t>(r)];
    std::vector<Flight> flights;
    std::map<Icao24, Line> lines;
    for (int s = r; s < c_.tracks; s += radars) {
      for (std::int64_t gen = gen_at(s, a);; ++gen) {
        const Line l = line(s, gen);
        if (l.begin >= b) break;
        const Time tb = std::max(l.begin, a), te = std::min(l.end, b);
        if (te - tb < 1e-3) continue;
        Flight f{address(s, gen), "BNC" + std::to_string(s), {}};
        auto point = [&](Time t) { f.points.push_back({t, frame.enu_to_geodetic(l.p0 + l.v * (t - l.tc)), kNaN}); };
        point(tb);
        for (Time t = a + kGridS * std::ceil((tb - a) / kGridS + 1e-9); t < te - 1e-3; t += kGridS) point(t);
        point(te);
        lines.emplace(f.icao24, l);
        flights.push_back(std::move(f));
      }
    }
    const SimOutput out = simulate(sc, flights);
    std::vector<const Line*> by_flight(out.flights.size());
    for (std::size_t i = 0; i < out.flights.size(); ++i) by_flight[i] = &lines.at(out.flights[i].icao24);
    for (const SimPlot& sp : out.radars.front().plots) {
      if (sp.false_alarm || sp.plot.time < a || sp.plot.time >= b) continue;
      const Line& l = *by_flight[sp.flight];
      RadarPlot p = sp.plot;
      p.has_track_number = true;
      p.track_number = static_cast<TrackNumber>(1 + l.slot + static_cast<std::int64_t>(c_.tracks) * l.gen);
      p.has_mode_3a = true;
      p.mode_3a = static_cast<std::uint16_t>(l.slot % 4096);
      plots.push_back(p);
    }
    for (const SimAdsb& sa : out.adsb)
      if (adsb_slot_[static_cast<std::size_t>(by_flight[sa.flight]->slot)] && sa.report.time >= a && sa.report.time < b)
        reports.push_back(sa.report);
  }
  std::stable_sort(plots.begin(), plots.end(), [](const RadarPlot& x, const RadarPlot& y) { return x.time < y.time; });
  std::stable_sort(reports.begin(), reports.end(), [](const AdsbReport& x, const AdsbReport& y) { return x.time < y.time; });
  plots_.insert(plots_.end(), plots.begin(), plots.end());
  adsb_.insert(adsb_.end(), reports.begin(), reports.end());
  ++chunks_;
}

const RadarPlot& Traffic::plot(std::uint64_t j) {
  if (j < plots_base_) throw std::out_of_range("Traffic: plot released");
  while (j >= plots_base_ + plots_.size()) next_chunk();
  return plots_[j - plots_base_];
}

const AdsbReport& Traffic::adsb(std::uint64_t m) {
  if (m < adsb_base_ || n_adsb_ == 0) throw std::out_of_range("Traffic: ADS-B report released or none");
  while (m >= adsb_base_ + adsb_.size()) next_chunk();
  return adsb_[m - adsb_base_];
}

void Traffic::prepare(std::uint64_t j_end) {
  if (j_end == 0) return;
  const Time last = plot(j_end - 1).time;
  while (n_adsb_ > 0 && (adsb_.empty() || adsb_.back().time <= last)) next_chunk();
}

void Traffic::release_before(std::uint64_t j, std::uint64_t m) {
  while (plots_base_ < j && !plots_.empty()) {
    plots_.pop_front();
    ++plots_base_;
  }
  while (adsb_base_ < m && !adsb_.empty()) {
    adsb_.pop_front();
    ++adsb_base_;
  }
}

}  // namespace radreg::bench
