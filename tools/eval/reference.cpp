#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "geo/correction.hpp"
#include "tracking/imm.hpp"
#include "tracking/rts.hpp"

namespace radreg::eval {

namespace {

struct RefTrack {
  std::size_t flight;
  std::vector<TimedMeasurement> plots;
};

/// The radar's plots per flight, true bias removed, exact noise; split at long gaps.
std::vector<RefTrack> reference_tracks(const SimOutput& sim, std::size_t radar, std::string& why_not) {
  const SimRadar& R = sim.radars.at(radar);
  std::vector<RefTrack> out;
  if (R.radar.elevation == ElevationMeasurement::kNone) {
    why_not = "2-D radar (no elevation measured): no reference";
    return out;
  }
  if (!R.radar.cartesian && !R.radar.polar) {
    why_not = "the scenario states no radar error: no reference";
    return out;
  }
  std::map<std::size_t, std::vector<TimedMeasurement>> by_flight;
  for (const SimPlot& sp : R.plots) {
    if (sp.false_alarm) continue;
    const Bias b = R.bias.at(sp.true_time);
    const Corrected c = correct(b, sp.plot.time, sp.plot.polar);
    TimedMeasurement tm;
    tm.time = c.time;
    if (R.radar.cartesian) {
      const auto& s = R.radar.cartesian->noise_sigma_m;
      const Vec3 var(s[0] * s[0], s[1] * s[1], s[2] * s[2]);
      const Mat3 rot = b.model == BiasModel::kRigid ? b.rigid.rotation : Mat3::Identity();
      tm.m.z = polar_to_enu(c.polar);
      tm.m.R = rot.transpose() * var.asDiagonal() * rot;
    } else {
      const PolarError& pe = *R.radar.polar;
      const double gain = pe.range_gain != 0.0 ? std::abs(pe.range_gain) : 1.0;
      tm.m = convert_measurement(c.polar, {pe.range_sigma_m / gain, pe.azimuth_sigma_deg, pe.elevation_sigma_deg});
    }
    by_flight[sp.flight].push_back(tm);
  }
  const double max_gap = 5.0 * R.radar.scan_period_s;
  for (auto& [flight, v] : by_flight) {
    std::stable_sort(v.begin(), v.end(), [](const TimedMeasurement& a, const TimedMeasurement& b) { return a.time < b.time; });
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i == 0 || v[i].time - v[i - 1].time > max_gap) out.push_back({flight, {}});
      out.back().plots.push_back(v[i]);
    }
  }
  return out;
}

ScoredState scored(const SimOutput& sim, std::size_t track, std::size_t flight, Time t, const State6& x) {
  const SimFlight& f = sim.flights[flight];
  return {static_cast<TrackNumber>(track + 1), t, x.head<3>(), x.tail<3>(), flight, 1, f.cooperative,
          f.cooperative ? f.icao24 : Icao24{0}};
}

/// Σ_axis MAE / raw MAE (axes whose raw MAE is 0 left out).
double score_of(const PolarMae& m, const PolarMae& raw) {
  double s = 0.0;
  if (raw.range_m > 0) s += m.range_m / raw.range_m;
  if (raw.azimuth_deg > 0) s += m.azimuth_deg / raw.azimuth_deg;
  if (raw.elevation_deg > 0) s += m.elevation_deg / raw.elevation_deg;
  return m.n > 0 ? s : std::numeric_limits<double>::infinity();
}

template <std::size_t N>
bool at_edge(double v, const double (&grid)[N]) {
  return v == grid[0] || v == grid[N - 1];
}

template <class RunFn>
TunedRun tune(const SimOutput& sim, std::size_t radar, double settle_s, Time t_from,
              const std::vector<std::vector<double>>& grid, RunFn run) {
  TunedRun best;
  const PolarMae raw = score_raw(sim, radar, t_from).all;
  double best_score = std::numeric_limits<double>::infinity();
  std::size_t best_i = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    std::vector<ScoredState> states = run(grid[i]);
    const PolarMae steady = score_states(sim, radar, states, settle_s, t_from).all;
    const double s = score_of(steady, raw);
    best.tuning.grid.push_back({grid[i], steady, s});
    if (s < best_score) {
      best_score = s;
      best_i = i;
      best.states = std::move(states);
    }
  }
  best.tuning.chosen = grid[best_i];
  return best;
}

}  // namespace

