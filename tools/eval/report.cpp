#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/eval_report.hpp"
#include "eval/published_association.hpp"
#include "eval/score.hpp"
#include "eval/tracking_score.hpp"
#include "geo/correction.hpp"
#include "geo/so3.hpp"
#include "registration/adsb_integrity.hpp"
#include "types/units.hpp"

namespace radreg::eval {

namespace {

using nlohmann::json;

json mae_json(const PolarMae& m) {
  return {{"range_m", m.range_m}, {"azimuth_deg", m.azimuth_deg}, {"elevation_deg", m.elevation_deg}, {"n", m.n}};
}

json bias_json(const Bias& b) {
  json j;
  j["model"] = b.model == BiasModel::kRigid ? "rigid" : b.model == BiasModel::kPolar ? "polar" : "none";
  const Vec3 w = so3::log(b.rigid.rotation);
  const double angle = w.norm();
  const Vec3 axis = angle > 0 ? Vec3(w / angle) : Vec3(Vec3::UnitZ());
  j["rigid"] = {{"translation_m", {b.rigid.translation_m.x(), b.rigid.translation_m.y(), b.rigid.translation_m.z()}},
                {"rotation_deg", units::rad2deg(angle)},
                {"rotation_axis", {axis.x(), axis.y(), axis.z()}}};
  j["polar"] = {{"range_offset_m", b.polar.range_offset_m}, {"range_gain", b.polar.range_gain},
                {"azimuth_offset_deg", b.polar.azimuth_offset_deg}, {"elevation_offset_deg", b.polar.elevation_offset_deg},
                {"time_offset_s", b.polar.time_offset_s}};
  return j;
}

struct ParamRow {
  std::string name, unit;
  double truth, estimate, sigma, sqrt_crlb;
  bool held;
};

/// Estimated vs true parameters of the true model, with the estimate's sigma and sqrt(CRLB).
std::vector<ParamRow> bias_rows(const Bias& truth, const BiasEstimate& e) {
  std::vector<ParamRow> rows;
  if (truth.model == BiasModel::kPolar) {
    const PolarBias& t = truth.polar;
    const PolarBias& p = e.bias.polar;
    const double tv[kPolarParams] = {t.range_offset_m, t.range_gain, t.azimuth_offset_deg, t.elevation_offset_deg, t.time_offset_s};
    const double ev[kPolarParams] = {p.range_offset_m, p.range_gain, p.azimuth_offset_deg, p.elevation_offset_deg, p.time_offset_s};
    for (std::size_t k = 0; k < kPolarParams; ++k)
      rows.push_back({kPolarParamNames[k], kPolarParamUnits[k], tv[k], ev[k], e.polar_sigma[k], e.polar_sqrt_crlb[k],
                      e.polar_held[k]});
  } else if (truth.model == BiasModel::kRigid) {
    // rotation error as the left perturbation R_true = exp(dw) R_est (the covariance's parameters)
    const Vec3 dw = so3::log_deg(truth.rigid.rotation * e.bias.rigid.rotation.transpose());
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      rows.push_back({std::string("rotation_err_") + axes[k], "deg", 0.0, -dw[k],
                      units::rad2deg(std::sqrt(std::max(0.0, e.rigid_cov(k, k)))),
                      units::rad2deg(e.rigid_sqrt_crlb[static_cast<std::size_t>(k)]), false});
    for (int k = 0; k < 3; ++k)
      rows.push_back({std::string("translation_") + axes[k], "m", truth.rigid.translation_m[k], e.bias.rigid.translation_m[k],
                      std::sqrt(std::max(0.0, e.rigid_cov(k + 3, k + 3))), e.rigid_sqrt_crlb[static_cast<std::size_t>(k + 3)],
                      false});
  }
  return rows;
}

/// Displacement of a bias at a point (comparable across models).
Vec3 effect_at(const Bias& b, const Vec3& p) {
  const Corrected d = distort(b, 0.0, enu_to_polar(p));
  return polar_to_enu(d.polar) - p;
}

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

json ratio_json(const PolarMae& a, const PolarMae& o) {
  return {{"range", ratio(a.range_m, o.range_m)},
          {"elevation", ratio(a.elevation_deg, o.elevation_deg)},
          {"azimuth", ratio(a.azimuth_deg, o.azimuth_deg)}};
}

json tracking_json(const TrackingScore& t) {
  return {{"timestamps", t.timestamps},
          {"truths", t.truths},
          {"truths_tracked", t.truths_tracked},
          {"tracks", t.tracks},
          {"completeness", t.completeness},
          {"ambiguity", t.ambiguity},
          {"spuriousness", t.spuriousness},
          {"positional_accuracy_m", t.positional_accuracy_m},
          {"velocity_accuracy_mps", t.velocity_accuracy_mps},
          {"longest_segment", t.longest_segment},
          {"track_number_changes", t.track_number_changes},
          {"track_number_changes_per_truth", t.track_number_changes_per_truth},
          {"track_number_changes_per_hour", t.track_number_changes_per_hour},
          {"false_tracks", t.false_tracks},
          {"gospa", {{"c_m", t.config.gospa_c_m}, {"p", t.config.gospa_p}, {"alpha", 2}, {"mean_m", t.gospa_m},
                     {"localisation_m", t.gospa_localisation_m}, {"missed_m", t.gospa_missed_m}, {"false_m", t.gospa_false_m}}},
          {"initiation_delay_s", {{"mean", t.initiation_delay_mean_s}, {"median", t.initiation_delay_median_s},
                                  {"max", t.initiation_delay_max_s}, {"initiated", t.initiated}}}};
}

json wrong_pairs_json(const std::vector<WrongPair>& wrong) {
  json out = json::array();
  for (const auto& w : wrong)
    out.push_back({{"track", w.track}, {"flight", hex24(w.flight)}, {"states", w.states},
                   {"truth", w.truth == kNoTruth ? json("false plots") : json(w.truth)},
                   {"first_s", w.first}, {"last_s", w.last}});
  return out;
}

json association_json(const PublishedAssociationScore& a) {
  return {{"per_state", {{"precision", a.state_precision}, {"recall", a.state_recall}, {"associated", a.associated},
                         {"correct", a.correct}, {"cooperative_states", a.cooperative_states}}},
          {"per_track", {{"precision", a.track_precision}, {"recall", a.track_recall}, {"pairs", a.pairs},
                         {"correct_pairs", a.correct_pairs}, {"eligible", a.eligible_truths}, {"recalled", a.recalled_truths}}},
          {"non_cooperative_tracks_associated", a.non_cooperative_associated},
          {"false_tracks_associated", a.false_associated},
          {"wrong_pairs", wrong_pairs_json(a.wrong_pairs)}};
}

json tracker_json(const TrackerStats& s) {
  return {{"renumbered", s.renumbered},           {"renumber_undone", s.renumber_undone},
          {"tentative_started", s.tentative_started}, {"confirmed", s.confirmed},
          {"own_deleted", s.own_deleted},          {"tentative_failed", s.tentative_failed},
          {"duplicates", s.duplicates},            {"tentative_capped", s.capped},
          {"address_conflicts", s.address_conflicts},
          {"manoeuvre_gated", s.manoeuvre_gated},
          {"identity_doubts", s.identity_doubts},
          {"track_capped", s.track_capped},
          {"time_resets", s.time_resets}};
}

json noise_json(const MeasurementNoise& n) {
  return {{"range_m", n.range_sigma_m}, {"azimuth_deg", n.azimuth_sigma_deg}, {"elevation_deg", n.elevation_sigma_deg}};
}

json noise_json(const OfflineRun& run) {
  const NoiseChoice& c = run.noise;
  auto axis = [](const AxisNoise& a) { return json{{"sigma", a.sigma}, {"samples", a.samples}, {"valid", a.valid}}; };
  return {{"used", noise_json(c.noise)},
          {"source", std::string(c.source.begin(), c.source.end())},
          {"tracks", {{"range_m", axis(c.track.range)}, {"azimuth_deg", axis(c.track.azimuth)},
                      {"elevation_deg", axis(c.track.elevation)}}},
          {"pairs", c.pair_samples > 0 ? noise_json(c.pairs) : json(nullptr)},
          {"pair_samples", c.pair_samples},
          {"learnt_after_s", run.noise_learnt_after_s}};
}

json tuning_json(const Tuning& t) {
  json j;
  j["available"] = t.available;
  if (!t.available) {
    j["why_not"] = t.why_not;
    return j;
  }
  j["model"] = t.model;
  j["tracks"] = t.tracks;
  json chosen;
  for (std::size_t i = 0; i < t.q_names.size(); ++i) chosen[t.q_names[i]] = t.chosen[i];
  j["chosen"] = chosen;
  j["chosen_at_grid_edge"] = t.chosen_at_grid_edge;
  j["score"] = "sum over range, azimuth, elevation of steady MAE / raw steady MAE (lowest chosen)";
  json grid = json::array();
  for (const auto& g : t.grid) {
    json p;
    for (std::size_t i = 0; i < t.q_names.size(); ++i) p[t.q_names[i]] = g.q[i];
    p["steady"] = mae_json(g.steady);
    p["score"] = g.score;
    grid.push_back(p);
  }
  j["grid"] = grid;
  if (t.filter_steady.n > 0) j["filter_steady"] = mae_json(t.filter_steady);
  return j;
}

std::string fixed(double v, int prec) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

/// Fault detection of one method's ADS-B integrity checks against the scenario's faulty flights
/// (SimFlight::fault: the truth, for scoring only). Per flight over the worker runs: the runs in
/// which it had pairs in the window and those in which it was left out. A flight is "detected"
/// when it was left out in at least half of the runs that could judge it (runs in which it had
/// at least the test's min_pairs pairs, or was left out); a faulty flight "would bias" when some
/// run had at least min_pairs of its pairs in the window (fewer are never tested).
json integrity_json(const SimOutput& sim, const OfflineRun& run) {
  const std::size_t min_pairs = AdsbIntegrityConfig{}.min_pairs;
  struct PerFlight {
    std::size_t runs = 0, judged = 0, excluded = 0;
    std::uint32_t max_pairs = 0;
    std::uint64_t pairs = 0, pairs_excluded = 0;
    std::map<std::string, std::size_t> reasons;
  };
  std::map<Icao24, PerFlight> per;
  for (const WorkerResult& w : run.attempts) {
    for (const auto& [icao, n] : w.window_flights) {
      PerFlight& f = per[icao];
      ++f.runs;
      f.max_pairs = std::max(f.max_pairs, n);
      f.pairs += n;
      const auto ex = std::find_if(w.excluded.begin(), w.excluded.end(), [&](const auto& e) { return e.icao24 == icao; });
      if (ex != w.excluded.end()) {
        ++f.excluded;
        f.pairs_excluded += n;
        ++f.reasons[enum_name(kIntegrityReasonNames, ex->reason)];
      }
      if (n >= min_pairs || ex != w.excluded.end()) ++f.judged;
    }
  }
  std::map<Icao24, const SimFlight*> by_icao;
  for (const auto& f : sim.flights) by_icao[f.icao24] = &f;
  std::size_t faulty = 0, faulty_biasing = 0, detected = 0, true_detected = 0, recalled = 0, healthy_ever = 0,
              healthy_flights = 0;
  std::uint64_t healthy_pairs = 0, healthy_pairs_excluded = 0;
  json faults = json::array();
  for (const auto& sf : sim.flights) {
    if (sf.fault == AdsbFaultKind::kNone) continue;
    ++faulty;
    const auto it = per.find(sf.icao24);
    const PerFlight f = it == per.end() ? PerFlight{} : it->second;
    const bool biasing = f.max_pairs >= min_pairs;
    const bool det = f.excluded > 0 && 2 * f.excluded >= f.judged;
    faulty_biasing += biasing ? 1 : 0;
    recalled += biasing && det ? 1 : 0;
    json reasons = json::object();
    for (const auto& [k, v] : f.reasons) reasons[k] = v;
    faults.push_back({{"icao24", sf.icao24}, {"fault", to_string(sf.fault)}, {"max_pairs_in_window", f.max_pairs},
                      {"would_bias", biasing}, {"runs_in_window", f.runs}, {"runs_judged", f.judged},
                      {"runs_excluded", f.excluded}, {"detected", det}, {"reasons", reasons}});
  }
  json healthy_excluded = json::array();
  for (const auto& [icao, f] : per) {
    const auto s = by_icao.find(icao);
    const bool is_faulty = s != by_icao.end() && s->second->fault != AdsbFaultKind::kNone;
    const bool det = f.excluded > 0 && 2 * f.excluded >= f.judged;
    detected += det ? 1 : 0;
    true_detected += det && is_faulty ? 1 : 0;
    if (is_faulty) continue;
    ++healthy_flights;
    healthy_pairs += f.pairs;
    healthy_pairs_excluded += f.pairs_excluded;
    if (f.excluded > 0) {
      ++healthy_ever;
      json reasons = json::object();
      for (const auto& [k, v] : f.reasons) reasons[k] = v;
      healthy_excluded.push_back({{"icao24", icao}, {"runs_in_window", f.runs}, {"runs_judged", f.judged},
                                  {"runs_excluded", f.excluded}, {"detected", det}, {"reasons", reasons}});
    }
  }
  json j;
  j["min_pairs"] = min_pairs;
  j["faulty_flights"] = faulty;
  j["faulty_would_bias"] = faulty_biasing;
  j["detected"] = detected;
  j["true_detections"] = true_detected;
  j["precision"] = detected > 0 ? json(static_cast<double>(true_detected) / static_cast<double>(detected)) : json(nullptr);
  j["recall"] = faulty_biasing > 0 ? json(static_cast<double>(recalled) / static_cast<double>(faulty_biasing)) : json(nullptr);
  j["healthy_flights"] = healthy_flights;
  j["healthy_ever_excluded"] = healthy_ever;
  j["healthy_pairs_excluded_share"] =
      healthy_pairs > 0 ? static_cast<double>(healthy_pairs_excluded) / static_cast<double>(healthy_pairs) : 0.0;
  j["faults"] = faults;
  j["healthy_excluded"] = healthy_excluded;
  return j;
}

}  // namespace

json radar_report(const Scenario& sc, const SimOutput& sim, std::size_t radar, const std::vector<MethodResult>& results,
                  const ReportOptions& options) {
  const SimRadar& R = sim.radars.at(radar);
  const double settle = 3.0 * R.radar.scan_period_s;
  const Time start = sc.traffic.start_unix_s;
  const Time first_plot = R.plots.empty() ? start : R.plots.front().plot.time;
  json j;
  j["radar"] = R.radar.id;
  std::size_t false_alarms = 0;
  for (const auto& p : R.plots) false_alarms += p.false_alarm ? 1 : 0;
  j["plots"] = R.plots.size();
  j["false_alarms"] = false_alarms;
  j["settle_s"] = settle;
  j["bias_true"] = bias_json(R.bias.at(start));
  j["bias_changes"] = !R.bias.constant();

  // Steady state: the states after the main method's first bias (plus the settle time), the
  // same states for every method; the whole-run figures include the start-up without a bias.
  const MethodResult* main_result = nullptr;
  const MethodResult* oracle = nullptr;
  const MethodResult* reference = nullptr;
  for (const auto& r : results) {
    if (r.method.oracle) oracle = &r;
    if (r.method.yardstick == Method::Yardstick::kReference && r.run.tuning.available) reference = &r;
    if (r.method.name == "radreg" || r.from_recording) main_result = &r;
  }
  const bool have_steady = main_result && !main_result->run.biases.empty();
  const Time t_steady = have_steady ? main_result->run.biases.front().computed + settle : 0.0;
  if (have_steady) {
    j["steady_from_unix_s"] = t_steady;
    j["steady_from_s"] = t_steady - start;
  } else {
    j["steady_from_unix_s"] = nullptr;
    j["steady_note"] = main_result ? "no bias was published: no steady state (the steady figures are the whole run)"
                                   : "no radreg method run: the steady figures are the whole run";
  }

  Vec3 centroid = Vec3::Zero();
  std::size_t n_centroid = 0;
  for (const auto& p : R.plots)
    if (!p.false_alarm) centroid += p.true_enu, ++n_centroid;
  if (n_centroid > 0) centroid /= static_cast<double>(n_centroid);

  std::map<std::string, MaeScore> all, steady;
  for (const auto& r : results) {
    const bool raw = r.method.name == "raw";
    all[r.method.name] = raw ? score_raw(sim, radar) : score_states(sim, radar, r.run.states, settle);
    steady[r.method.name] = raw ? score_raw(sim, radar, t_steady) : score_states(sim, radar, r.run.states, settle, t_steady);
  }
  for (const auto& r : results) {
    const bool raw = r.method.name == "raw";
    const MaeScore& a = all[r.method.name];
    json m;
    m["description"] = r.method.description;
    m["all"] = mae_json(a.all);
    m["cooperative"] = mae_json(a.cooperative);
    m["non_cooperative"] = mae_json(a.non_cooperative);
    m["steady"] = mae_json(steady[r.method.name].all);
    if (reference) {
      m["ratio_to_reference"] = ratio_json(a.all, all[reference->method.name].all);
      m["steady_ratio_to_reference"] = ratio_json(steady[r.method.name].all, steady[reference->method.name].all);
    }
    if (r.method.yardstick != Method::Yardstick::kNone) {
      m["tuning"] = tuning_json(r.run.tuning);
      if (oracle) {
        m["ratio_to_oracle"] = ratio_json(a.all, all[oracle->method.name].all);
        m["steady_ratio_to_oracle"] = ratio_json(steady[r.method.name].all, steady[oracle->method.name].all);
      }
    } else if (!raw) {
      m["before_first_bias"] = mae_json(a.unbiased);
      m["bias_seconds_per_100_tracks"] = r.run.seconds_per_100_tracks();
      m["bias_versions"] = r.run.biases.size();
      if (!r.run.biases.empty()) {
        const BiasEstimate& e = r.run.biases.back();
        const Bias truth = R.bias.at(e.computed);
        m["bias_estimated"] = bias_json(e.bias);
        m["bias_method"] = e.method;
        m["first_bias_after_s"] = r.run.biases.front().computed - first_plot;
        json params = json::array();
        for (const auto& p : bias_rows(truth, e))
          params.push_back({{"name", p.name}, {"unit", p.unit}, {"true", p.truth}, {"estimate", p.estimate},
                            {"sigma", p.sigma}, {"sqrt_crlb", p.sqrt_crlb}, {"held", p.held}});
        m["bias_parameters"] = params;
        m["bias_effect_error_at_centroid_m"] = (effect_at(truth, centroid) - effect_at(e.bias, centroid)).norm();
        // RMS over the estimated (not held) parameters of (estimate − truth) / sqrt(CRLB)
        double ss = 0.0;
        std::size_t ns = 0;
        for (const auto& p : bias_rows(truth, e))
          if (!p.held && p.sqrt_crlb > 0.0) ss += std::pow((p.estimate - p.truth) / p.sqrt_crlb, 2), ++ns;
        m["bias_error_rms_sqrt_crlb"] = ns > 0 ? json(std::sqrt(ss / static_cast<double>(ns))) : json(nullptr);
        m["excluded_flights_final"] = e.excluded_flights.size();
      }
      if (!r.from_recording && !r.run.attempts.empty() && r.method.integrity &&
          r.method.bias != BiasMethod::kNone && r.method.bias != BiasMethod::kFixed)
        m["integrity"] = integrity_json(sim, r.run);
      if (oracle) {
        m["ratio_to_oracle"] = ratio_json(a.all, all[oracle->method.name].all);
        m["steady_ratio_to_oracle"] = ratio_json(steady[r.method.name].all, steady[oracle->method.name].all);
      }
      m["tracking"] = tracking_json(score_tracking(sim, radar, r.run.states));
      m["association"] = association_json(score_published_association(sim, r.run.states, settle));
      if (!r.from_recording) {
        m["tracker"] = tracker_json(r.run.tracker);
        m["association"]["address_disagreements"] = r.run.address_disagreements;
        m["association"]["address_out_of_gate"] = r.run.address_out_of_gate;
        m["noise"] = noise_json(r.run);
      }
    }
    j["methods"][r.method.name] = m;
    j["method_order"].push_back(r.method.name);
  }
  // the error model: the residuals of the pairs of the main method's final window
  const MethodResult* em = main_result;
  if (!em)
    for (const auto& r : results)
      if (!r.run.final_pairs.empty()) em = &r;
  if (em && !em->run.final_pairs.empty()) {
    const ErrorModelReport e = error_model_report(em->run.final_pairs);
    std::vector<std::string> files;
    if (!options.plots_dir.empty()) files = write_error_model_svgs(e, options.plots_dir, options.title.empty() ? sc.name : options.title);
    j["error_model"] = error_model_json(e, files);
    std::ostringstream text;
    print_error_model(e, files, text);
    j["error_model_text"] = text.str();
  }
  return j;
}

void print_radar_report(const json& r, std::ostream& out) {
  const auto& methods = r.at("methods");
  out << "radar " << r.at("radar") << ": " << r.at("plots") << " plots (" << r.at("false_alarms") << " false alarms)\n"
      << "mean absolute errors against the TRUTH (noiseless trajectory at each state's time), radar polar frame;\n"
      << "states counted after " << r.at("settle_s") << " s of each track; time = bias computation per 100 tracks\n\n";
  out << std::left << std::setw(12) << "method" << std::right << std::setw(10) << "range m" << std::setw(11) << "elev deg"
      << std::setw(11) << "azim deg" << std::setw(10) << "time s" << std::setw(20) << "x oracle r/e/a" << std::setw(20)
      << "x reference r/e/a" << "   non-cooperative r/e/a\n";
  auto row = [&](const std::string& name, const json& m, const char* key, const char* ratio_key, const char* ref_key,
                 bool with_time) {
    const auto& a = m.at(key);
    std::ostringstream os;
    os << std::fixed << std::left << std::setw(12) << name << std::right << std::setw(10) << std::setprecision(2)
       << a.at("range_m").get<double>() << std::setw(11) << std::setprecision(4) << a.at("elevation_deg").get<double>()
       << std::setw(11) << a.at("azimuth_deg").get<double>();
    const double t = m.value("bias_seconds_per_100_tracks", -1.0);
    if (with_time && t >= 0) os << std::setw(10) << std::setprecision(4) << t;
    else os << std::setw(10) << (with_time ? "-" : "");
    if (m.contains(ratio_key)) {
      const auto& q = m.at(ratio_key);
      os << std::setw(20) << (fixed(q.at("range"), 2) + "/" + fixed(q.at("elevation"), 2) + "/" + fixed(q.at("azimuth"), 2));
    } else {
      os << std::setw(20) << "-";
    }
    if (m.contains(ref_key)) {
      const auto& q = m.at(ref_key);
      os << std::setw(20) << (fixed(q.at("range"), 2) + "/" + fixed(q.at("elevation"), 2) + "/" + fixed(q.at("azimuth"), 2));
    } else {
      os << std::setw(20) << "-";
    }
    if (with_time) {
      const auto& nc = m.at("non_cooperative");
      if (nc.at("n").get<std::size_t>() > 0)
        os << "   " << fixed(nc.at("range_m"), 1) << "/" << fixed(nc.at("elevation_deg"), 4) << "/" << fixed(nc.at("azimuth_deg"), 4);
    }
    out << os.str() << "\n";
  };
  const auto& order = r.at("method_order");
  for (const auto& n : order) row(n, methods.at(n.get<std::string>()), "all", "ratio_to_oracle", "ratio_to_reference", true);
  if (r.at("steady_from_unix_s").is_null()) out << "\nsteady state: " << r.at("steady_note").get<std::string>() << "\n";
  else
    out << "\nsteady state: the same states for every method, from " << fixed(r.at("steady_from_s"), 0)
        << " s into the scenario (after radreg's first bias)\n";
  for (const auto& n : order) row(n, methods.at(n.get<std::string>()), "steady", "steady_ratio_to_oracle", "steady_ratio_to_reference", false);
  for (const auto& n : order) {
    const json& mv = methods.at(n.get<std::string>());
    if (!mv.contains("tuning")) continue;
    const json& t = mv.at("tuning");
    out << "  " << n.get<std::string>() << ": ";
    if (!t.at("available").get<bool>()) {
      out << t.at("why_not").get<std::string>() << "\n";
      continue;
    }
    out << "tuned on the truth, chosen";
    for (auto it = t.at("chosen").begin(); it != t.at("chosen").end(); ++it) out << " " << it.key() << " " << it.value().get<double>();
    out << " (q in m2/s3)" << (t.at("chosen_at_grid_edge").get<bool>() ? ", at the grid's edge" : "");
    if (t.contains("filter_steady")) {
      const auto& f = t.at("filter_steady");
      out << "; its forward CV filter " << fixed(f.at("range_m"), 2) << " / " << fixed(f.at("elevation_deg"), 4) << " / "
          << fixed(f.at("azimuth_deg"), 4);
    }
    out << "\n";
  }

  out << "\ntracking (SIAP, GOSPA c " << "2000 m, p 2, alpha 2), published tracks against the truths in coverage:\n";
  out << std::left << std::setw(12) << "method" << std::right << std::setw(8) << "compl" << std::setw(8) << "ambig" << std::setw(8)
      << "spur" << std::setw(9) << "PA m" << std::setw(8) << "LS" << std::setw(10) << "TNchg/tr" << std::setw(9) << "GOSPA" << std::setw(7)
      << "false" << std::setw(10) << "init s" << std::setw(12) << "assoc P/R" << "\n";
  for (const auto& name : order) {
    const json& mv = methods.at(name.get<std::string>());
    if (!mv.contains("tracking")) continue;
    const auto& t = mv.at("tracking");
    const auto& a = mv.at("association").at("per_track");
    out << std::left << std::setw(12) << name.get<std::string>() << std::right << std::setw(8) << fixed(t.at("completeness"), 3) << std::setw(8)
        << fixed(t.at("ambiguity"), 3) << std::setw(8) << fixed(t.at("spuriousness"), 3) << std::setw(9)
        << fixed(t.at("positional_accuracy_m"), 1) << std::setw(8) << fixed(t.at("longest_segment"), 3) << std::setw(10)
        << fixed(t.at("track_number_changes_per_truth"), 3) << std::setw(9) << fixed(t.at("gospa").at("mean_m"), 1) << std::setw(7)
        << t.at("false_tracks").get<std::size_t>() << std::setw(10) << fixed(t.at("initiation_delay_s").at("median"), 1)
        << std::setw(12) << (fixed(100.0 * a.at("precision").get<double>(), 1) + "/" + fixed(100.0 * a.at("recall").get<double>(), 1))
        << "\n";
  }
  out << "\nmethods:\n";
  for (const auto& n : order)
    out << "  " << std::left << std::setw(12) << n.get<std::string>() << methods.at(n.get<std::string>()).at("description").get<std::string>() << "\n";
  // the bias of the main method
  const json* main = nullptr;
  std::string main_name;
  for (const char* n : {"radreg", "recording"})
    if (methods.contains(n) && methods.at(n).contains("bias_parameters")) main = &methods.at(n), main_name = n;
  if (main) {
    out << "\nbias (" << main_name << ", " << main->at("bias_method").get<std::string>() << ", " << main->at("bias_versions")
        << " versions, the first " << fixed(main->at("first_bias_after_s"), 1) << " s after the first plot), against the truth at its time:\n";
    out << std::left << std::setw(20) << "parameter" << std::right << std::setw(12) << "true" << std::setw(12) << "estimate"
        << std::setw(11) << "sigma" << std::setw(11) << "sqrt CRLB" << std::setw(13) << "|err|/sCRLB" << "\n";
    for (const auto& p : main->at("bias_parameters")) {
      const std::string unit = p.at("unit");
      const int prec = unit == "m" ? 2 : unit.empty() ? 6 : 4;
      const double crlb = p.at("sqrt_crlb"), err = std::abs(p.at("estimate").get<double>() - p.at("true").get<double>());
      std::ostringstream os;
      os << std::fixed << std::left << std::setw(20) << (p.at("name").get<std::string>() + (unit.empty() ? "" : " " + unit))
         << std::right << std::setprecision(prec) << std::setw(12) << p.at("true").get<double>() << std::setw(12)
         << p.at("estimate").get<double>() << std::setw(11) << p.at("sigma").get<double>() << std::setw(11) << crlb << std::setw(11)
         << std::setprecision(2) << (crlb > 0 ? err / crlb : 0.0) << (p.at("held").get<bool>() ? "  held at prior" : "");
      out << os.str() << "\n";
    }
    out << "bias effect error at the traffic centroid: " << fixed(main->at("bias_effect_error_at_centroid_m"), 1) << " m\n";
    if (main->contains("integrity")) {
      const json& g = main->at("integrity");
      auto share = [](const json& v) { return v.is_null() ? std::string("-") : fixed(100.0 * v.get<double>(), 0) + " %"; };
      out << "ADS-B integrity: " << g.at("faulty_flights") << " faulty flights (" << g.at("faulty_would_bias")
          << " with pairs enough to bias), " << g.at("detected") << " flights excluded, precision " << share(g.at("precision"))
          << ", recall " << share(g.at("recall")) << "; healthy flights ever excluded " << g.at("healthy_ever_excluded")
          << " of " << g.at("healthy_flights") << " (" << fixed(100.0 * g.at("healthy_pairs_excluded_share").get<double>(), 2)
          << " % of their pairs)\n";
    }
  }
  if (r.contains("error_model_text")) out << "\n" << r.at("error_model_text").get<std::string>();
}

json cross_radar(const SimOutput& sim, const std::vector<std::vector<MethodResult>>& per_radar, const std::string& method) {
  json out = json::array();
  const std::size_t n = sim.radars.size();
  std::vector<RadarFrame> frames;
  for (const auto& r : sim.radars) frames.emplace_back(r.radar.site);
  auto states_of = [&](std::size_t radar) -> const std::vector<ScoredState>* {
    for (const auto& r : per_radar[radar])
      if (r.method.name == method) return &r.run.states;
    return nullptr;
  };
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double d : v) s += d;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      // before: raw plots of b indexed by flight, time-aligned to a's plots with the truth's velocity
      std::map<std::size_t, std::vector<const SimPlot*>> plots_b;
      for (const auto& p : sim.radars[b].plots)
        if (!p.false_alarm) plots_b[p.flight].push_back(&p);
      const double Tb = sim.radars[b].radar.scan_period_s;
      std::vector<double> before, after;
      for (const auto& pa : sim.radars[a].plots) {
        if (pa.false_alarm) continue;
        const auto it = plots_b.find(pa.flight);
        if (it == plots_b.end()) continue;
        const SimPlot* best = nullptr;
        for (const SimPlot* pb : it->second)
          if (std::abs(pb->plot.time - pa.plot.time) < Tb && (!best || std::abs(pb->plot.time - pa.plot.time) < std::abs(best->plot.time - pa.plot.time)))
            best = pb;
        if (!best || !sim.paths[pa.flight].covers(best->plot.time)) continue;
        const Vec3 ea = frames[a].enu_to_ecef(polar_to_enu(pa.plot.polar));
        const Vec3 v = frames[b].enu_to_ecef_rotation() * sim.paths[pa.flight].velocity(frames[b], best->plot.time);
        const Vec3 eb = frames[b].enu_to_ecef(polar_to_enu(best->plot.polar)) + (pa.plot.time - best->plot.time) * v;
        before.push_back((ea - eb).norm());
      }
      const auto* sa = states_of(a);
      const auto* sb = states_of(b);
      if (sa && sb) {
        std::map<std::size_t, std::vector<const ScoredState*>> by_truth;
        for (const auto& s : *sb)
          if (s.truth != kNoTruth) by_truth[s.truth].push_back(&s);
        for (const auto& s : *sa) {
          if (s.truth == kNoTruth) continue;
          const auto it = by_truth.find(s.truth);
          if (it == by_truth.end()) continue;
          const ScoredState* best = nullptr;
          for (const ScoredState* q : it->second)
            if (std::abs(q->time - s.time) < Tb && (!best || std::abs(q->time - s.time) < std::abs(best->time - s.time))) best = q;
          if (!best) continue;
          const Vec3 ea = frames[a].enu_to_ecef(s.enu_m);
          const Vec3 eb = frames[b].enu_to_ecef(best->enu_m + (s.time - best->time) * best->vel_enu_mps);
          after.push_back((ea - eb).norm());
        }
      }
      out.push_back({{"radars", {sim.radars[a].radar.id, sim.radars[b].radar.id}},
                     {"before", {{"mean_m", mean(before)}, {"median_m", median(before)}, {"n", before.size()},
                                 {"what", "raw plots, time-aligned with the truth's velocity"}}},
                     {"after", {{"mean_m", mean(after)}, {"median_m", median(after)}, {"n", after.size()},
                                {"what", method + " states, time-aligned with their own velocity"}}}});
    }
  return out;
}

void print_cross_radar(const json& j, std::ostream& out) {
  out << "cross-radar distance between the pictures of the same aircraft (ECEF):\n";
  for (const auto& e : j)
    out << "  radars " << e.at("radars")[0] << " and " << e.at("radars")[1] << ": before correction mean "
        << fixed(e.at("before").at("mean_m"), 1) << " m (median " << fixed(e.at("before").at("median_m"), 1) << "), after mean "
        << fixed(e.at("after").at("mean_m"), 1) << " m (median " << fixed(e.at("after").at("median_m"), 1) << ")\n";
}

}  // namespace radreg::eval
