// The "Field conditions" keys of the scenario format, each measured on the simulated output of the
// bundled scenarios (tests/data/scenarios) or of a variant of one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <vector>

#include "geo/correction.hpp"
#include "geo/refraction.hpp"
#include "sim_test_util.hpp"

using namespace radreg;
using namespace radreg::test;

namespace {

constexpr double kFt25 = 25.0 * 0.3048;

struct Stats {
  double n = 0, s = 0, s2 = 0;
  void add(double x) { ++n, s += x, s2 += x * x; }
  double mean() const { return s / n; }
  double sd() const { return std::sqrt(std::max(0.0, s2 / n - mean() * mean())); }
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Counts of `x` in `bins` equal bins of [lo, hi): the largest |count − expected| / sqrt(expected).
double worst_bin_z(const std::vector<double>& x, double lo, double hi, int bins) {
  std::vector<double> c(static_cast<std::size_t>(bins), 0.0);
  for (double v : x) c[std::min<std::size_t>(static_cast<std::size_t>((v - lo) / (hi - lo) * bins), c.size() - 1)] += 1;
  const double e = static_cast<double>(x.size()) / bins;
  double worst = 0;
  for (double k : c) worst = std::max(worst, std::abs(k - e) / std::sqrt(e));
  return worst;
}

}  // namespace

// --- traffic.truth_tolerance_m ------------------------------------------------------------------

TEST(TruthTolerance, EachTruthIsAtTheToleranceFromItsPointsAndSamplesComeFromIt) {
  const SimRun& r = bundled("drift-step");  // 80 m
  const SimOutput& o = r.sim;
  std::size_t at_tolerance = 0;
  for (const auto& p : o.paths) {
    const auto& src = p.source_points();
    double ss = 0;
    for (std::size_t k = 0; k < src.size(); ++k) ss += (src[k] - p.position(p.spline().t[k])).squaredNorm();
    const double rms = std::sqrt(ss / static_cast<double>(src.size()));
    EXPECT_NEAR(rms, p.rms_residual_m(), 1e-6);
    if (std::isfinite(p.smoothing_weight())) {
      EXPECT_NEAR(rms, 80.0, 1e-5);
      ++at_tolerance;
    } else {
      EXPECT_LE(rms, 80.0);  // already a straight line within 80 m
    }
  }
  EXPECT_GT(at_tolerance, o.paths.size() * 9 / 10);
  note("drift-step: ", at_tolerance, " of ", o.paths.size(), " truths at the 80 m tolerance, the others straight lines within it");
  // plots are scored against the smoothed truth, and ADS-B is drawn from it: 5 m horizontal noise
  for (const auto& sp : o.radars[0].plots) {
    if (!sp.false_alarm) {
      ASSERT_EQ(sp.true_enu, o.paths[sp.flight].position(sp.true_time));
    }
  }
  Stats east, north;
  for (std::size_t i = 0; i < o.adsb.size(); i += 7) {
    const auto& a = o.adsb[i];
    const Vec3 d = local_offset(o.paths[a.flight].geodetic(a.report.time), a.report.position);
    east.add(d.x());
    north.add(d.y());
  }
  note("drift-step ADS-B about the smoothed truth: east ", east.mean(), " ± ", east.sd(), " m, north ", north.mean(), " ± ", north.sd(), " m");
  EXPECT_NEAR(east.sd(), 5.0, 0.25);
  EXPECT_NEAR(north.sd(), 5.0, 0.25);
  EXPECT_NEAR(east.mean(), 0.0, 0.3);
}

TEST(TruthTolerance, SmoothTruthHasAirlinerAccelerations) {
  // scenarios.md: an interpolating spline through the Swiss file accelerates at 1.5-2.5 m/s²
  // median, 0.4 m/s² at an 80 m tolerance
  nlohmann::json j = scenario_json("drift-step");
  j["traffic"]["truth_tolerance_m"] = 0.0;
  const SimOutput interp = simulate_file(load_scenario(write_scenario(j)));
  const SimOutput& smooth = bundled("drift-step").sim;
  auto median_acc = [](const SimOutput& o) {
    std::vector<double> a;
    for (const auto& p : o.paths)
      for (double t = p.t_begin(); t <= p.t_end(); t += 5.0) a.push_back(p.acceleration(t).norm());
    return median(a);
  };
  const double mi = median_acc(interp), ms = median_acc(smooth);
  note("drift-step median |acceleration| of the truth: interpolating ", mi, " m/s², 80 m tolerance ", ms, " m/s²");
  EXPECT_GT(mi, 1.0) << mi;
  EXPECT_LT(ms, 0.6) << ms;
  EXPECT_LT(ms, mi / 3.0);
}

TEST(TruthTolerance, OneHertzFlightCheckTrack) {
  const SimOutput& o = bundled("flightcheck-savan").sim;  // 20 m on a 1 Hz track
  ASSERT_EQ(o.flights.size(), 1u);
  const TruthPath& p = o.paths[0];
  EXPECT_GT(p.source_points().size(), 10000u);
  EXPECT_TRUE(std::isfinite(p.smoothing_weight()));
  EXPECT_NEAR(p.rms_residual_m(), 20.0, 1e-4);
  note("flightcheck-savan: ", p.source_points().size(), " points, weight ", p.smoothing_weight(), " s³, RMS ", p.rms_residual_m(), " m");
}

// --- radar.track_numbers ------------------------------------------------------------------------

TEST(TrackNumbers, NoneCarriesNoNumber) {
  const SimOutput& o = bundled("primary-clutter").sim;
  std::size_t real = 0;
  for (const auto& sp : o.radars[0].plots) {
    EXPECT_FALSE(sp.plot.has_track_number);
    real += !sp.false_alarm;
  }
  EXPECT_GT(real, 10000u);
}

namespace {

struct Lifetimes {
  double mle = 0;       ///< maximum-likelihood mean lifetime, s
  int changes = 0;
  Stats segments;       ///< lengths of the numbers seen from change to change, s
};

/// Track-number changes between consecutive plots of a flight (unstable track numbers).
Lifetimes measure_lifetimes(const SimOutput& o, double scan_s) {
  const auto& plots = o.radars[0].plots;
  const std::size_t n_real = std::count_if(o.flights.begin(), o.flights.end(), [](const SimFlight& f) { return !f.ghost; });
  std::map<std::size_t, std::vector<const SimPlot*>> by_flight;
  std::map<TrackNumber, std::set<std::size_t>> flights_of;
  for (const auto& sp : plots) {
    EXPECT_TRUE(sp.plot.has_track_number);
    by_flight[sp.flight].push_back(&sp);
    flights_of[sp.plot.track_number].insert(sp.flight);
  }
  for (const auto& [tn, fl] : flights_of) EXPECT_EQ(fl.size(), 1u) << "number " << tn << " on two flights";
  Lifetimes out;
  double exposure = 0;
  int intervals = 0;
  for (auto& [f, v] : by_flight) {
    std::sort(v.begin(), v.end(), [](const SimPlot* a, const SimPlot* b) { return a->true_time < b->true_time; });
    std::set<TrackNumber> done;
    Time seg_start = -1;  // time of the last change seen in continuous coverage (-1: none)
    for (std::size_t k = 1; k < v.size(); ++k) {
      const TrackNumber a = v[k - 1]->plot.track_number, b = v[k]->plot.track_number;
      if (a != b) {
        EXPECT_TRUE(done.insert(a).second) << "number " << a << " came back";
        EXPECT_GE(b, 1000 + n_real);  // a fresh number (the initial ones are 1000 .. 1000 + N − 1)
      }
      const double dt = v[k]->true_time - v[k - 1]->true_time;
      if (dt > 1.5 * scan_s) {  // not one scan apart (a missed detection, a coverage gap)
        seg_start = -1;
        continue;
      }
      exposure += dt;
      ++intervals;
      if (a != b) {
        ++out.changes;
        if (seg_start >= 0) out.segments.add(v[k]->true_time - seg_start);
        seg_start = v[k]->true_time;
      }
    }
  }
  // A plot interval of length dt shows a change with probability 1 − exp(−dt/L) (two changes in
  // one interval look like one): L = −dt / ln(1 − changes/intervals), dt the mean interval.
  out.mle = -(exposure / intervals) / std::log1p(-static_cast<double>(out.changes) / intervals);
  return out;
}

}  // namespace

TEST(TrackNumbers, UnstableNumbersChangeWithTheMeanLifetime) {
  // the bundled scenario: lifetime 600 s, scan 4 s, about 100 changes seen (±10 % each)
  const Lifetimes shipped = measure_lifetimes(bundled("modes-faulty-adsb").sim, 4.0);
  EXPECT_GT(shipped.changes, 60);
  EXPECT_NEAR(shipped.mle, 600.0, 0.3 * 600.0) << shipped.changes << " changes";
  note("modes-faulty-adsb: ", shipped.changes, " number changes seen, mean lifetime ", shipped.mle, " s (600 s)");
  // a 60 s lifetime: about 1000 changes (±3 %), exponential (standard deviation = mean)
  nlohmann::json j = scenario_json("modes-faulty-adsb");
  j["radar"]["track_number_lifetime_s"] = 60.0;
  const Lifetimes short_lived = measure_lifetimes(simulate_file(load_scenario(write_scenario(j))), 4.0);
  EXPECT_GT(short_lived.changes, 800);
  EXPECT_NEAR(short_lived.mle, 60.0, 0.1 * 60.0) << short_lived.changes << " changes";
  note("lifetime 60 s: ", short_lived.changes, " changes, mean lifetime ", short_lived.mle, " s; whole segments ",
       short_lived.segments.mean(), " ± ", short_lived.segments.sd(), " s (", short_lived.segments.n, ")");
  ASSERT_GT(short_lived.segments.n, 300);
  // segments seen whole inside continuous coverage are biased short; a fixed lifetime would
  // give a standard deviation near 0 instead
  EXPECT_NEAR(short_lived.segments.sd() / short_lived.segments.mean(), 1.0, 0.25)
      << short_lived.segments.mean() << " ± " << short_lived.segments.sd();
}

TEST(TrackNumbers, RadarKeepsOneNumberPerFlight) {
  const SimOutput& o = bundled("drift-step").sim;
  std::map<std::size_t, std::set<TrackNumber>> numbers;
  for (const auto& sp : o.radars[0].plots) numbers[sp.flight].insert(sp.plot.track_number);
  for (const auto& [f, s] : numbers) EXPECT_EQ(s.size(), 1u) << f;
}

// --- radar.false_alarms_per_scan, false_alarm_max_elevation_deg -------------------------------

TEST(FalseAlarms, PoissonPerScanUniformInRangeAzimuthElevation) {
  const SimRun& r = bundled("primary-clutter");  // 30 per scan, 5 s scans, 220 km, 8 deg
  const ScenarioRadar& radar = r.scenario.radars[0];
  const Time t0 = r.scenario.traffic.start_unix_s;
  const double T = radar.scan_period_s;
  const std::size_t scans = static_cast<std::size_t>(r.scenario.traffic.duration_s / T);
  std::vector<double> per_scan(scans + 1, 0.0), range, az, el;
  for (const auto& sp : r.sim.radars[0].plots) {
    if (!sp.false_alarm) continue;
    const RadarPlot& p = sp.plot;
    EXPECT_FALSE(p.has_track_number);
    EXPECT_FALSE(p.has_address);
    EXPECT_FALSE(p.has_mode_c);
    EXPECT_EQ(sp.flight, SIZE_MAX);
    // reported when the beam passes its azimuth
    const double k = std::floor((p.time - t0) / T);
    ASSERT_NEAR(p.time, t0 + (k + p.polar.azimuth_deg / 360.0) * T, 1e-6);
    EXPECT_EQ(sp.true_time, p.time);
    per_scan[static_cast<std::size_t>(k)] += 1;
    range.push_back(p.polar.range_m);
    az.push_back(p.polar.azimuth_deg);
    el.push_back(p.polar.elevation_deg);
  }
  per_scan.pop_back();  // the partial scan at the very end
  Stats c;
  for (double x : per_scan) c.add(x);
  // mean 30 (standard error 0.2) and Poisson dispersion: variance = mean (±2)
  note("primary-clutter: ", per_scan.size(), " scans, false alarms per scan ", c.mean(), " (variance ", c.sd() * c.sd(),
       "), range worst bin z ", worst_bin_z(range, 0.0, 220000.0, 20), ", azimuth ", worst_bin_z(az, 0.0, 360.0, 20),
       ", elevation ", worst_bin_z(el, 0.0, 8.0, 20));
  EXPECT_NEAR(c.mean(), 30.0, 0.7);
  EXPECT_NEAR(c.sd() * c.sd(), 30.0, 5.0);
  ASSERT_GT(range.size(), 20000u);
  EXPECT_GT(*std::min_element(range.begin(), range.end()), 0.0);
  EXPECT_LE(*std::max_element(range.begin(), range.end()), 220000.0);
  EXPECT_GE(*std::min_element(el.begin(), el.end()), 0.0);
  EXPECT_LE(*std::max_element(el.begin(), el.end()), 8.0);
  EXPECT_GE(*std::min_element(az.begin(), az.end()), 0.0);
  EXPECT_LT(*std::max_element(az.begin(), az.end()), 360.0);
  // uniform: 20 bins each within 4.5 standard deviations, means at the middle
  EXPECT_LT(worst_bin_z(range, 0.0, 220000.0, 20), 4.5);
  EXPECT_LT(worst_bin_z(az, 0.0, 360.0, 20), 4.5);
  EXPECT_LT(worst_bin_z(el, 0.0, 8.0, 20), 4.5);
  Stats rs;
  for (double x : range) rs.add(x);
  EXPECT_NEAR(rs.mean(), 110000.0, 1500.0);
  EXPECT_NEAR(rs.sd(), 220000.0 / std::sqrt(12.0), 1500.0);
}

TEST(FalseAlarms, NoneByDefault) {
  for (const char* name : {"drift-step", "modes-faulty-adsb"})
    for (const auto& sp : bundled(name).sim.radars[0].plots) ASSERT_FALSE(sp.false_alarm) << name;
}

// --- radar.mode_s, radar.mode_c -----------------------------------------------------------------

TEST(ModeS, CooperativeFlightsPlotsCarryTheirAddress) {
  const SimOutput& o = bundled("multi-radar").sim;  // radar 22 is Mode S, 10 % non-cooperative
  std::size_t coop = 0, noncoop = 0;
  for (const auto& sp : o.radars[1].plots) {
    const SimFlight& f = o.flights[sp.flight];
    if (f.cooperative) {
      ASSERT_TRUE(sp.plot.has_address);
      ASSERT_EQ(sp.plot.address, f.icao24);
      ++coop;
    } else {
      ASSERT_FALSE(sp.plot.has_address);
      ++noncoop;
    }
  }
  EXPECT_GT(coop, 1000u);
  EXPECT_GT(noncoop, 100u);
  for (const auto& sp : o.radars[0].plots) ASSERT_FALSE(sp.plot.has_address);  // radar 21 is not
}

TEST(ModeC, PressureAltitudeIsTrueHeightMinusOffsetIn25FtSteps) {
  const SimOutput& o = bundled("modes-faulty-adsb").sim;  // offset 150 m
  Stats err;
  for (const auto& sp : o.radars[0].plots) {
    ASSERT_TRUE(sp.plot.has_mode_c);
    const double q = sp.plot.mode_c_height_m / kFt25;
    ASSERT_NEAR(q, std::round(q), 1e-9);
    const double truth = o.paths[sp.flight].geodetic(sp.true_time).height_m - 150.0;
    ASSERT_LE(std::abs(sp.plot.mode_c_height_m - truth), kFt25 / 2 + 1e-9);
    ASSERT_NEAR(sp.plot.mode_c_height_m, std::round(truth / kFt25) * kFt25, 1e-6);
    err.add(sp.plot.mode_c_height_m - truth);
  }
  EXPECT_GT(err.n, 10000);
  EXPECT_GT(err.sd(), 0.5);  // really rounded to the 25 ft grid, not the truth
  for (const auto& sp : bundled("drift-step").sim.radars[0].plots) ASSERT_FALSE(sp.plot.has_mode_c);
}

// --- radar.elevation ----------------------------------------------------------------------------

TEST(Elevation, TwoDRadarReportsNoElevation) {
  const SimRun& r = bundled("enroute-2d");  // 2-D, Mode C offset 120 m, azimuth offset 0.12 deg
  Stats az;
  std::size_t n = 0;
  for (const auto& sp : r.sim.radars[0].plots) {
    ASSERT_EQ(sp.plot.elevation_source, ElevationSource::kNone);
    ASSERT_EQ(sp.plot.polar.elevation_deg, 0.0);
    ASSERT_TRUE(sp.plot.has_mode_c);
    EXPECT_LE(std::abs(sp.plot.mode_c_height_m - (r.sim.paths[sp.flight].geodetic(sp.true_time).height_m - 120.0)),
              kFt25 / 2 + 1e-9);
    EXPECT_GT(sp.true_polar.elevation_deg, -1e-9);  // the truth still has its elevation
    az.add(wrap_180(sp.plot.polar.azimuth_deg - sp.true_polar.azimuth_deg));
    ++n;
  }
  EXPECT_GT(n, 10000u);
  EXPECT_NEAR(az.mean(), 0.12, 0.002);  // range and azimuth as before
  EXPECT_NEAR(az.sd(), 0.07, 0.002);
  ASSERT_TRUE(r.scenario.radars[0].nominal_accuracy);
  EXPECT_DOUBLE_EQ(r.scenario.radars[0].nominal_accuracy->azimuth_sigma_deg, 0.08);
}

// --- radar.refraction ---------------------------------------------------------------------------

TEST(Refraction, MeasuredElevationIsTheApparentOne) {
  // primary-polar without elevation bias and noise: measured − true elevation is the refraction
  nlohmann::json j = scenario_json("primary-polar");
  j["radar_error"]["polar"]["elevation_offset_deg"] = 0.0;
  j["radar_error"]["polar"]["elevation_sigma_deg"] = 0.0;
  const SimOutput straight = simulate_file(load_scenario(write_scenario(j)));
  j["radar"]["refraction"] = "4/3-earth";
  const SimOutput bent = simulate_file(load_scenario(write_scenario(j)));
  ASSERT_EQ(bent.radars[0].plots.size(), straight.radars[0].plots.size());
  Stats near100, near250;
  for (std::size_t i = 0; i < bent.radars[0].plots.size(); ++i) {
    const SimPlot& b = bent.radars[0].plots[i];
    const SimPlot& s = straight.radars[0].plots[i];
    ASSERT_EQ(s.plot.polar.elevation_deg, s.true_polar.elevation_deg);
    ASSERT_EQ(b.true_polar.elevation_deg, s.true_polar.elevation_deg);  // same truth, same draws
    ASSERT_EQ(b.plot.polar.range_m, s.plot.polar.range_m);
    ASSERT_NEAR(b.plot.polar.elevation_deg, apparent_elevation_deg(b.true_polar.range_m, b.true_polar.elevation_deg), 1e-12);
    const double d = b.plot.polar.elevation_deg - b.true_polar.elevation_deg;
    const double R = b.true_polar.range_m;
    if (std::abs(R - 1e5) < 5e3) near100.add(d);
    if (std::abs(R - 2.4e5) < 5e3) near250.add(d);
  }
  // about R/(8a) cos ε: 0.11 deg at 100 km, 0.27 deg at 240 km
  note("refraction: measured − true elevation ", near100.mean(), " deg at 100 km, ", near250.mean(), " deg at 240 km");
  EXPECT_NEAR(near100.mean(), 0.112, 0.006);
  EXPECT_NEAR(near250.mean(), 0.27, 0.01);
}

TEST(Refraction, CartesianModelMovesTheTruthBeforeItsError) {
  nlohmann::json j = scenario_json("paper-s1");
  j["radar"]["refraction"] = "4/3-earth";
  auto& c = j["radar_error"]["cartesian"];
  c["offset_m"] = {0.0, 0.0, 0.0};
  c["noise_sigma_m"] = {0.0, 0.0, 0.0};
  const SimOutput o = simulate_file(load_scenario(write_scenario(j)));
  ASSERT_GT(o.radars[0].plots.size(), 1000u);
  for (const auto& sp : o.radars[0].plots) {
    ASSERT_NEAR(sp.plot.polar.elevation_deg, apparent_elevation_deg(sp.true_polar.range_m, sp.true_polar.elevation_deg), 1e-9);
    ASSERT_NEAR(sp.plot.polar.range_m, sp.true_polar.range_m, 1e-6);
  }
}

// --- radar_error.polar drift_per_hour and steps -----------------------------------------------

TEST(BiasChange, DriftAndStepFollowTheExactRule) {
  const SimRun& r = bundled("drift-step");  // azimuth 0.2 deg + 0.06 deg/h; at 3000 s: azimuth −0.1, range −20 m
  const Time t0 = r.scenario.traffic.start_unix_s;
  const SimRadar& radar = r.sim.radars[0];
  ASSERT_EQ(radar.bias.step_times(), std::vector<Time>{t0 + 3000.0});
  Stats az_before, az_after, rg_before, rg_after, az_resid, rg_resid;
  for (const auto& sp : radar.plots) {
    const double t = sp.true_time - t0;
    const double daz = wrap_180(sp.plot.polar.azimuth_deg - sp.true_polar.azimuth_deg);
    const double drg = sp.plot.polar.range_m - sp.true_polar.range_m;  // gain 1
    // the truth as the format defines it, written out here independently of TrueBias
    const double az_true = (t < 3000.0 ? 0.2 : -0.1) + 0.06 * t / 3600.0;
    const double rg_true = t < 3000.0 ? 50.0 : -20.0;
    const Bias b = radar.bias.at(sp.true_time);
    ASSERT_NEAR(b.polar.azimuth_offset_deg, az_true, 1e-12);
    ASSERT_EQ(b.polar.range_offset_m, rg_true);
    az_resid.add(daz - az_true);
    rg_resid.add(drg - rg_true);
    if (t >= 2400 && t < 3000) az_before.add(daz), rg_before.add(drg);
    if (t >= 3000 && t < 3600) az_after.add(daz), rg_after.add(drg);
  }
  note("drift-step: azimuth error − true bias ", az_resid.mean(), " ± ", az_resid.sd(), " deg; jump at the step ",
       az_after.mean() - az_before.mean(), " deg, ", rg_after.mean() - rg_before.mean(), " m");
  EXPECT_NEAR(az_resid.mean(), 0.0, 0.002);
  EXPECT_NEAR(az_resid.sd(), 0.1, 0.002);
  EXPECT_NEAR(rg_resid.mean(), 0.0, 0.5);
  // the jump at the step: −0.3 deg (+ 10 minutes of drift: 0.01 deg), −70 m
  EXPECT_NEAR(az_after.mean() - az_before.mean(), -0.3 + 0.01, 0.01);
  EXPECT_NEAR(rg_after.mean() - rg_before.mean(), -70.0, 3.0);
  // and the drift alone over the last hour (no step in it): +0.06 deg
  Stats first, last;
  for (const auto& sp : radar.plots) {
    const double t = sp.true_time - t0;
    const double daz = wrap_180(sp.plot.polar.azimuth_deg - sp.true_polar.azimuth_deg);
    if (t >= 3600 && t < 4200) first.add(daz);
    if (t >= 6600 && t < 7200) last.add(daz);
  }
  EXPECT_NEAR(last.mean() - first.mean(), 0.05, 0.006);  // 50 minutes apart
}

// --- adsb_error.nacp and adsb_faults ----------------------------------------------------------

TEST(AdsbFaults, EachFaultAffectsExactlyItsFlightsAsSpecified) {
  const SimRun& r = bundled("modes-faulty-adsb");
  const SimOutput& o = r.sim;
  std::map<AdsbFaultKind, std::vector<std::size_t>> by_kind;
  std::set<std::size_t> involved;  // faulty flights and ghost sources
  for (std::size_t i = 0; i < o.flights.size(); ++i) {
    const SimFlight& f = o.flights[i];
    if (f.fault == AdsbFaultKind::kNone) continue;
    EXPECT_TRUE(f.cooperative);
    by_kind[f.fault].push_back(i);
    EXPECT_TRUE(involved.insert(f.ghost ? f.ghost_of : i).second) << "flight " << i << " in two faults";
  }
  EXPECT_EQ(by_kind[AdsbFaultKind::kPositionOffset].size(), 2u);
  EXPECT_EQ(by_kind[AdsbFaultKind::kTimeOffset].size(), 1u);
  EXPECT_EQ(by_kind[AdsbFaultKind::kBaroAsGeometric].size(), 1u);
  EXPECT_EQ(by_kind[AdsbFaultKind::kDegraded].size(), 1u);
  EXPECT_EQ(by_kind[AdsbFaultKind::kGhost].size(), 1u);
  EXPECT_EQ(involved.size(), 6u);

  std::map<std::size_t, std::vector<const SimAdsb*>> reports;
  for (const auto& a : o.adsb) reports[a.flight].push_back(&a);
  const Time t0 = r.scenario.traffic.start_unix_s;
  for (const auto& [i, v] : reports) {
    const SimFlight& f = o.flights[i];
    const TruthPath& path = o.paths[i];
    ASSERT_FALSE(v.empty());
    Stats e, n, u, h_err;
    for (const SimAdsb* a : v) {
      const AdsbReport& rep = a->report;
      const Time truth_time = f.fault == AdsbFaultKind::kTimeOffset ? rep.time - 1.5 : rep.time;
      ASSERT_NEAR(std::remainder(truth_time - t0, 1.0), 0.0, 1e-6);  // true times on the ADS-B grid
      const Geodetic g = path.geodetic(truth_time);
      const Vec3 d = local_offset(g, rep.position);
      e.add(d.x()), n.add(d.y()), u.add(d.z());
      EXPECT_EQ(rep.nacp, f.fault == AdsbFaultKind::kDegraded ? 5 : 9);
      if (f.fault == AdsbFaultKind::kBaroAsGeometric) {
        ASSERT_NEAR(rep.position.height_m, g.height_m - 150.0, 1e-6);
        ASSERT_NEAR(rep.baro_height_m, g.height_m - 150.0, 1e-6);
      } else {
        ASSERT_NEAR(rep.baro_height_m, g.height_m, 1e-6);
      }
      if (f.fault == AdsbFaultKind::kTimeOffset) h_err.add(local_offset(path.geodetic(rep.time), rep.position).head<2>().norm());
    }
    const double sig = f.fault == AdsbFaultKind::kDegraded ? 150.0 : 5.0;
    const double tol = 4.0 * sig / std::sqrt(e.n) + 0.2;
    Vec3 expect = Vec3::Zero();
    if (f.fault == AdsbFaultKind::kPositionOffset) expect = Vec3(400.0, -250.0, 0.0);
    if (f.fault == AdsbFaultKind::kBaroAsGeometric) expect.z() = -150.0;
    if (f.fault != AdsbFaultKind::kNone)
      note(to_string(f.fault), " flight ", i, ": ", v.size(), " reports, offset [", e.mean(), ", ", n.mean(), ", ", u.mean(),
           "] m, horizontal sd ", e.sd(), "/", n.sd(), " m, NACp ", int(v.front()->report.nacp),
           f.fault == AdsbFaultKind::kTimeOffset ? ", vs the truth at the reported time " : "",
           f.fault == AdsbFaultKind::kTimeOffset ? std::to_string(h_err.mean()) + " m" : "");
    EXPECT_NEAR(e.mean(), expect.x(), tol) << "flight " << i;
    EXPECT_NEAR(n.mean(), expect.y(), tol) << "flight " << i;
    if (f.fault != AdsbFaultKind::kBaroAsGeometric) {
      EXPECT_NEAR(u.mean(), expect.z(), 4.0 * 8.0 / std::sqrt(u.n) + 0.2);
    }
    if (e.n > 200) {
      EXPECT_NEAR(e.sd(), sig, 0.15 * sig) << "flight " << i;
      EXPECT_NEAR(n.sd(), sig, 0.15 * sig) << "flight " << i;
    }
    if (f.fault == AdsbFaultKind::kTimeOffset) {
      EXPECT_GT(h_err.mean(), 150.0);  // 1.5 s at airliner speed
    }
  }
}

TEST(AdsbFaults, GhostsExistOnlyInAdsbWithFreshAddresses) {
  const SimRun& r = bundled("modes-faulty-adsb");
  const SimOutput& o = r.sim;
  std::set<Icao24> in_slice;
  const std::string csv = read_maybe_gzip(r.scenario.traffic.source);
  for (const auto& f : parse_trajectory_csv(csv, r.scenario.traffic.start_unix_s,
                                            r.scenario.traffic.start_unix_s + r.scenario.traffic.duration_s))
    in_slice.insert(f.icao24);
  std::size_t ghosts = 0;
  for (std::size_t i = 0; i < o.flights.size(); ++i) {
    const SimFlight& g = o.flights[i];
    if (!g.ghost) continue;
    ++ghosts;
    EXPECT_EQ(g.fault, AdsbFaultKind::kGhost);
    EXPECT_TRUE(g.cooperative);
    ASSERT_LT(g.ghost_of, o.flights.size());
    const SimFlight& src = o.flights[g.ghost_of];
    EXPECT_FALSE(src.ghost);
    EXPECT_EQ(src.fault, AdsbFaultKind::kNone);  // the copied flight reports normally
    EXPECT_EQ(in_slice.count(g.icao24), 0u) << "ghost address " << g.icao24 << " is a real one";
    for (const auto& sr : o.radars)
      for (const auto& sp : sr.plots) ASSERT_NE(sp.flight, i) << "a ghost has no radar echo";
    // its reports: the copied flight's truth shifted by [3000, 2000, 0] m in the local frame
    Stats e, n, u;
    std::size_t count = 0, src_count = 0;
    for (const auto& a : o.adsb) {
      src_count += a.flight == g.ghost_of;
      if (a.flight != i) continue;
      ++count;
      EXPECT_EQ(a.report.icao24, g.icao24);
      EXPECT_EQ(a.report.nacp, 9);
      const Vec3 d = local_offset(o.paths[g.ghost_of].geodetic(a.report.time), a.report.position);
      e.add(d.x()), n.add(d.y()), u.add(d.z());
    }
    EXPECT_EQ(count, src_count);
    EXPECT_NEAR(e.mean(), 3000.0, 3.0);
    EXPECT_NEAR(n.mean(), 2000.0, 3.0);
    EXPECT_NEAR(u.mean(), 0.0, 3.0);
  }
  EXPECT_EQ(ghosts, 1u);
}

TEST(AdsbFaults, TooManyFaultyFlightsIsAnErrorNamingTheFault) {
  nlohmann::json j = scenario_json("modes-faulty-adsb");
  j["adsb_faults"][4]["flights"] = 90;  // the degraded fault: more than the cooperative flights left
  const Scenario sc = load_scenario(write_scenario(j));
  try {
    simulate_file(sc);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("adsb_faults[4].flights"), std::string::npos) << e.what();
  }
}

