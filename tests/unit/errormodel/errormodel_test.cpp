#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "errormodel/gmm.hpp"
#include "errormodel/residuals.hpp"
#include "errormodel/robust.hpp"
#include "geo/frames.hpp"

using namespace radreg;

namespace {

struct Component {
  double w, mu, sigma;
};

std::vector<double> draw(const std::vector<Component>& mix, std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) {
    double r = u(rng);
    std::size_t j = 0;
    while (j + 1 < mix.size() && r > mix[j].w) r -= mix[j++].w;
    x.push_back(mix[j].mu + mix[j].sigma * g(rng));
  }
  return x;
}

// Planted mixtures (components sorted by mean, as the fit returns them), with the tolerances of
// a fit on n = 4000 points: weights ±0.03, means ±max(0.05, 0.1 sigma), sigmas ±10 %.
void expect_recovered(const GaussianMixture1d& m, const std::vector<Component>& planted) {
  ASSERT_EQ(m.k(), static_cast<int>(planted.size()));
  for (std::size_t j = 0; j < planted.size(); ++j) {
    EXPECT_NEAR(m.weights[j], planted[j].w, 0.03) << "component " << j;
    EXPECT_NEAR(m.means[j], planted[j].mu, std::max(0.05, 0.1 * planted[j].sigma)) << "component " << j;
    EXPECT_NEAR(m.sigmas[j], planted[j].sigma, 0.1 * planted[j].sigma) << "component " << j;
  }
}

const std::vector<std::vector<Component>> kPlanted{
    {{1.0, 0.05, 0.2}},                                      // K = 1 (e.g. azimuth, deg)
    {{0.6, -1.0, 0.3}, {0.4, 1.5, 0.8}},                     // K = 2
    {{0.2, -1.0, 0.4}, {0.5, 0.0, 0.1}, {0.3, 0.8, 0.2}},    // K = 3
};

}  // namespace

TEST(Gmm, EmRecoversPlantedMixtures) {
  for (const auto& planted : kPlanted) {
    const auto x = draw(planted, 4000, 17);
    const GmmFit f = fit_gmm(x, static_cast<int>(planted.size()));
    EXPECT_TRUE(f.converged);
    EXPECT_EQ(f.n, 4000u);
    expect_recovered(f.mixture, planted);
    double sw = 0.0;
    for (double w : f.mixture.weights) sw += w;
    EXPECT_NEAR(sw, 1.0, 1e-12);
    // BIC is consistent with the reported log-likelihood.
    EXPECT_NEAR(f.bic, -2 * f.log_likelihood + (3.0 * planted.size() - 1) * std::log(4000.0), 1e-6);
  }
}

TEST(Gmm, BicPicksThePlantedK) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    for (const auto& planted : kPlanted) {
      const auto x = draw(planted, 4000, seed);
      const GmmSelection s = select_gmm(x);
      ASSERT_EQ(s.fits.size(), 4u);
      EXPECT_EQ(s.k, static_cast<int>(planted.size())) << "seed " << seed;
      for (std::size_t i = 0; i < s.fits.size(); ++i) {
        EXPECT_EQ(s.fits[i].mixture.k(), static_cast<int>(i) + 1);
        EXPECT_GE(s.bic[i], s.best.bic);
      }
      // More components never fit worse (log-likelihood non-decreasing in K, up to EM's local
      // optima: allow a small slack).
      for (std::size_t i = 1; i < s.fits.size(); ++i) {
        EXPECT_GE(s.fits[i].log_likelihood, s.fits[i - 1].log_likelihood - 1.0);
      }
      expect_recovered(s.best.mixture, planted);
    }
  }
}

TEST(Gmm, DeterministicAndOrderIndependent) {
  auto x = draw(kPlanted[2], 2000, 5);
  const GmmFit a = fit_gmm(x, 3);
  std::mt19937 rng(1);
  std::shuffle(x.begin(), x.end(), rng);
  const GmmFit b = fit_gmm(x, 3);
  EXPECT_EQ(a.mixture.means, b.mixture.means);
  EXPECT_EQ(a.mixture.sigmas, b.mixture.sigmas);
  EXPECT_EQ(a.log_likelihood, b.log_likelihood);
}

