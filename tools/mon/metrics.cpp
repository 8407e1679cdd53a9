#include "metrics.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <vector>

namespace radreg::mon {

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

struct Family {
  std::string type;  // "counter" | "gauge"
  std::string unit;  // OpenMetrics UNIT ("seconds", "meters"), empty: none
  std::string help;
  std::vector<std::pair<std::string, std::string>> samples;  // labels text, value
};

class Families {
 public:
  void add(const std::string& name, const std::string& type, const std::string& unit, const std::string& help,
           const std::string& labels, double value) {
    Family& f = by_name_[name];
    if (f.type.empty()) {
      f.type = type;
      f.unit = unit;
      f.help = help;
    }
    f.samples.emplace_back(labels, number(value));
  }
  std::string text(MetricsFormat fmt) const {
    std::string out;
    for (const auto& [name, f] : by_name_) {
      const bool counter = f.type == "counter";
      const std::string sample = counter ? name + "_total" : name;
      const std::string family = fmt == MetricsFormat::kPrometheus ? sample : name;
      out += "# TYPE " + family + " " + f.type + "\n";
      if (fmt == MetricsFormat::kOpenMetrics && !f.unit.empty()) out += "# UNIT " + family + " " + f.unit + "\n";
      out += "# HELP " + family + " " + f.help + "\n";
      for (const auto& [labels, value] : f.samples) out += sample + "{" + labels + "} " + value + "\n";
    }
    if (fmt == MetricsFormat::kOpenMetrics) out += "# EOF\n";
    return out;
  }

 private:
  std::map<std::string, Family> by_name_;  // sorted: the output does not depend on arrival order
};

double num(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nan("");
  if (it->is_boolean()) return it->get<bool>() ? 1.0 : 0.0;
  return it->get<double>();
}

}  // namespace

std::string metric_name(std::string_view counter) {
  std::string n = "radreg_";
  for (char c : counter) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    n += ok ? c : '_';
  }
  return n;
}

std::string escape_label(std::string_view v) {
  std::string out;
  for (char c : v) {
    if (c == '\\') out += "\\\\";
    else if (c == '"') out += "\\\"";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::string format_metrics(const nlohmann::json& snapshot, MetricsFormat fmt) {
  Families fam;
  for (const auto& i : snapshot.at("instances")) {
    const std::string inst = "instance=\"" + escape_label(i.at("instance").get<std::string>()) + "\"";
    if (i.contains("counters"))
      for (const auto& [name, v] : i.at("counters").items())
        fam.add(metric_name(name), "counter", "", "radregd counter " + name + " (DaemonStatus)", inst, v.get<double>());
    fam.add("radreg_uptime_seconds", "gauge", "seconds", "Seconds since radregd started.", inst, num(i, "uptime_s"));
    fam.add("radreg_status_time_seconds", "gauge", "seconds", "Unix time of the latest DaemonStatus sample.", inst,
            num(i, "time_unix_s"));
    fam.add("radreg_queue_depth", "gauge", "", "Samples waiting on radregd's hot path.", inst, num(i, "queue_depth"));
    if (i.contains("latency_us"))
      for (const char* stat : {"p50", "p99", "max"})
        fam.add("radreg_hot_path_latency_seconds", "gauge", "seconds",
                "Plot received to FilteredTrack written, over the last status period.",
                inst + ",stat=\"" + stat + "\"", num(i.at("latency_us"), stat) / 1e6);
    if (!i.contains("sensors")) continue;
    for (const auto& s : i.at("sensors")) {
      const std::string l = inst + ",sensor=\"" + number(num(s, "sensor")) + "\"";
      auto gauge = [&](const char* name, const char* unit, const char* help, double v) {
        fam.add(std::string("radreg_sensor_") + name, "gauge", unit, help, l, v);
      };
      gauge("bias_version", "", "Version of the bias applied to the radar (0: none).", num(s, "bias_version"));
      if (num(s, "bias_age_s") >= 0)
        gauge("bias_age_seconds", "seconds", "Seconds since the applied bias was computed.", num(s, "bias_age_s"));
      gauge("bias_stale", "", "1 when the applied bias is older than the configured maximum age.", num(s, "bias_stale"));
      gauge("adsb_traffic", "", "1 when associated ADS-B data arrived recently.", num(s, "adsb_traffic"));
      gauge("tracks", "", "Live filtered tracks of the radar.", num(s, "tracks"));
      gauge("associated_tracks", "", "Tracks with an associated ADS-B flight.", num(s, "associated_tracks"));
      gauge("mean_tmp", "", "Mean track-match percentage of the associated tracks.", num(s, "mean_tmp"));
      if (!s.contains("bias")) continue;
      const auto& b = s.at("bias");
      gauge("residual_before_meters", "meters", "RMS 3-D residual radar - ADS-B before correction.",
            num(b, "residual_before_m"));
      gauge("residual_after_meters", "meters", "RMS 3-D residual radar - ADS-B after correction.",
            num(b, "residual_after_m"));
      gauge("bias_tracks_used", "", "Tracks the applied bias was estimated from.", num(b, "tracks_used"));
      gauge("bias_points_used", "", "Points the applied bias was estimated from.", num(b, "points_used"));
    }
  }
  return fam.text(fmt);
}

}  // namespace radreg::mon
