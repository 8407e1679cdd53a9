// radreg-eval: runs a scenario offline through radregd's engine (or scores a recording of what a
// running radregd published) and prints accuracy against the scenario's truth.
//
//   radreg-eval --scenario FILE [--tracks RECORDING] [--config DAEMON.json] [--json]
//
// Truth = the noiseless trajectory at the state's time. Errors are mean absolute errors in the
// radar's polar frame (range m, azimuth deg, elevation deg), as in the paper's Table 1.
// JSON schema: tools/eval/README.md.
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "common/json_reader.hpp"
#include "common/recording.hpp"
#include "common/scenario_file.hpp"
#include "config.hpp"
#include "engine.hpp"
#include "eval/score.hpp"
#include "geo/correction.hpp"

using namespace radreg;

namespace {

void usage() {
  std::cerr << "usage: radreg-eval --scenario FILE [--tracks RECORDING] [--config DAEMON.json] [--json]\n";
}

DaemonConfig config_for(const Scenario& sc, const std::string& config_path) {
  DaemonConfig cfg;
  if (!config_path.empty()) cfg = load_config(config_path);
  // the radar of the scenario: site and scan period are what a deployed radreg is configured with
  RadarConfig rc;
  for (const auto& r : cfg.radars)
    if (r.id == sc.radar.id) rc = r;
  rc.id = sc.radar.id;
  rc.site = sc.radar.site;
  rc.scan_period_s = sc.radar.scan_period_s;
  cfg.radars = {rc};
  return cfg;
}

struct OfflineResult {
  std::vector<FilteredTrack> tracks;
  std::vector<BiasEstimate> biases;
  double bias_seconds = 0.0;
  std::size_t bias_runs = 0;
  std::size_t max_tracks_in_window = 0;
};

/// The daemon's engine, driven synchronously in data-time order (worker run every
/// min_new_pairs plots, as the daemon's worker is triggered).
OfflineResult run_offline(const SimOutput& sim, const DaemonConfig& cfg, bool verbose) {
  OfflineResult out;
  RadarEngine engine(cfg.radars[0], cfg);
  std::size_t ip = 0, ia = 0;
  FilteredTrack ft;
  while (ip < sim.plots.size()) {
    if (ia < sim.adsb.size() && sim.adsb[ia].report.time <= sim.plots[ip].plot.time) {
      engine.on_adsb(sim.adsb[ia++].report);
      continue;
    }
    Reject r;
    if (engine.on_plot(sim.plots[ip++].plot, ft, r)) out.tracks.push_back(ft);
    if (engine.new_plots() >= cfg.bias.min_new_pairs) {
      const auto t0 = std::chrono::steady_clock::now();
      const WorkerResult w = engine.recompute_bias();
      out.bias_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++out.bias_runs;
      out.max_tracks_in_window = std::max<std::size_t>(out.max_tracks_in_window, w.estimate.tracks_used);
      if (w.accepted) out.biases.push_back(engine.bias()->estimate);
      if (verbose)
        std::cerr << "worker at t=" << std::fixed << sim.plots[ip - 1].plot.time << ": " << w.pairs << " pairs, "
                  << (w.accepted ? "accepted v" + std::to_string(w.estimate.version) : "not accepted: " + w.reason) << "\n";
    }
  }
  return out;
}

nlohmann::json mae_json(const PolarMae& m) {
  return {{"range_m", m.range_m}, {"azimuth_deg", m.azimuth_deg}, {"elevation_deg", m.elevation_deg}, {"n", m.n}};
}

std::string row(const std::string& name, const PolarMae& m, const std::string& extra = "") {
  std::ostringstream os;
  os << std::left << std::setw(28) << name << std::right << std::fixed << std::setw(10) << std::setprecision(2)
     << m.range_m << std::setw(12) << std::setprecision(4) << m.elevation_deg << std::setw(12) << m.azimuth_deg
     << std::setw(9) << m.n << "  " << extra;
  return os.str();
}

nlohmann::json bias_json(const Bias& b) {
  nlohmann::json j;
  j["model"] = b.model == BiasModel::kRigid ? "rigid" : b.model == BiasModel::kPolar ? "polar" : "none";
  const Eigen::AngleAxisd aa(b.rigid.rotation);
  j["rigid"] = {{"translation_m", {b.rigid.translation_m.x(), b.rigid.translation_m.y(), b.rigid.translation_m.z()}},
                {"rotation_deg", aa.angle() * 180.0 / M_PI},
                {"rotation_axis", {aa.axis().x(), aa.axis().y(), aa.axis().z()}}};
  j["polar"] = {{"range_offset_m", b.polar.range_offset_m}, {"range_gain", b.polar.range_gain},
                {"azimuth_offset_deg", b.polar.azimuth_offset_deg}, {"elevation_offset_deg", b.polar.elevation_offset_deg},
                {"time_offset_s", b.polar.time_offset_s}};
  return j;
}

std::string bias_text(const Bias& b) {
  std::ostringstream os;
  os << std::fixed;
  if (b.model == BiasModel::kRigid) {
    const Eigen::AngleAxisd aa(b.rigid.rotation);
    os << "rigid  t = [" << std::setprecision(1) << b.rigid.translation_m.x() << ", " << b.rigid.translation_m.y()
       << ", " << b.rigid.translation_m.z() << "] m, rotation " << std::setprecision(3) << aa.angle() * 180.0 / M_PI
       << " deg about [" << std::setprecision(2) << aa.axis().x() << ", " << aa.axis().y() << ", " << aa.axis().z() << "]";
  } else if (b.model == BiasModel::kPolar) {
    os << "polar  range " << std::setprecision(1) << b.polar.range_offset_m << " m, gain " << std::setprecision(5)
       << b.polar.range_gain << ", azimuth " << std::setprecision(3) << b.polar.azimuth_offset_deg << " deg, elevation "
       << b.polar.elevation_offset_deg << " deg, time " << b.polar.time_offset_s << " s";
  } else {
    os << "none";
  }
  return os.str();
}

/// Effective translation of a bias at the centroid of the truth (comparable across models).
Vec3 effect_at(const Bias& b, const Vec3& p) {
  const Corrected d = distort(b, 0.0, enu_to_polar(p));
  return polar_to_enu(d.polar) - p;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, tracks_path, config_path;
  bool json = false, verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { if (i + 1 >= argc) { usage(); std::exit(2); } return argv[++i]; };
    if (a == "--scenario") scenario_path = next();
    else if (a == "--tracks") tracks_path = next();
    else if (a == "--config") config_path = next();
    else if (a == "--json") json = true;
    else if (a == "--verbose") verbose = true;
    else { usage(); return 2; }
  }
  if (scenario_path.empty()) { usage(); return 2; }
  try {
    const Scenario sc = load_scenario(scenario_path);
    const SimOutput sim = simulate_file(sc);
    const DaemonConfig cfg = config_for(sc, config_path);
    std::vector<FilteredTrack> tracks;
    std::vector<BiasEstimate> biases;
    std::string source;
    double bias_s_per_100 = -1;
    if (!tracks_path.empty()) {
      Recording rec = read_recording(tracks_path);
      tracks = std::move(rec.tracks);
      biases = std::move(rec.biases);
      source = "recording " + tracks_path;
    } else {
      OfflineResult off = run_offline(sim, cfg, verbose);
      tracks = std::move(off.tracks);
      biases = std::move(off.biases);
      source = "offline engine";
      if (off.bias_runs > 0 && off.max_tracks_in_window > 0)
        bias_s_per_100 = off.bias_seconds / static_cast<double>(off.bias_runs) * 100.0 /
                         static_cast<double>(off.max_tracks_in_window);
    }
    const double settle = 3.0 * sc.radar.scan_period_s;
    const TrackScore s = score_tracks(sim, tracks, settle);
    const Bias est = biases.empty() ? Bias{} : biases.back().bias;

    Vec3 centroid = Vec3::Zero();
    for (const auto& p : sim.plots) centroid += p.true_enu;
    if (!sim.plots.empty()) centroid /= static_cast<double>(sim.plots.size());
    const Vec3 eff_true = effect_at(sim.true_bias, centroid), eff_est = effect_at(est, centroid);

    if (json) {
      nlohmann::json j;
      j["scenario"] = sc.name;
      j["source"] = source;
      j["truth"] = "noiseless trajectory at the state time";
      j["flights"] = sim.flights.size();
      j["plots"] = sim.plots.size();
      j["adsb_reports"] = sim.adsb.size();
      j["settle_s"] = settle;
      j["raw"] = {{"all", mae_json(s.raw)}, {"cooperative", mae_json(s.raw_coop)}, {"non_cooperative", mae_json(s.raw_noncoop)}};
      j["filtered"] = {{"all", mae_json(s.filtered)}, {"cooperative", mae_json(s.filtered_coop)},
                       {"non_cooperative", mae_json(s.filtered_noncoop)}, {"with_bias", mae_json(s.filtered_biased)},
                       {"before_bias", mae_json(s.filtered_unbiased)}};
      j["unmatched_states"] = s.unmatched;
      j["bias_true"] = bias_json(sim.true_bias);
      j["bias_estimated"] = bias_json(est);
      j["bias_versions"] = biases.size();
      j["bias_effect_at_centroid_m"] = {{"true", {eff_true.x(), eff_true.y(), eff_true.z()}},
                                        {"estimated", {eff_est.x(), eff_est.y(), eff_est.z()}},
                                        {"error_norm", (eff_true - eff_est).norm()}};
      j["bias_seconds_per_100_tracks"] = bias_s_per_100;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "scenario " << sc.name << ": " << sim.flights.size() << " flights, " << sim.plots.size() << " plots, "
              << sim.adsb.size() << " ADS-B reports; scored: " << source << "\n"
              << "errors against the truth (noiseless trajectory), mean absolute, radar polar frame;\n"
              << "filtered states counted after " << settle << " s of each track\n\n";
    std::cout << std::left << std::setw(28) << "" << std::right << std::setw(10) << "range m" << std::setw(12)
              << "elev deg" << std::setw(12) << "azim deg" << std::setw(9) << "n" << "\n";
    std::cout << row("raw plots", s.raw) << "\n";
    std::cout << row("filtered (all)", s.filtered) << "\n";
    std::cout << row("  before first bias", s.filtered_unbiased) << "\n";
    std::cout << row("  with a bias applied", s.filtered_biased) << "\n";
    if (s.raw_noncoop.n > 0) {
      std::cout << row("raw, non-cooperative", s.raw_noncoop) << "\n";
      std::cout << row("filtered, non-cooperative", s.filtered_noncoop) << "\n";
    }
    std::cout << "\nbias (true)      " << bias_text(sim.true_bias) << "\n";
    std::cout << "bias (estimated) " << bias_text(est) << "  [" << biases.size() << " versions]\n";
    std::cout << std::fixed << std::setprecision(1) << "effect at the traffic centroid: true [" << eff_true.x() << ", "
              << eff_true.y() << ", " << eff_true.z() << "] m, estimated [" << eff_est.x() << ", " << eff_est.y() << ", "
              << eff_est.z() << "] m, error " << (eff_true - eff_est).norm() << " m\n";
    if (bias_s_per_100 >= 0)
      std::cout << std::setprecision(4) << "bias computation: " << bias_s_per_100 << " s per 100 tracks\n";
    if (s.unmatched) std::cout << s.unmatched << " filtered states did not match a simulated track\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-eval: " << e.what() << "\n";
    return 1;
  }
}
