// radregd's configuration: typed structs shaped like the components they configure, parsed from
// JSON in one place (config.cpp). Every key is defined ONCE, in describe_config() below: its path,
// unit, range, default (the member initialisers here), whether SIGHUP may change it (live) or it
// needs a restart, and its documentation. The parser, the reload check (which names every key that
// changed) and the key reference (radregd --print-keys, the README table, radregd.json(5)) all
// come from that one function.
//
// Settings are split by when they apply: RestartSettings (DDS, radars, filter, estimation
// window) are fixed for a process; LiveSettings (input checks, bias schedule, status period) are
// swapped by SIGHUP. Both compare with ==, so a reload compares the whole thing.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "registration/adsb_integrity.hpp"
#include "tracking/filter.hpp"
#include "tracking/measurement.hpp"
#include "tracking/tracker.hpp"
#include "types/enum_names.hpp"
#include "types/samples.hpp"

namespace radreg {

struct RadarConfig {
  SensorId id = 0;
  std::string name;
  Geodetic site;                      ///< required: WGS-84 antenna position
  double scan_period_s = 4.0;         ///< required
  /// How plots find their tracks: the radar's numbers, radreg's own tracking, or own tracking
  /// for plots without a number (tracking/tracker.hpp).
  NumberingPolicy track_numbers = NumberingPolicy::kAuto;
  /// Nominal (specified) accuracy: the prior for the filter until the error model has data.
  MeasurementNoise nominal{60.0, 0.3, 0.3};
  bool operator==(const RadarConfig&) const = default;
};

struct DdsConfig {
  int domain_id = 0;
  std::string profiles_file;          ///< Fast DDS XML profiles (required in practice, see --check-config)
  std::string participant_profile;    ///< profile name in that file; empty = its default
  bool operator==(const DdsConfig&) const = default;
};

/// What the time checks of the input compare a sample's time with.
enum class TimeReference { kWall, kData };
inline constexpr EnumName<TimeReference> kTimeReferenceNames[] = {{TimeReference::kWall, "wall"},
                                                                  {TimeReference::kData, "data"}};

struct InputConfig {
  /// kWall: sample times are checked against the system clock (live feeds);
  /// kData: against the newest accepted sample time (replays at any speed).
  TimeReference time_reference = TimeReference::kWall;
  double max_future_s = 30.0;         ///< reject samples newer than reference + this
  double max_past_s = 600.0;          ///< reject samples older than reference - this
  double max_range_m = 500000.0;      ///< reject plots beyond this slant range
  bool operator==(const InputConfig&) const = default;
};

struct FilterConfig {
  FilterModel model = FilterModel::kEmaImm;
  CvConfig cv;                        ///< filter.cv: the "cv" model
  EmaImmConfig ema_imm;               ///< filter.ema_imm: the "ema-imm" model (the paper's)
  ImmConfig imm;                      ///< the "imm" model (no keys yet: its default model set)
  AlphaBetaGains alpha_beta;          ///< filter.alpha_beta: the "alpha-beta" baseline
  double track_timeout_s = 60.0;      ///< delete a track not updated for this long (data time)
  FilterSettings settings() const { return {model, cv, ema_imm, imm, alpha_beta}; }
  bool operator==(const FilterConfig& o) const {
    return settings() == o.settings() && track_timeout_s == o.track_timeout_s;
  }
};

/// How the worker estimates the bias: "auto" fits the rigid (paper) and polar models and applies
/// the one that explains held-back data better; the others force one estimator (baselines).
/// "fixed" keeps the bias installed at start (restored state, or the evaluator's oracle) and only
/// re-estimates the noise from the data; "none" applies no bias at all.
enum class BiasMethod { kAuto, kRigid, kPolar, kMl, kKalmanH, kFixed, kNone };
inline constexpr EnumName<BiasMethod> kBiasMethodNames[] = {
    {BiasMethod::kAuto, "auto"}, {BiasMethod::kRigid, "rigid"},      {BiasMethod::kPolar, "polar"},
    {BiasMethod::kMl, "ml"},     {BiasMethod::kKalmanH, "kalman-h"}, {BiasMethod::kFixed, "fixed"},
    {BiasMethod::kNone, "none"}};

/// The estimation window and estimator (restart settings of "bias").
struct BiasConfig {
  BiasMethod method = BiasMethod::kAuto;
  double window_s = 1200.0;           ///< sliding window of plots and ADS-B kept per radar
  std::size_t max_window_plots = 200000;  ///< memory bound per radar (oldest dropped first)
  std::size_t min_pairs = 300;        ///< at least this many matched pairs for an estimate
  std::size_t min_tracks = 3;         ///< from at least this many radar tracks
  double pair_gate_m = 5000.0;        ///< radar/ADS-B distance gate for pairing
  AdsbIntegrityConfig integrity;      ///< which ADS-B flights may enter the window (bias.integrity)
  bool operator==(const BiasConfig&) const = default;
};

/// When the worker re-estimates and when a bias is stale (live settings of "bias").
struct BiasSchedule {
  /// the bias is re-estimated once per interval (wall clock) when new plots arrived, or earlier
  /// once min_new_pairs new plots arrived but at most every quarter interval; association runs
  /// at every worker wake-up (a quarter interval, at most 250 ms)
  double recompute_interval_s = 5.0;
  std::size_t min_new_pairs = 200;
  double max_age_s = 3600.0;          ///< a bias older than this (data time) is flagged stale
  bool operator==(const BiasSchedule&) const = default;
};

/// Fixed for the life of the process.
struct RestartSettings {
  std::string instance = "radregd";
  DdsConfig dds;
  std::vector<RadarConfig> radars;    ///< at least one
  FilterConfig filter;
  BiasConfig bias;
  std::string state_dir;              ///< where the bias state is kept; empty = no persistence
  bool operator==(const RestartSettings&) const = default;
};

/// What SIGHUP may change while running.
struct LiveSettings {
  InputConfig input;
  BiasSchedule bias;
  double status_period_s = 1.0;
  bool operator==(const LiveSettings&) const = default;
};

struct DaemonConfig {
  std::string source_file;            ///< the file it was read from (for messages)
  RestartSettings restart;
  LiveSettings live;
  std::vector<std::string> warnings;  ///< e.g. deprecated keys, to be logged by the caller
};

/// Reads and validates a config file. Throws ConfigError naming the file and key.
DaemonConfig load_config(const std::string& path);

// ---- the key definitions -------------------------------------------------------------------

enum class Apply { kLive, kRestart };

/// What a key is, for the parser, the reload check and the documentation.
struct KeyInfo {
  std::string_view name;  ///< the key within its object ("window_s")
  std::string_view unit;  ///< "s", "m", "deg", "" ...
  Apply apply;
  std::string_view doc;
  bool required = false;
};

/// Every key of radregd.json, in the order of the file, visited with `v` (a parser, a diff, a
/// documentation writer: see config.cpp). `v` must provide
///   number(KeyInfo, double&, lo, hi)              integer(KeyInfo, T&, lo, hi)
///   boolean(KeyInfo, bool&)                        text(KeyInfo, std::string&, max_len)
///   path(KeyInfo, std::string&)                    choice(KeyInfo, E&, table)
///   object(name, required, fn())                   array(name, min, max, vector<T>&, fn(T&))
///   deprecated(old_name, new_key, double&, lo, hi) (an old flat key mapped onto a new one)
template <class V>
void describe_config(V& v, DaemonConfig& c) {
  constexpr Apply R = Apply::kRestart, L = Apply::kLive;
  RestartSettings& rs = c.restart;
  LiveSettings& ls = c.live;
  v.text(KeyInfo{"instance", "", R, "name of this radregd on the DaemonStatus topic"}, rs.instance, 64);
  v.object("dds", false, [&] {
    v.integer(KeyInfo{"domain_id", "", R, "DDS domain id (0-232)"}, rs.dds.domain_id, 0, 232);
    v.path(KeyInfo{"profiles_file", "", R, "Fast DDS XML profiles file (relative to this file)"}, rs.dds.profiles_file);
    v.text(KeyInfo{"participant_profile", "", R, "participant profile in that file; empty: its is_default_profile"},
           rs.dds.participant_profile, 255);
  });
  v.array("radars", 1, 256, rs.radars, [&](RadarConfig& r) {
    v.integer(KeyInfo{"id", "", R, "sensor id as on DDS (unique)", true}, r.id, 0, 0xFFFFFFFFLL);
    v.text(KeyInfo{"name", "", R, "display name (default radar-<id>)"}, r.name, 64);
    v.object("site", true, [&] {
      v.number(KeyInfo{"lat_deg", "deg", R, "WGS-84 latitude of the antenna", true}, r.site.lat_deg, -90, 90);
      v.number(KeyInfo{"lon_deg", "deg", R, "WGS-84 longitude of the antenna", true}, r.site.lon_deg, -180, 180);
      v.number(KeyInfo{"height_m", "m", R, "antenna height above the WGS-84 ellipsoid", true}, r.site.height_m, -500, 9000);
    });
    v.number(KeyInfo{"scan_period_s", "s", R, "antenna rotation period", true}, r.scan_period_s, 0.1, 60);
    v.choice(KeyInfo{"track_numbers", "", R,
                     "radar: plots carry the radar's track numbers (others are rejected); own: radreg tracks every plot itself; "
                     "auto: the radar's number when a plot has one, radreg's own tracking otherwise"},
             r.track_numbers, kNumberingPolicyNames);
    v.object("nominal_accuracy", false, [&] {
      v.number(KeyInfo{"range_sigma_m", "m", R, "specified range accuracy, 1 sigma (the prior)"}, r.nominal.range_sigma_m,
               0.1, 10000);
      v.number(KeyInfo{"azimuth_sigma_deg", "deg", R, "specified azimuth accuracy, 1 sigma"}, r.nominal.azimuth_sigma_deg,
               1e-4, 10);
      v.number(KeyInfo{"elevation_sigma_deg", "deg", R, "specified elevation accuracy, 1 sigma"},
               r.nominal.elevation_sigma_deg, 1e-4, 10);
    });
  });
  v.object("input", false, [&] {
    v.choice(KeyInfo{"time_reference", "", L, "wall: check sample times against the clock (live feeds); data: against the newest sample (replays)"},
             ls.input.time_reference, kTimeReferenceNames);
    v.number(KeyInfo{"max_future_s", "s", L, "reject samples newer than the reference + this"}, ls.input.max_future_s, 0.1, 1e6);
    v.number(KeyInfo{"max_past_s", "s", L, "reject samples older than the reference - this"}, ls.input.max_past_s, 0.1, 1e7);
    v.number(KeyInfo{"max_range_m", "m", L, "reject plots beyond this slant range"}, ls.input.max_range_m, 1000, 2e6);
  });
  v.object("filter", false, [&] {
    v.choice(KeyInfo{"model", "", R, "track filter: the paper's EMA-IMM, an IMM, a CV Kalman filter, the alpha-beta baseline, or none"},
             rs.filter.model, kFilterModelNames);
    v.number(KeyInfo{"track_timeout_s", "s", R, "delete a track not updated for this long (data time)"},
             rs.filter.track_timeout_s, 1, 3600);
    v.deprecated("q_horizontal", "filter.cv.q_horizontal", rs.filter.cv.q_horizontal, 1e-6, 1e4);
    v.deprecated("q_vertical", "filter.cv.q_vertical", rs.filter.cv.q_vertical, 1e-6, 1e4);
    v.object("cv", false, [&] {
      v.number(KeyInfo{"q_horizontal", "m2/s3", R, "process noise (white acceleration) east and north"},
               rs.filter.cv.q_horizontal, 1e-6, 1e4);
      v.number(KeyInfo{"q_vertical", "m2/s3", R, "process noise up"}, rs.filter.cv.q_vertical, 1e-6, 1e4);
    });
    v.object("ema_imm", false, [&] {
      auto& e = rs.filter.ema_imm;
      v.number(KeyInfo{"q_cv_horizontal", "m2/s3", R, "process noise of the straight-flight model"}, e.q_cv_horizontal, 1e-6, 1e4);
      v.number(KeyInfo{"q_turn_horizontal", "m2/s3", R, "process noise of the turn models"}, e.q_turn_horizontal, 1e-6, 1e4);
      v.number(KeyInfo{"q_vertical", "m2/s3", R, "process noise up, every model"}, e.q_vertical, 1e-6, 1e4);
      v.number(KeyInfo{"p_stay", "", R, "probability of keeping the model from one plot to the next"}, e.p_stay, 0.5, 0.9999);
    });
    v.object("alpha_beta", false, [&] {
      auto& g = rs.filter.alpha_beta;
      double a = g.alpha.x(), b = g.beta.x();
      v.number(KeyInfo{"alpha", "", R, "position gain of the alpha-beta baseline (every axis)"}, a, 1e-3, 1.0);
      v.number(KeyInfo{"beta", "", R, "velocity gain of the alpha-beta baseline (every axis)"}, b, 1e-3, 1.999);
      g.alpha.setConstant(a);
      g.beta.setConstant(b);
    });
  });
  v.object("bias", false, [&] {
    v.choice(KeyInfo{"method", "", R, "estimator: auto (model choice), rigid, polar, ml, kalman-h, fixed or none"},
             rs.bias.method, kBiasMethodNames);
    v.number(KeyInfo{"window_s", "s", R, "sliding window of matched pairs"}, rs.bias.window_s, 10, 86400);
    v.integer(KeyInfo{"max_window_plots", "", R, "memory bound of the window per radar"}, rs.bias.max_window_plots, 100, 10000000);
    v.number(KeyInfo{"recompute_interval_s", "s", L, "re-estimate once per interval (wall clock) when new plots came"},
             ls.bias.recompute_interval_s, 0.05, 86400);
    v.integer(KeyInfo{"min_new_pairs", "", L, "... or after this many new plots, at most every quarter interval"},
              ls.bias.min_new_pairs, 1, 10000000);
    v.integer(KeyInfo{"min_pairs", "", R, "least matched pairs for an estimate"}, rs.bias.min_pairs, 3, 10000000);
    v.integer(KeyInfo{"min_tracks", "", R, "least radar tracks for an estimate"}, rs.bias.min_tracks, 1, 100000);
    v.number(KeyInfo{"pair_gate_m", "m", R, "radar/ADS-B distance gate for pairing"}, rs.bias.pair_gate_m, 10, 100000);
    v.number(KeyInfo{"max_age_s", "s", L, "a bias older than this (data time) is flagged stale"}, ls.bias.max_age_s, 1, 1e8);
    v.object("integrity", false, [&] {
      auto& g = rs.bias.integrity;
      v.boolean(KeyInfo{"enabled", "", R, "leave flights whose ADS-B fails the checks below out of the bias window"}, g.enabled);
      v.integer(KeyInfo{"min_nacp", "", R,
                        "least NACp: 7 = EPU < 185 m (0.1 NM); NACp 6 (556 m) is a radar's own error at 100 km and would "
                        "bias more than it informs"},
                g.min_nacp, 0, 11);
      v.integer(KeyInfo{"min_nic", "", R, "least NIC: 5 = containment radius < 1 NM"}, g.min_nic, 0, 11);
      v.boolean(KeyInfo{"accept_unknown_quality", "", R, "NACp or NIC 0 (not sent) passes the gates above"},
                g.accept_unknown_quality);
      v.number(KeyInfo{"max_speed_mps", "m/s", R, "a flight's consecutive reports further apart than this speed allows (plus "
                                                  "jump_tolerance_m) are a jump"},
               g.max_speed_mps, 50, 1500);
      v.number(KeyInfo{"jump_tolerance_m", "m", R, "noise allowed on a jump"}, g.jump_tolerance_m, 0, 1e5);
      v.number(KeyInfo{"max_climb_mps", "m/s", R, "a height change faster than this (plus climb_tolerance_m) is implausible"},
               g.max_climb_mps, 5, 300);
      v.number(KeyInfo{"climb_tolerance_m", "m", R, "noise allowed on a height change"}, g.climb_tolerance_m, 0, 1e4);
      v.number(KeyInfo{"duplicate_window_s", "s", R, "a report back at the other position of a jump within this time is a "
                                                     "duplicate address"},
               g.duplicate_window_s, 1, 3600);
      v.integer(KeyInfo{"min_pairs", "", R, "least pairs of a flight for the consistency test against the radar"},
                g.min_pairs, 3, 1000000);
      v.integer(KeyInfo{"min_flights", "", R, "least tested flights for the consistency test (the reference scatter)"},
                g.min_flights, 3, 100000);
      v.number(KeyInfo{"mean_chi2", "", R, "a flight's mean residual is inconsistent beyond this sum of squared z over "
                                           "range, azimuth and elevation (3 dof; 30: p = 1.4e-6)"},
               g.mean_chi2, 1, 1e6);
      v.number(KeyInfo{"spread_z", "", R, "a flight's residual spread is inconsistent beyond this z of its log spread "
                                          "(its sampling and the flights' scatter of spreads)"},
               g.spread_z, 1, 100);
      v.number(KeyInfo{"spread_min_ratio", "", R, "... and beyond this ratio to the flights' pooled spread"},
               g.spread_min_ratio, 1, 100);
    });
  });
  v.number(KeyInfo{"status_period_s", "s", L, "how often DaemonStatus is published"}, ls.status_period_s, 0.05, 3600);
  v.path(KeyInfo{"state_dir", "", R, "where the bias state is kept; empty: no persistence"}, rs.state_dir);
}

/// One key of the configuration as the documentation shows it.
struct KeyDoc {
  std::string key;        ///< full path, "radars[].site.lat_deg"
  std::string type;       ///< "number", "integer", "string", "path", "boolean", "one of ..."
  std::string default_value;
  std::string range;      ///< "[lo, hi]" or the choices
  std::string unit;
  Apply apply = Apply::kRestart;
  bool required = false;
  std::string doc;
};
/// Every key, from describe_config (defaults from a default-constructed config).
std::vector<KeyDoc> config_keys();

/// The keys whose values differ between two configurations, with their apply class
/// ("bias.window_s", restart).
std::vector<std::pair<std::string, Apply>> changed_keys(const DaemonConfig& a, const DaemonConfig& b);

}  // namespace radreg