TunedRun run_reference(const SimOutput& sim, std::size_t radar, double settle_s, Time t_from) {
  std::string why_not;
  const std::vector<RefTrack> tracks = reference_tracks(sim, radar, why_not);
  std::vector<std::vector<double>> grid;
  for (double lo : kReferenceQLow)
    for (double hi : kReferenceQHigh)
      for (double rho : kVerticalRatio)
        for (double p : kReferencePStay) grid.push_back({lo, hi, rho, p});
  auto run = [&](const std::vector<double>& q) {
    ImmConfig cfg;
    cfg.models = {MotionModel{0.0, q[0], q[0] * q[2]}, MotionModel{0.0, q[1], q[1] * q[2]}};
    cfg.p_stay = q[3];
    std::vector<ScoredState> states;
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      ImmFilter f(cfg);
      for (const TimedMeasurement& tm : tracks[k].plots) {
        if (!f.initialized()) f.init(tm.time, tm.m);
        else if (f.update(tm.time, tm.m) < 0) continue;
        states.push_back(scored(sim, k, tracks[k].flight, tm.time, f.state()));
      }
    }
    return states;
  };
  if (tracks.empty()) {
    TunedRun r;
    r.tuning.why_not = why_not.empty() ? "no plots" : why_not;
    return r;
  }
  TunedRun r = tune(sim, radar, settle_s, t_from, grid, run);
  Tuning& t = r.tuning;
  t.available = true;
  t.model = "IMM (Blom-Bar-Shalom) of CV low q and CV high q, CWNA, vertical q = horizontal q x vertical_ratio, "
            "p_stay on the diagonal of the transition matrix, true bias, exact noise";
  t.q_names = {"q_low", "q_high", "vertical_ratio", "p_stay"};
  t.chosen_at_grid_edge = at_edge(t.chosen[0], kReferenceQLow) || at_edge(t.chosen[1], kReferenceQHigh) ||
                          at_edge(t.chosen[2], kVerticalRatio);  // p_stay: two values, not a range
  t.tracks = tracks.size();
  return r;
}

TunedRun run_smoother(const SimOutput& sim, std::size_t radar, double settle_s, Time t_from) {
  std::string why_not;
  const std::vector<RefTrack> tracks = reference_tracks(sim, radar, why_not);
  if (tracks.empty()) {
    TunedRun r;
    r.tuning.why_not = why_not.empty() ? "no plots" : why_not;
    return r;
  }
  std::vector<std::vector<double>> grid;
  for (double q : kSmootherQ)
    for (double rho : kVerticalRatio) grid.push_back({q, rho});
  auto run_both = [&](const std::vector<double>& q, std::vector<ScoredState>* filtered) {
    CvConfig cfg;
    cfg.q_horizontal = q[0];
    cfg.q_vertical = q[0] * q[1];
    std::vector<ScoredState> states;
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      std::vector<KalmanStep> steps = cv_forward(tracks[k].plots, cfg);
      rts_smooth(steps);
      for (const KalmanStep& s : steps) {
        states.push_back(scored(sim, k, tracks[k].flight, s.time, s.x_smooth));
        if (filtered) filtered->push_back(scored(sim, k, tracks[k].flight, s.time, s.x));
      }
    }
    return states;
  };
  TunedRun r = tune(sim, radar, settle_s, t_from, grid, [&](const std::vector<double>& q) { return run_both(q, nullptr); });
  std::vector<ScoredState> filtered;
  run_both(r.tuning.chosen, &filtered);
  Tuning& t = r.tuning;
  t.available = true;
  t.model = "fixed-interval RTS smoother of a CV Kalman filter, CWNA, vertical q = q x vertical_ratio, true bias, "
            "exact noise";
  t.q_names = {"q", "vertical_ratio"};
  t.chosen_at_grid_edge = at_edge(t.chosen[0], kSmootherQ) || at_edge(t.chosen[1], kVerticalRatio);
  t.filter_steady = score_states(sim, radar, filtered, settle_s, t_from).all;
  t.tracks = tracks.size();
  return r;
}

}  // namespace radreg::eval
