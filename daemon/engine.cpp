#include "engine.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

#include "geo/correction.hpp"

namespace radreg {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Robust standard deviation (1.4826 × median absolute deviation).
double robust_sigma(const std::vector<double>& v) {
  const double m = median(v);
  std::vector<double> d;
  d.reserve(v.size());
  for (double x : v) d.push_back(std::abs(x - m));
  return 1.4826 * median(d);
}

/// Rigid fit measured = R · truth + t minimising the squared distances (Kabsch/Umeyama).
RigidBias fit_rigid(const std::vector<MatchedPair>& pairs, const std::vector<bool>& use) {
  std::size_t n = 0;
  for (bool u : use) n += u;
  Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(n)), dst(3, static_cast<Eigen::Index>(n));
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!use[i]) continue;
    src.col(k) = pairs[i].adsb_enu_m;
    dst.col(k) = polar_to_enu(pairs[i].radar);
    ++k;
  }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, false);
  RigidBias b;
  b.rotation = T.topLeftCorner<3, 3>();
  b.translation_m = T.topRightCorner<3, 1>();
  return b;
}

double rms_residual(const Bias& bias, const std::vector<MatchedPair>& pairs) {
  if (pairs.empty()) return 0.0;
  double s = 0.0;
  for (const auto& p : pairs) {
    const Corrected c = correct(bias, p.time, p.radar);
    s += (polar_to_enu(c.polar) - p.adsb_enu_m).squaredNorm();
  }
  return std::sqrt(s / static_cast<double>(pairs.size()));
}

}  // namespace

RadarEngine::RadarEngine(const RadarConfig& radar, const DaemonConfig& cfg)
    : radar_(radar), filter_cfg_(cfg.filter), bias_cfg_(cfg.bias), frame_(radar.site) {
  auto none = std::make_shared<BiasSnapshot>();
  none->estimate.sensor = radar.id;
  none->noise = radar.nominal;
  bias_.store(std::move(none));
}

bool RadarEngine::on_plot(const RadarPlot& p, FilteredTrack& out, Reject& reject) {
  const std::shared_ptr<const BiasSnapshot> snap = bias_.load(std::memory_order_acquire);
  const Corrected c = correct(snap->estimate.bias, p.time, p.polar);

  auto [it, fresh] = tracks_.try_emplace(p.track_number, Track{CvFilter(filter_cfg_.cv), 0.0});
  Track& tr = it->second;
  if (!fresh && c.time <= tr.filter.time()) {
    reject = Reject::kOutOfOrder;
    return false;
  }
  if (!tr.filter.initialized() || c.time - tr.last > filter_cfg_.track_timeout_s) {
    tr.filter = CvFilter(filter_cfg_.cv);
    tr.filter.init(c.time, c.polar, snap->noise);
  } else {
    tr.filter.update(c.time, c.polar, snap->noise);
  }
  tr.last = c.time;

  out.sensor = radar_.id;
  out.track_number = p.track_number;
  out.time = c.time;
  out.enu_m = tr.filter.position();
  out.vel_enu_mps = tr.filter.velocity();
  out.cov = tr.filter.covariance();
  out.position = frame_.enu_to_geodetic(out.enu_m);
  out.polar = enu_to_polar(out.enu_m);
  const auto a = snap->associations.find(p.track_number);
  out.associated = a != snap->associations.end();
  out.icao24 = out.associated ? a->second : 0;
  out.bias_version = snap->estimate.version;

  if (p.time > latest_time_.load(std::memory_order_relaxed)) latest_time_.store(p.time, std::memory_order_relaxed);
  // prune tracks not updated for a while (amortised: once per track timeout of data time)
  if (c.time - last_prune_ > filter_cfg_.track_timeout_s) {
    for (auto t = tracks_.begin(); t != tracks_.end();)
      t = c.time - t->second.last > filter_cfg_.track_timeout_s ? tracks_.erase(t) : std::next(t);
    last_prune_ = c.time;
  }
  track_count_.store(tracks_.size(), std::memory_order_relaxed);

  {
    std::lock_guard lk(window_mu_);
    plots_.push_back(p);
    while (plots_.size() > bias_cfg_.max_window_plots ||
           (!plots_.empty() && plots_.front().time < p.time - bias_cfg_.window_s))
      plots_.pop_front();
  }
  new_plots_.fetch_add(1, std::memory_order_relaxed);
  reject = Reject::kNone;
  return true;
}