TEST(Gmm, RobustToOutliersAndDegenerateData) {
  // 1 % gross outliers (±50 sigma of the bulk) on a two-component residual: the fit stays finite,
  // and the two heaviest components are the planted ones.
  auto x = draw(kPlanted[1], 4000, 9);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  for (int i = 0; i < 40; ++i) x.push_back(u(rng));
  const GmmSelection s = select_gmm(x);
  ASSERT_GE(s.k, 2);
  for (int j = 0; j < s.k; ++j) {
    EXPECT_TRUE(std::isfinite(s.best.mixture.means[j]));
    EXPECT_GT(s.best.mixture.sigmas[j], 0.0);
  }
  std::vector<std::size_t> idx(static_cast<std::size_t>(s.k));
  for (std::size_t j = 0; j < idx.size(); ++j) idx[j] = j;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) {
    return s.best.mixture.weights[a] > s.best.mixture.weights[b];
  });
  std::vector<std::size_t> top{idx[0], idx[1]};
  std::sort(top.begin(), top.end(), [&](auto a, auto b) { return s.best.mixture.means[a] < s.best.mixture.means[b]; });
  EXPECT_NEAR(s.best.mixture.means[top[0]], -1.0, 0.05);
  EXPECT_NEAR(s.best.mixture.means[top[1]], 1.5, 0.12);
  EXPECT_NEAR(s.best.mixture.sigmas[top[0]], 0.3, 0.04);

  // A cluster of identical values cannot collapse a component: the variance floor holds.
  std::vector<double> y = draw(kPlanted[0], 500, 4);
  for (int i = 0; i < 50; ++i) y.push_back(0.7);
  const GmmFit f = fit_gmm(y, 2);
  const double floor = 0.01 * mad_sigma(y);
  for (double sg : f.mixture.sigmas) EXPECT_GE(sg, floor * (1 - 1e-12));
  EXPECT_TRUE(std::isfinite(f.log_likelihood));
  // All identical, empty, NaN-only.
  const std::vector<double> same(20, 3.0);
  const GmmSelection z = select_gmm(same);
  ASSERT_GE(z.k, 1);
  EXPECT_NEAR(z.best.mixture.means[0], 3.0, 1e-9);
  EXPECT_TRUE(std::isfinite(z.best.log_likelihood));
  EXPECT_EQ(select_gmm(std::vector<double>{}).k, 0);
  EXPECT_EQ(fit_gmm(std::vector<double>{std::nan("")}, 2).n, 0u);
  double integral = 0.0;
  for (double t = -10; t < 10; t += 0.001) integral += s.best.mixture.pdf(t) * 0.001;
  // pdf integrates to one (the outlier component, if any, spreads beyond ±10: count it apart).
  double outside = 0.0;
  for (int j = 0; j < s.k; ++j)
    if (s.best.mixture.sigmas[j] > 5.0) outside += s.best.mixture.weights[j] * 0.5;
  EXPECT_NEAR(integral, 1.0, 0.02 + outside);
}

