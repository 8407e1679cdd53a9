// ASTERIX Category 002 (monoradar service messages, the legacy companion of CAT001 that CAT034
// replaced), editions 1.0-1.1: value types of the decoded items.
//   UAP: 010 000 020 030 041 050 060 070 100 090 080 - SP RFS
// Every item is decoded except SP (skipped) and RFS (its extent is followed, its items are not
// decoded). Conventions: see common.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "asterix/common.hpp"

namespace radreg::asterix::cat002 {

inline constexpr int kCategory = 2;

/// One repetition of I002/070 Plot count values.
struct PlotCount {
  bool antenna_2 = false;  ///< A: counter for antenna 2
  std::uint8_t ident = 0;  ///< IDENT: 1 sole primary plots, 2 sole SSR plots, 3 combined plots
  std::uint16_t count = 0;  ///< COUNTER, 10 bits
  bool operator==(const PlotCount&) const = default;
};

/// I002/100 Dynamic window type 1: a polar window whose meaning the message type gives.
struct PolarWindow {
  double rho_start_nm = 0.0;  ///< LSB 1/128 NM, [0, 512)
  double rho_end_nm = 0.0;
  double theta_start_deg = 0.0;  ///< degrees clockwise from north, LSB 360/2^16
  double theta_end_deg = 0.0;
  bool operator==(const PolarWindow&) const = default;
};

/// I002/090 Collimation error: PSR position minus SSR position, averaged by the radar.
struct CollimationError {
  double range_nm = 0.0;     ///< RE, NM, LSB 1/128, two's complement
  double azimuth_deg = 0.0;  ///< AE, degrees, LSB 360/2^14, two's complement
  bool operator==(const CollimationError&) const = default;
};

/// I002/000 message type values (1-127 standard, 128-255 application-defined).
enum MessageType : std::uint8_t {
  kNorthMarker = 1,
  kSectorCrossing = 2,
  kSouthMarker = 3,
  kBlindZoneFilteringOn = 8,   ///< activation of blind zone filtering
  kBlindZoneFilteringOff = 9,  ///< stop of blind zone filtering
};

/// One CAT002 record. Absent optional = item not in the record.
struct Record {
  static constexpr int kCategory = cat002::kCategory;
  std::optional<DataSourceId> data_source;  ///< I002/010
  /// I002/030 Time of day, s since UTC midnight, LSB 1/128 (north crossing time in a north
  /// marker, sector crossing time in a sector message).
  std::optional<double> time_of_day_s;
  std::optional<std::uint8_t> message_type;  ///< I002/000, see MessageType
  /// I002/020 Sector number: the azimuth of the sector, degrees, LSB 360/2^8.
  std::optional<double> sector_azimuth_deg;
  std::optional<double> antenna_period_s;  ///< I002/041 antenna rotation period, s, LSB 1/128
  std::optional<std::vector<PlotCount>> plot_counts;   ///< I002/070
  std::optional<PolarWindow> dynamic_window;           ///< I002/100
  std::optional<CollimationError> collimation_error;   ///< I002/090
  /// I002/050 Station configuration status, I002/060 station processing mode, I002/080
  /// warning/error conditions: the 7-bit values of their FX-chained octets (radar-specific).
  std::optional<std::vector<std::uint8_t>> station_status;
  std::optional<std::vector<std::uint8_t>> processing_mode;
  std::optional<std::vector<std::uint8_t>> warnings;
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat002
