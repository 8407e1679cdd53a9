#include "registration/model_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <utility>

#include "registration/residuals.hpp"
#include "errormodel/robust.hpp"
#include "registration/covariance_bound.hpp"
#include "registration/track_clouds.hpp"

namespace radreg {

double holdout_score(const PairSubset& pairs, const Bias& bias, const Prior& prior,
                     double huber_k) {
  if (pairs.empty()) return std::numeric_limits<double>::infinity();
  double s = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const MatchedPair& p = pairs[i];
    const double d = corrected_residual_enu(p, bias).norm() /
                     nominal_axis_sigma_m(prior, p.radar.range_m, p.radar.elevation_deg);
    s += huber_loss(d, huber_k);
  }
  return s / static_cast<double>(pairs.size());
}

ModelChoice choose_model(std::span<const MatchedPair> pairs, const ModelChoiceConfig& cfg,
                         const RigidEstimatorConfig& rcfg, const PolarEstimatorConfig& pcfg,
                         const Prior& prior) {
  ModelChoice out;
  const std::vector<TrackCloud> clouds = group_by_track(pairs, 1);
  std::vector<char> held(pairs.size(), 0);
  const std::size_t k = std::max<std::size_t>(cfg.every_kth, 2);

  bool by_track = cfg.split == HoldoutSplit::kEveryKthTrack && clouds.size() >= 2;
  if (by_track) {
    std::size_t n_held = 0;
    for (std::size_t c = 0; c < clouds.size(); ++c)
      if (c % k == k - 1) n_held += clouds[c].pair_index.size();
    if (clouds.size() < k) {  // too few tracks for every k-th: hold back the last one
      n_held = clouds.back().pair_index.size();
    }
    by_track = n_held >= cfg.min_heldout_pairs && n_held < pairs.size();
  }
  std::set<std::pair<TrackNumber, Icao24>> train_keys;
  if (by_track) {
    out.split_used = HoldoutSplit::kEveryKthTrack;
    for (std::size_t c = 0; c < clouds.size(); ++c) {
      const bool h = clouds.size() < k ? c + 1 == clouds.size() : c % k == k - 1;
      for (std::size_t i : clouds[c].pair_index) held[i] = h ? 1 : 0;
      if (h) {
        ++out.heldout_tracks;
      } else {
        ++out.train_tracks;
        train_keys.insert({clouds[c].track_number, clouds[c].icao24});
      }
    }
  } else {
    out.split_used = HoldoutSplit::kTimeTail;
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
    for (const MatchedPair& p : pairs) {
      t0 = std::min(t0, p.time);
      t1 = std::max(t1, p.time);
    }
    const double cut = t1 - cfg.time_tail_share * (t1 - t0);
    for (std::size_t i = 0; i < pairs.size(); ++i) held[i] = pairs[i].time > cut ? 1 : 0;
  }

  std::vector<std::uint32_t> train_idx, test_idx;
  train_idx.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    (held[i] ? test_idx : train_idx).push_back(static_cast<std::uint32_t>(i));
  const PairSubset train(pairs, train_idx), test(pairs, test_idx);
  out.train_pairs = train.size();
  out.heldout_pairs = test.size();

  std::vector<TrackCandidate> train_cand;
  if (by_track) {
    out.all_candidates = rigid_candidates(clouds, rcfg, prior);
    for (const TrackCandidate& c : out.all_candidates)
      if (train_keys.count({c.track_number, c.icao24})) train_cand.push_back(c);
  } else {
    std::vector<MatchedPair> train_copy;  // grouping needs contiguous pairs (one track: small)
    train_copy.reserve(train.size());
    for (std::size_t i = 0; i < train.size(); ++i) train_copy.push_back(train[i]);
    const std::vector<TrackCloud> tc = group_by_track(train_copy, rcfg.min_track_points);
    train_cand = rigid_candidates(tc, rcfg, prior);
    std::set<std::pair<TrackNumber, Icao24>> keys;
    for (const MatchedPair& p : train_copy) keys.insert({p.track_number, p.icao24});
    out.train_tracks = keys.size();
    std::set<std::pair<TrackNumber, Icao24>> hk;
    for (std::size_t i = 0; i < test.size(); ++i) hk.insert({test[i].track_number, test[i].icao24});
    out.heldout_tracks = hk.size();
  }

  out.rigid = fit_rigid_bias(train, train_cand, rcfg, prior);
  out.polar = estimate_polar_bias(train, prior, pcfg);

  const double inf = std::numeric_limits<double>::infinity();
  Bias none;
  Bias rigid{BiasModel::kRigid, out.rigid.bias, {}};
  Bias polar{BiasModel::kPolar, {}, out.polar.bias};
  out.scores.pairs = test.size();
  out.scores.none = holdout_score(test, none, prior, cfg.huber_k);
  out.scores.rigid = out.rigid.valid ? holdout_score(test, rigid, prior, cfg.huber_k) : inf;
  out.scores.polar = out.polar.valid ? holdout_score(test, polar, prior, cfg.huber_k) : inf;

  out.chosen = BiasModel::kNone;
  double best = cfg.allow_none ? out.scores.none : inf;
  if (out.scores.rigid < best) {
    best = out.scores.rigid;
    out.chosen = BiasModel::kRigid;
  }
  if (out.scores.polar < best) {
    best = out.scores.polar;
    out.chosen = BiasModel::kPolar;
  }
  return out;
}

}  // namespace radreg
