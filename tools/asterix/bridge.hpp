// radreg-asterix's logic without I/O or DDS: the bridge configuration, ASTERIX records to
// radreg samples (CAT048 and CAT001 -> RadarPlot, CAT021 -> AdsbReport, CAT034 and CAT002
// counted), time of day to absolute time, and the counters. tools/asterix/main.cpp adds the
// sockets, files and DDS.
//
// Conversion rules (every record is accounted for: published, or dropped and counted under one
// reason, never guessed; "<cat>.records" = "<cat>.published" + the "<cat>.dropped.*" counters):
//   CAT048 and CAT001 -> RadarPlot
//     * I010 SAC/SIC -> radar id through the config; unknown SAC/SIC: dropped, counted per SAC/SIC.
//     * I020 SIM or TST set (simulated / test target): dropped.
//     * I040 rho (NM -> m, slant range) and theta (azimuth from true north); missing: dropped
//       (a record without a measured position, e.g. a TYP 0 "no detection" CAT048 track message
//       or a CAT001 track with only I042, is not a plot); rho = 0: dropped.
//     * time: CAT048 I140 time of day -> absolute time (TodResolver); missing: dropped.
//       CAT001 I141 truncated time of day (modulo 512 s) -> the instant nearest a reference
//       (asterix::resolve_truncated_time_of_day, right within +-256 s): the recording time of
//       the block (a .gps trailer, dated like a time of day), else the external reference (the
//       receive time or the pcap capture time), else the latest time of day resolved from a full
//       ToD item (e.g. the radar's CAT002 north marker); none: dropped ("no_time_reference").
//     * elevation and RadarPlot::elevation_source, in order of preference:
//         1. I048/110 3-D height (ft above MSL), kMeasured: height above the ellipsoid = height +
//            the site's geoid_undulation_m; the elevation is the one at which a target at the
//            measured slant range and azimuth has that WGS-84 ellipsoidal height
//            (elevation_from_height);
//         2. I048/090 or I001/090 Mode C (validated, not garbled), kFromModeC: the pressure
//            altitude (FL x 100 ft) used as an approximate height above MSL, then as 1. Pressure
//            altitude differs from the true height by the atmosphere's deviation from ISA
//            (typically 100-300 m at cruise levels), so these elevations are approximate (about
//            0.1 deg at 100 km);
//         3. neither (or the height is unreachable at that range): elevation 0, kNone, counted as
//            <cat>.elevation.none.
//     * track number: I048/161 (12 bits), or I001/161 (16 bits) of a CAT001 track (I001/020
//       TYP = 1); a record without one is published as an untracked plot
//       (has_track_number = false), counted as <cat>.no_track_number.
//     * I220 (CAT048 only) -> has_address, address (Mode S 24-bit address).
//     * I070 Mode 3/A (V = 0, G = 0) -> mode_3a; I090 Mode C (V = 0, G = 0) -> mode_c_height_m
//       = FL x 30.48 m; invalid ones are counted and left out.
//   CAT021 -> AdsbReport (any SAC/SIC: AdsbReport has no source field)
//     * I080 address, I170 callsign, I071 time of applicability of the position (else I073 time
//       of message reception), I131 high-resolution position (else I130), I140 geometric height
//       (ft above the WGS-84 ellipsoid); any of address, time, position or geometric height
//       missing: dropped. I040 SIM or TST set: dropped.
//     * I145 flight level -> baro_height_m (FL x 30.48 m).
//     * I160 ground vector -> vel_east = gs sin(track), vel_north = gs cos(track); I157 geometric
//       vertical rate (else I155 barometric) -> vel_up; a value with its RE bit set is not used.
//     * I090 -> nacp, nic (NUCp/NIC field).
//   CAT034 and CAT002 (service messages, never published): counted by message type (north
//   marker per SAC/SIC, sector crossing, south marker, blind zone filtering on/off, other), with
//   the mean interval between north markers (the scan period seen) and the I041 antenna period.
//   Their times of day are resolved too (a reference for the truncated times of CAT001).
//   Any record with a value outside its specification's limits (DecodedRecord::out_of_limits) is
//   dropped as <cat>.dropped.out_of_limits; CAT062 and other categories are counted per block.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "asterix/cat001.hpp"
#include "asterix/cat002.hpp"
#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/decoder.hpp"
#include "geo/frames.hpp"
#include "types/samples.hpp"

