// radreg-bench's traffic: straight-line flights through the coverage, simulated by lib/sim (the
// scenario simulator: beam-crossing plot times, the radar's polar bias applied by
// geo/correction.hpp's distort, Gaussian noise, Mode C), as an endless stream.
//
// `tracks` slots, slot s seen by radar s % radars only; each slot flies straight lines of
// `lifetime_s` (staggered, so that tracks end and start all the time), each line a new radar
// track number 1 + s + tracks * generation (slot_of_track inverts it). Every adsb_every-th track
// of each radar also broadcasts ADS-B (noise free, every adsb_period_s). The stream is simulated
// in chunks of data time (kChunkPlots of scans) as the bench asks for plots; prepare() simulates
// ahead, so that nothing is simulated while a paced phase runs.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "geo/frames.hpp"
#include "sim/scenario.hpp"
#include "types/samples.hpp"

namespace radreg::bench {

/// The bias and noise of every bench radar (lib/sim's polar radar_error).
PolarError bench_radar_error();

struct TrafficConfig {
  std::vector<Geodetic> sites;   ///< radar i has sensor id i+1
  int tracks = 1000;             ///< simultaneous tracks (slots), over all radars (slot % radars)
  double scan_s = 4.0;           ///< each track has one plot per scan
  int adsb_every = 10;           ///< every n-th track of each radar also broadcasts ADS-B
  double adsb_period_s = 2.0;
  double lifetime_s = 1200.0;    ///< a slot's straight line lasts this long (then a new track)
  double no_end_s = 0.0;         ///< no straight line ends in the first no_end_s of data time
  Time t0 = 1.7e9;
  std::uint64_t seed = 1;
  PolarError error = bench_radar_error();
};

class Traffic {
 public:
  explicit Traffic(TrafficConfig c);
  const TrafficConfig& config() const { return c_; }
  int adsb_aircraft() const { return n_adsb_; }
  /// Plots per second of data time (one per track and scan).
  double plot_data_rate() const { return c_.tracks / c_.scan_s; }

  /// Plot j of the stream (j counts from 0, in time order) and ADS-B report m (likewise).
  const RadarPlot& plot(std::uint64_t j);
  const AdsbReport& adsb(std::uint64_t m);
  Time plot_time(std::uint64_t j) { return plot(j).time; }
  Time adsb_time(std::uint64_t m) { return adsb(m).time; }
  int slot_of_track(TrackNumber tn) const { return static_cast<int>((tn - 1) % static_cast<TrackNumber>(c_.tracks)); }

  /// Simulates ahead: plots up to j_end (exclusive) and the ADS-B reports up to the last one's time.
  void prepare(std::uint64_t j_end);
  /// Forgets plots before j and ADS-B reports before m (already published).
  void release_before(std::uint64_t j, std::uint64_t m);

 private:
  struct Line {
    int slot = 0;
    std::int64_t gen = 0;
    Time begin = 0, end = 0;  ///< the straight line's life, [begin, end)
    Vec3 p0, v;               ///< ENU position at the closest approach (time tc), velocity
    Time tc = 0;
  };
  Line line(int s, std::int64_t gen) const;
  std::int64_t gen_at(int s, Time t) const;
  /// Simulates the next chunk of data time and appends its plots and reports.
  void next_chunk();

  TrafficConfig c_;
  std::vector<RadarFrame> frames_;
  std::vector<double> off_;     ///< per slot: phase of its life cycle, [0, lifetime)
  std::vector<bool> adsb_slot_;
  int n_adsb_ = 0;
  double chunk_s_ = 0;
  std::uint64_t chunks_ = 0;
  std::deque<RadarPlot> plots_;
  std::deque<AdsbReport> adsb_;
  std::uint64_t plots_base_ = 0, adsb_base_ = 0;  ///< stream index of the deques' fronts
};

}  // namespace radreg::bench
