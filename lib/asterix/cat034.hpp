// ASTERIX Category 034 (monoradar service messages), editions 1.27-1.29 UAP: value types of the
// decoded items. Items decoded: I010, I000, I030, I020, I041. Every other UAP item (I050, I060
// compound, I070 repetitive, I100, I110, I120, I090, RE, SP) is skipped by its length rule.
// Conventions: see common.hpp.
#pragma once

#include <cstdint>
#include <optional>

#include "asterix/common.hpp"

namespace radreg::asterix::cat034 {

inline constexpr int kCategory = 34;

/// I034/000 message type values.
enum MessageType : std::uint8_t {
  kNorthMarker = 1,
  kSectorCrossing = 2,
  kGeographicalFiltering = 3,
  kJammingStrobe = 4,
};

/// One CAT034 record. Absent optional = item not in the record.
struct Record {
  static constexpr int kCategory = cat034::kCategory;
  std::optional<DataSourceId> data_source;     ///< I034/010
  std::optional<std::uint8_t> message_type;    ///< I034/000, see MessageType
  std::optional<double> time_of_day_s;         ///< I034/030, s since UTC midnight, LSB 1/128
  std::optional<double> sector_azimuth_deg;    ///< I034/020 sector number, deg, LSB 360/2^8
  std::optional<double> antenna_period_s;      ///< I034/041 antenna rotation period, s, LSB 1/128
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat034