namespace radreg::bridge {

/// One radar of the bridge configuration: its ASTERIX source and its site.
struct BridgeRadar {
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  SensorId id = 0;  ///< radar id published in RadarPlot.sensor_id (as in radregd's config)
  std::string name;
  Geodetic site;    ///< WGS-84, height above the ellipsoid, metres
  /// Geoid height N at the site (height above the ellipsoid of MSL), metres: added to the MSL
  /// heights of I110 and Mode C. 0 treats MSL as the ellipsoid.
  double geoid_undulation_m = 0.0;
};

/// The bridge configuration file:
///   { "dds": { "domain_id", "profiles_file", "participant_profile" },   (all optional)
///     "date": "YYYY-MM-DD",                                              (optional, UTC)
///     "radars": [ { "sac", "sic", "id", "name" (optional),
///                   "site": { "lat_deg", "lon_deg", "height_m", "geoid_undulation_m" (opt.) } } ] }
/// Parsed strictly: unknown keys, missing keys, values out of range, duplicate SAC/SIC or id are
/// errors naming the file and the key. Relative paths are resolved against the file's folder.
struct BridgeConfig {
  int domain_id = 0;
  std::string profiles_file;
  std::string participant_profile;
  std::optional<std::string> date;  ///< "YYYY-MM-DD", the UTC date of the first time of day
  std::vector<BridgeRadar> radars;
  std::string source_file;
};

/// Throws radreg::ConfigError ("FILE: key 'radars[0].site.lat_deg': ...").
BridgeConfig load_bridge_config(const std::string& path);

/// UTC midnight starting the date "YYYY-MM-DD" (proleptic Gregorian), or nullopt if malformed.
std::optional<Time> parse_date(const std::string& yyyy_mm_dd);

/// Elevation (degrees above the site's horizontal) of a target seen at slant range `range_m` and
/// azimuth `azimuth_deg` from `frame`'s site whose WGS-84 height above the ellipsoid is
/// `height_m`. Exact WGS-84 geometry through RadarFrame (GeographicLib), solved by a safeguarded
/// Newton iteration to 1e-9 deg. nullopt when no elevation in [-90, 90] reaches that height.
std::optional<double> elevation_from_height(const RadarFrame& frame, double range_m, double azimuth_deg,
                                            double height_m);

/// Time of day -> absolute time.
///   * With a date: the first time of day is taken on that date; every later one is the instant
///     nearest the previous resolved time (within +-12 h). So a time of day that jumps back by
///     more than 12 h is on the next day (midnight rollover), and a small step back (late or
///     reordered data) stays on the same day.
///   * Without a date: the instant nearest the external reference (a pcap capture time, or the
///     receiving host's clock).
///   * Neither: nullopt.
class TodResolver {
 public:
  explicit TodResolver(std::optional<Time> date_midnight = std::nullopt) : date_(date_midnight) {}
  std::optional<Time> resolve(double tod_s, std::optional<Time> external_reference);
  bool has_date() const { return date_.has_value(); }
  /// The latest instant resolved, if any.
  std::optional<Time> last() const { return last_; }
  /// Times the resolved UTC day changed from one record to the next.
  std::uint64_t day_changes() const { return day_changes_; }

 private:
  std::optional<Time> date_;
  std::optional<Time> last_;
  std::uint64_t day_changes_ = 0;
};

/// Counters by name, e.g. "cat048.dropped.unknown_source".
using Counters = std::map<std::string, std::uint64_t>;

/// The times a datagram or a recorded block comes with (see TodResolver and the CAT001 rule).
struct TimeReference {
  /// Absolute time: the receive time (host clock) or the pcap capture time.
  std::optional<Time> external;
  /// Recording time of day (a .gps block trailer), s since UTC midnight, no date.
  std::optional<double> recording_tod_s;
};

/// Decodes ASTERIX buffers and hands the converted samples to the sinks; counts everything.
class Bridge {
 public:
  using PlotSink = std::function<void(const RadarPlot&)>;
  using AdsbSink = std::function<void(const AdsbReport&)>;

