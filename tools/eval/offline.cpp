#include "offline.hpp"

#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace radreg::eval {

const std::vector<Method>& all_methods() {
  static const std::vector<Method> m = {
      {"raw", "the radar's plots, no correction, no filter", BiasMethod::kNone, FilterModel::kNone},
      {"radreg", "radreg: model choice (rigid vs polar) + EMA-IMM", BiasMethod::kAuto, FilterModel::kEmaImm},
      {"paper", "paper: RANSAC+ICP+GA rigid bias + EMA-IMM", BiasMethod::kRigid, FilterModel::kEmaImm},
      {"ml", "[6] maximum-likelihood registration (polar offsets), no filter", BiasMethod::kMl, FilterModel::kNone},
      {"kalman-h", "[7] real-time Kalman registration of a transform H, no filter", BiasMethod::kKalmanH, FilterModel::kNone},
      {"alpha-beta", "alpha-beta filter, no registration", BiasMethod::kNone, FilterModel::kAlphaBeta},
      {"oracle", "the same EMA-IMM fed the true bias (noise still from the data)", BiasMethod::kFixed, FilterModel::kEmaImm,
       true},
      {"reference", "textbook IMM (CV low q + CV high q), true bias, exact noise, truth association, q grid-tuned on the truth",
       BiasMethod::kNone, FilterModel::kImm, false, Method::Yardstick::kReference},
      {"smoother", "fixed-interval RTS smoother of a CV filter on the reference's tracks, q grid-tuned (offline lower bound)",
       BiasMethod::kNone, FilterModel::kCv, false, Method::Yardstick::kSmoother},
  };
  return m;
}

const Method& trusting_method() {
  static const Method m{"radreg-trusting", "radreg with the ADS-B integrity checks off", BiasMethod::kAuto,
                        FilterModel::kEmaImm, false, Method::Yardstick::kNone, false};
  return m;
}

std::vector<Method> methods_from(const std::string& list) {
  if (list.empty()) return all_methods();
  std::vector<Method> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    bool found = false;
    for (const auto& m : all_methods())
      if (m.name == name) out.push_back(m), found = true;
    if (!found && name == trusting_method().name) out.push_back(trusting_method()), found = true;
    if (!found) throw std::runtime_error("unknown method '" + name + "'");
  }
  return out;
}

DaemonConfig radar_config(const Scenario& sc, std::size_t radar, const std::string& config_path) {
  DaemonConfig cfg;
  if (!config_path.empty()) cfg = load_config(config_path);
  const ScenarioRadar& r = sc.radars.at(radar);
  RadarConfig rc;
  for (const auto& c : cfg.restart.radars)
    if (c.id == r.id) rc = c;
  rc.id = r.id;
  rc.site = r.site;
  rc.scan_period_s = r.scan_period_s;
  if (r.nominal_accuracy)
    rc.nominal = {r.nominal_accuracy->range_sigma_m, r.nominal_accuracy->azimuth_sigma_deg,
                  r.nominal_accuracy->elevation_sigma_deg};
  cfg.restart.radars = {rc};
  return cfg;
}

double OfflineRun::seconds_per_100_tracks() const {
  if (bias_runs == 0 || max_tracks_in_window == 0) return -1.0;
  return bias_seconds / static_cast<double>(bias_runs) * 100.0 / static_cast<double>(max_tracks_in_window);
}

namespace {
bool same(const Bias& a, const Bias& b) {
  return a.model == b.model && a.rigid.rotation == b.rigid.rotation && a.rigid.translation_m == b.rigid.translation_m &&
         a.polar.range_offset_m == b.polar.range_offset_m && a.polar.range_gain == b.polar.range_gain &&
         a.polar.azimuth_offset_deg == b.polar.azimuth_offset_deg &&
         a.polar.elevation_offset_deg == b.polar.elevation_offset_deg && a.polar.time_offset_s == b.polar.time_offset_s;
}
}  // namespace

OfflineRun run_offline(const SimOutput& sim, std::size_t radar, const DaemonConfig& base, const Method& method,
                       bool verbose) {
  DaemonConfig cfg = base;
  cfg.restart.bias.method = method.bias;
  cfg.restart.filter.model = method.filter;
  if (!method.integrity) cfg.restart.bias.integrity.enabled = false;
  OfflineRun out;
  RadarEngine engine(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  const SimRadar& R = sim.radars.at(radar);
  Bias oracle_bias;
  auto install_oracle = [&](Time t) {
    const Bias b = R.bias.at(t);
    if (oracle_bias.model != BiasModel::kNone && same(b, oracle_bias)) return;
    oracle_bias = b;
    auto snap = std::make_shared<BiasSnapshot>(*engine.bias());
    snap->estimate.bias = b;
    snap->estimate.version = 1;
    snap->estimate.method = "oracle";
    engine.install(snap);
  };
  std::size_t ip = 0, ia = 0;
  FilteredTrack ft;
  const std::vector<SimPlot>& plots = R.plots;
  while (ip < plots.size()) {
    if (ia < sim.adsb.size() && sim.adsb[ia].report.time <= plots[ip].plot.time) {
      engine.on_adsb(sim.adsb[ia++].report);
      continue;
    }
    const SimPlot& sp = plots[ip++];
    if (method.oracle) install_oracle(sp.true_time);
    Reject r;
    if (engine.on_plot(sp.plot, ft, r) == PlotOutcome::kPublished)
      out.states.push_back({ft.track_number, ft.time, ft.enu_m, ft.vel_enu_mps, sp.false_alarm ? kNoTruth : sp.flight,
                            ft.bias_version, ft.associated, ft.icao24});
    if (engine.new_plots() >= cfg.live.bias.min_new_pairs) {
      const auto t0 = std::chrono::steady_clock::now();
      WorkerResult w = engine.recompute_bias();
      out.bias_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++out.bias_runs;
      out.max_tracks_in_window = std::max<std::size_t>(out.max_tracks_in_window, w.estimate.tracks_used);
      if (w.accepted) out.biases.push_back(engine.bias()->estimate);
      out.noise = w.noise;
      if (out.noise_learnt_after_s < 0 && w.noise.source[0] != 'n' && w.noise.source[1] != 'n' && w.noise.source[2] != 'n')
        out.noise_learnt_after_s = sp.plot.time - plots.front().plot.time;
      if (verbose)
        std::cerr << method.name << " worker at t=" << std::fixed << sp.plot.time << ": " << w.pairs << " pairs, "
                  << (w.accepted ? "accepted v" + std::to_string(w.estimate.version) : "not accepted: " + w.reason) << "\n";
      w.report = BiasReport{};
      out.attempts.push_back(std::move(w));
    }
  }
  out.final_pairs = engine.window_pairs();
  out.tracker = engine.tracker_stats_now();
  out.address_disagreements = engine.address_disagreements();
  out.address_out_of_gate = engine.address_out_of_gate();
  return out;
}

}  // namespace radreg::eval
