#include "engine.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

#include "errormodel/robust.hpp"
#include "geo/correction.hpp"
#include "types/units.hpp"
#include "registration/kalman_h.hpp"
#include "registration/ml_registration.hpp"
#include "registration/residuals.hpp"

namespace radreg {
namespace {

AssociatorConfig associator_config(const RadarConfig& radar, const FilterConfig& f) {
  AssociatorConfig c;
  c.gate.scan_period_s = radar.scan_period_s;
  c.track_timeout_s = f.track_timeout_s;
  return c;
}

TrackerConfig tracker_config(const RadarConfig& radar, const FilterConfig& f) {
  TrackerConfig c;
  c.filter = f.settings();
  c.scan_period_s = radar.scan_period_s;
  c.numbering = radar.track_numbers;
  c.track_timeout_s = f.track_timeout_s;
  return c;
}

TrackNoiseConfig track_noise_config(const RadarConfig& radar, const BiasConfig& b) {
  TrackNoiseConfig c;
  c.scan_period_s = radar.scan_period_s;
  c.window_s = b.window_s;  // the same window as the pairs', so that sample counts compare
  c.window = b.max_window_plots;
  return c;
}

Prior prior_of(const RadarConfig& r) {
  Prior p;
  p.range_sigma_m = r.nominal.range_sigma_m;
  p.azimuth_sigma_deg = r.nominal.azimuth_sigma_deg;
  p.elevation_sigma_deg = r.nominal.elevation_sigma_deg;
  return p;
}

/// The noise of the corrected measurements, from the data: robust (MAD) sigma per polar axis of
/// corrected radar - synced ADS-B.
MeasurementNoise noise_of(const Bias& bias, std::span<const MatchedPair> pairs) {
  std::vector<double> dr, da, de;
  dr.reserve(pairs.size());
  da.reserve(pairs.size());
  de.reserve(pairs.size());
  for (const auto& p : pairs) {
    const Corrected c = correct(bias, p.time, p.radar);
    const Polar a = enu_to_polar(p.adsb_enu_m);
    dr.push_back(c.polar.range_m - a.range_m);
    da.push_back(wrap_180(c.polar.azimuth_deg - a.azimuth_deg));
    de.push_back(c.polar.elevation_deg - a.elevation_deg);
  }
  return {std::max(1.0, mad_sigma(dr)), std::max(1e-4, mad_sigma(da)), std::max(1e-4, mad_sigma(de))};
}

std::size_t count_tracks(const std::vector<MatchedPair>& pairs) {
  std::vector<TrackNumber> tns;
  tns.reserve(pairs.size());
  for (const auto& p : pairs) tns.push_back(p.track_number);
  std::sort(tns.begin(), tns.end());
  return static_cast<std::size_t>(std::unique(tns.begin(), tns.end()) - tns.begin());
}

/// Robust (median) 3-D distance between corrected radar and ADS-B over `pairs`.
double median_residual(const Bias& bias, std::span<const MatchedPair> pairs) {
  std::vector<double> d;
  d.reserve(pairs.size());
  for (const auto& p : pairs) d.push_back(corrected_residual_enu(p, bias).norm());
  return median(d);
}

}  // namespace

RadarEngine::RadarEngine(const RadarConfig& radar, const FilterConfig& filter, const BiasConfig& bias)
    : radar_(radar),
      filter_cfg_(filter),
      bias_cfg_(bias),
      frame_(radar.site),
      tracker_(tracker_config(radar, filter)),
      associator_(frame_, associator_config(radar, filter)),
      track_noise_(track_noise_config(radar, bias)),
      prior_(prior_of(radar)),
      adsb_monitor_(bias.integrity) {
  reg_cfg_.min_pairs = bias_cfg_.min_pairs;
  auto none = std::make_shared<BiasSnapshot>();
  none->estimate.sensor = radar.id;
  none->noise = radar.nominal;
  bias_.store(std::move(none));
}

MeasurementNoise RadarEngine::noise_for(const RadarPlot& p, const MeasurementNoise& learnt) const {
  MeasurementNoise n = learnt;
  switch (p.elevation_source) {
    case ElevationSource::kMeasured: break;
    case ElevationSource::kFromModeC: {
      // a height from Mode C: pressure vs geometric altitude (QNH, temperature) dominate, a few
      // hundred metres; as an angle at this range
      const double r = std::max(1000.0, p.polar.range_m);
      n.elevation_sigma_deg = std::max(n.elevation_sigma_deg, units::rad2deg(kModeCHeightSigmaM / r));
      break;
    }
    case ElevationSource::kNone: n.elevation_sigma_deg = kUnknownElevationSigmaDeg; break;
  }
  return n;
}

PlotOutcome RadarEngine::on_plot(const RadarPlot& p, FilteredTrack& out, Reject& reject) {
  const std::shared_ptr<const BiasSnapshot> snap = bias_.load(std::memory_order_acquire);
  const Corrected c = correct(snap->estimate.bias, p.time, p.polar);
  if (p.time > latest_time_.load(std::memory_order_relaxed)) latest_time_.store(p.time, std::memory_order_relaxed);

  const TrackUpdate u = tracker_.on_plot(p, Measurement{c.time, c.polar, noise_for(p, snap->noise)});
  tracker_.drain_deleted([this](TrackNumber n) { ended_.push_back(n); });
  tracker_.drain_identity_doubts([this](TrackNumber n, Time t) {
    std::lock_guard lk(inbox_mu_);
    if (inbox_doubts_.size() < bias_cfg_.max_window_plots) inbox_doubts_.emplace_back(n, t);
    else inbox_dropped_.fetch_add(1, std::memory_order_relaxed);
  });
  track_count_.store(tracker_.confirmed_count(), std::memory_order_relaxed);
  if ((++stats_tick_ & 63u) == 0) {  // the status reads a snapshot, refreshed every 64 plots
    std::lock_guard lk(stats_mu_);
    tracker_stats_ = tracker_.stats();
  }
  reject = Reject::kNone;
  if (u.outcome == TrackOutcome::kOutOfOrder) {
    reject = Reject::kOutOfOrder;
    return PlotOutcome::kRefused;
  }
  if (!u.publish()) return PlotOutcome::kHeld;
  const Track& tr = *u.track;
  const TrackFilter& f = tr.filter;

  out.sensor = radar_.id;
  out.track_number = tr.number;
  out.number_owner = tr.owner;
  out.time = c.time;
  out.enu_m = f.position();
  out.vel_enu_mps = f.velocity();
  out.cov = f.covariance();
  out.position = frame_.enu_to_geodetic(out.enu_m);
  out.polar = enu_to_polar(out.enu_m);
  out.has_address = tr.has_address;
  out.address = tr.address;
  const auto a = snap->associations.find(tr.number);
  out.associated = a != snap->associations.end();
  if (out.associated) {
    // an association older than a doubt on the track's identity (a crossing) is not published:
    // the worker ends it and the track earns a new one on its own plots
    const auto since = snap->associated_since.find(tr.number);
    if (since != snap->associated_since.end() && tr.identity_doubt >= since->second) out.associated = false;
  }
  out.icao24 = out.associated ? a->second : 0;
  out.bias_version = snap->estimate.version;

  // the worker associates published tracks by their output number (stable through renumbering)
  bool kept;
  {
    std::lock_guard lk(inbox_mu_);
    kept = inbox_plots_.size() < bias_cfg_.max_window_plots;
    if (kept) {
      inbox_plots_.push_back(p);
      inbox_plots_.back().has_track_number = true;
      inbox_plots_.back().track_number = tr.number;
    }
  }
  if (!kept) inbox_dropped_.fetch_add(1, std::memory_order_relaxed);
  new_plots_.fetch_add(1, std::memory_order_relaxed);
  return PlotOutcome::kPublished;
}

void RadarEngine::on_adsb(const AdsbReport& a) {
  bool kept;
  {
    std::lock_guard lk(inbox_mu_);
    kept = inbox_adsb_.size() < 20 * bias_cfg_.max_window_plots;
    if (kept) inbox_adsb_.push_back(a);
  }
  if (!kept) inbox_dropped_.fetch_add(1, std::memory_order_relaxed);
  if (a.time > latest_adsb_.load(std::memory_order_relaxed)) latest_adsb_.store(a.time, std::memory_order_relaxed);
}

void RadarEngine::count(const std::vector<AssociationEvent>& events) {
  for (const auto& e : events) {
    if (e.kind == AssociationEventKind::kStarted) assoc_started_.fetch_add(1, std::memory_order_relaxed);
    else assoc_ended_[static_cast<std::size_t>(e.reason)].fetch_add(1, std::memory_order_relaxed);
  }
}

void RadarEngine::drain_inbox() {
  // double buffers: the hot path gets back cleared vectors with their capacity, so that appending
  // to the inbox does not allocate once the rate is steady
  std::vector<RadarPlot>& plots = drained_plots_;
  std::vector<AdsbReport>& adsb = drained_adsb_;
  std::vector<std::pair<TrackNumber, Time>>& doubts = drained_doubts_;
  plots.clear();
  adsb.clear();
  doubts.clear();
  {
    std::lock_guard lk(inbox_mu_);
    plots.swap(inbox_plots_);
    adsb.swap(inbox_adsb_);
    doubts.swap(inbox_doubts_);
  }
  for (const auto& [n, t] : doubts) associator_.identity_reset(n, t);
  // Replay the inbox in time order, as the samples would arrive live: ADS-B up to each batch's
  // time, plots in batches of one second of radar time (the associator keeps only a few scans
  // of gate points, so ADS-B must not run far ahead of the plots).
  std::stable_sort(plots.begin(), plots.end(), [](const RadarPlot& x, const RadarPlot& y) { return x.time < y.time; });
  std::stable_sort(adsb.begin(), adsb.end(), [](const AdsbReport& x, const AdsbReport& y) { return x.time < y.time; });
  // the plots of confirmed tracks (each carries its output number) feed the track-noise
  // estimator: raw plots, the bias cancels in the third differences
  for (const RadarPlot& p : plots)
    track_noise_.add(p.track_number, {p.time, p.polar, p.elevation_source == ElevationSource::kMeasured});
  if (!plots.empty()) track_noise_.prune(plots.back().time, filter_cfg_.track_timeout_s);
  std::size_t ia = 0;
  for (std::size_t ip = 0; ip < plots.size();) {
    const Time batch_end = plots[ip].time + 1.0;
    std::size_t jp = ip;
    while (jp < plots.size() && plots[jp].time < batch_end) ++jp;
    while (ia < adsb.size() && adsb[ia].time <= batch_end) {
      if (bias_cfg_.integrity.enabled) adsb_monitor_.add(adsb[ia]);
      associator_.add_adsb(adsb[ia++]);
    }
    count(associator_.add_scan(std::span<const RadarPlot>(plots.data() + ip, jp - ip)));
    ip = jp;
  }
  while (ia < adsb.size()) {
    if (bias_cfg_.integrity.enabled) adsb_monitor_.add(adsb[ia]);
    associator_.add_adsb(adsb[ia++]);
  }
  if (!adsb.empty()) adsb_monitor_.prune(adsb.back().time - bias_cfg_.window_s);
  count(associator_.add_scan({}));
  for (auto& mp : associator_.take_matched_pairs()) pairs_.push_back(std::move(mp));
  address_disagreements_.store(associator_.stats().address_disagreements, std::memory_order_relaxed);
  address_out_of_gate_.store(associator_.stats().address_out_of_gate, std::memory_order_relaxed);
  if (!pairs_.empty()) {
    const Time newest = pairs_.back().time;
    while (!pairs_.empty() && (pairs_.size() > bias_cfg_.max_window_plots || pairs_.front().time < newest - bias_cfg_.window_s))
      pairs_.pop_front();
  }
}

namespace {
void fill_polar(const PolarFit& f, BiasEstimate& e) {
  e.bias.polar = f.bias;
  for (int k = 0; k < kPolarParams; ++k) {
    const auto i = static_cast<std::size_t>(k);
    e.polar_sigma[i] = std::sqrt(std::max(0.0, f.covariance(k, k)));
    e.polar_sqrt_crlb[i] = std::sqrt(std::max(0.0, f.crlb(k, k)));
    e.polar_held[i] = f.held[i];
  }
}
void fill_rigid(const RigidMatrix& cov, const RigidMatrix& crlb, BiasEstimate& e) {
  if (cov.allFinite()) e.rigid_cov = cov;
  for (int k = 0; k < 6; ++k) e.rigid_sqrt_crlb[static_cast<std::size_t>(k)] = std::sqrt(std::max(0.0, crlb(k, k)));
}
}  // namespace

// Combining the two estimates. Both measure the radar's random error, with different flaws:
//   * the ADS-B pairs' (MAD of corrected radar − synced ADS-B) cancels the aircraft's motion
//     exactly, but needs ADS-B and a bias, and holds the ADS-B error and the residual of the bias
//     correction (a few metres here);
//   * the tracks' (third differences, errormodel/track_noise.hpp) needs neither, and is there
//     within two minutes of confirmed tracks, but takes the part of the aircraft's motion that is
//     not a quadratic over four scans for noise: measured on the simulator's interpolated
//     trajectories, range +16-21 % on primary-polar (6 s scans), +4 % range and +11 % angles on
//     paper-s2, against the pairs' and the truth.
// So: with at least kPairsPreferred × min_pairs pairs the pairs' estimate alone; with fewer, the
// per-axis variances averaged with weights by sample count (each is a robust sigma, whose
// variance goes as 1 / independent samples; the track samples count n / 2.31 for their overlap);
// without either, `previous` (the nominal accuracy, or the noise restored or learnt earlier).
NoiseChoice RadarEngine::choose_noise(const Bias* bias, const std::vector<MatchedPair>& pairs,
                                      const MeasurementNoise& previous) const {
  NoiseChoice c;
  c.track = track_noise_.estimate();
  const bool have_pairs = bias != nullptr && pairs.size() >= bias_cfg_.min_pairs;
  const bool pairs_only = have_pairs && pairs.size() >= kPairsPreferred * bias_cfg_.min_pairs;
  if (have_pairs) {
    c.pairs = noise_of(*bias, pairs);
    c.pair_samples = pairs.size();
  }
  auto combine = [&](const AxisNoise& t, double p, double prev, double floor, char& src) {
    const double np = have_pairs ? static_cast<double>(c.pair_samples) : 0.0;
    const double nt = t.valid && !pairs_only ? t.effective_samples() : 0.0;
    if (np + nt <= 0.0) {
      src = 'n';
      return prev;
    }
    src = np > 0.0 && nt > 0.0 ? 'c' : np > 0.0 ? 'p' : 't';
    const double ts = std::max(floor, t.sigma);
    return std::sqrt((np * p * p + nt * ts * ts) / (np + nt));
  };
  c.noise.range_sigma_m = combine(c.track.range, c.pairs.range_sigma_m, previous.range_sigma_m, 1.0, c.source[0]);
  c.noise.azimuth_sigma_deg =
      combine(c.track.azimuth, c.pairs.azimuth_sigma_deg, previous.azimuth_sigma_deg, 1e-4, c.source[1]);
  c.noise.elevation_sigma_deg =
      combine(c.track.elevation, c.pairs.elevation_sigma_deg, previous.elevation_sigma_deg, 1e-4, c.source[2]);
  return c;
}

bool RadarEngine::estimate(const std::vector<MatchedPair>& pairs, const Prior& prior, WorkerResult& r) {
  BiasEstimate& e = r.estimate;
  e.sensor = radar_.id;
  e.computed = pairs.back().time;
  e.valid_from = pairs.front().time;
  e.valid_to = pairs.back().time;
  e.points_used = static_cast<std::uint32_t>(pairs.size());
  e.tracks_used = static_cast<std::uint32_t>(count_tracks(pairs));
  switch (bias_cfg_.method) {
    case BiasMethod::kAuto: {
      r.report = estimate_bias(pairs, reg_cfg_, prior);
      const BiasReport& rep = r.report;
      if (!rep.valid) {
        r.reason = "estimator found no valid bias";
        return false;
      }
      e.method = rep.chosen == BiasModel::kRigid ? "auto:rigid" : rep.chosen == BiasModel::kPolar ? "auto:polar" : "auto:none";
      e.bias = rep.bias;
      e.bias.rigid = rep.rigid.bias;  // both models' parameters are reported, whatever the choice
      fill_polar(rep.polar, e);
      fill_rigid(rep.rigid.covariance, rep.rigid.crlb, e);
      e.points_used = static_cast<std::uint32_t>(rep.pairs_used);
      e.tracks_used = static_cast<std::uint32_t>(rep.tracks_used);
      break;
    }
    case BiasMethod::kRigid: {
      const RigidFit f = fit_rigid_bias(pairs, reg_cfg_.rigid, prior);
      if (!f.valid) {
        r.reason = "rigid estimator found no valid bias";
        return false;
      }
      e.method = "rigid:ransac-icp-ga";
      e.bias.model = BiasModel::kRigid;
      e.bias.rigid = f.bias;
      fill_rigid(f.covariance, f.crlb, e);
      break;
    }
    case BiasMethod::kPolar: {
      const PolarFit f = estimate_polar_bias(pairs, prior, reg_cfg_.polar);
      if (!f.valid) {
        r.reason = "polar estimator found no valid bias";
        return false;
      }
      e.method = "polar:ml";
      e.bias.model = BiasModel::kPolar;
      fill_polar(f, e);
      break;
    }
    case BiasMethod::kMl: {
      const MlRegistration m = ml_register_polar(pairs);
      e.method = "ml[6]";
      e.bias = m.bias;
      break;
    }
    case BiasMethod::kKalmanH: {
      const KalmanHResult k = kalman_h_register(pairs, prior);
      e.method = "kalman-h[7]";
      e.bias.model = BiasModel::kRigid;
      e.bias.rigid = k.bias;
      e.rigid_cov = k.covariance;
      break;
    }
    case BiasMethod::kFixed:
    case BiasMethod::kNone:
      return false;
  }
  const ResidualStats before = residual_stats(pairs, Bias{}), after = residual_stats(pairs, e.bias);
  e.residual_before_m = before.enu_rms_m;
  e.residual_after_m = after.enu_rms_m;
  return true;
}

std::vector<MatchedPair> RadarEngine::screen(const std::vector<MatchedPair>& pairs, const Bias* reference,
                                             const MeasurementNoise& noise, std::vector<FlightExclusion>& out) const {
  if (!bias_cfg_.integrity.enabled || pairs.empty()) return pairs;
  const Time since = pairs.front().time;
  std::unordered_map<Icao24, IntegrityReason> verdict;
  std::unordered_map<Icao24, std::size_t> count;
  for (const auto& p : pairs) {
    ++count[p.icao24];
    if (!verdict.contains(p.icao24)) verdict[p.icao24] = adsb_monitor_.flagged_since(p.icao24, since);
  }
  // flights already excluded (by an earlier pass) stay out
  for (const auto& e : out) verdict[e.icao24] = e.reason;
  std::vector<MatchedPair> kept;
  kept.reserve(pairs.size());
  for (const auto& p : pairs)
    if (verdict[p.icao24] == IntegrityReason::kNone) kept.push_back(p);
  for (const auto& [icao, why] : verdict)
    if (why != IntegrityReason::kNone && std::none_of(out.begin(), out.end(), [&](const auto& e) { return e.icao24 == icao; }))
      out.push_back({icao, why, count[icao]});
  if (reference != nullptr) {
    const ResidualScale scale{noise.range_sigma_m, noise.azimuth_sigma_deg, noise.elevation_sigma_deg};
    const ConsistencyReport rep = flight_consistency(kept, *reference, scale, bias_cfg_.integrity);
    std::unordered_map<Icao24, bool> drop;
    for (const auto& f : rep.flights)
      if (f.reason != IntegrityReason::kNone) {
        drop[f.icao24] = true;
        out.push_back({f.icao24, f.reason, f.pairs});
      }
    if (!drop.empty()) std::erase_if(kept, [&](const MatchedPair& p) { return drop.contains(p.icao24); });
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.icao24 < y.icao24; });
  return kept;
}

