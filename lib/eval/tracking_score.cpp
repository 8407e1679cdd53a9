#include "eval/tracking_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

namespace radreg {

std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  if (rows == 0) return {};
  const int cols = static_cast<int>(cost[0].size());
  std::vector<int> out(static_cast<std::size_t>(rows), -1);
  if (cols == 0) return out;
  const bool transposed = rows > cols;
  const int n = transposed ? cols : rows, m = transposed ? rows : cols;  // n <= m
  auto c = [&](int i, int j) { return transposed ? cost[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]
                                                 : cost[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
  // Kuhn–Munkres with potentials (1-indexed; p[j] = row matched to column j)
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n) + 1, 0.0), v(static_cast<std::size_t>(m) + 1, 0.0);
  std::vector<int> p(static_cast<std::size_t>(m) + 1, 0), way(static_cast<std::size_t>(m) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(m) + 1, inf);
    std::vector<char> used(static_cast<std::size_t>(m) + 1, 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = p[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur = c(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(p[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= m; ++j) {
    const int i = p[static_cast<std::size_t>(j)];
    if (i == 0) continue;
    if (transposed) out[static_cast<std::size_t>(j - 1)] = i - 1;
    else out[static_cast<std::size_t>(i - 1)] = j - 1;
  }
  return out;
}

namespace {

struct Gospa {
  double total = 0, loc = 0, missed = 0, false_ = 0;  // the p-th powers
};

/// GOSPA (α = 2) of truths X against estimates Y, by clusters of objects within c of each other.
Gospa gospa(const std::vector<Vec3>& x, const std::vector<Vec3>& y, double c, double p) {
  Gospa g;
  const double cp = std::pow(c, p), half = 0.5 * cp;
  const std::size_t nx = x.size(), ny = y.size();
  // union-find over truths (0..nx) and estimates (nx..nx+ny) linked when within c
  std::vector<std::size_t> parent(nx + ny);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      if ((x[i] - y[j]).squaredNorm() < c * c) parent[find(i)] = find(nx + j);
  std::map<std::size_t, std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> clusters;
  for (std::size_t i = 0; i < nx; ++i) clusters[find(i)].first.push_back(i);
  for (std::size_t j = 0; j < ny; ++j) clusters[find(nx + j)].second.push_back(j);
  for (const auto& [root, members] : clusters) {
    const auto& xi = members.first;
    const auto& yj = members.second;
    if (xi.empty()) {
      g.false_ += half * static_cast<double>(yj.size());
      continue;
    }
    if (yj.empty()) {
      g.missed += half * static_cast<double>(xi.size());
      continue;
    }
    std::vector<std::vector<double>> cost(xi.size(), std::vector<double>(yj.size()));
    for (std::size_t a = 0; a < xi.size(); ++a)
      for (std::size_t b = 0; b < yj.size(); ++b) cost[a][b] = std::min(std::pow((x[xi[a]] - y[yj[b]]).norm(), p), cp);
    const std::vector<int> as = min_cost_assignment(cost);
    std::size_t paired = 0;
    for (std::size_t a = 0; a < xi.size(); ++a) {
      if (as[a] < 0) continue;
      const double d = cost[a][static_cast<std::size_t>(as[a])];
      if (d < cp) {
        g.loc += d;
        ++paired;
      }
    }
    g.missed += half * static_cast<double>(xi.size() - paired);
    g.false_ += half * static_cast<double>(yj.size() - paired);
  }
  g.total = g.loc + g.missed + g.false_;
  return g;
}

bool in_coverage(const ScenarioRadar& r, const Vec3& enu) {
  const Polar p = enu_to_polar(enu);
  return p.range_m <= r.max_range_m && p.elevation_deg >= 0.0;
}

}  // namespace

TrackingScore score_tracking(const SimOutput& sim, std::size_t radar, const std::vector<ScoredState>& states_in,
                             const TrackingScoreConfig& cfg) {
  TrackingScore s;
  s.config = cfg;
  const SimRadar& R = sim.radars.at(radar);
  const RadarFrame frame(R.radar.site);
  const double T = R.radar.scan_period_s;
  if (R.plots.empty()) return s;
  // the truths this radar saw: first and last plot times
  std::vector<Time> first(sim.flights.size(), std::numeric_limits<double>::infinity()), last(sim.flights.size(), -1.0);
  for (const SimPlot& p : R.plots) {
    if (p.false_alarm || p.flight >= sim.flights.size()) continue;
    first[p.flight] = std::min(first[p.flight], p.plot.time);
    last[p.flight] = std::max(last[p.flight], p.plot.time);
  }
  std::vector<std::size_t> seen;
  for (std::size_t f = 0; f < sim.flights.size(); ++f)
    if (last[f] >= 0.0 && !sim.flights[f].ghost) seen.push_back(f);
  s.truths = seen.size();

  std::vector<ScoredState> states = states_in;
  std::sort(states.begin(), states.end(), [](const ScoredState& a, const ScoredState& b) { return a.time < b.time; });
  // false tracks and initiation delays (per track number / truth)
  std::unordered_map<TrackNumber, std::pair<std::size_t, std::size_t>> per_track;  // false, all
  std::vector<Time> first_state(sim.flights.size(), std::numeric_limits<double>::infinity());
  for (const ScoredState& st : states) {
    auto& pt = per_track[st.track];
    ++pt.second;
    if (st.truth == kNoTruth) ++pt.first;
    else if (st.truth < first_state.size()) first_state[st.truth] = std::min(first_state[st.truth], st.time);
  }
  s.tracks = per_track.size();
  for (const auto& [tn, c] : per_track)
    if (2 * c.first > c.second) ++s.false_tracks;
  std::vector<double> delays;
  for (std::size_t f : seen)
    if (std::isfinite(first_state[f])) delays.push_back(first_state[f] - first[f]);
  s.initiated = delays.size();
  if (!delays.empty()) {
    std::sort(delays.begin(), delays.end());
    s.initiation_delay_mean_s = std::accumulate(delays.begin(), delays.end(), 0.0) / static_cast<double>(delays.size());
    s.initiation_delay_median_s = delays[delays.size() / 2];
    s.initiation_delay_max_s = delays.back();
  }

  // the grid
  const Time t0 = R.plots.front().plot.time, t1 = R.plots.back().plot.time;
  double J = 0, JT = 0, NA = 0, N = 0, PA = 0, VA = 0;
  Gospa gsum;
  struct Run {
    TrackNumber current = 0;
    bool has = false;
    std::size_t run = 0, longest = 0, present = 0, changes = 0;
  };
  std::vector<Run> runs(sim.flights.size());
  std::unordered_map<TrackNumber, ScoredState> latest;  // track -> its latest state so far
  std::size_t next = 0;
  std::vector<Vec3> xs, ys;
  for (Time t = t0 + T; t <= t1 + T; t += T) {
    // a track is dropped from `latest` once it coasted too long (keeps the map small)
    ++s.timestamps;
    while (next < states.size() && states[next].time <= t) {
      latest[states[next].track] = states[next];
      ++next;
    }
    xs.clear();
    ys.clear();
    std::unordered_map<std::size_t, std::vector<const ScoredState*>> on_truth;
    for (const auto& [tn, st] : latest) {
      if (st.time <= t - cfg.coast_scans * T) continue;  // not updated for longer than a display coasts
      // a track still coasting on an aircraft whose recorded trajectory has ended: the truth is
      // unknown at t, so the track is neither spurious nor assigned (it is not scored at t)
      if (st.truth != kNoTruth && st.truth < sim.paths.size() && !sim.paths[st.truth].covers(t)) continue;
      ++N;
      ys.push_back(st.enu_m + (t - st.time) * st.vel_enu_mps);
      if (st.truth != kNoTruth) on_truth[st.truth].push_back(&st);
    }
    for (std::size_t f : seen) {
      const TruthPath& path = sim.paths[f];
      // a truth is expected from its first plot for as long after its last plot as a track may
      // coast (else a track's last coasting moments count as spurious: ~0.01 on a clean feed)
      if (t < first[f] || t > last[f] + cfg.coast_scans * T || !path.covers(t)) continue;
      const Vec3 x = path.position(frame, t);
      if (!in_coverage(R.radar, x)) continue;
      ++J;
      xs.push_back(x);
      Run& r = runs[f];
      ++r.present;
      const auto it = on_truth.find(f);
      if (it == on_truth.end()) {
        r.run = 0;
        continue;
      }
      ++JT;
      NA += static_cast<double>(it->second.size());
      bool still = false;
      for (const ScoredState* st : it->second) {
        const Vec3 tp = path.position(frame, st->time), tv = path.velocity(frame, st->time);
        PA += (st->enu_m - tp).norm();
        VA += (st->vel_enu_mps - tv).norm();
        still = still || (r.has && st->track == r.current);
      }
      if (!still) {
        TrackNumber lowest = it->second.front()->track;
        for (const ScoredState* st : it->second) lowest = std::min(lowest, st->track);
        if (r.has) ++r.changes;
        r.current = lowest;
        r.has = true;
        r.run = 0;
      }
      r.longest = std::max(r.longest, ++r.run);
    }
    const Gospa g = gospa(xs, ys, cfg.gospa_c_m, cfg.gospa_p);
    gsum.total += std::pow(g.total, 1.0 / cfg.gospa_p);  // the mean of the per-timestamp GOSPA
    gsum.loc += g.loc;
    gsum.missed += g.missed;
    gsum.false_ += g.false_;
  }
  s.completeness = J > 0 ? JT / J : 0.0;
  s.ambiguity = JT > 0 ? NA / JT : 1.0;
  s.spuriousness = N > 0 ? (N - NA) / N : 0.0;
  s.positional_accuracy_m = NA > 0 ? PA / NA : 0.0;
  s.velocity_accuracy_mps = NA > 0 ? VA / NA : 0.0;
  double tl = 0, tt = 0, tracked_time = 0;
  for (std::size_t f : seen) {
    const Run& r = runs[f];
    tl += static_cast<double>(r.longest);
    tt += static_cast<double>(r.present);
    if (r.has) {
      ++s.truths_tracked;
      s.track_number_changes += r.changes;
    }
  }
  for (std::size_t f : seen) tracked_time += static_cast<double>(runs[f].present) * T;
  s.longest_segment = tt > 0 ? tl / tt : 0.0;
  s.track_number_changes_per_truth =
      s.truths_tracked ? static_cast<double>(s.track_number_changes) / static_cast<double>(s.truths_tracked) : 0.0;
  s.track_number_changes_per_hour = tracked_time > 0 ? static_cast<double>(s.track_number_changes) / (tracked_time / 3600.0) : 0.0;
  if (s.timestamps > 0) {
    const double n = static_cast<double>(s.timestamps), q = 1.0 / cfg.gospa_p;
    s.gospa_m = gsum.total / n;
    s.gospa_localisation_m = std::pow(gsum.loc / n, q);
    s.gospa_missed_m = std::pow(gsum.missed / n, q);
    s.gospa_false_m = std::pow(gsum.false_ / n, q);
  }
  return s;
}

}  // namespace radreg
