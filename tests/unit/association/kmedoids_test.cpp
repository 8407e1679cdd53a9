#include "association/kmedoids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace radreg;

namespace {

// Three planted 2-D clusters (sigma 1.5, 80 points each) and 24 outliers spread over ±200.
struct Planted {
  Eigen::Matrix2Xd points;
  std::vector<int> truth;  // planted cluster of each point, -1 for outliers
  std::vector<Eigen::Vector2d> centres{{0.0, 0.0}, {30.0, 0.0}, {10.0, 25.0}};
};

Planted planted(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.5);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  Planted p;
  const int per = 80, outliers = 24;
  p.points.resize(2, 3 * per + outliers);
  int c = 0;
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < per; ++i, ++c) {
      p.points.col(c) = p.centres[static_cast<std::size_t>(k)] + Eigen::Vector2d(g(rng), g(rng));
      p.truth.push_back(k);
    }
  }
  for (int i = 0; i < outliers; ++i, ++c) {
    p.points.col(c) = Eigen::Vector2d(u(rng), u(rng));
    p.truth.push_back(-1);
  }
  return p;
}

double cost_of(const Eigen::MatrixXd& pts, const std::vector<std::size_t>& medoids) {
  double total = 0.0;
  for (Eigen::Index i = 0; i < pts.cols(); ++i) {
    double b = 1e300;
    for (auto m : medoids) b = std::min(b, (pts.col(i) - pts.col(static_cast<Eigen::Index>(m))).norm());
    total += b;
  }
  return total;
}

}  // namespace

TEST(KMedoids, RecoversPlantedMedoidsDespiteOutliers) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const Planted p = planted(seed);
    for (KMedoidsInit init : {KMedoidsInit::kBuild, KMedoidsInit::kRandom}) {
      KMedoidsOptions opt;
      opt.init = init;
      opt.seed = seed;
      const KMedoidsResult r = kmedoids(p.points, 3, opt);
      ASSERT_EQ(r.medoids.size(), 3u);
      // Each planted centre has a medoid within 1.2 (sample medoid of 80 points with sigma 1.5 is
      // ~0.2 from the centre; the outliers, 10 % of the points, may not drag it further).
      for (const auto& c : p.centres) {
        double best = 1e9;
        for (auto m : r.medoids) best = std::min(best, (p.points.col(static_cast<Eigen::Index>(m)) - c).norm());
        EXPECT_LT(best, 1.2) << "seed " << seed << " centre " << c.transpose();
      }
      // Every planted point lies in the cluster of its own centre's medoid.
      for (int k = 0; k < 3; ++k) {
        int label = -1;
        for (std::size_t i = 0; i < p.truth.size(); ++i) {
          if (p.truth[i] != k) continue;
          if (label < 0) label = r.labels[i];
          EXPECT_EQ(r.labels[i], label);
        }
      }
      EXPECT_NEAR(r.total_distance, cost_of(p.points, r.medoids), 1e-9 * r.total_distance);
    }
  }
  // The contrast the paper draws: the mean of a planted cluster together with the outliers that
  // share its cluster is pulled far more than the medoid is. (Shown for the cluster with the
  // most outliers attached.)
  const Planted p = planted(1);
  const KMedoidsResult r = kmedoids(p.points, 3);
  double worst_mean_shift = 0.0, worst_medoid_shift = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int label = r.labels[static_cast<std::size_t>(k * 80)];
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < p.truth.size(); ++i) {
      if (r.labels[i] == label) {
        sum += p.points.col(static_cast<Eigen::Index>(i));
        ++n;
      }
    }
    const Eigen::Vector2d c = p.centres[static_cast<std::size_t>(k)];
    worst_mean_shift = std::max(worst_mean_shift, (sum / n - c).norm());
    worst_medoid_shift = std::max(
        worst_medoid_shift,
        (p.points.col(static_cast<Eigen::Index>(r.medoids[static_cast<std::size_t>(label)])) - c).norm());
  }
  EXPECT_GT(worst_mean_shift, 3.0 * worst_medoid_shift);
}

