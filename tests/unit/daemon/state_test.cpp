#include "state.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <fstream>

using namespace radreg;
namespace fs = std::filesystem;

namespace {
struct StateDir {
  fs::path dir = fs::path(::testing::TempDir()) / ("radreg-state-" + std::to_string(::getpid()));
  StateDir() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~StateDir() { fs::remove_all(dir); }
};

std::vector<RadarConfig> radars() {
  RadarConfig a, b;
  a.id = 1;
  a.site = {47.482, 8.397, 866.0};
  b.id = 2;
  b.site = {46.428, 6.1, 1677.0};
  return {a, b};
}

SavedBias saved(SensorId id, const Geodetic& site) {
  SavedBias s;
  s.site = site;
  s.noise = {45.0, 0.1, 0.15};
  s.estimate.sensor = id;
  s.estimate.version = 7;
  s.estimate.method = "test";
  s.estimate.bias.model = BiasModel::kRigid;
  s.estimate.bias.rigid.rotation = Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.estimate.bias.rigid.translation_m = {200, 210, 390};
  s.estimate.polar_held = {false, true, false, false, true};
  return s;
}
}  // namespace

TEST(State, SaveThenLoadRoundTrips) {
  StateDir d;
  const auto rs = radars();
  save_state(d.dir.string(), {{1, saved(1, rs[0].site)}, {2, saved(2, rs[1].site)}});
  EXPECT_FALSE(fs::exists(state_file(d.dir.string()) + ".tmp"));
  const LoadedState l = load_state(d.dir.string(), rs);
  EXPECT_TRUE(l.file_found);
  EXPECT_TRUE(l.problems.empty());
  ASSERT_EQ(l.entries.size(), 2u);
  const auto& e = l.entries.at(1);
  EXPECT_EQ(e.estimate.version, 7u);
  EXPECT_EQ(e.estimate.bias.model, BiasModel::kRigid);
  EXPECT_LT((e.estimate.bias.rigid.translation_m - Eigen::Vector3d(200, 210, 390)).norm(), 1e-9);
  EXPECT_LT((e.estimate.bias.rigid.rotation - saved(1, rs[0].site).estimate.bias.rigid.rotation).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(e.noise.azimuth_sigma_deg, 0.1);
  EXPECT_TRUE(e.estimate.polar_held[1]);
}

TEST(State, NoFileIsNotAProblem) {
  StateDir d;
  const LoadedState l = load_state(d.dir.string(), radars());
  EXPECT_FALSE(l.file_found);
  EXPECT_TRUE(l.problems.empty());
  EXPECT_TRUE(l.entries.empty());
}

TEST(State, CorruptFileIsReportedAndIgnored) {
  StateDir d;
  std::ofstream(state_file(d.dir.string())) << "{ \"radreg_state_version\": 1, \"radars\": [ {";
  const LoadedState l = load_state(d.dir.string(), radars());
  EXPECT_TRUE(l.entries.empty());
  ASSERT_EQ(l.problems.size(), 1u);
  EXPECT_NE(l.problems[0].find("corrupt"), std::string::npos);
}

TEST(State, WrongVersionOrBadValuesAreIgnored) {
  StateDir d;
  std::ofstream(state_file(d.dir.string())) << R"({ "format": "radreg-bias-state", "version": 99, "radars": [] })";
  LoadedState l = load_state(d.dir.string(), radars());
  EXPECT_TRUE(l.entries.empty());
  ASSERT_EQ(l.problems.size(), 1u);
  EXPECT_NE(l.problems[0].find("version"), std::string::npos);

  const auto rs = radars();
  SavedBias bad = saved(1, rs[0].site);
  bad.estimate.bias.rigid.rotation(0, 0) = 3.0;  // not a rotation
  save_state(d.dir.string(), {{1, bad}});
  l = load_state(d.dir.string(), rs);
  EXPECT_TRUE(l.entries.empty());
  ASSERT_EQ(l.problems.size(), 1u);
  EXPECT_NE(l.problems[0].find("malformed"), std::string::npos);
}

TEST(State, MismatchedSiteOrUnknownRadarIsNotTrusted) {
  StateDir d;
  const auto rs = radars();
  Geodetic moved = rs[0].site;
  moved.lat_deg += 0.01;
  save_state(d.dir.string(), {{1, saved(1, moved)}, {2, saved(2, rs[1].site)}, {9, saved(9, rs[1].site)}});
  const LoadedState l = load_state(d.dir.string(), rs);
  ASSERT_EQ(l.entries.size(), 1u);
  EXPECT_TRUE(l.entries.count(2));
  EXPECT_EQ(l.problems.size(), 2u);
}