TEST(AdsbNacp, EveryReportCarriesTheScenariosNacp) {
  nlohmann::json j = scenario_json("e2e-short");
  j["adsb_error"]["nacp"] = 7;
  const SimOutput o = simulate_file(load_scenario(write_scenario(j)));
  ASSERT_FALSE(o.adsb.empty());
  for (const auto& a : o.adsb) ASSERT_EQ(a.report.nacp, 7);
  for (const auto& a : bundled("drift-step").sim.adsb) ASSERT_EQ(a.report.nacp, 9);  // the default
}

// --- radars ---------------------------------------------------------------------------------------

TEST(SeveralRadars, ShareTrafficAndAdsbAndDrawIndependentNoise) {
  const SimRun& r = bundled("multi-radar");
  const SimOutput& o = r.sim;
  ASSERT_EQ(o.radars.size(), 3u);
  const SensorId ids[3] = {21, 22, 23};
  std::vector<std::set<std::size_t>> seen(3);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(o.radars[k].radar.id, ids[k]);
    for (const auto& sp : o.radars[k].plots) {
      ASSERT_EQ(sp.plot.sensor, ids[k]);
      seen[k].insert(sp.flight);
      // each radar's truth is in its own frame
      ASSERT_LT((sp.true_enu - o.paths[sp.flight].position(RadarFrame(o.radars[k].radar.site), sp.true_time)).norm(), 1e-6);
    }
    EXPECT_GT(seen[k].size(), 30u);
    EXPECT_TRUE(std::is_sorted(o.radars[k].plots.begin(), o.radars[k].plots.end(),
                               [](const SimPlot& a, const SimPlot& b) { return a.plot.time < b.plot.time; }));
  }
  // max_tracks counts coverage of any radar: every flight is seen by some radar, not all by each
  std::set<std::size_t> any;
  for (const auto& flights_seen : seen) any.insert(flights_seen.begin(), flights_seen.end());
  EXPECT_EQ(any.size(), o.flights.size());
  EXPECT_LT(seen[0].size(), o.flights.size());
  for (std::size_t i = 0; i < o.flights.size(); ++i) EXPECT_GT(o.flights[i].time_in_coverage_s, 0.0);
  // one ADS-B picture: every cooperative flight reports, whichever radar sees it
  std::set<std::size_t> reporting;
  for (const auto& a : o.adsb) reporting.insert(a.flight);
  for (std::size_t i = 0; i < o.flights.size(); ++i) EXPECT_EQ(reporting.count(i) > 0, o.flights[i].cooperative);
  // noise: each radar's statistics are its own, and the two polar radars' draws are uncorrelated
  auto range_z = [&](std::size_t k) {
    const SimRadar& sr = o.radars[k];
    std::vector<const SimPlot*> v;
    for (const auto& sp : sr.plots) v.push_back(&sp);
    std::sort(v.begin(), v.end(), [](const SimPlot* a, const SimPlot* b) {  // the order of the draws
      return a->flight != b->flight ? a->flight < b->flight : a->true_time < b->true_time;
    });
    std::vector<double> z;
    for (const SimPlot* sp : v) {
      const Corrected d = distort(sr.bias.at(sp->true_time), sp->true_time, sp->true_polar);
      z.push_back((sp->plot.polar.range_m - d.polar.range_m) / sr.radar.polar->range_sigma_m);
    }
    return z;
  };
  const auto z0 = range_z(0), z1 = range_z(1);
  Stats s0, s1;
  for (double z : z0) s0.add(z);
  for (double z : z1) s1.add(z);
  EXPECT_NEAR(s0.sd(), 1.0, 0.03);
  EXPECT_NEAR(s1.sd(), 1.0, 0.03);
  const std::size_t m = std::min(z0.size(), z1.size());
  double c = 0;
  for (std::size_t i = 0; i < m; ++i) c += z0[i] * z1[i];
  EXPECT_LT(std::abs(c / static_cast<double>(m)), 4.0 / std::sqrt(static_cast<double>(m)));
  note("multi-radar: ", o.flights.size(), " flights, plots ", o.radars[0].plots.size(), "/", o.radars[1].plots.size(), "/",
       o.radars[2].plots.size(), ", range noise sd/sigma ", s0.sd(), " and ", s1.sd(), ", correlation of the draws ",
       c / static_cast<double>(m), " over ", m);
  // the Cartesian radar: 60/60/90 m noise about R·true + offset
  const Bias rigid = o.radars[2].bias.base();
  ASSERT_EQ(rigid.model, BiasModel::kRigid);
  Stats ex, ez;
  for (const auto& sp : o.radars[2].plots) {
    const Vec3 e = polar_to_enu(sp.plot.polar) - (rigid.rigid.rotation * sp.true_enu + rigid.rigid.translation_m);
    ex.add(e.x()), ez.add(e.z());
  }
  EXPECT_NEAR(ex.sd(), 60.0, 2.0);
  EXPECT_NEAR(ez.sd(), 90.0, 3.0);
  // each radar numbers its own tracks
  std::map<std::size_t, TrackNumber> tn0, tn1;
  for (const auto& sp : o.radars[0].plots) tn0[sp.flight] = sp.plot.track_number;
  for (const auto& sp : o.radars[1].plots) tn1[sp.flight] = sp.plot.track_number;
  int same = 0, both = 0;
  for (const auto& [f, tn] : tn0)
    if (tn1.count(f)) ++both, same += tn1[f] == tn;
  EXPECT_GT(both, 10);
  EXPECT_LT(same, both / 4);
}
