// RANSAC coarse alignment and k-d-tree ICP (paper §2.1 steps 2–3).
#include <gtest/gtest.h>

#include <vector>

#include "registration/icp.hpp"
#include "registration/ransac.hpp"
#include "registration/track_clouds.hpp"
#include "synthetic.hpp"

using namespace radreg;

namespace {

struct Clouds {
  synth::Data data;
  std::vector<Vec3> radar, adsb;
};

// Turning tracks around the site with the paper's rigid bias, σ = 50 m per axis.
Clouds make_clouds(std::size_t tracks, std::uint64_t seed) {
  synth::Config c;
  c.tracks = tracks;
  c.points = 150;
  c.seed = seed;
  c.turning_share = 1.0;
  c.rigid = synth::paper_rigid(seed);
  c.cartesian_sigma_m = Vec3(50, 50, 50);
  Clouds out{synth::make(c), {}, {}};
  for (const MatchedPair& p : out.data.pairs) {
    out.radar.push_back(polar_to_enu(p.radar));
    out.adsb.push_back(p.adsb_enu_m);
  }
  return out;
}

// Error of an alignment (radar → ADS-B) against the planted bias: rotation angle (deg) and the
// largest displacement over the pairs (m).
std::pair<double, double> error(const RigidTransform& align, const synth::Data& d) {
  const RigidBias b = to_bias(align.inverse());
  return {so3::distance_deg(b.rotation, d.truth.rigid.rotation),
          synth::max_displacement_m(b, d.truth.rigid, d.pairs)};
}

}  // namespace

// Tolerances: the planted transform is 0.3° about a random axis with a [200, 200, 400] m offset
// (≈ 1.2 km displacement at 200 km); 12 tracks × 150 plots with σ = 50 m determine it to a few
// thousandths of a degree, so 0.02° and 50 m are ~5× the observed error.
TEST(Icp, RecoversPlantedTransformFromBadStartWithRansacInit) {
  const Clouds c = make_clouds(12, 5);
  // A bad start: 8° and 50 km off. ICP from there alone lands in a wrong local optimum ...
  const RigidTransform bad{so3::exp(Vec3(0.3, 0.2, 1.0).normalized() * 8.0 * synth::kDeg),
                           Vec3(50e3, -50e3, 0.0)};
  IcpConfig ic;
  ic.max_iterations = 50;
  const IcpResult alone = icp_align(c.radar, c.adsb, bad, ic);
  EXPECT_GT(error(alone.transform, c.data).first, 1.0);
  // ... while RANSAC's consensus (which needs no start) initialises ICP near the optimum.
  Rng rng(1);
  RansacConfig rc;
  rc.inlier_distance_m = 300.0;
  const RansacResult r = ransac_align(c.radar, c.adsb, rc, rng);
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.inlier_share, 0.95);
  const IcpResult icp = icp_align(c.radar, c.adsb, r.transform, ic);
  EXPECT_TRUE(icp.converged);
  EXPECT_LE(icp.iterations, 5);
  const auto [rot_err, disp_err] = error(icp.transform, c.data);
  EXPECT_LT(rot_err, 0.02);
  EXPECT_LT(disp_err, 50.0);
  // The identity start was itself bad (≫ the tolerance).
  EXPECT_GT(error(RigidTransform{}, c.data).second, 400.0);
  // RMS of the kept nearest-neighbour correspondences ≈ the noise (√3 · 50 m), not the bias.
  EXPECT_LT(icp.rms_m, 120.0);
}

TEST(Icp, TimeCorrespondencesAgreeWithNearestNeighbours) {
  const Clouds c = make_clouds(12, 6);
  Rng rng(2);
  RansacConfig rc;
  rc.inlier_distance_m = 300.0;
  const RansacResult r = ransac_align(c.radar, c.adsb, rc, rng);
  IcpConfig nn, tm;
  tm.correspondence = IcpCorrespondence::kTime;
  const IcpResult a = icp_align(c.radar, c.adsb, r.transform, nn);
  const IcpResult b = icp_align(c.radar, c.adsb, r.transform, tm);
  EXPECT_LT(error(a.transform, c.data).second, 50.0);
  EXPECT_LT(error(b.transform, c.data).second, 50.0);
  EXPECT_LT(so3::distance_deg(a.transform.rotation, b.transform.rotation), 0.02);
}