void RadarEngine::count_exclusions(const std::vector<FlightExclusion>& excluded, std::size_t pairs_excluded) {
  std::unordered_map<Icao24, IntegrityReason> now;
  for (const auto& e : excluded) {
    now[e.icao24] = e.reason;
    const auto before = excluded_before_.find(e.icao24);
    if (before == excluded_before_.end() || before->second != e.reason)
      integrity_excluded_[static_cast<std::size_t>(e.reason)].fetch_add(1, std::memory_order_relaxed);
  }
  excluded_before_ = std::move(now);
  integrity_flights_now_.store(excluded.size(), std::memory_order_relaxed);
  integrity_pairs_now_.store(pairs_excluded, std::memory_order_relaxed);
}

WorkerResult RadarEngine::recompute_bias() {
  WorkerResult r;
  recompute(r);
  count_exclusions(r.excluded, r.pairs_excluded);
  return r;
}

void RadarEngine::recompute(WorkerResult& r) {
  new_plots_.store(0, std::memory_order_relaxed);
  drain_inbox();
  auto snap = std::make_shared<BiasSnapshot>();
  for (const auto& st : associator_.states()) {
    if (!st.associated) continue;
    snap->associations[st.track] = st.icao24;
    snap->tmp[st.track] = st.tmp;
    snap->associated_since[st.track] = st.associated_since;
  }
  const auto current = bias();
  const Bias* current_bias = current->estimate.version != 0 ? &current->estimate.bias : nullptr;
  const std::vector<MatchedPair> window(pairs_.begin(), pairs_.end());
  {
    std::unordered_map<Icao24, std::uint32_t> n;
    for (const auto& p : window) ++n[p.icao24];
    r.window_flights.assign(n.begin(), n.end());
    std::sort(r.window_flights.begin(), r.window_flights.end());
  }
  // ADS-B integrity: flights whose reports fail the checks, and (with a bias) flights whose
  // residuals are inconsistent with the others', leave the window; the noise they are judged
  // by: the ADS-B pairs' robust (MAD) noise with the current bias over the whole window (cheap:
  // no track-noise estimate; without a bias the screen needs none)
  const MeasurementNoise screen_noise = current_bias != nullptr && !window.empty() ? noise_of(*current_bias, window) : current->noise;
  std::vector<MatchedPair> pairs = screen(window, current_bias, screen_noise, r.excluded);
  const std::size_t tracks = count_tracks(pairs);
  r.pairs = pairs.size();
  r.pairs_excluded = window.size() - pairs.size();
  // the current bias stays; the noise is re-chosen at every run (the tracks' estimate needs no bias)
  auto keep_current = [&] {
    auto keep = std::make_shared<BiasSnapshot>(*current);
    keep->associations = snap->associations;
    keep->tmp = snap->tmp;
    keep->associated_since = snap->associated_since;
    r.noise = choose_noise(current->estimate.version != 0 ? &current->estimate.bias : nullptr, pairs, current->noise);
    keep->noise = r.noise.noise;
    install(keep);
  };
  if (pairs.size() < bias_cfg_.min_pairs || tracks < bias_cfg_.min_tracks) {
    r.reason = "not enough associated data (" + std::to_string(pairs.size()) + " pairs, " + std::to_string(tracks) +
               " tracks)";
    keep_current();  // the association state stays visible even without a new bias
    return;
  }
  if (bias_cfg_.method == BiasMethod::kNone) {
    r.reason = "bias estimation disabled (bias.method = none)";
    keep_current();
    return;
  }
  if (bias_cfg_.method == BiasMethod::kFixed) {
    // the installed bias stays; only the noise level is learnt from the data
    auto keep = std::make_shared<BiasSnapshot>(*current);
    keep->associations = snap->associations;
    keep->tmp = snap->tmp;
    keep->associated_since = snap->associated_since;
    r.noise = choose_noise(&current->estimate.bias, pairs, current->noise);
    keep->noise = r.noise.noise;
    install(keep);
    r.reason = "bias fixed (bias.method = fixed)";
    return;
  }
  r.attempted = true;
  // The estimators weigh and gate the pairs by the plots' random error: the noise learnt so far
  // (tracks and the current bias's pairs; the nominal accuracy only until either has enough
  // samples), so that a wrong nominal accuracy does not steer the bias either.
  Prior prior = prior_;
  MeasurementNoise prior_noise;
  {
    const MeasurementNoise n = choose_noise(current_bias, pairs, current->noise).noise;
    prior_noise = n;
    prior.range_sigma_m = n.range_sigma_m;
    prior.azimuth_sigma_deg = n.azimuth_sigma_deg;
    prior.elevation_sigma_deg = n.elevation_sigma_deg;
  }
  if (!estimate(pairs, prior, r)) {
    keep_current();
    return;
  }
  if (current_bias == nullptr && bias_cfg_.integrity.enabled) {
    // no bias yet to judge the flights by: judge them by this first candidate, and estimate
    // again without the flights it finds inconsistent
    const std::size_t before = r.excluded.size();
    std::vector<MatchedPair> kept = screen(pairs, &r.estimate.bias, prior_noise, r.excluded);
    if (r.excluded.size() > before && kept.size() >= bias_cfg_.min_pairs && count_tracks(kept) >= bias_cfg_.min_tracks) {
      pairs = std::move(kept);
      r.pairs = pairs.size();
      r.pairs_excluded = window.size() - pairs.size();
      WorkerResult again;
      if (!estimate(pairs, prior, again)) {
        r.reason = again.reason;
        keep_current();
        return;
      }
      r.estimate = again.estimate;
      r.report = std::move(again.report);
    } else {
      r.excluded.resize(before);
    }
  }
  BiasEstimate& e = r.estimate;
  for (const auto& x : r.excluded)
    e.excluded_flights.push_back({x.icao24, enum_name(kIntegrityReasonNames, x.reason), static_cast<std::uint32_t>(x.pairs)});

  r.noise = choose_noise(&e.bias, pairs, current->noise);
  snap->noise = r.noise.noise;

  // Guard: the candidate replaces the current bias only when it explains the most recent data
  // (the newest quarter of the window) better, by the median 3-D residual.
  const std::span<const MatchedPair> recent(pairs.data() + pairs.size() * 3 / 4, pairs.size() - pairs.size() * 3 / 4);
  r.candidate_residual_m = median_residual(e.bias, recent);
  r.current_residual_m = median_residual(current->estimate.bias, recent);
  if (current->estimate.version != 0 && r.candidate_residual_m >= r.current_residual_m) {
    r.reason = "guard: candidate median residual " + std::to_string(r.candidate_residual_m) +
               " m is not below the current " + std::to_string(r.current_residual_m) + " m";
    keep_current();
    return;
  }
  e.version = std::max(next_version_, current->estimate.version + 1);
  next_version_ = e.version + 1;
  snap->estimate = e;
  install(snap);
  r.accepted = true;
  return;
}

}  // namespace radreg
