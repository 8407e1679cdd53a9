// The data clock (input.time_reference = "data"): the time the samples themselves say it is,
// robust to a source that lies. Every source (a radar, an ADS-B flight) keeps the times of its
// last few samples, and its time is their median; the clock is the (lower) median of the
// sources' times. So a single forged sample — a report stamped 1e12, or a stream walked
// forward 29 s per sample from one forged address — moves neither its source's time nor the
// clock while the other sources are honest; it falls outside the window around the clock and is
// rejected (time_future). Every sample with a finite time is noted, accepted or not (a clock
// poisoned at start-up, before the honest sources spoke, recovers as soon as they do).
//
// A source that has gone silent (a flight that landed, an ADS-B receiver that died) stops
// counting once it missed max(256, 4 x sources) samples of the others, and is forgotten after
// four times that; at most max_sources are kept, the longest silent dropped first: memory is
// bounded whatever arrives. Silence is counted in samples, not in time: the clock has no other
// time than the samples'.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace radreg {

class DataClock {
 public:
  struct Config {
    std::size_t max_sources = 4096;
  };
  static constexpr std::size_t kPerSource = 5;  ///< sample times kept per source

  DataClock() : DataClock(Config{}) {}
  explicit DataClock(Config c) : cfg_(c) {}

  /// A source key: radars and ADS-B flights in separate ranges.
  static std::uint64_t radar_source(std::uint32_t sensor) { return (1ull << 32) | sensor; }
  static std::uint64_t adsb_source(std::uint32_t icao24) { return (2ull << 32) | icao24; }

  /// Whether any source has spoken (before that every time is acceptable), and the clock.
  bool ready() const;
  double now() const;
  /// Notes a sample's time for its source (every sample with a finite time).
  void note(std::uint64_t source, double t);
  /// Live sources (for the status).
  std::size_t sources() const;

 private:
  struct Source {
    std::array<double, kPerSource> times{};
    std::size_t n = 0, next = 0;
    std::uint64_t last_seq = 0;  ///< the sample count when it last spoke
    double median() const;
  };
  void refresh_locked();
  Config cfg_;
  mutable std::mutex mu_;
  std::unordered_map<std::uint64_t, Source> sources_;
  std::vector<double> scratch_;
  double clock_ = 0.0;
  bool ready_ = false;
  std::uint64_t seq_ = 0;
  std::size_t since_refresh_ = 0;
};

}  // namespace radreg