TEST(RobustSummary, MedianMadAndClippedSigmaIgnoreOutliers) {
  auto x = draw({{1.0, 10.0, 2.0}}, 5000, 21);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(100.0, 1000.0);
  for (int i = 0; i < 500; ++i) x.push_back(u(rng));  // 9 % gross outliers on one side
  x.push_back(std::nan(""));
  const RobustSummary s = robust_summary(x);
  EXPECT_EQ(s.n, 5500u);
  // A 9 % one-sided contamination moves the median by Phi^-1(0.55) = 0.13 sigma and inflates the
  // MAD by 13 % (the bulk must hold 55 % within the MAD); the clipped sigma recovers sigma.
  EXPECT_NEAR(s.median, 10.0 + 0.126 * 2.0, 0.12);
  EXPECT_NEAR(s.mad_sigma, 2.0 * 1.127, 0.12);
  EXPECT_NEAR(s.clipped_mean, 10.0, 0.3);
  EXPECT_NEAR(s.clipped_sigma, 2.0, 0.1);
  EXPECT_GT(s.stddev, 50.0);           // the plain estimate is ruined
  EXPECT_LT(s.q25, s.median);
  EXPECT_GT(s.q75, s.median);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{3, 1, 2, 10}), 2.5);
  EXPECT_DOUBLE_EQ(mad_sigma(std::vector<double>{1, 1, 1}), 0.0);
  EXPECT_EQ(robust_summary(std::vector<double>{}).n, 0u);
}

TEST(Residuals, RadarMinusAdsbInPolarWithAzimuthWrapped) {
  // ADS-B truth at azimuth 359.9 deg; the radar reads +0.2 deg (0.1 deg), +45 m, -0.05 deg.
  const Polar truth{80000.0, 359.9, 4.0};
  MatchedPair m;
  m.sensor = 3;
  m.track_number = 12;
  m.icao24 = 0x3c4b26;
  m.time = 1533117600.5;
  m.adsb_enu_m = polar_to_enu(truth);
  m.radar = {truth.range_m + 45.0, 0.1, truth.elevation_deg - 0.05};
  const PolarResidual r = residual(m);
  EXPECT_NEAR(r.range_m, 45.0, 1e-6);
  EXPECT_NEAR(r.azimuth_deg, 0.2, 1e-9);
  EXPECT_NEAR(r.elevation_deg, -0.05, 1e-9);
  EXPECT_NEAR(r.adsb.azimuth_deg, 359.9, 1e-9);
  EXPECT_EQ(r.track_number, 12u);
  EXPECT_EQ(r.icao24, 0x3c4b26u);
  // The other way round across north.
  m.adsb_enu_m = polar_to_enu({80000.0, 0.05, 4.0});
  m.radar.azimuth_deg = 359.95;
  EXPECT_NEAR(residual(m).azimuth_deg, -0.1, 1e-9);
  // Components.
  const std::vector<MatchedPair> pairs{m, m};
  const auto rs = residuals(pairs);
  ASSERT_EQ(rs.size(), 2u);
  const auto az = component(rs, ResidualComponent::kAzimuth);
  EXPECT_NEAR(az[1], -0.1, 1e-9);
  EXPECT_NEAR(component(rs, ResidualComponent::kRange)[0], 45.0, 1e-6);
}

TEST(Residuals, MixtureSeparatesSystematicFromRandomError) {
  // The paper's picture: azimuth residuals of two error sources — most plots with a 0.15 deg
  // systematic offset and 0.05 deg noise, a fifth (say, a second beam) at -0.1 deg with 0.2 deg.
  const std::vector<Component> planted{{0.2, -0.1, 0.2}, {0.8, 0.15, 0.05}};
  const auto x = draw(planted, 5000, 8);
  const GmmSelection s = select_gmm(x);
  EXPECT_EQ(s.k, 2);
  expect_recovered(s.best.mixture, planted);
}

TEST(Robust, ClippedSigmaAboutAKnownCentreIgnoresGrossErrors) {
  // 90 % N(0, 2), 10 % far off (±40..100): the clipped sigma about 0 is 2 within 2 %; the plain
  // standard deviation is not
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 2.0);
  std::uniform_real_distribution<double> u(40.0, 100.0);
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) x.push_back(i % 10 == 0 ? (i % 20 == 0 ? -u(rng) : u(rng)) : g(rng));
  EXPECT_NEAR(clipped_sigma_about(x, 0.0), 2.0, 0.04);
  EXPECT_GT(robust_summary(x).stddev, 10.0);
  EXPECT_EQ(clipped_sigma_about(std::vector<double>{}, 0.0), 0.0);
}
