// radreg-mon's Prometheus / OpenMetrics text: the snapshot radreg-mon builds from DaemonStatus
// and BiasEstimate (the `--once --json` document) as metric families. Pure: text in, text out.
//
//   counters (every DaemonStatus counter):  "plot.rejected.time_past" -> family
//       radreg_plot_rejected_time_past, sample radreg_plot_rejected_time_past_total{instance="..."}
//   gauges per instance: radreg_uptime_seconds, radreg_status_time_seconds (the sample's time),
//       radreg_queue_depth, radreg_hot_path_latency_seconds{stat="p50"|"p99"|"max"}
//   gauges per radar ({instance, sensor}): radreg_sensor_bias_version, radreg_sensor_bias_age_seconds
//       (absent without a bias), radreg_sensor_bias_stale (0/1), radreg_sensor_adsb_traffic (0/1),
//       radreg_sensor_tracks, radreg_sensor_associated_tracks, radreg_sensor_mean_tmp, and from the
//       BiasEstimate when one is known: radreg_sensor_residual_{before,after}_meters,
//       radreg_sensor_bias_tracks_used, radreg_sensor_bias_points_used
//
// kOpenMetrics: OpenMetrics 1.0 text (TYPE/UNIT/HELP per family, counter families named
// without _total, "# EOF" last), for Prometheus scraping with the OpenMetrics content type.
// kPrometheus: the classic text format 0.0.4 (counter TYPE lines name the _total sample, no UNIT,
// no EOF), which node-exporter's textfile collector reads.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace radreg::mon {

enum class MetricsFormat { kOpenMetrics, kPrometheus };

/// "plot.rejected.time_past" -> "radreg_plot_rejected_time_past": every character outside
/// [A-Za-z0-9_] becomes '_'.
std::string metric_name(std::string_view counter);

/// A label value with \, " and newline escaped.
std::string escape_label(std::string_view v);

/// The text of every instance of `snapshot` ({"instances": [...]}, see tools/mon/main.cpp).
std::string format_metrics(const nlohmann::json& snapshot, MetricsFormat f);

}  // namespace radreg::mon
