#include "config.hpp"

#include <filesystem>
#include <set>

#include "io/json_reader.hpp"

namespace radreg {

bool parse_bias_method(const std::string& s, BiasMethod& out) {
  for (BiasMethod m : {BiasMethod::kAuto, BiasMethod::kRigid, BiasMethod::kPolar, BiasMethod::kMl, BiasMethod::kKalmanH,
                       BiasMethod::kFixed, BiasMethod::kNone})
    if (s == bias_method_name(m)) {
      out = m;
      return true;
    }
  return false;
}

const char* bias_method_name(BiasMethod m) {
  switch (m) {
    case BiasMethod::kAuto: return "auto";
    case BiasMethod::kRigid: return "rigid";
    case BiasMethod::kPolar: return "polar";
    case BiasMethod::kMl: return "ml";
    case BiasMethod::kKalmanH: return "kalman-h";
    case BiasMethod::kFixed: return "fixed";
    case BiasMethod::kNone: return "none";
  }
  return "?";
}

DaemonConfig load_config(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  JsonObject root(doc, path, "");
  DaemonConfig c;
  c.source_file = path;
  c.instance = root.string_or("instance", c.instance);
  if (c.instance.empty() || c.instance.size() > 64) root.fail("instance", "must be 1..64 characters");
  if (root.has("dds")) {
    JsonObject d = root.object("dds");
    c.dds.domain_id = static_cast<int>(d.integer_or("domain_id", c.dds.domain_id, 0, 232));
    c.dds.profiles_file = d.string_or("profiles_file", c.dds.profiles_file);
    c.dds.participant_profile = d.string_or("participant_profile", c.dds.participant_profile);
    d.finish();
  }
  std::set<SensorId> ids;
  root.each("radars", [&](JsonObject& r) {
    RadarConfig rc;
    auto [entry, site] = read_radar_entry(r, ids);
    site.finish();
    rc.id = entry.id;
    rc.name = entry.name;
    rc.site = entry.site;
    rc.scan_period_s = r.number("scan_period_s", 0.1, 60);
    if (r.has("nominal_accuracy")) {
      JsonObject n = r.object("nominal_accuracy");
      rc.nominal.range_sigma_m = n.number_or("range_sigma_m", rc.nominal.range_sigma_m, 0.1, 10000);
      rc.nominal.azimuth_sigma_deg = n.number_or("azimuth_sigma_deg", rc.nominal.azimuth_sigma_deg, 1e-4, 10);
      rc.nominal.elevation_sigma_deg = n.number_or("elevation_sigma_deg", rc.nominal.elevation_sigma_deg, 1e-4, 10);
      n.finish();
    }
    c.radars.push_back(rc);
  });
  if (c.radars.empty()) root.fail("radars", "at least one radar is required");
  if (root.has("input")) {
    JsonObject i = root.object("input");
    c.input.time_reference = i.string_or("time_reference", c.input.time_reference);
    if (c.input.time_reference != "wall" && c.input.time_reference != "data")
      i.fail("time_reference", "must be \"wall\" or \"data\"");
    c.input.max_future_s = i.number_or("max_future_s", c.input.max_future_s, 0.1, 1e6);
    c.input.max_past_s = i.number_or("max_past_s", c.input.max_past_s, 0.1, 1e7);
    c.input.max_range_m = i.number_or("max_range_m", c.input.max_range_m, 1000, 2e6);
    i.finish();
  }
  if (root.has("filter")) {
    JsonObject f = root.object("filter");
    if (f.has("model") && !parse_filter_model(f.string("model"), c.filter.model))
      f.fail("model", "must be one of \"ema-imm\", \"imm\", \"cv\", \"alpha-beta\", \"none\"");
    c.filter.cv.q_horizontal = f.number_or("q_horizontal", c.filter.cv.q_horizontal, 1e-6, 1e4);
    c.filter.cv.q_vertical = f.number_or("q_vertical", c.filter.cv.q_vertical, 1e-6, 1e4);
    c.filter.track_timeout_s = f.number_or("track_timeout_s", c.filter.track_timeout_s, 1, 3600);
    if (f.has("ema_imm")) {
      JsonObject e = f.object("ema_imm");
      c.filter.ema.q_cv_horizontal = e.number_or("q_cv_horizontal", c.filter.ema.q_cv_horizontal, 1e-6, 1e4);
      c.filter.ema.q_turn_horizontal = e.number_or("q_turn_horizontal", c.filter.ema.q_turn_horizontal, 1e-6, 1e4);
      c.filter.ema.q_vertical = e.number_or("q_vertical", c.filter.ema.q_vertical, 1e-6, 1e4);
      c.filter.ema.p_stay = e.number_or("p_stay", c.filter.ema.p_stay, 0.5, 0.9999);
      e.finish();
    }
    f.finish();
  }
  if (root.has("bias")) {
    JsonObject b = root.object("bias");
    if (b.has("method") && !parse_bias_method(b.string("method"), c.bias.method))
      b.fail("method", "must be one of \"auto\", \"rigid\", \"polar\", \"ml\", \"kalman-h\", \"fixed\", \"none\"");
    c.bias.window_s = b.number_or("window_s", c.bias.window_s, 10, 86400);
    c.bias.max_window_plots = static_cast<std::size_t>(
        b.integer_or("max_window_plots", static_cast<long long>(c.bias.max_window_plots), 100, 10000000));
    c.bias.recompute_interval_s = b.number_or("recompute_interval_s", c.bias.recompute_interval_s, 0.05, 86400);
    c.bias.min_new_pairs = static_cast<std::size_t>(
        b.integer_or("min_new_pairs", static_cast<long long>(c.bias.min_new_pairs), 1, 10000000));
    c.bias.min_pairs = static_cast<std::size_t>(b.integer_or("min_pairs", static_cast<long long>(c.bias.min_pairs), 3, 10000000));
    c.bias.min_tracks = static_cast<std::size_t>(b.integer_or("min_tracks", static_cast<long long>(c.bias.min_tracks), 1, 100000));
    c.bias.pair_gate_m = b.number_or("pair_gate_m", c.bias.pair_gate_m, 10, 100000);
    c.bias.max_age_s = b.number_or("max_age_s", c.bias.max_age_s, 1, 1e8);
    b.finish();
  }
  c.status_period_s = root.number_or("status_period_s", c.status_period_s, 0.05, 3600);
  c.state_dir = root.string_or("state_dir", c.state_dir);
  root.finish();
  // relative paths are relative to the config file's folder
  const auto base = std::filesystem::path(path).parent_path();
  auto resolve = [&](std::string& p) {
    if (!p.empty() && std::filesystem::path(p).is_relative()) p = (base / p).lexically_normal().string();
  };
  resolve(c.dds.profiles_file);
  resolve(c.state_dir);
  return c;
}

}  // namespace radreg
