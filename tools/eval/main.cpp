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

#include "io/json_reader.hpp"
#include "common/eval_report.hpp"
#include "io/recording.hpp"
#include "io/scenario_file.hpp"
#include "config.hpp"
#include "engine.hpp"
#include "eval/score.hpp"
#include "geo/correction.hpp"

using namespace radreg;

namespace {

void usage() {
  std::cerr << "usage: radreg-eval --scenario FILE [--tracks RECORDING] [--config DAEMON.json] [--json]\n"
               "                   [--methods LIST] [--plots DIR] [--verbose]\n"
               "  methods: raw,radreg,paper,ml,kalman-h,alpha-beta,oracle (default: all)\n";
}

/// One row of the Table 1: a bias estimator and a filter in the same engine as radregd.
struct Method {
  std::string name;
  std::string description;
  BiasMethod bias;
  FilterModel filter;
  bool oracle = false;
};

const std::vector<Method>& all_methods() {
  static const std::vector<Method> m = {
      {"raw", "the radar's plots, no correction, no filter", BiasMethod::kNone, FilterModel::kNone},
      {"radreg", "radreg: model choice (rigid vs polar) + EMA-IMM", BiasMethod::kAuto, FilterModel::kEmaImm},
      {"paper", "paper: RANSAC+ICP+GA rigid bias + EMA-IMM", BiasMethod::kRigid, FilterModel::kEmaImm},
      {"ml", "[6] maximum-likelihood registration (polar offsets), no filter", BiasMethod::kMl, FilterModel::kNone},
      {"kalman-h", "[7] real-time Kalman registration of a transform H, no filter", BiasMethod::kKalmanH, FilterModel::kNone},
      {"alpha-beta", "alpha-beta filter, no registration", BiasMethod::kNone, FilterModel::kAlphaBeta},
      {"oracle", "the same EMA-IMM fed the true bias (noise still from the data)", BiasMethod::kFixed, FilterModel::kEmaImm, true},
  };
  return m;
}

/// Rotation vector (deg) of R.
Vec3 rotvec_deg(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle() * 180.0 / M_PI;
}

struct ParamRow {
  std::string name, unit;
  double truth, estimate, sigma, sqrt_crlb;
  bool held;
};

/// Estimated vs true parameters of the applied model, with the estimate's sigma and sqrt(CRLB).
std::vector<ParamRow> bias_rows(const Bias& truth, const BiasEstimate& e) {
  std::vector<ParamRow> rows;
  if (truth.model == BiasModel::kPolar) {
    const PolarBias& t = truth.polar;
    const PolarBias& p = e.bias.polar;
    const char* names[5] = {"range_offset", "range_gain", "azimuth_offset", "elevation_offset", "time_offset"};
    const char* units[5] = {"m", "", "deg", "deg", "s"};
    const double tv[5] = {t.range_offset_m, t.range_gain, t.azimuth_offset_deg, t.elevation_offset_deg, t.time_offset_s};
    const double ev[5] = {p.range_offset_m, p.range_gain, p.azimuth_offset_deg, p.elevation_offset_deg, p.time_offset_s};
    for (std::size_t k = 0; k < 5; ++k)
      rows.push_back({names[k], units[k], tv[k], ev[k], e.polar_sigma[k], e.polar_sqrt_crlb[k], e.polar_held[k]});
  } else if (truth.model == BiasModel::kRigid) {
    // rotation error as the left perturbation R_true = exp(dw) R_est (the covariance's parameters)
    const Vec3 dw = rotvec_deg(truth.rigid.rotation * e.bias.rigid.rotation.transpose());
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(k);
      rows.push_back({std::string("rotation_err_") + axes[k], "deg", 0.0, -dw[k],
                      std::sqrt(std::max(0.0, e.rigid_cov(k, k))) * 180.0 / M_PI, e.rigid_sqrt_crlb[i] * 180.0 / M_PI, false});
    }
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(k + 3);
      rows.push_back({std::string("translation_") + axes[k], "m", truth.rigid.translation_m[k], e.bias.rigid.translation_m[k],
                      std::sqrt(std::max(0.0, e.rigid_cov(k + 3, k + 3))), e.rigid_sqrt_crlb[i], false});
    }
  }
  return rows;
}