void RadarEngine::on_adsb(const AdsbReport& a) {
  const WindowAdsb w{a.time, frame_.geodetic_to_enu(a.position)};
  std::lock_guard lk(window_mu_);
  auto& q = adsb_[a.icao24];
  if (!q.empty() && a.time <= q.back().time) return;  // duplicate or late: the window keeps order
  q.push_back(w);
  while (!q.empty() && q.front().time < a.time - bias_cfg_.window_s) q.pop_front();
  if (a.time > latest_adsb_.load(std::memory_order_relaxed)) latest_adsb_.store(a.time, std::memory_order_relaxed);
  // forget flights that left long ago
  if (adsb_.size() > 64) {
    for (auto it = adsb_.begin(); it != adsb_.end();)
      it = (it->second.empty() || it->second.back().time < a.time - bias_cfg_.window_s) ? adsb_.erase(it) : std::next(it);
  }
}

// Skeleton association: each plot votes for the ADS-B flight nearest to it (ADS-B linearly
// interpolated at the plot time, within the gate); a radar track is associated with the flight
// that wins at least 85 % of its votes (over >= 5 plots). The paper's K-Medoids/TMP associator
// replaces this.
std::vector<MatchedPair> RadarEngine::pair_window(BiasSnapshot& assoc, Time& t_from, Time& t_to) const {
  std::vector<RadarPlot> plots;
  std::map<Icao24, std::vector<WindowAdsb>> adsb;
  {
    std::lock_guard lk(window_mu_);
    plots.assign(plots_.begin(), plots_.end());
    for (const auto& [icao, q] : adsb_) adsb[icao].assign(q.begin(), q.end());
  }
  t_from = plots.empty() ? 0.0 : plots.front().time;
  t_to = plots.empty() ? 0.0 : plots.back().time;

  auto interp = [](const std::vector<WindowAdsb>& q, Time t, Vec3& out) {
    auto it = std::lower_bound(q.begin(), q.end(), t, [](const WindowAdsb& w, Time x) { return w.time < x; });
    if (it == q.begin() || it == q.end()) return false;
    const auto& b = *it;
    const auto& a = *(it - 1);
    if (b.time - a.time > 10.0) return false;
    const double u = (t - a.time) / (b.time - a.time);
    out = a.enu + u * (b.enu - a.enu);
    return true;
  };

  struct Vote {
    Icao24 icao;
    Vec3 adsb;
  };
  std::map<TrackNumber, std::vector<std::pair<const RadarPlot*, Vote>>> votes;
  const double gate2 = bias_cfg_.pair_gate_m * bias_cfg_.pair_gate_m;
  for (const auto& p : plots) {
    const Vec3 z = polar_to_enu(p.polar);
    double best = gate2;
    Vote v{0, Vec3::Zero()};
    bool found = false;
    for (const auto& [icao, q] : adsb) {
      Vec3 a;
      if (!interp(q, p.time, a)) continue;
      const double d2 = (a - z).squaredNorm();
      if (d2 < best) {
        best = d2;
        v = {icao, a};
        found = true;
      }
    }
    votes[p.track_number].push_back({&p, found ? v : Vote{0, Vec3::Zero()}});
  }
  std::vector<MatchedPair> pairs;
  for (const auto& [tn, vs] : votes) {
    std::map<Icao24, std::size_t> count;
    for (const auto& [p, v] : vs)
      if (v.icao != 0) ++count[v.icao];
    if (vs.size() < 5 || count.empty()) continue;
    const auto best = std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; });
    const double share = static_cast<double>(best->second) / static_cast<double>(vs.size());
    if (share < 0.85) continue;
    assoc.associations[tn] = best->first;
    assoc.tmp[tn] = share;
    for (const auto& [p, v] : vs) {
      if (v.icao != best->first) continue;
      MatchedPair mp;
      mp.sensor = radar_.id;
      mp.track_number = tn;
      mp.icao24 = v.icao;
      mp.time = p->time;
      mp.radar = p->polar;
      mp.adsb_enu_m = v.adsb;
      pairs.push_back(mp);
    }
  }
  return pairs;
}