TEST(KMedoids, ResultDoesNotDependOnInputOrder) {
  const Planted p = planted(5);
  const Eigen::Index n = p.points.cols();
  for (KMedoidsInit init : {KMedoidsInit::kBuild, KMedoidsInit::kRandom}) {
    KMedoidsOptions opt;
    opt.init = init;
    opt.seed = 99;
    // Use K = 4 so that the outliers matter and the local optimum reached could depend on the
    // visiting order if the algorithm were not canonicalised.
    const KMedoidsResult ref = kmedoids(p.points, 4, opt);
    std::mt19937 rng(11);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<Eigen::Index> perm(static_cast<std::size_t>(n));
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      Eigen::Matrix2Xd shuffled(2, n);
      for (Eigen::Index i = 0; i < n; ++i) shuffled.col(i) = p.points.col(perm[static_cast<std::size_t>(i)]);
      const KMedoidsResult r = kmedoids(shuffled, 4, opt);
      ASSERT_EQ(r.medoids.size(), ref.medoids.size());
      for (std::size_t m = 0; m < r.medoids.size(); ++m) {
        EXPECT_EQ(shuffled.col(static_cast<Eigen::Index>(r.medoids[m])),
                  p.points.col(static_cast<Eigen::Index>(ref.medoids[m])));
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        EXPECT_EQ(r.labels[static_cast<std::size_t>(i)],
                  ref.labels[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])]);
      }
      EXPECT_DOUBLE_EQ(r.total_distance, ref.total_distance);
    }
  }
}

TEST(KMedoids, ResultIsALocalOptimumOfTheSwapNeighbourhood) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd pts(3, 25);
    for (Eigen::Index i = 0; i < pts.cols(); ++i) pts.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const int k = 2 + trial % 4;
    KMedoidsOptions opt;
    opt.init = trial % 2 ? KMedoidsInit::kRandom : KMedoidsInit::kBuild;
    opt.seed = static_cast<std::uint64_t>(trial);
    const KMedoidsResult r = kmedoids(pts, k, opt);
    const double c = cost_of(pts, r.medoids);
    EXPECT_NEAR(c, r.total_distance, 1e-9);
    // No single medoid/non-medoid swap lowers the cost.
    for (std::size_t m = 0; m < r.medoids.size(); ++m) {
      for (std::size_t x = 0; x < 25; ++x) {
        if (std::find(r.medoids.begin(), r.medoids.end(), x) != r.medoids.end()) continue;
        auto alt = r.medoids;
        alt[m] = x;
        EXPECT_GE(cost_of(pts, alt), c - 1e-9) << "trial " << trial;
      }
    }
  }
}

TEST(KMedoids, EdgeCases) {
  EXPECT_TRUE(kmedoids(Eigen::Matrix2Xd(2, 0), 3).medoids.empty());
  Eigen::Matrix2Xd line(2, 5);
  line << 0, 1, 2, 3, 100, 0, 0, 0, 0, 0;
  const auto one = kmedoids(line, 1);
  ASSERT_EQ(one.medoids.size(), 1u);
  EXPECT_EQ(one.medoids[0], 2u);  // the 1-medoid (median), not pulled by the point at 100
  EXPECT_DOUBLE_EQ(one.total_distance, 2 + 1 + 0 + 1 + 98);
  const auto all = kmedoids(line, 9);  // k clamped to n
  EXPECT_EQ(all.medoids.size(), 5u);
  EXPECT_DOUBLE_EQ(all.total_distance, 0.0);
  const auto two = kmedoids(line, 2);
  EXPECT_EQ(two.labels, (std::vector<int>{0, 0, 0, 0, 1}));
  // Identical points: fine, and a distance-matrix call gives the same clustering.
  Eigen::Matrix2Xd dup(2, 4);
  dup << 1, 1, 5, 5, 1, 1, 5, 5;
  const auto d = kmedoids(dup, 2);
  EXPECT_EQ(d.labels[0], d.labels[1]);
  EXPECT_EQ(d.labels[2], d.labels[3]);
  EXPECT_NE(d.labels[0], d.labels[2]);
  Eigen::MatrixXd dm(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) dm(i, j) = (dup.col(i) - dup.col(j)).norm();
  const auto dd = kmedoids_from_distances(dm, 2);
  EXPECT_DOUBLE_EQ(dd.total_distance, 0.0);
}
