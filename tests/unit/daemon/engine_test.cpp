#include "engine.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "common/scenario_file.hpp"
#include "eval/score.hpp"

using namespace radreg;

namespace {
DaemonConfig config_for(const Scenario& sc) {
  DaemonConfig c;
  RadarConfig r;
  r.id = sc.radar.id;
  r.site = sc.radar.site;
  r.scan_period_s = sc.radar.scan_period_s;
  c.radars = {r};
  return c;
}
}  // namespace

TEST(Engine, EstimatesTheRigidBiasAndImprovesTracks) {
  const Scenario sc = load_scenario(std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json");
  const SimOutput sim = simulate_file(sc);
  const DaemonConfig cfg = config_for(sc);
  RadarEngine e(cfg.radars[0], cfg);
  EXPECT_EQ(e.bias()->estimate.version, 0u);
  std::size_t ia = 0;
  std::vector<FilteredTrack> out;
  FilteredTrack ft;
  int accepted = 0;
  for (const auto& sp : sim.plots) {
    while (ia < sim.adsb.size() && sim.adsb[ia].report.time <= sp.plot.time) e.on_adsb(sim.adsb[ia++].report);
    Reject r;
    ASSERT_TRUE(e.on_plot(sp.plot, ft, r));
    out.push_back(ft);
    if (e.new_plots() >= 300) accepted += e.recompute_bias().accepted;
  }
  ASSERT_GT(accepted, 0);
  const auto b = e.bias();
  EXPECT_GT(b->estimate.version, 0u);
  ASSERT_EQ(b->estimate.bias.model, BiasModel::kRigid);
  EXPECT_LT((b->estimate.bias.rigid.translation_m - sim.true_bias.rigid.translation_m).norm(), 30.0);
  const Eigen::AngleAxisd d(b->estimate.bias.rigid.rotation.transpose() * sim.true_bias.rigid.rotation);
  EXPECT_LT(d.angle() * 180 / M_PI, 0.03);
  EXPECT_LT(b->estimate.residual_after_m, 0.5 * b->estimate.residual_before_m);
  // association: the tracks still live at the end are associated, each with its own flight
  EXPECT_GE(b->associations.size(), 15u);
  for (const auto& [tn, icao] : b->associations) {
    bool right = false;
    for (const auto& f : sim.flights) right |= f.track_number == tn && f.icao24 == icao;
    EXPECT_TRUE(right) << "track " << tn;
  }
  const TrackScore s = score_tracks(sim, out, 12.0);
  EXPECT_LT(s.filtered_biased.azimuth_deg, 0.4 * s.raw.azimuth_deg);
  EXPECT_LT(s.filtered_biased.elevation_deg, 0.3 * s.raw.elevation_deg);
  // the noise estimated from the data is near the truth's (50/100/100 m ENU at ~100 km)
  EXPECT_GT(b->noise.range_sigma_m, 30.0);
  EXPECT_LT(b->noise.range_sigma_m, 150.0);
}

TEST(Engine, RejectsOutOfOrderPlotsOfATrack) {
  DaemonConfig cfg;
  RadarConfig r;
  r.id = 1;
  r.site = {47, 8, 500};
  cfg.radars = {r};
  RadarEngine e(r, cfg);
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.track_number = 3;
  p.time = 100.0;
  p.polar = {50000, 10, 3};
  FilteredTrack ft;
  Reject rj;
  EXPECT_TRUE(e.on_plot(p, ft, rj));
  p.time = 104.0;
  EXPECT_TRUE(e.on_plot(p, ft, rj));
  p.time = 102.0;
  EXPECT_FALSE(e.on_plot(p, ft, rj));
  EXPECT_EQ(rj, Reject::kOutOfOrder);
  EXPECT_EQ(e.track_count(), 1u);
  // not enough data: no estimate, the bias stays version 0
  const WorkerResult w = e.recompute_bias();
  EXPECT_FALSE(w.attempted);
  EXPECT_EQ(e.bias()->estimate.version, 0u);
}