  /// `log` receives the rate-limited warnings (the first 3 of each reason, then the 10th, 100th,
  /// 1000th, ...).
  Bridge(const BridgeConfig& cfg, std::optional<Time> date_midnight, std::ostream& log);

  void set_sinks(PlotSink plots, AdsbSink adsb) {
    plot_sink_ = std::move(plots);
    adsb_sink_ = std::move(adsb);
  }

  /// Decodes every data block of `bytes` (a UDP datagram, or one block of a recording) and
  /// converts its records, with the times `ref` (see TimeReference).
  void process(std::span<const std::uint8_t> bytes, const TimeReference& ref);
  /// The same with only an external time reference.
  void process(std::span<const std::uint8_t> bytes, std::optional<Time> reference) {
    process(bytes, TimeReference{reference, std::nullopt});
  }

  /// Conversions of single records (also used by process()). nullopt: dropped, reason counted.
  std::optional<RadarPlot> convert(const asterix::cat048::Record& r, std::optional<Time> reference);
  std::optional<RadarPlot> convert(const asterix::cat001::Record& r, const TimeReference& ref);
  std::optional<AdsbReport> convert(const asterix::cat021::Record& r, std::optional<Time> reference);
  void account(const asterix::cat034::Record& r, std::optional<Time> reference);
  void account(const asterix::cat002::Record& r, std::optional<Time> reference);

  /// Adds n to a counter (also for main's own counters: input, DDS).
  void count(const std::string& name, std::uint64_t n = 1) { counters_[name] += n; }
  Counters counters() const;
  std::uint64_t counter(const std::string& name) const;

  /// Multi-line human summary (all counters, grouped), for stderr.
  std::string summary() const;
  /// One line: records in / published / dropped per category.
  std::string brief() const;
  /// The counters as a JSON object {"name": value, ...}.
  std::string counters_json() const;

 private:
  struct Site {
    BridgeRadar radar;
    RadarFrame frame;
  };
  struct ScanStats {
    std::uint64_t north_markers = 0;
    std::optional<Time> first_marker, last_marker;
    std::optional<double> antenna_period_s;
  };
  /// What CAT048 and CAT001 target reports give a RadarPlot (see the rules above).
  struct TargetReport {
    const char* cat = "";  ///< "cat048", "cat001"
    std::optional<asterix::DataSourceId> source{};
    bool simulated = false, test = false;
    std::optional<asterix::PolarPosition> polar{};
    std::optional<double> height_3d_ft{};
    std::optional<asterix::FlightLevel> flight_level{};
    std::optional<asterix::Mode3A> mode_3a{};
    std::optional<TrackNumber> track_number{};
    std::optional<Icao24> address{};
  };
  /// Checks and converts a target report; `resolve_time` gives its time, or nullopt after
  /// counting why not.
  template <class ResolveTime>
  std::optional<RadarPlot> to_plot(const TargetReport& t, ResolveTime resolve_time);
  void set_elevation(const Site& s, const TargetReport& t, RadarPlot& p);
  /// Counts a north marker, sector crossing, ... of CAT034 or CAT002.
  void account_service(const char* cat, const std::optional<asterix::DataSourceId>& source, const char* type,
                       std::optional<double> tod_s, std::optional<double> antenna_period_s,
                       std::optional<Time> reference);
  void warn(const std::string& reason, const std::string& message);
  void drop(const char* cat, const std::string& reason, const std::string& detail);

  std::map<std::uint32_t, Site> sites_;  // by DataSourceId::key()
  TodResolver tod_;
  std::ostream& log_;
  PlotSink plot_sink_;
  AdsbSink adsb_sink_;
  Counters counters_;
  std::map<std::string, std::uint64_t> warned_;
  std::map<std::uint32_t, ScanStats> scans_;
  asterix::DecodeResult scratch_;
};

/// "SAC/SIC" as text, e.g. "20/4".
std::string source_name(std::uint8_t sac, std::uint8_t sic);

}  // namespace radreg::bridge