WorkerResult RadarEngine::recompute_bias() {
  WorkerResult r;
  new_plots_.store(0, std::memory_order_relaxed);
  auto snap = std::make_shared<BiasSnapshot>();
  Time t_from = 0, t_to = 0;
  std::vector<MatchedPair> pairs = pair_window(*snap, t_from, t_to);
  r.pairs = pairs.size();
  if (pairs.size() < bias_cfg_.min_pairs || snap->associations.size() < bias_cfg_.min_tracks) {
    r.reason = "not enough associated data (" + std::to_string(pairs.size()) + " pairs, " +
               std::to_string(snap->associations.size()) + " tracks)";
    // keep the association state visible even without a new bias
    auto keep = std::make_shared<BiasSnapshot>(*bias());
    keep->associations = snap->associations;
    keep->tmp = snap->tmp;
    install(keep);
    return r;
  }
  r.attempted = true;

  // Rigid fit, then one trimming pass at 3 robust sigmas.
  std::vector<bool> use(pairs.size(), true);
  RigidBias rb = fit_rigid(pairs, use);
  std::vector<double> res(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    res[i] = (polar_to_enu(pairs[i].radar) - (rb.rotation * pairs[i].adsb_enu_m + rb.translation_m)).norm();
  const double cut = median(res) + 3.0 * robust_sigma(res);
  for (std::size_t i = 0; i < pairs.size(); ++i) use[i] = res[i] <= cut;
  rb = fit_rigid(pairs, use);

  BiasEstimate& e = r.estimate;
  e.sensor = radar_.id;
  e.method = "skeleton-rigid-lsq";
  e.bias.model = BiasModel::kRigid;
  e.bias.rigid = rb;
  e.computed = t_to;
  e.valid_from = t_from;
  e.valid_to = t_to;
  e.points_used = static_cast<std::uint32_t>(std::count(use.begin(), use.end(), true));
  e.tracks_used = static_cast<std::uint32_t>(snap->associations.size());
  e.residual_before_m = rms_residual(Bias{}, pairs);
  e.residual_after_m = rms_residual(e.bias, pairs);

  // noise of the corrected measurements, from the data (robust, per polar axis)
  std::vector<double> dr, da, de;
  for (const auto& p : pairs) {
    const Corrected c = correct(e.bias, p.time, p.radar);
    const Polar a = enu_to_polar(p.adsb_enu_m);
    dr.push_back(c.polar.range_m - a.range_m);
    da.push_back(wrap_180(c.polar.azimuth_deg - a.azimuth_deg));
    de.push_back(c.polar.elevation_deg - a.elevation_deg);
  }
  snap->noise = {std::max(1.0, robust_sigma(dr)), std::max(1e-4, robust_sigma(da)), std::max(1e-4, robust_sigma(de))};

  // Guard: replace the current bias only when the candidate explains the same data better.
  const auto current = bias();
  r.candidate_residual_m = e.residual_after_m;
  r.current_residual_m = rms_residual(current->estimate.bias, pairs);
  if (current->estimate.version != 0 && r.candidate_residual_m >= r.current_residual_m) {
    r.reason = "guard: candidate residual " + std::to_string(r.candidate_residual_m) + " m is not below current " +
               std::to_string(r.current_residual_m) + " m";
    auto keep = std::make_shared<BiasSnapshot>(*current);
    keep->associations = snap->associations;
    keep->tmp = snap->tmp;
    install(keep);
    return r;
  }
  e.version = next_version_++;
  if (current->estimate.version >= e.version) e.version = current->estimate.version + 1, next_version_ = e.version + 1;
  snap->estimate = e;
  install(snap);
  r.accepted = true;
  return r;
}

}  // namespace radreg
