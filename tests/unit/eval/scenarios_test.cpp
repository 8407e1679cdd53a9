// The association and the error model on the bundled scenarios (fixed seeds), scored against
// the simulator's truth, and the radreg-eval report built from them.
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>
#include <sstream>

#include "association/associator.hpp"
#include "association/pairing.hpp"
#include "common/eval_report.hpp"
#include "io/scenario_file.hpp"
#include "errormodel/residuals.hpp"
#include "eval/association_score.hpp"
#include "eval/error_model_report.hpp"

using namespace radreg;

namespace {

struct ScenarioRun {
  Scenario scenario;
  SimOutput sim;
  RecordingAssociation association;
  AssociationScore score;
};

ScenarioRun run_scenario(const std::string& name) {
  ScenarioRun r;
  r.scenario = load_scenario(std::string(RADREG_TEST_DATA) + "/scenarios/" + name + ".json");
  r.sim = simulate_file(r.scenario);
  AssociatorConfig cfg;  // radregd's defaults for a radar
  cfg.gate.scan_period_s = r.scenario.radars.at(0).scan_period_s;
  std::vector<RadarPlot> plots;
  for (const auto& p : r.sim.radars.at(0).plots) plots.push_back(p.plot);
  std::vector<AdsbReport> reports;
  for (const auto& a : r.sim.adsb) reports.push_back(a.report);
  r.association = associate_recording(RadarFrame(r.scenario.radars.at(0).site), cfg, plots, reports);
  AssociationTimeline tl;
  tl.apply(r.association.events);
  AssociationScoreConfig sc;
  sc.gate_window_s = cfg.gate.scan_period_s;
  sc.min_plots = cfg.tmp.min_votes;
  r.score = score_association(r.sim, tl, sc);
  return r;
}

const ScenarioRun& paper_s2() {
  static const ScenarioRun r = run_scenario("paper-s2");
  return r;
}
const ScenarioRun& primary_polar() {
  static const ScenarioRun r = run_scenario("primary-polar");
  return r;
}

void expect_good_association(const AssociationScore& s) {
  EXPECT_GE(s.track_precision, 0.995);
  EXPECT_GE(s.track_recall, 0.98);
  EXPECT_GE(s.plot_precision, 0.995);
  EXPECT_GE(s.plot_recall, 0.95);  // the first min_votes - 1 plots of each track are missed
  EXPECT_EQ(s.noncoop_tracks_associated, 0u);
  EXPECT_EQ(s.noncoop_associated_plots, 0u);
  // nearly every cooperative track is long enough to count
  EXPECT_GE(s.eligible_tracks, s.cooperative_tracks * 95 / 100);
  for (const auto& t : s.per_track) {
    if (t.eligible) {
      EXPECT_TRUE(t.recalled) << "track " << t.track << " never associated";
    }
  }
}

}  // namespace

TEST(ScenarioAssociation, PaperS2) {
  const AssociationScore& s = paper_s2().score;
  EXPECT_EQ(s.tracks, 90u);
  EXPECT_EQ(s.noncooperative_tracks, 0u);
  expect_good_association(s);
}

TEST(ScenarioAssociation, PrimaryPolarNeverAssociatesNonCooperativeTargets) {
  const AssociationScore& s = primary_polar().score;
  EXPECT_GE(s.noncooperative_tracks, 10u);  // 15 % of the flights
  expect_good_association(s);
}

// The paper's point (method.md §1.3): a Cartesian radar error (offset + rotation) seen in polar
// coordinates is not one Gaussian; the BIC picks several components for the range error.
TEST(ScenarioErrorModel, PaperS2RangeErrorIsAMixture) {
  const auto r = residuals(paper_s2().association.pairs);
  const GmmSelection g = select_gmm(component(r, ResidualComponent::kRange));
  EXPECT_GE(g.k, 2);
  ASSERT_GE(g.bic.size(), 2u);
  EXPECT_LT(g.best.bic, g.bic[0] - 100.0);  // far better than one Gaussian
}