DaemonConfig config_for(const Scenario& sc, const std::string& config_path) {
  DaemonConfig cfg;
  if (!config_path.empty()) cfg = load_config(config_path);
  // the radar of the scenario: site and scan period are what a deployed radreg is configured with
  // (the scenario's first radar; with radar.nominal_accuracy, what the operator's config states)
  const ScenarioRadar& radar = sc.radars.at(0);
  RadarConfig rc;
  for (const auto& r : cfg.restart.radars)
    if (r.id == radar.id) rc = r;
  rc.id = radar.id;
  rc.site = radar.site;
  rc.scan_period_s = radar.scan_period_s;
  if (radar.nominal_accuracy)
    rc.nominal = {radar.nominal_accuracy->range_sigma_m, radar.nominal_accuracy->azimuth_sigma_deg,
                  radar.nominal_accuracy->elevation_sigma_deg};
  cfg.restart.radars = {rc};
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
OfflineResult run_offline(const SimOutput& sim, const DaemonConfig& cfg, bool verbose, const Bias* fixed = nullptr) {
  OfflineResult out;
  RadarEngine engine(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  if (fixed) {
    auto snap = std::make_shared<BiasSnapshot>(*engine.bias());
    snap->estimate.bias = *fixed;
    snap->estimate.version = 1;
    snap->estimate.method = "oracle";
    engine.install(snap);
  }
  std::size_t ip = 0, ia = 0;
  FilteredTrack ft;
  const std::vector<SimPlot>& plots = sim.radars.at(0).plots;  // the scenario's first radar
  while (ip < plots.size()) {
    if (ia < sim.adsb.size() && sim.adsb[ia].report.time <= plots[ip].plot.time) {
      engine.on_adsb(sim.adsb[ia++].report);
      continue;
    }
    Reject r;
    if (engine.on_plot(plots[ip++].plot, ft, r) == PlotOutcome::kPublished) out.tracks.push_back(ft);
    if (engine.new_plots() >= cfg.live.bias.min_new_pairs) {
      const auto t0 = std::chrono::steady_clock::now();
      const WorkerResult w = engine.recompute_bias();
      out.bias_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++out.bias_runs;
      out.max_tracks_in_window = std::max<std::size_t>(out.max_tracks_in_window, w.estimate.tracks_used);
      if (w.accepted) out.biases.push_back(engine.bias()->estimate);
      if (verbose)
        std::cerr << "worker at t=" << std::fixed << plots[ip - 1].plot.time << ": " << w.pairs << " pairs, "
                  << (w.accepted ? "accepted v" + std::to_string(w.estimate.version) : "not accepted: " + w.reason) << "\n";
    }
  }
  if (verbose) {
    const TrackerStats t = engine.tracker_stats();
    std::cerr << "tracker: renumbered " << t.renumbered << ", numbered deleted " << t.numbered_deleted << ", tentative " << t.tentative_started << "\n";
  }
  return out;
}

nlohmann::json mae_json(const PolarMae& m) {
  return {{"range_m", m.range_m}, {"azimuth_deg", m.azimuth_deg}, {"elevation_deg", m.elevation_deg}, {"n", m.n}};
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
  std::string scenario_path, tracks_path, config_path, methods_arg, plots_dir;
  bool json = false, verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { if (i + 1 >= argc) { usage(); std::exit(2); } return argv[++i]; };
    if (a == "--scenario") scenario_path = next();
    else if (a == "--tracks") tracks_path = next();
    else if (a == "--config") config_path = next();
    else if (a == "--methods") methods_arg = next();
    else if (a == "--plots") plots_dir = next();
    else if (a == "--json") json = true;
    else if (a == "--verbose") verbose = true;
    else { usage(); return 2; }
  }
  if (scenario_path.empty()) { usage(); return 2; }
  try {
    const Scenario sc = load_scenario(scenario_path);
    const SimOutput sim = simulate_file(sc);
    const DaemonConfig base = config_for(sc, config_path);
    const double settle = 3.0 * sc.radars.at(0).scan_period_s;
    // Radar 0 only, its bias at the start (constant in every scenario this evaluator was written for).
    const std::vector<SimPlot>& sim_plots = sim.radars.at(0).plots;
    const Bias true_bias = sim.radars.at(0).bias.at(sc.traffic.start_unix_s);

    std::vector<Method> methods;
    if (!tracks_path.empty()) {
      methods.push_back(all_methods().front());  // raw
      methods.push_back({"recording", "what radregd published (" + tracks_path + ")", BiasMethod::kAuto, FilterModel::kEmaImm});
    } else if (methods_arg.empty()) {
      methods = all_methods();
    } else {
      std::stringstream ss(methods_arg);
      std::string name;
      while (std::getline(ss, name, ',')) {
        bool found = false;
        for (const auto& m : all_methods())
          if (m.name == name) methods.push_back(m), found = true;
        if (!found) throw std::runtime_error("unknown method '" + name + "'");
      }
    }

    struct Result {
      Method method;
      TrackScore score;
      std::vector<FilteredTrack> tracks;
      std::vector<BiasEstimate> biases;
      double s_per_100 = -1;
    };
    std::vector<Result> results;
    for (const auto& m : methods) {
      Result r{m, {}, {}, {}, -1};
      std::vector<FilteredTrack>& tracks = r.tracks;
      if (m.name == "raw") {
        // the plots themselves: scored from the simulation, nothing to run
      } else if (m.name == "recording") {
        Recording rec = read_recording(tracks_path);
        tracks = std::move(rec.tracks);
        r.biases = std::move(rec.biases);
      } else {
        DaemonConfig cfg = base;
        cfg.restart.bias.method = m.bias;
        cfg.restart.filter.model = m.filter;
        OfflineResult off = run_offline(sim, cfg, verbose, m.oracle ? &true_bias : nullptr);
        tracks = std::move(off.tracks);
        r.biases = std::move(off.biases);
        if (off.bias_runs > 0 && off.max_tracks_in_window > 0 && m.bias != BiasMethod::kNone && m.bias != BiasMethod::kFixed)
          r.s_per_100 = off.bias_seconds / static_cast<double>(off.bias_runs) * 100.0 / static_cast<double>(off.max_tracks_in_window);
      }
      r.score = score_tracks(sim, tracks, settle);
      results.push_back(std::move(r));
    }
    // Steady state: the states after the main method's first bias (plus the settle time), the
    // same states for every method; the full-run figures include the start-up without a bias.
    double t_steady = 0.0;
    for (const auto& r : results)
      if ((r.method.name == "radreg" || r.method.name == "recording") && !r.biases.empty()) t_steady = r.biases.front().computed;
    std::vector<TrackScore> steady;
    for (const auto& r : results) steady.push_back(score_tracks(sim, r.tracks, settle, t_steady + settle));
    std::size_t oracle_index = results.size();
    for (std::size_t k = 0; k < results.size(); ++k)
      if (results[k].method.oracle) oracle_index = k;
    const Result* oracle = nullptr;
    const Result* main_result = nullptr;
    for (const auto& r : results) {
      if (r.method.oracle) oracle = &r;
      if (r.method.name == "radreg" || r.method.name == "recording") main_result = &r;
    }
    if (!main_result)
      for (const auto& r : results)
        if (!r.biases.empty()) main_result = &r;
    auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };

    Vec3 centroid = Vec3::Zero();
    std::size_t n_centroid = 0;
    for (const auto& p : sim_plots)
      if (!p.false_alarm) centroid += p.true_enu, ++n_centroid;
    if (n_centroid > 0) centroid /= static_cast<double>(n_centroid);

    if (json) {
      nlohmann::json j;
      j["scenario"] = sc.name;
      j["truth"] = "noiseless trajectory at the state time (scores are against the truth, not ADS-B)";
      j["flights"] = sim.flights.size();
      j["plots"] = sim_plots.size();
      j["adsb_reports"] = sim.adsb.size();
      j["settle_s"] = settle;
      j["bias_true"] = bias_json(true_bias);
      for (const auto& r : results) {
        const bool raw = r.method.name == "raw";
        nlohmann::json m;
        m["description"] = r.method.description;
        m["all"] = mae_json(raw ? r.score.raw : r.score.filtered);
        m["cooperative"] = mae_json(raw ? r.score.raw_coop : r.score.filtered_coop);
        m["non_cooperative"] = mae_json(raw ? r.score.raw_noncoop : r.score.filtered_noncoop);
        if (!raw) m["before_first_bias"] = mae_json(r.score.filtered_unbiased);
        m["bias_seconds_per_100_tracks"] = r.s_per_100;
        m["bias_versions"] = r.biases.size();
        if (!r.biases.empty()) {
          m["bias_estimated"] = bias_json(r.biases.back().bias);
          m["bias_method"] = r.biases.back().method;
          nlohmann::json params = nlohmann::json::array();
          for (const auto& p : bias_rows(true_bias, r.biases.back()))
            params.push_back({{"name", p.name}, {"unit", p.unit}, {"true", p.truth}, {"estimate", p.estimate},
                              {"sigma", p.sigma}, {"sqrt_crlb", p.sqrt_crlb}, {"held", p.held}});
          m["bias_parameters"] = params;
          const Vec3 err = effect_at(true_bias, centroid) - effect_at(r.biases.back().bias, centroid);
          m["bias_effect_error_at_centroid_m"] = err.norm();
        }
        const std::size_t k = static_cast<std::size_t>(&r - results.data());
        m["steady"] = mae_json(raw ? steady[k].raw : steady[k].filtered);
        if (oracle && !raw) {
          const PolarMae a = r.score.filtered, o = oracle->score.filtered;
          m["ratio_to_oracle"] = {{"range", ratio(a.range_m, o.range_m)}, {"elevation", ratio(a.elevation_deg, o.elevation_deg)},
                                  {"azimuth", ratio(a.azimuth_deg, o.azimuth_deg)}};
          const PolarMae sa = steady[k].filtered, so = steady[oracle_index].filtered;
          m["steady_ratio_to_oracle"] = {{"range", ratio(sa.range_m, so.range_m)},
                                         {"elevation", ratio(sa.elevation_deg, so.elevation_deg)},
                                         {"azimuth", ratio(sa.azimuth_deg, so.azimuth_deg)}};
        }
        j["methods"][r.method.name] = m;
      }
      j["steady_from_unix_s"] = t_steady + settle;
      std::ostringstream sink;
      if (tracks_path.empty()) add_association_report(sc, sim, j, sink, plots_dir);
      std::cout << j.dump(2) << "\n";
      return 0;
    }

    std::cout << "scenario " << sc.name << ": " << sim.flights.size() << " flights, " << sim_plots.size() << " plots, "
              << sim.adsb.size() << " ADS-B reports\n"
              << "mean absolute errors against the TRUTH (noiseless trajectory at each state's time), radar polar frame;\n"
              << "filtered states counted after " << settle << " s of each track; time = bias computation per 100 tracks\n\n";
    std::cout << std::left << std::setw(12) << "method" << std::right << std::setw(10) << "range m" << std::setw(11)
              << "elev deg" << std::setw(11) << "azim deg" << std::setw(10) << "time s" << std::setw(20) << "x oracle r/e/a"
              << "   non-cooperative r/e/a\n";
    for (const auto& r : results) {
      const bool raw = r.method.name == "raw";
      const PolarMae a = raw ? r.score.raw : r.score.filtered;
      const PolarMae nc = raw ? r.score.raw_noncoop : r.score.filtered_noncoop;
      std::ostringstream os;
      os << std::fixed << std::left << std::setw(12) << r.method.name << std::right << std::setw(10) << std::setprecision(2)
         << a.range_m << std::setw(11) << std::setprecision(4) << a.elevation_deg << std::setw(11) << a.azimuth_deg;
      if (r.s_per_100 >= 0) os << std::setw(10) << std::setprecision(4) << r.s_per_100;
      else os << std::setw(10) << "-";
      if (oracle && !raw) {
        const PolarMae o = oracle->score.filtered;
        std::ostringstream q;
        q << std::fixed << std::setprecision(2) << ratio(a.range_m, o.range_m) << "/" << ratio(a.elevation_deg, o.elevation_deg)
          << "/" << ratio(a.azimuth_deg, o.azimuth_deg);
        os << std::setw(20) << q.str();
      } else {
        os << std::setw(20) << "-";
      }
      if (nc.n > 0) os << "   " << std::setprecision(1) << nc.range_m << "/" << std::setprecision(4) << nc.elevation_deg << "/" << nc.azimuth_deg;
      std::cout << os.str() << "\n";
    }
    std::cout << "\nsteady state: the same states for every method, from " << std::fixed << std::setprecision(0)
              << t_steady + settle - sc.traffic.start_unix_s << " s into the scenario (after radreg's first bias)\n";
    for (std::size_t k = 0; k < results.size(); ++k) {
      const bool raw = results[k].method.name == "raw";
      const PolarMae a = raw ? steady[k].raw : steady[k].filtered;
      std::ostringstream os;
      os << std::fixed << std::left << std::setw(12) << results[k].method.name << std::right << std::setw(10)
         << std::setprecision(2) << a.range_m << std::setw(11) << std::setprecision(4) << a.elevation_deg << std::setw(11)
         << a.azimuth_deg << std::setw(10) << "";
      if (oracle_index < results.size() && !raw) {
        const PolarMae o = steady[oracle_index].filtered;
        std::ostringstream q;
        q << std::fixed << std::setprecision(2) << ratio(a.range_m, o.range_m) << "/" << ratio(a.elevation_deg, o.elevation_deg)
          << "/" << ratio(a.azimuth_deg, o.azimuth_deg);
        os << std::setw(20) << q.str();
      }
      std::cout << os.str() << "\n";
    }
    std::cout << "\nmethods:\n";
    for (const auto& r : results) std::cout << "  " << std::left << std::setw(12) << r.method.name << r.method.description << "\n";
    std::cout << "\nbias (true)       " << bias_text(true_bias) << "\n";
    if (main_result && !main_result->biases.empty()) {
      const BiasEstimate& e = main_result->biases.back();
      std::cout << "bias (" << main_result->method.name << ")  " << bias_text(e.bias) << "   [" << e.method << ", "
                << main_result->biases.size() << " versions]\n\n";
      std::cout << std::left << std::setw(20) << "parameter" << std::right << std::setw(12) << "true" << std::setw(12)
                << "estimate" << std::setw(11) << "sigma" << std::setw(11) << "sqrt CRLB" << std::setw(13) << "|err|/sCRLB" << "\n";
      for (const auto& p : bias_rows(true_bias, e)) {
        std::ostringstream os;
        const int prec = p.unit == "m" ? 2 : p.unit == "" ? 6 : 4;
        os << std::fixed << std::left << std::setw(20) << (p.name + (p.unit.empty() ? "" : " " + p.unit)) << std::right
           << std::setprecision(prec) << std::setw(12) << p.truth << std::setw(12) << p.estimate << std::setw(11) << p.sigma
           << std::setw(11) << p.sqrt_crlb << std::setw(11) << std::setprecision(2)
           << (p.sqrt_crlb > 0 ? std::abs(p.estimate - p.truth) / p.sqrt_crlb : 0.0) << (p.held ? "  held at prior" : "");
        std::cout << os.str() << "\n";
      }
      const Vec3 err = effect_at(true_bias, centroid) - effect_at(e.bias, centroid);
      std::cout << std::fixed << std::setprecision(1) << "bias effect error at the traffic centroid: " << err.norm() << " m\n";
    }
    if (tracks_path.empty()) {
      nlohmann::json unused;
      std::cout << "\n";
      add_association_report(sc, sim, unused, std::cout, plots_dir);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-eval: " << e.what() << "\n";
    return 1;
  }
}
