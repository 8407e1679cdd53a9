// Rigid transforms in the radar-centred ENU frame and their least-squares fits: the closed-form
// Kabsch/Umeyama solution (used for RANSAC's minimal 3-point samples) and a regularised
// Gauss–Newton step (used inside ICP and for refits on ill-conditioned, e.g. straight-line, clouds).
//
// A `RigidTransform` maps x ↦ R·x + t (metres, ENU). The radar's rigid bias (types/bias.hpp) is the
// transform true ↦ measured; the ICP/RANSAC alignment of a radar cloud onto ADS-B is its inverse.
#pragma once

#include <Eigen/Core>
#include <span>

#include "geo/frames.hpp"
#include "geo/so3.hpp"
#include "types/bias.hpp"

namespace radreg {

/// 6×6 covariance of a rigid bias perturbation (δω rad, δt m): R = exp(δω)·R̂, t = t̂ + δt.
using RigidMatrix = Eigen::Matrix<double, 6, 6>;

struct RigidTransform {
  Mat3 rotation = Mat3::Identity();     ///< proper rotation (det = +1)
  Vec3 translation_m = Vec3::Zero();    ///< metres, ENU

  Vec3 apply(const Vec3& x) const { return rotation * x + translation_m; }
  RigidTransform inverse() const {
    return {rotation.transpose(), -(rotation.transpose() * translation_m)};
  }
  /// (*this ∘ other)(x) = this(other(x)).
  RigidTransform compose(const RigidTransform& other) const {
    return {rotation * other.rotation, rotation * other.translation_m + translation_m};
  }
};

/// The rigid bias as a transform true ↦ measured, and back.
inline RigidTransform to_transform(const RigidBias& b) { return {b.rotation, b.translation_m}; }
inline RigidBias to_bias(const RigidTransform& t) { return {t.rotation, t.translation_m}; }

/// Least-squares rigid fit to ≈ R·from + t over corresponding points (Kabsch/Umeyama without
/// scale, SVD of the 3×3 cross-covariance, reflection excluded). Needs ≥ 3 points; for collinear
/// points the rotation about the line is arbitrary (use `refine_rigid` with a rotation prior).
RigidTransform kabsch(std::span<const Vec3> from, std::span<const Vec3> to);

/// Gauss–Newton refinement of `init` for fixed correspondences, minimising
///   Σ_i w_i |to_i − (R·from_i + t)|² + λ·|log R|²
/// (w_i = 1 when `weights` is empty; λ = `rotation_prior_weight_m2`, in m², = σ_noise²/σ_rot²
/// for a zero-mean rotation prior of σ_rot radians; λ = 0: plain least squares). Each step
/// rotates about the weighted centroid, where rotation and translation decouple, so the step is
/// closed-form; `steps` steps (the problem is nearly linear: 1–2 suffice). Needs ≥ 1 point.
RigidTransform refine_rigid(std::span<const Vec3> from, std::span<const Vec3> to,
                            const RigidTransform& init, double rotation_prior_weight_m2 = 0.0,
                            int steps = 2, std::span<const double> weights = {});

}  // namespace radreg
