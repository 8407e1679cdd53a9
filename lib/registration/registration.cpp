#include "registration/registration.hpp"

#include <cstdint>
#include <set>
#include <vector>
#include <utility>

namespace radreg {

BiasReport estimate_bias(std::span<const MatchedPair> pairs, const RegistrationConfig& cfg,
                         const Prior& prior) {
  BiasReport rep;
  rep.pairs_used = pairs.size();
  {
    std::set<std::pair<TrackNumber, Icao24>> keys;
    for (const MatchedPair& p : pairs) keys.insert({p.track_number, p.icao24});
    rep.tracks_used = keys.size();
  }
  std::vector<std::uint32_t> stats_idx;
  const std::size_t ns = (cfg.max_stats_pairs == 0 || cfg.max_stats_pairs >= pairs.size())
                             ? pairs.size() : cfg.max_stats_pairs;
  stats_idx.reserve(ns);
  for (std::size_t k = 0; k < ns; ++k) stats_idx.push_back(static_cast<std::uint32_t>(k * pairs.size() / ns));
  const PairSubset stats_pairs(pairs, stats_idx);
  rep.before = residual_stats(stats_pairs, Bias{});
  if (pairs.size() < cfg.min_pairs) {
    rep.after = rep.before;
    return rep;
  }

  ModelChoice mc = choose_model(pairs, cfg.choice, cfg.rigid, cfg.polar, prior);
  rep.chosen = mc.chosen;
  rep.scores = mc.scores;
  rep.split_used = mc.split_used;
  rep.train_pairs = mc.train_pairs;
  rep.heldout_pairs = mc.heldout_pairs;
  rep.rigid = std::move(mc.rigid);
  rep.polar = std::move(mc.polar);

  if (cfg.refit_on_all && rep.chosen == BiasModel::kRigid) {
    // With the ML refit on, refit the training estimate on all pairs (the GA's choice among the
    // training tracks' biases stays); the paper-only pipeline reruns the GA on all candidates.
    RigidFit all = cfg.rigid.refine            ? refit_rigid_bias(pairs, rep.rigid, cfg.rigid)
                   : mc.all_candidates.empty() ? fit_rigid_bias(pairs, cfg.rigid, prior)
                                               : fit_rigid_bias(pairs, mc.all_candidates, cfg.rigid, prior);
    if (all.valid) {
      rep.rigid = std::move(all);
      rep.rigid_refit = true;
    }
  } else if (cfg.refit_on_all && rep.chosen == BiasModel::kPolar) {
    PolarEstimatorConfig pc = cfg.polar;
    pc.initial = rep.polar.bias;
    PolarFit all = estimate_polar_bias(pairs, prior, pc);
    if (all.valid) {
      rep.polar = std::move(all);
      rep.polar_refit = true;
    }
  }

  rep.bias.model = rep.chosen;
  if (rep.chosen == BiasModel::kRigid) {
    rep.bias.rigid = rep.rigid.bias;
    rep.covariance = rep.rigid.covariance;
    rep.crlb = rep.rigid.crlb;
  } else if (rep.chosen == BiasModel::kPolar) {
    rep.bias.polar = rep.polar.bias;
    rep.covariance = rep.polar.covariance;
    rep.crlb = rep.polar.crlb;
  }
  rep.after = residual_stats(stats_pairs, rep.bias);
  rep.valid = true;
  return rep;
}

}  // namespace radreg
