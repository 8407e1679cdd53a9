// radreg-mon --format openmetrics|prometheus: the text of a DaemonStatus snapshot.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "mon/metrics.hpp"

using radreg::mon::format_metrics;
using radreg::mon::MetricsFormat;

namespace {

nlohmann::json snapshot() {
  return nlohmann::json::parse(R"({ "instances": [
    { "instance": "lab \"A\"", "time_unix_s": 1700000000.5, "uptime_s": 12.25, "queue_depth": 3,
      "latency_us": { "p50": 40.0, "p99": 120.0, "max": 2500.0 },
      "counters": { "plot.received": 1000, "plot.rejected.time_past": 7, "track.published": 990 },
      "sensors": [
        { "sensor": 4, "bias_version": 2, "bias_age_s": 8.5, "bias_stale": false, "adsb_traffic": true,
          "tracks": 11, "associated_tracks": 9, "mean_tmp": 0.93,
          "bias": { "residual_before_m": 310.5, "residual_after_m": 41.0, "tracks_used": 9, "points_used": 812 } },
        { "sensor": 7, "bias_version": 0, "bias_age_s": -1, "bias_stale": true, "adsb_traffic": false,
          "tracks": 0, "associated_tracks": 0, "mean_tmp": 0 } ] },
    { "instance": "b", "time_unix_s": 1700000001, "uptime_s": 5, "queue_depth": 0,
      "latency_us": { "p50": 1, "p99": 2, "max": 3 }, "counters": { "plot.received": 5 }, "sensors": [] } ] })");
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// sample line ("name{labels} value") -> value
std::map<std::string, std::string> samples(const std::string& text) {
  std::map<std::string, std::string> m;
  for (const auto& l : lines(text))
    if (!l.empty() && l[0] != '#') m[l.substr(0, l.rfind(' '))] = l.substr(l.rfind(' ') + 1);
  return m;
}

}  // namespace

TEST(Metrics, CounterNamesMapToPrometheusNames) {
  EXPECT_EQ(radreg::mon::metric_name("plot.received"), "radreg_plot_received");
  EXPECT_EQ(radreg::mon::metric_name("plot.rejected.time_past"), "radreg_plot_rejected_time_past");
  EXPECT_EQ(radreg::mon::metric_name("a-b c"), "radreg_a_b_c");
  EXPECT_EQ(radreg::mon::escape_label("x\"y\\z\nw"), "x\\\"y\\\\z\\nw");
}

