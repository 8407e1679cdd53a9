// radreg-eval: runs a scenario offline through radregd's engine, once per method and radar (or
// scores a recording of what a running radregd published), and reports against the truth:
// accuracy (the paper's Table 1), tracking (SIAP, GOSPA), the published association, the bias.
//
//   radreg-eval --scenario FILE [--tracks RECORDING] [--config DAEMON.json] [--json]
//               [--methods LIST] [--plots DIR] [--verbose]
//
// Offline runs: offline.hpp. Report keys: tools/eval/README.md.
#include <algorithm>
#include <iostream>

#include "common/args.hpp"
#include "io/recording.hpp"
#include "io/scenario_file.hpp"
#include "offline.hpp"
#include "report.hpp"

using namespace radreg;
using namespace radreg::eval;

namespace {

void usage() {
  std::cerr << "usage: radreg-eval --scenario FILE [--tracks RECORDING] [--config DAEMON.json] [--json]\n"
               "                   [--methods LIST] [--plots DIR] [--verbose]\n"
               "  methods: raw,radreg,paper,ml,kalman-h,alpha-beta,oracle,reference,smoother (default: all)\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, tracks_path, config_path, methods_arg, plots_dir;
  bool json = false, verbose = false;
  bool help = false;
  if (const int rc = parse_arguments("radreg-eval", usage, [&] {
        for (Args a(argc, argv); a.next();) {
          if (a.is("--scenario")) scenario_path = a.value();
          else if (a.is("--tracks")) tracks_path = a.value();
          else if (a.is("--config")) config_path = a.value();
          else if (a.is("--methods")) methods_arg = a.value();
          else if (a.is("--plots")) plots_dir = a.value();
          else if (a.is("--json")) json = true;
          else if (a.is("--verbose")) verbose = true;
          else if (a.is("--help") || a.is("-h")) help = true;
          else throw UsageError("unknown option " + a.flag());
        }
      });
      rc >= 0)
    return rc;
  if (help) {
    usage();
    return 0;
  }
  if (scenario_path.empty()) {
    usage();
    return 2;
  }
  try {
    const Scenario sc = load_scenario(scenario_path);
    const SimOutput sim = simulate_file(sc);
    std::vector<Method> methods;
    Recording rec;
    if (!tracks_path.empty()) {
      methods.push_back(all_methods().front());  // raw
      methods.push_back({"recording", "what radregd published (" + tracks_path + ")", BiasMethod::kAuto, FilterModel::kEmaImm});
      rec = read_recording(tracks_path);
    } else {
      methods = methods_from(methods_arg);
      // with faulty ADS-B, radreg also runs trusting every flight: what the integrity checks change
      const bool has_radreg = std::any_of(methods.begin(), methods.end(), [](const Method& m) { return m.name == "radreg"; });
      const bool has_trusting =
          std::any_of(methods.begin(), methods.end(), [](const Method& m) { return m.name == trusting_method().name; });
      if (!sc.adsb_faults.empty() && has_radreg && !has_trusting) methods.push_back(trusting_method());
    }
    std::vector<std::vector<MethodResult>> per_radar(sim.radars.size());
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["truth"] = "noiseless trajectory at the state time (scores are against the truth, not ADS-B)";
    j["flights"] = sim.flights.size();
    j["adsb_reports"] = sim.adsb.size();
    j["radars"] = nlohmann::json::array();
    for (std::size_t r = 0; r < sim.radars.size(); ++r) {
      const DaemonConfig cfg = radar_config(sc, r, config_path);
      for (const auto& m : methods) {
        MethodResult res{m, {}, false};
        if (m.name == "recording") {
          res.from_recording = true;
          const double gate = 3000.0;  // attribution of a recorded state to the nearest truth
          res.run.states = attribute_by_distance(sim, r, rec.tracks, gate);
          for (const auto& b : rec.biases)
            if (b.sensor == sim.radars[r].radar.id) res.run.biases.push_back(b);
        } else if (m.name != "raw" && m.yardstick == Method::Yardstick::kNone) {
          res.run = run_offline(sim, r, cfg, m, verbose);
        }
        per_radar[r].push_back(std::move(res));
      }
      // the yardsticks are tuned on the steady window, which starts after radreg's first bias
      const double settle = 3.0 * sim.radars[r].radar.scan_period_s;
      Time t_steady = 0.0;
      for (const auto& res : per_radar[r])
        if (res.method.name == "radreg" && !res.run.biases.empty()) t_steady = res.run.biases.front().computed + settle;
      for (auto& res : per_radar[r]) {
        if (res.method.yardstick == Method::Yardstick::kNone) continue;
        TunedRun tr = res.method.yardstick == Method::Yardstick::kReference ? run_reference(sim, r, settle, t_steady)
                                                                          : run_smoother(sim, r, settle, t_steady);
        res.run.states = std::move(tr.states);
        res.run.tuning = std::move(tr.tuning);
      }
      ReportOptions opt;
      if (!plots_dir.empty()) opt.plots_dir = sim.radars.size() > 1 ? plots_dir + "/radar-" + std::to_string(sim.radars[r].radar.id) : plots_dir;
      j["radars"].push_back(radar_report(sc, sim, r, per_radar[r], opt));
    }
    if (sim.radars.size() > 1) j["cross_radar"] = cross_radar(sim, per_radar, tracks_path.empty() ? "radreg" : "recording");
    if (json) {
      // one radar: its report at the top level too (the keys of a single-radar run)
      if (sim.radars.size() == 1)
        for (auto it = j["radars"][0].begin(); it != j["radars"][0].end(); ++it) j[it.key()] = it.value();
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "scenario " << sc.name << ": " << sim.flights.size() << " flights, " << sim.radars.size() << " radar(s), "
              << sim.adsb.size() << " ADS-B reports\n\n";
    for (const auto& r : j["radars"]) {
      print_radar_report(r, std::cout);
      std::cout << "\n";
    }
    if (j.contains("cross_radar")) print_cross_radar(j["cross_radar"], std::cout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-eval: " << e.what() << "\n";
    return 1;
  }
}
