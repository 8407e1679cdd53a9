// radreg-eval's methods and how they run: each method is radregd's own engine (daemon/engine:
// the tracker, the association, the bias worker) with one bias estimator and one filter, driven
// offline on one radar of a simulated scenario in data-time order — plots and the shared ADS-B
// merged by time, the worker run every min_new_pairs plots as the daemon's worker is triggered.
// Every published state keeps the truth of the plot that made it (for scoring).
#pragma once

#include <string>
#include <vector>

#include "config.hpp"
#include "engine.hpp"
#include "reference.hpp"
#include "eval/score.hpp"
#include "sim/scenario.hpp"
#include "sim/simulator.hpp"

namespace radreg::eval {

/// One row of the Table 1: a bias estimator and a filter in the same engine as radregd.
struct Method {
  std::string name;
  std::string description;
  BiasMethod bias = BiasMethod::kAuto;
  FilterModel filter = FilterModel::kEmaImm;
  bool oracle = false;  ///< fed the true bias (the engine method that sees it)
  /// Not the engine: the yardsticks of reference.hpp (true bias, exact noise, truth association,
  /// process noise tuned on the truth).
  enum class Yardstick { kNone, kReference, kSmoother } yardstick = Yardstick::kNone;
  bool integrity = true;  ///< the ADS-B integrity checks on (bias.integrity.enabled as configured)
};

/// raw, radreg, paper, ml, kalman-h, alpha-beta, oracle, reference, smoother.
const std::vector<Method>& all_methods();
/// "radreg-trusting": radreg with the ADS-B integrity checks off (every flight's pairs enter the
/// window), the reference for what the checks change; not in all_methods(), added to the run by
/// radreg-eval on a scenario with adsb_faults (or named in --methods).
const Method& trusting_method();
/// The methods of a comma-separated list (empty: all); throws std::runtime_error on an unknown name.
std::vector<Method> methods_from(const std::string& list);

/// What a deployed radreg would be configured with for radar `radar` of the scenario: its id,
/// site, scan period and (if the scenario states one) the operator's nominal accuracy, on top of
/// `config_path` (a radregd.json; empty: the defaults).
DaemonConfig radar_config(const Scenario& sc, std::size_t radar, const std::string& config_path);

struct OfflineRun {
  std::vector<ScoredState> states;     ///< every published state, with its truth
  std::vector<BiasEstimate> biases;    ///< every accepted estimate, in order
  std::vector<WorkerResult> attempts;  ///< every estimation attempt (accepted or not), without reports
  std::vector<MatchedPair> final_pairs;  ///< the window at the end (the error model's data)
  TrackerStats tracker;
  std::uint64_t address_disagreements = 0, address_out_of_gate = 0;  ///< the associator's (Mode S)
  NoiseChoice noise;                   ///< the noise chosen by the last worker run
  double noise_learnt_after_s = -1.0;  ///< first worker run whose noise was learnt on every axis (-1: never)
  Tuning tuning;                       ///< reference / smoother: what the grid chose
  double bias_seconds = 0.0;           ///< CPU time of the estimation
  std::size_t bias_runs = 0;
  std::size_t max_tracks_in_window = 0;
  /// Bias computation per call scaled to 100 tracks (-1: no estimation).
  double seconds_per_100_tracks() const;
};

/// Runs `method` on radar `radar` of `sim` with `cfg` (from radar_config).
OfflineRun run_offline(const SimOutput& sim, std::size_t radar, const DaemonConfig& cfg, const Method& method,
                       bool verbose);

}  // namespace radreg::eval