TEST(Metrics, OpenMetricsTextHasEveryCounterAndGaugeOfEveryInstance) {
  const std::string text = format_metrics(snapshot(), MetricsFormat::kOpenMetrics);
  const auto ls = lines(text);
  ASSERT_FALSE(ls.empty());
  EXPECT_EQ(ls.back(), "# EOF");
  const auto s = samples(text);
  const std::string a = "instance=\"lab \\\"A\\\"\"";
  EXPECT_EQ(s.at("radreg_plot_received_total{" + a + "}"), "1000");
  EXPECT_EQ(s.at("radreg_plot_received_total{instance=\"b\"}"), "5");
  EXPECT_EQ(s.at("radreg_plot_rejected_time_past_total{" + a + "}"), "7");
  EXPECT_EQ(s.at("radreg_track_published_total{" + a + "}"), "990");
  EXPECT_EQ(s.at("radreg_uptime_seconds{" + a + "}"), "12.25");
  EXPECT_EQ(s.at("radreg_status_time_seconds{" + a + "}"), "1700000000.5");
  EXPECT_EQ(s.at("radreg_queue_depth{" + a + "}"), "3");
  EXPECT_EQ(s.at("radreg_hot_path_latency_seconds{" + a + ",stat=\"p99\"}"), "0.00012");
  EXPECT_EQ(s.at("radreg_hot_path_latency_seconds{" + a + ",stat=\"max\"}"), "0.0025");
  const std::string r4 = a + ",sensor=\"4\"", r7 = a + ",sensor=\"7\"";
  EXPECT_EQ(s.at("radreg_sensor_bias_version{" + r4 + "}"), "2");
  EXPECT_EQ(s.at("radreg_sensor_bias_age_seconds{" + r4 + "}"), "8.5");
  EXPECT_FALSE(s.count("radreg_sensor_bias_age_seconds{" + r7 + "}")) << "no bias: no age (not -1)";
  EXPECT_EQ(s.at("radreg_sensor_bias_stale{" + r7 + "}"), "1");
  EXPECT_EQ(s.at("radreg_sensor_adsb_traffic{" + r4 + "}"), "1");
  EXPECT_EQ(s.at("radreg_sensor_tracks{" + r4 + "}"), "11");
  EXPECT_EQ(s.at("radreg_sensor_associated_tracks{" + r4 + "}"), "9");
  EXPECT_EQ(s.at("radreg_sensor_mean_tmp{" + r4 + "}"), "0.93");
  EXPECT_EQ(s.at("radreg_sensor_residual_after_meters{" + r4 + "}"), "41");
  EXPECT_EQ(s.at("radreg_sensor_bias_points_used{" + r4 + "}"), "812");
  EXPECT_FALSE(s.count("radreg_sensor_residual_after_meters{" + r7 + "}"));

  // every family: TYPE first, then (UNIT,) HELP, then its samples, contiguous, each family once
  std::set<std::string> families;
  std::string current, type;
  for (const auto& l : ls) {
    if (l == "# EOF") break;
    if (l.rfind("# TYPE ", 0) == 0) {
      std::istringstream in(l.substr(7));
      in >> current >> type;
      EXPECT_TRUE(families.insert(current).second) << "family twice: " << current;
      EXPECT_TRUE(type == "counter" || type == "gauge") << l;
      EXPECT_EQ(current.find("_total"), std::string::npos) << "OpenMetrics counter families have no _total: " << l;
      continue;
    }
    if (l.rfind("# UNIT ", 0) == 0) {
      const std::string unit = l.substr(l.rfind(' ') + 1);
      EXPECT_EQ(l, "# UNIT " + current + " " + unit);
      EXPECT_EQ(current.substr(current.size() - unit.size()), unit) << "the name ends in its unit";
      continue;
    }
    if (l.rfind("# HELP " + current + " ", 0) == 0) continue;
    ASSERT_NE(l[0], '#') << "unexpected line " << l;
    const std::string name = l.substr(0, l.find('{'));
    EXPECT_EQ(name, type == "counter" ? current + "_total" : current) << l;
  }
  EXPECT_TRUE(families.count("radreg_plot_received"));
  EXPECT_TRUE(families.count("radreg_sensor_tracks"));
}

TEST(Metrics, PrometheusTextNamesTheTotalSampleAndHasNoEof) {
  const std::string text = format_metrics(snapshot(), MetricsFormat::kPrometheus);
  EXPECT_NE(text.find("# TYPE radreg_plot_received_total counter\n"), std::string::npos);
  EXPECT_NE(text.find("# TYPE radreg_uptime_seconds gauge\n"), std::string::npos);
  EXPECT_EQ(text.find("# EOF"), std::string::npos);
  EXPECT_EQ(text.find("# UNIT"), std::string::npos);
  // the same samples as the OpenMetrics text
  EXPECT_EQ(samples(text), samples(format_metrics(snapshot(), MetricsFormat::kOpenMetrics)));
}

TEST(Metrics, NoInstanceGivesAnEmptyExposition) {
  const auto j = nlohmann::json::parse(R"({ "instances": [] })");
  EXPECT_EQ(format_metrics(j, MetricsFormat::kOpenMetrics), "# EOF\n");
  EXPECT_EQ(format_metrics(j, MetricsFormat::kPrometheus), "");
}
