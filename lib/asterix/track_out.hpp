// radreg's corrected, filtered tracks as ASTERIX CAT062 system tracks: the pure conversion
// FilteredTrack -> cat062::Record (radreg-asterix-out sends the records; encoder.hpp encodes).
//
// One record per FilteredTrack update, with:
//   I010  the SDPS's SAC/SIC (configured)            I015  service identification (configured)
//   I070  time of track information: the UTC time of day of the state (LSB 1/128 s)
//   I105  WGS-84 position of the filtered state (LSB 180/2^25 deg, ~0.6 m)
//   I185  Cartesian velocity, x east / y north at the *target* (the radar ENU velocity rotated
//         into the target's local frame; LSB 1/4 m/s), the vertical component is dropped
//   I040  the system track number (16 bits, SystemTrackNumbers below)
//   I380  ADR: the associated ADS-B flight's ICAO address, else the Mode S address seen on the
//         radar's plots; absent when neither is known
//   I080  monosensor (MON), confirmed; TSB on the first message of a system track number
//   I290  TRK: the track's age (time since its first update on this output; 63.75 s = "or more")
// Not sent, since a FilteredTrack does not carry them: the ages of the other sensor kinds
// (I290 PSR/SSR/MDS/ES: which detection updated the track is not on the topic), I100 (no system
// plane), I130/I135 (the height's source is not on the topic), TSE (an ended track sends no sample).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "asterix/cat062.hpp"
#include "types/track.hpp"

namespace radreg::asterix {

struct TrackOutConfig {
  DataSourceId sdps{0, 1};       ///< I062/010 of the records
  std::uint8_t service_id = 1;   ///< I062/015
  /// A system track number is released when its track has not been updated for this long (data
  /// time of the updates), so that 16 bits suffice for any number of tracks over time.
  double release_after_s = 120.0;
};

/// The 16-bit I062/040 numbers of radreg's tracks. radreg's track numbers are 32 bits (the
/// radar's own, or radreg's from 2^31 up) and per sensor: each (sensor, number, owner) gets a
/// system track number 1..65535 at its first update, kept while it updates, released after
/// `release_after_s` of silence and then reused in turn (the least recently freed last).
/// Pure: time is the updates' data time.
class SystemTrackNumbers {
 public:
  explicit SystemTrackNumbers(double release_after_s = 120.0) : release_after_s_(release_after_s) {}

  struct Assigned {
    std::uint16_t number = 0;
    bool first = false;      ///< the first update of this system track
    Time started = 0.0;      ///< time of the track's first update
  };
  /// The number of the track of `t` (assigning one on its first update); nullopt when all 65535
  /// numbers are held by live tracks.
  std::optional<Assigned> assign(const FilteredTrack& t);
  std::size_t live() const { return by_key_.size(); }

 private:
  void release_silent(Time now);
  using Key = std::tuple<SensorId, TrackNumber, NumberOwner>;
  struct Entry {
    std::uint16_t number;
    Time started, last;
  };
  double release_after_s_;
  std::map<Key, Entry> by_key_;
  std::vector<bool> used_ = std::vector<bool>(65536, false);
  std::uint32_t next_ = 1;
  std::optional<Time> last_sweep_;
};

/// The velocity of `t` as I062/185 wants it: east and north components (m/s) in the local frame
/// at the target. The radar's site is recovered from the position and its radar ENU offset (a
/// FilteredTrack carries both), then the ENU velocity is rotated from the site's frame to the
/// target's (at 200 km the two norths differ by up to ~1.8 deg).
Eigen::Vector2d velocity_at_target(const FilteredTrack& t);

/// The CAT062 record of one update (`n` from SystemTrackNumbers::assign). The values are as
/// `t` has them: out-of-range ones (e.g. a velocity beyond +-8192 m/s) fail in the encoder.
cat062::Record to_cat062(const FilteredTrack& t, const TrackOutConfig& c, const SystemTrackNumbers::Assigned& n);

}  // namespace radreg::asterix