TEST(Icp, PerTrackCoarseBiasOfATurningTrack) {
  // One turning track: the paper's coarse bias function of one track pair. Its rotation is
  // determined by the track's own extent only (tens of km): 0.25° and 120 m over the track.
  const Clouds c = make_clouds(6, 7);
  const auto clouds = group_by_track(c.data.pairs, 10);
  ASSERT_EQ(clouds.size(), 6u);
  for (const TrackCloud& t : clouds) {
    Rng rng(t.track_number);
    RansacConfig rc;
    rc.inlier_distance_m = 300.0;
    const RansacResult r = ransac_align(t.radar_enu_m, t.adsb_enu_m, rc, rng);
    EXPECT_FALSE(r.translation_only);
    const IcpResult icp = icp_align(t.radar_enu_m, t.adsb_enu_m, r.transform, IcpConfig{});
    std::vector<MatchedPair> own;
    for (std::size_t i : t.pair_index) own.push_back(c.data.pairs[i]);
    const RigidBias b = to_bias(icp.transform.inverse());
    EXPECT_LT(so3::distance_deg(b.rotation, c.data.truth.rigid.rotation), 0.25);
    EXPECT_LT(synth::max_displacement_m(b, c.data.truth.rigid, own), 120.0);
  }
}

TEST(Ransac, RejectsOutliers) {
  Clouds c = make_clouds(8, 8);
  // 30 % of the radar points displaced by 3–8 km (misassociated plots).
  Rng rng(9);
  std::size_t outliers = 0;
  for (std::size_t i = 0; i < c.radar.size(); ++i) {
    if (i % 10 < 3) {
      const Vec3 dir = Vec3(rng.normal(), rng.normal(), 0.2 * rng.normal()).normalized();
      c.radar[i] += dir * rng.uniform(3000.0, 8000.0);
      ++outliers;
    }
  }
  RansacConfig rc;
  rc.inlier_distance_m = 300.0;
  const RansacResult r = ransac_align(c.radar, c.adsb, rc, rng);
  EXPECT_TRUE(r.success);
  const double clean_share = 1.0 - static_cast<double>(outliers) / static_cast<double>(c.radar.size());
  EXPECT_NEAR(r.inlier_share, clean_share, 0.03);
  const auto [rot_err, disp_err] = error(r.transform, c.data);
  EXPECT_LT(rot_err, 0.05);
  EXPECT_LT(disp_err, 80.0);
  // A plain least-squares fit on everything is pulled far off by the outliers.
  EXPECT_GT(error(kabsch(c.radar, c.adsb), c.data).second, 4.0 * disp_err);
}

TEST(Ransac, StraightTrackUsesTranslationOnlyHypotheses) {
  synth::Config cfg;
  cfg.tracks = 1;
  cfg.points = 150;
  cfg.turning_share = 0.0;
  cfg.seed = 10;
  cfg.rigid.translation_m = Vec3(200, 200, 400);  // no rotation: a straight track cannot show one
  const synth::Data d = synth::make(cfg);
  std::vector<Vec3> radar, adsb;
  for (const MatchedPair& p : d.pairs) {
    radar.push_back(polar_to_enu(p.radar));
    adsb.push_back(p.adsb_enu_m);
  }
  Rng rng(3);
  RansacConfig rc;
  rc.inlier_distance_m = 300.0;
  rc.rotation_prior_weight_m2 = 50.0 * 50.0 / std::pow(synth::kDeg, 2);  // 1° prior
  const RansacResult r = ransac_align(radar, adsb, rc, rng);
  EXPECT_TRUE(r.translation_only);
  EXPECT_TRUE(r.success);
  const RigidBias b = to_bias(r.transform.inverse());
  EXPECT_LT(so3::distance_deg(b.rotation, Mat3::Identity()), 0.1);
  EXPECT_LT(synth::max_displacement_m(b, d.truth.rigid, d.pairs), 60.0);
}

TEST(Ransac, FixedSeedSameResult) {
  const Clouds c = make_clouds(4, 11);
  RansacConfig rc;
  rc.inlier_distance_m = 300.0;
  Rng a(42), b(42);
  const RansacResult ra = ransac_align(c.radar, c.adsb, rc, a);
  const RansacResult rb = ransac_align(c.radar, c.adsb, rc, b);
  EXPECT_EQ(ra.hypotheses, rb.hypotheses);
  EXPECT_EQ(ra.inliers, rb.inliers);
  EXPECT_TRUE(ra.transform.rotation == rb.transform.rotation);
  EXPECT_TRUE(ra.transform.translation_m == rb.transform.translation_m);
}