// primary-polar's radar error IS Gaussian in polar terms: one component with the scenario's
// offsets and sigmas, and the whole radreg-eval report (JSON, text, pictures) built from it.
TEST(ScenarioErrorModel, PrimaryPolarReportRecoversThePolarErrorModel) {
  const ScenarioRun& base = primary_polar();
  const auto dir = std::filesystem::temp_directory_path() / "radreg_eval_scenario_test";
  std::filesystem::remove_all(dir);
  nlohmann::json j;
  std::ostringstream text;
  const EvalReport rep = add_association_report(base.scenario, base.sim, j, text, dir.string());

  // the report's own association run is the one scored above
  EXPECT_EQ(rep.score.correct_plots, base.score.correct_plots);
  EXPECT_EQ(rep.association.pairs.size(), base.association.pairs.size());

  const PolarError& pe = *base.scenario.radars.at(0).polar;
  const ErrorModelReport& e = rep.error_model;
  ASSERT_GT(e.pairs, 5000u);
  EXPECT_EQ(e.azimuth.gmm.k, 1);
  EXPECT_EQ(e.elevation.gmm.k, 1);
  EXPECT_EQ(e.range.gmm.k, 1);
  EXPECT_NEAR(e.azimuth.gmm.best.mixture.means[0], pe.azimuth_offset_deg, 0.005);
  EXPECT_NEAR(e.azimuth.gmm.best.mixture.sigmas[0], pe.azimuth_sigma_deg, 0.005);
  EXPECT_NEAR(e.elevation.gmm.best.mixture.means[0], pe.elevation_offset_deg, 0.005);
  EXPECT_NEAR(e.elevation.gmm.best.mixture.sigmas[0], pe.elevation_sigma_deg, 0.006);
  // range: offset + (gain - 1) x range, averaged over the pairs
  const auto res = residuals(rep.association.pairs);
  double mean_range = 0.0;
  for (const auto& x : res) mean_range += x.adsb.range_m;
  mean_range /= static_cast<double>(res.size());
  EXPECT_NEAR(e.range.gmm.best.mixture.means[0], pe.range_offset_m + (pe.range_gain - 1.0) * mean_range, 2.0);
  EXPECT_GT(e.range.gmm.best.mixture.sigmas[0], pe.range_sigma_m);  // + the gain's spread over ranges
  EXPECT_LT(e.range.gmm.best.mixture.sigmas[0], pe.range_sigma_m * 1.25);

  // JSON (tools/eval/SCHEMA.md)
  const auto& a = j.at("association");
  EXPECT_DOUBLE_EQ(a.at("per_track").at("precision").get<double>(), rep.score.track_precision);
  EXPECT_DOUBLE_EQ(a.at("per_track").at("recall").get<double>(), rep.score.track_recall);
  EXPECT_DOUBLE_EQ(a.at("per_plot").at("recall").get<double>(), rep.score.plot_recall);
  EXPECT_EQ(a.at("tracks_associated").get<std::size_t>(), rep.score.tracks_associated);
  EXPECT_EQ(a.at("non_cooperative_tracks_associated").get<std::size_t>(), 0u);
  EXPECT_EQ(a.at("config").at("scan_period_s").get<double>(), base.scenario.radars.at(0).scan_period_s);
  const auto& m = j.at("error_model");
  EXPECT_EQ(m.at("pairs").get<std::size_t>(), e.pairs);
  for (const char* axis : {"range", "azimuth", "elevation"}) {
    const auto& x = m.at(axis);
    const int k = x.at("k").get<int>();
    EXPECT_EQ(x.at("weights").size(), static_cast<std::size_t>(k)) << axis;
    EXPECT_EQ(x.at("means").size(), static_cast<std::size_t>(k)) << axis;
    EXPECT_EQ(x.at("sigmas").size(), static_cast<std::size_t>(k)) << axis;
    EXPECT_EQ(x.at("bic_per_k").size(), 4u) << axis;
    const auto counts = x.at("histogram").at("counts").get<std::vector<std::size_t>>();
    const std::size_t in_bins = std::accumulate(counts.begin(), counts.end(), std::size_t{0});
    EXPECT_EQ(in_bins + x.at("histogram").at("below").get<std::size_t>() +
                  x.at("histogram").at("above").get<std::size_t>(),
              e.pairs)
        << axis;
  }
  ASSERT_EQ(m.at("plots").size(), 3u);
  for (const auto& f : m.at("plots")) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>()));

  // text
  const std::string t = text.str();
  EXPECT_NE(t.find("per radar track"), std::string::npos);
  EXPECT_NE(t.find("per plot"), std::string::npos);
  EXPECT_NE(t.find("azimuth (deg)"), std::string::npos);
  EXPECT_NE(t.find("error_elevation.svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}
