// radreg-asterix's replays: the units of a recording (a pcap datagram or a recorded block) with
// the times they come with, and the pacing of a replay (--speed, --max-rate).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "asterix/recording.hpp"
#include "bridge.hpp"

namespace radreg::bridge {

/// One unit of replayed input.
struct ReplayUnit {
  std::span<const std::uint8_t> bytes;
  std::optional<double> pace_s;  ///< when it was recorded (an absolute time or a time of day), for --speed
  TimeReference reference;       ///< what Bridge::process resolves its times against
};

/// The datagrams of a capture (to `udp_port` only, when >= 0): paced by and referenced to the
/// capture time.
std::vector<ReplayUnit> pcap_units(const asterix::PcapCapture& cap, int udp_port);
/// The blocks of a .gps recording: paced by the trailer's recording time of day, which is also
/// their time reference (TimeReference::recording_tod_s: CAT001's truncated times resolve against it).
std::vector<ReplayUnit> gps_units(const asterix::BlockRecording& rec);
/// The blocks of a raw .ast recording: paced by the first time of day of their records; no reference.
std::vector<ReplayUnit> ast_units(const asterix::BlockRecording& rec);

/// First time of day in a buffer's CAT048/021/034 records.
std::optional<double> first_tod(std::span<const std::uint8_t> bytes);

/// Paces a replay: a unit is due `speed` times faster than recorded (speed 0: as soon as
/// possible), and after a unit that published n samples the next waits n / max_rate s.
class ReplayPacer {
 public:
  using Clock = std::chrono::steady_clock;
  ReplayPacer(double speed, double max_rate, Clock::time_point t0) : speed_(speed), min_gap_s_(1.0 / max_rate), t0_(t0), slot_(t0) {}
  /// The instant unit `u` is due (recording times of day unwrapped over midnight).
  Clock::time_point due(const ReplayUnit& u);
  /// Sleeps until due(u).
  void wait(const ReplayUnit& u);
  /// After the unit: it published `samples` samples.
  void published(std::uint64_t samples);

 private:
  double speed_, min_gap_s_;
  Clock::time_point t0_, slot_;
  std::optional<double> pace0_, prev_pace_;
};

}  // namespace radreg::bridge
