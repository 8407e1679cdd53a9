#include "registration/icp.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace radreg {
namespace {

// nanoflann dataset adaptor over a span of ENU points.
struct CloudAdaptor {
  std::span<const Vec3> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t idx, std::size_t dim) const { return pts[idx][static_cast<Eigen::Index>(dim)]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox& /*bb*/) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, CloudAdaptor, double, std::uint32_t>, CloudAdaptor, 3,
    std::uint32_t>;

}  // namespace

IcpResult icp_align(std::span<const Vec3> source, std::span<const Vec3> target,
                    const RigidTransform& init, const IcpConfig& cfg) {
  IcpResult res;
  res.transform = init;
  if (source.empty() || target.empty()) return res;
  const bool by_time = cfg.correspondence == IcpCorrespondence::kTime;
  const std::size_t n_src = by_time ? std::min(source.size(), target.size()) : source.size();

  std::vector<std::size_t> sub;
  const std::size_t m =
      (cfg.max_source_points == 0 || cfg.max_source_points >= n_src) ? n_src : cfg.max_source_points;
  sub.reserve(m);
  for (std::size_t k = 0; k < m; ++k) sub.push_back(k * n_src / m);

  CloudAdaptor adaptor{target};
  std::optional<KdTree> tree;
  if (!by_time) tree.emplace(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(8));

  std::vector<std::uint32_t> match(m);
  std::vector<double> d2(m), d2sorted(m);
  std::vector<Vec3> from, to;
  from.reserve(m);
  to.reserve(m);
  const double max_d2 = cfg.max_distance_m > 0.0 ? cfg.max_distance_m * cfg.max_distance_m
                                                  : std::numeric_limits<double>::infinity();
  RigidTransform cur = init;
  double keep_d2 = 0.0;

  auto correspond = [&](const RigidTransform& t) {
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 q = t.apply(source[sub[k]]);
      if (by_time) {
        match[k] = static_cast<std::uint32_t>(sub[k]);
        d2[k] = (target[sub[k]] - q).squaredNorm();
      } else {
        std::uint32_t idx = 0;
        double dist2 = 0.0;
        tree->knnSearch(q.data(), 1, &idx, &dist2);
        match[k] = idx;
        d2[k] = dist2;
      }
    }
    // Trim: keep the closest trim_share (at least 3 correspondences).
    d2sorted = d2;
    const auto keep = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::ceil(cfg.trim_share * static_cast<double>(m))),
        std::min<std::size_t>(3, m), m);
    std::nth_element(d2sorted.begin(), d2sorted.begin() + static_cast<std::ptrdiff_t>(keep - 1),
                     d2sorted.end());
    keep_d2 = std::min(d2sorted[keep - 1], max_d2);
    from.clear();
    to.clear();
    for (std::size_t k = 0; k < m; ++k) {
      if (d2[k] <= keep_d2) {
        from.push_back(source[sub[k]]);
        to.push_back(target[match[k]]);
      }
    }
  };

  for (int it = 0; it < cfg.max_iterations; ++it) {
    correspond(cur);
    res.iterations = it + 1;
    if (from.empty()) break;
    const RigidTransform next = refine_rigid(from, to, cur, cfg.rotation_prior_weight_m2, 1);
    double moved = 0.0;
    for (const Vec3& s : from) moved = std::max(moved, (next.apply(s) - cur.apply(s)).norm());
    cur = next;
    if (moved < cfg.tolerance_m) {
      res.converged = true;
      break;
    }
  }
  correspond(cur);
  double ss = 0.0;
  for (std::size_t k = 0; k < from.size(); ++k) ss += (to[k] - cur.apply(from[k])).squaredNorm();
  res.transform = cur;
  res.correspondences = from.size();
  res.rms_m = from.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(from.size()));
  return res;
}

}  // namespace radreg
