// radregd's configuration: one typed struct, parsed from JSON in one place (config.cpp), with
// every default in this header. Unknown keys and out-of-range values are rejected naming the file
// and the key. See config/radregd.json for a commented example and README for each key.
#pragma once

#include <string>
#include <vector>

#include "track_filter.hpp"
#include "tracking/kalman.hpp"
#include "tracking/measurement.hpp"
#include "types/samples.hpp"

namespace radreg {

struct RadarConfig {
  SensorId id = 0;
  std::string name;
  Geodetic site;                      ///< required: WGS-84 antenna position
  double scan_period_s = 4.0;         ///< required
  /// Nominal (specified) accuracy: the prior for the filter until the error model has data.
  MeasurementNoise nominal{60.0, 0.3, 0.3};
};

struct DdsConfig {
  int domain_id = 0;
  std::string profiles_file;          ///< Fast DDS XML profiles; empty = built-in transports
  std::string participant_profile;    ///< profile name in that file; empty = its default
};

struct InputConfig {
  /// "wall": sample times are checked against the system clock (live feeds);
  /// "data": against the newest accepted sample time (replays at any speed).
  std::string time_reference = "wall";
  double max_future_s = 30.0;         ///< reject samples newer than reference + this
  double max_past_s = 600.0;          ///< reject samples older than reference - this
  double max_range_m = 500000.0;      ///< reject plots beyond this slant range
};

struct FilterConfig {
  FilterModel model = FilterModel::kEmaImm;  ///< "ema-imm" (the paper's), "imm", "cv", "alpha-beta", "none"
  CvConfig cv;                        ///< q_horizontal / q_vertical apply to "cv"
  EmaImmConfig ema;
  ImmConfig imm;
  AlphaBetaGains alpha_beta;
  double track_timeout_s = 60.0;      ///< delete a track not updated for this long (data time)
};

/// How the worker estimates the bias: "auto" fits the rigid (paper) and polar models and applies
/// the one that explains held-back data better; the others force one estimator (baselines).
/// "fixed" keeps the bias installed at start (restored state, or the evaluator's oracle) and only
/// re-estimates the noise from the data; "none" applies no bias at all.
enum class BiasMethod { kAuto, kRigid, kPolar, kMl, kKalmanH, kFixed, kNone };
bool parse_bias_method(const std::string& s, BiasMethod& out);
const char* bias_method_name(BiasMethod m);

struct BiasConfig {
  BiasMethod method = BiasMethod::kAuto;
  double window_s = 1200.0;           ///< sliding window of plots and ADS-B kept per radar
  std::size_t max_window_plots = 200000;  ///< memory bound per radar (oldest dropped first)
  /// the bias is re-estimated once per interval (wall clock) when new plots arrived, or earlier
  /// once min_new_pairs new plots arrived but at most every quarter interval; association runs
  /// at every worker wake-up (a quarter interval, at most 250 ms)
  double recompute_interval_s = 5.0;
  std::size_t min_new_pairs = 200;
  std::size_t min_pairs = 300;        ///< at least this many matched pairs for an estimate
  std::size_t min_tracks = 3;         ///< from at least this many radar tracks
  double pair_gate_m = 5000.0;        ///< radar/ADS-B distance gate for pairing
  double max_age_s = 3600.0;          ///< a bias older than this (data time) is flagged stale
};

struct DaemonConfig {
  std::string source_file;            ///< the file it was read from (for messages)
  std::string instance = "radregd";
  DdsConfig dds;
  std::vector<RadarConfig> radars;    ///< at least one
  InputConfig input;
  FilterConfig filter;
  BiasConfig bias;
  double status_period_s = 1.0;
  std::string state_dir;              ///< where the bias state is kept; empty = no persistence
};

/// Reads and validates a config file. Throws ConfigError naming the file and key.
DaemonConfig load_config(const std::string& path);

}  // namespace radreg
