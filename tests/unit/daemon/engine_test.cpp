#include "engine.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <set>

#include "io/scenario_file.hpp"
#include "eval/score.hpp"

using namespace radreg;

namespace {
DaemonConfig config_for(const Scenario& sc) {
  DaemonConfig c;
  RadarConfig r;
  r.id = sc.radars.at(0).id;
  r.site = sc.radars.at(0).site;
  r.scan_period_s = sc.radars.at(0).scan_period_s;
  c.restart.radars = {r};
  return c;
}
/// One radar (id 1) with the default settings.
DaemonConfig one_radar() {
  DaemonConfig c;
  RadarConfig r;
  r.id = 1;
  r.site = {47, 8, 500};
  c.restart.radars = {r};
  return c;
}
RadarPlot track_plot(TrackNumber tn, double t, const Polar& polar) {
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.track_number = tn;
  p.time = t;
  p.polar = polar;
  return p;
}
}  // namespace

TEST(Engine, EstimatesTheRigidBiasAndImprovesTracks) {
  const Scenario sc = load_scenario(std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json");
  const SimOutput sim = simulate_file(sc);
  const DaemonConfig cfg = config_for(sc);
  RadarEngine e(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  EXPECT_EQ(e.bias()->estimate.version, 0u);
  std::size_t ia = 0;
  std::vector<ScoredState> out;
  FilteredTrack ft;
  int accepted = 0;
  for (const auto& sp : sim.radars.at(0).plots) {
    while (ia < sim.adsb.size() && sim.adsb[ia].report.time <= sp.plot.time) e.on_adsb(sim.adsb[ia++].report);
    Reject r;
    ASSERT_EQ(e.on_plot(sp.plot, ft, r), PlotOutcome::kPublished);
    out.push_back({ft.track_number, ft.time, ft.enu_m, ft.vel_enu_mps, sp.flight, ft.bias_version, ft.associated, ft.icao24});
    if (e.new_plots() >= 300) accepted += e.recompute_bias().accepted;
  }
  ASSERT_GT(accepted, 0);
  const auto b = e.bias();
  EXPECT_GT(b->estimate.version, 0u);
  ASSERT_EQ(b->estimate.bias.model, BiasModel::kRigid);
  const Bias truth = sim.radars.at(0).bias.base();
  EXPECT_LT((b->estimate.bias.rigid.translation_m - truth.rigid.translation_m).norm(), 30.0);
  const Eigen::AngleAxisd d(b->estimate.bias.rigid.rotation.transpose() * truth.rigid.rotation);
  EXPECT_LT(d.angle() * 180 / M_PI, 0.03);
  EXPECT_LT(b->estimate.residual_after_m, 0.5 * b->estimate.residual_before_m);
  // association: the tracks still live at the end are associated, each with its own flight
  EXPECT_GE(b->associations.size(), 15u);
  for (const auto& [tn, icao] : b->associations) {
    bool right = false;
    for (const auto& sp : sim.radars.at(0).plots)
      right |= sp.plot.track_number == tn && sim.flights[sp.flight].icao24 == icao;
    EXPECT_TRUE(right) << "track " << tn;
  }
  const MaeScore s = score_states(sim, 0, out, 12.0), raw = score_raw(sim, 0);
  EXPECT_LT(s.biased.azimuth_deg, 0.4 * raw.all.azimuth_deg);
  EXPECT_LT(s.biased.elevation_deg, 0.3 * raw.all.elevation_deg);
  // the noise estimated from the data is near the truth's (50/100/100 m ENU at ~100 km)
  EXPECT_GT(b->noise.range_sigma_m, 30.0);
  EXPECT_LT(b->noise.range_sigma_m, 150.0);
}

TEST(Engine, RejectsOutOfOrderPlotsOfATrack) {
  const DaemonConfig cfg = one_radar();
  RadarEngine e(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  RadarPlot p = track_plot(3, 100.0, {50000, 10, 3});
  FilteredTrack ft;
  Reject rj;
  EXPECT_EQ(e.on_plot(p, ft, rj), PlotOutcome::kPublished);
  p.time = 104.0;
  EXPECT_EQ(e.on_plot(p, ft, rj), PlotOutcome::kPublished);
  p.time = 102.0;
  EXPECT_EQ(e.on_plot(p, ft, rj), PlotOutcome::kRefused);
  EXPECT_EQ(rj, Reject::kOutOfOrder);
  EXPECT_EQ(e.track_count(), 1u);
  // not enough data: no estimate, the bias stays version 0
  const WorkerResult w = e.recompute_bias();
  EXPECT_FALSE(w.attempted);
  EXPECT_EQ(e.bias()->estimate.version, 0u);
}

namespace radreg::test {
long allocation_count();  // tests/unit/tracking/alloc_counter.cpp, linked into this test
}

TEST(Engine, HotPathAllocatesNothingOnceTracksAndTheInboxAreWarm) {
  const DaemonConfig cfg = one_radar();
  RadarEngine e(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  FilteredTrack ft;
  Reject rj;
  double t = 1000.0;
  auto scan = [&] {  // one scan of 200 tracks on radial paths
    for (TrackNumber tn = 1; tn <= 200; ++tn)
      ASSERT_EQ(e.on_plot(track_plot(tn, t + 0.01 * tn, {30000.0 + 100.0 * tn + 0.2 * t, 1.7 * tn, 2.0}), ft, rj), PlotOutcome::kPublished);
    t += 4.0;
  };
  // three scans with the worker's drain in between: tracks created, both inbox buffers grown
  for (int k = 0; k < 3; ++k) {
    scan();
    e.associate();
  }
  const long before = test::allocation_count();
  scan();
  EXPECT_EQ(test::allocation_count() - before, 0) << "heap allocations on the hot path";
  EXPECT_EQ(e.track_count(), 200u);
  EXPECT_EQ(e.inbox_dropped(), 0u);
  // the counter is live: a new track does allocate
  const RadarPlot p = track_plot(999, t, {60000, 45, 3});
  const long b2 = test::allocation_count();
  ASSERT_EQ(e.on_plot(p, ft, rj), PlotOutcome::kPublished);
  EXPECT_GT(test::allocation_count(), b2);
}

// ADS-B integrity in the worker: on e2e-short, one flight's ADS-B displaced by 400 m (a bad GNSS
// source, its NACp unchanged) and another's NACp 5: both are left out of the window, counted by
// reason and listed on the estimate; no other flight is; the bias is still right.
TEST(Engine, LeavesFaultyAdsbFlightsOutOfTheWindow) {
  const Scenario sc = load_scenario(std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json");
  SimOutput sim = simulate_file(sc);
  const DaemonConfig cfg = config_for(sc);
  const RadarFrame frame(sc.radars.at(0).site);
  // the two cooperative flights with the most plots
  std::vector<std::size_t> plots(sim.flights.size(), 0);
  for (const auto& sp : sim.radars.at(0).plots)
    if (!sp.false_alarm) ++plots[sp.flight];
  std::vector<std::size_t> order(plots.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return plots[a] > plots[b]; });
  std::erase_if(order, [&](std::size_t i) { return !sim.flights[i].cooperative; });
  ASSERT_GE(order.size(), 10u);
  const std::size_t offset_flight = order[0], poor_flight = order[1];
  for (auto& a : sim.adsb) {
    if (a.flight == offset_flight)
      a.report.position = frame.enu_to_geodetic(frame.geodetic_to_enu(a.report.position) + Vec3(400.0, -250.0, 0.0));
    if (a.flight == poor_flight) a.report.nacp = 5;
  }
  const Icao24 offset_icao = sim.flights[offset_flight].icao24, poor_icao = sim.flights[poor_flight].icao24;

  RadarEngine e(cfg.restart.radars[0], cfg.restart.filter, cfg.restart.bias);
  std::size_t ia = 0;
  FilteredTrack ft;
  int accepted = 0;
  std::set<Icao24> ever;
  for (const auto& sp : sim.radars.at(0).plots) {
    while (ia < sim.adsb.size() && sim.adsb[ia].report.time <= sp.plot.time) e.on_adsb(sim.adsb[ia++].report);
    Reject r;
    e.on_plot(sp.plot, ft, r);
    if (e.new_plots() >= 300) {
      const WorkerResult w = e.recompute_bias();
      accepted += w.accepted;
      for (const auto& x : w.excluded) ever.insert(x.icao24);
    }
  }
  ASSERT_GT(accepted, 0);
  const BiasEstimate& est = e.bias()->estimate;
  std::map<Icao24, std::string> listed;
  for (const auto& x : est.excluded_flights) listed[x.icao24] = x.reason;
  EXPECT_EQ(listed[offset_icao], "mean_residual");
  EXPECT_EQ(listed[poor_icao], "nacp");
  EXPECT_EQ(ever, (std::set<Icao24>{offset_icao, poor_icao}));
  EXPECT_GE(e.integrity_excluded(IntegrityReason::kMeanResidual), 1u);
  EXPECT_GE(e.integrity_excluded(IntegrityReason::kNacp), 1u);
  EXPECT_EQ(e.integrity_excluded(IntegrityReason::kSpread), 0u);
  EXPECT_EQ(e.integrity_excluded_flights_now(), 2u);
  EXPECT_GT(e.integrity_excluded_pairs_now(), 0u);
  // the bias as on clean data (EstimatesTheRigidBiasAndImprovesTracks)
  const Bias truth = sim.radars.at(0).bias.base();
  EXPECT_LT((est.bias.rigid.translation_m - truth.rigid.translation_m).norm(), 30.0);
}
