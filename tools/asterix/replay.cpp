#include "replay.hpp"

#include <algorithm>
#include <thread>

#include "asterix/decoder.hpp"
#include "asterix/time_of_day.hpp"

namespace radreg::bridge {

namespace ax = radreg::asterix;

std::vector<ReplayUnit> pcap_units(const ax::PcapCapture& cap, int udp_port) {
  std::vector<ReplayUnit> units;
  for (const auto& d : cap.datagrams)
    if (udp_port < 0 || d.dst_port == udp_port) units.push_back({d.payload, d.time, TimeReference{d.time, std::nullopt}});
  return units;
}

std::vector<ReplayUnit> gps_units(const ax::BlockRecording& rec) {
  std::vector<ReplayUnit> units;
  for (const auto& b : rec.blocks) units.push_back({b.bytes, b.recording_tod_s, TimeReference{std::nullopt, b.recording_tod_s}});
  return units;
}

std::vector<ReplayUnit> ast_units(const ax::BlockRecording& rec) {
  std::vector<ReplayUnit> units;
  for (const auto& b : rec.blocks) units.push_back({b.bytes, first_tod(b.bytes), TimeReference{}});
  return units;
}

std::optional<double> first_tod(std::span<const std::uint8_t> bytes) {
  const ax::DecodeResult r = ax::decode(bytes);
  for (const auto& rec : r.records) {
    if (const auto* a = std::get_if<ax::cat048::Record>(&rec.value); a && a->time_of_day_s) return a->time_of_day_s;
    if (const auto* b = std::get_if<ax::cat021::Record>(&rec.value)) {
      if (b->toa_position_s) return b->toa_position_s;
      if (b->tomr_position_s) return b->tomr_position_s;
    }
    if (const auto* c = std::get_if<ax::cat034::Record>(&rec.value); c && c->time_of_day_s) return c->time_of_day_s;
  }
  return std::nullopt;
}

ReplayPacer::Clock::time_point ReplayPacer::due(const ReplayUnit& u) {
  if (!(speed_ > 0) || !u.pace_s) return slot_;
  // the instant nearest the previous one: a time of day that rolled over midnight goes on
  const double p = prev_pace_ ? ax::resolve_time_of_day(*u.pace_s, *prev_pace_) : *u.pace_s;
  prev_pace_ = p;
  if (!pace0_) pace0_ = p;
  const auto at = t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((p - *pace0_) / speed_));
  return std::max(at, slot_);
}

void ReplayPacer::wait(const ReplayUnit& u) { std::this_thread::sleep_until(due(u)); }

void ReplayPacer::published(std::uint64_t samples) {
  slot_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(min_gap_s_ * static_cast<double>(samples)));
}

}  // namespace radreg::bridge
