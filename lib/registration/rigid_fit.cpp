#include "registration/rigid_fit.hpp"

#include "geo/so3.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace radreg {

RigidTransform kabsch(std::span<const Vec3> from, std::span<const Vec3> to) {
  const std::size_t n = std::min(from.size(), to.size());
  RigidTransform out;
  if (n == 0) return out;
  Vec3 cf = Vec3::Zero(), ct = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    cf += from[i];
    ct += to[i];
  }
  cf /= static_cast<double>(n);
  ct /= static_cast<double>(n);
  Mat3 h = Mat3::Zero();  // Σ (from − cf)(to − ct)ᵀ
  for (std::size_t i = 0; i < n; ++i) h.noalias() += (from[i] - cf) * (to[i] - ct).transpose();
  const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 u = svd.matrixU(), v = svd.matrixV();
  Mat3 d = Mat3::Identity();
  if ((v * u.transpose()).determinant() < 0.0) d(2, 2) = -1.0;  // exclude reflections
  out.rotation = v * d * u.transpose();
  out.translation_m = ct - out.rotation * cf;
  return out;
}

RigidTransform refine_rigid(std::span<const Vec3> from, std::span<const Vec3> to,
                            const RigidTransform& init, double lambda, int steps,
                            std::span<const double> weights) {
  const std::size_t n = std::min(from.size(), to.size());
  RigidTransform cur = init;
  if (n == 0) return cur;
  const bool weighted = weights.size() >= n;
  for (int s = 0; s < steps; ++s) {
    // Current images q_i = R·from_i + t and their weighted centroid c.
    double wsum = 0.0;
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weighted ? weights[i] : 1.0;
      c += w * cur.apply(from[i]);
      wsum += w;
    }
    if (wsum <= 0.0) return cur;
    c /= wsum;
    // Model: to ≈ exp(δω)(q − c) + c + δt'. Linearised, with d = q − c and e = to − q:
    //   e ≈ δω × d + δt'. Normal equations are block-diagonal because Σ w d = 0:
    //   (Σ w (|d|² I − d dᵀ) + λ I) δω = Σ w d × e − λ ω₀,   δt' = Σ w e / Σ w.
    Mat3 h = Mat3::Zero();
    Vec3 g = Vec3::Zero(), esum = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weighted ? weights[i] : 1.0;
      const Vec3 q = cur.apply(from[i]);
      const Vec3 d = q - c, e = to[i] - q;
      h.noalias() += w * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
      g += w * d.cross(e);
      esum += w * e;
    }
    const Vec3 omega0 = so3::log(cur.rotation);
    h.diagonal().array() += lambda;
    g -= lambda * omega0;
    // Tiny diagonal loading keeps a rank-deficient (collinear, λ = 0) problem solvable: the
    // unobservable rotation then stays where it is.
    h.diagonal().array() += 1e-12 * (h.trace() + 1.0);
    const Vec3 domega = h.ldlt().solve(g);
    const Vec3 dt = esum / wsum;
    const Mat3 dr = so3::exp(domega);
    cur.rotation = dr * cur.rotation;
    cur.translation_m = dr * (cur.translation_m - c) + c + dt;
  }
  return cur;
}

}  // namespace radreg
