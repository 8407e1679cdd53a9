// The spline on real trajectories: OpenSky state vectors over Switzerland (tests/data/README.md),
// one sample every 10 s. Fit on every other sample (20 s spacing), check at the dropped ones.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "geo/frames.hpp"
#include "sync/spline.hpp"

using namespace radreg;

namespace {

struct Row {
  double t, lat, lon, alt_ft;
};

// icao24+callsign -> rows in file order (the file is sorted by icao24, callsign, time).
std::map<std::string, std::vector<Row>> read_traffic(const std::string& path) {
  std::map<std::string, std::vector<Row>> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  char buf[512];
  bool header = true;
  while (gzgets(f, buf, sizeof buf)) {
    if (header) { header = false; continue; }
    std::stringstream ss(buf);
    std::string cell[9];
    for (auto& c : cell) std::getline(ss, c, ',');
    if (cell[3].empty() || cell[4].empty() || cell[5].empty()) continue;
    out[cell[1] + "/" + cell[2]].push_back(
        {std::stod(cell[0]), std::stod(cell[3]), std::stod(cell[4]), std::stod(cell[5])});
  }
  gzclose(f);
  return out;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

TEST(TrackSplineRealData, InterpolatesDroppedSamplesOfOpenSkyTracks) {
  const auto flights =
      read_traffic(std::string(RADREG_TEST_DATA) + "/traffic/opensky_switzerland_2018-08-01_slice.csv.gz");
  ASSERT_GT(flights.size(), 100u) << "fixture missing or unreadable";
  const RadarFrame frame({47.4820, 8.3970, 866.0});  // paper-s1/s2 site

  SplineConfig cfg;
  cfg.max_gap_s = 25.0;  // knots are 20 s apart after dropping every other sample
  std::vector<double> err_3d, err_v, err_along_s, err_cross, err_cross_chord;
  for (const auto& [id, rows] : flights) {
    // Positions in radar ENU; baro feet taken as geometric metres (as the simulator does).
    std::vector<TimedPosition> all;
    for (const auto& r : rows) {
      all.push_back({r.t, frame.geodetic_to_enu({r.lat, r.lon, r.alt_ft * 0.3048})});
    }
    std::vector<TimedPosition> fit;
    for (std::size_t i = 0; i < all.size(); i += 2) fit.push_back(all[i]);
    const TrackSpline s(fit, cfg);
    for (std::size_t i = 1; i + 1 < all.size(); i += 2) {
      // Only where both neighbours are the adjacent 10 s samples (no hole around the test point).
      if (all[i].time - all[i - 1].time != 10.0 || all[i + 1].time - all[i].time != 10.0) continue;
      const auto v = s.at(all[i].time);
      ASSERT_TRUE(v.has_value());
      const Eigen::Vector3d e = v->position_m - all[i].position_m;
      const Eigen::Vector3d u = v->velocity_mps.normalized();
      const double along = e.dot(u);
      err_3d.push_back(e.norm());
      err_v.push_back(std::abs(e.z()));
      err_along_s.push_back(std::abs(along) / v->velocity_mps.norm());
      err_cross.push_back((e - along * u).norm());
      // The chord (linear interpolation) for comparison.
      const Eigen::Vector3d c =
          0.5 * (all[i - 1].position_m + all[i + 1].position_m) - all[i].position_m;
      err_cross_chord.push_back((c - c.dot(u) * u).norm());
    }
  }
  ASSERT_GT(err_3d.size(), 5000u);
  std::printf("%zu dropped samples: 3-D error median %.1f m p95 %.1f m; cross-track median %.1f m"
              " p95 %.1f m (chord p95 %.1f m); along-track in time median %.2f s p95 %.2f s;"
              " vertical p95 %.1f m\n",
              err_3d.size(), percentile(err_3d, 0.5), percentile(err_3d, 0.95),
              percentile(err_cross, 0.5), percentile(err_cross, 0.95),
              percentile(err_cross_chord, 0.95), percentile(err_along_s, 0.5),
              percentile(err_along_s, 0.95), percentile(err_v, 0.95));

  // Bounds. The error at a dropped sample splits into two parts of different origin:
  //  * Cross-track (and vertical): the spline's shape error. A standard-rate turn (3 deg/s at
  //    230 m/s, radius R ~4.4 km) sampled every 20 s puts the chord ~590 m off the arc at
  //    mid-interval; the cubic spline's error bound (5/384) h^4 max|d4x/dt4| with
  //    d4x/dt4 = R w^4 gives ~70 m. Aircraft mostly fly straight (error ~0), so: median < 10 m,
  //    95th percentile < 70 m, and the spline must beat the chord (lower 95th percentile).
  //    Measured: median 3.1 m, p95 35 m (chord p95 79 m); vertical p95 7 m.
  //  * Along-track: dominated by the data's own time-stamp jitter (OpenSky state vectors carry
  //    the last position received, which can be seconds old), not by the spline. In seconds of
  //    flight it must stay at the level of that jitter: median < 0.5 s, p95 < 3 s.
  //    Measured: median 0.24 s, p95 1.8 s (3-D error median 57 m, p95 417 m, mostly this).
  // Knots here are 20 s apart; the simulator resamples the 10 s data to 1 s, with knots 10 s
  // apart, so its shape error is ~16x smaller (h^4).
  EXPECT_LT(percentile(err_cross, 0.5), 10.0);
  EXPECT_LT(percentile(err_cross, 0.95), 70.0);
  EXPECT_LT(percentile(err_cross, 0.95), percentile(err_cross_chord, 0.95));
  EXPECT_LT(percentile(err_v, 0.95), 70.0);
  EXPECT_LT(percentile(err_along_s, 0.5), 0.5);
  EXPECT_LT(percentile(err_along_s, 0.95), 3.0);
}
