// ASTERIX Category 021 (ADS-B target reports), editions 2.1-2.6 UAP: value types of the decoded
// items. Items decoded: I010, I040, I071, I073, I075, I130, I131, I140, I145, I080, I170, I090,
// I155, I157, I160. Every other UAP item (including compound I220/I110/I295, repetitive I250,
// and the explicit RE and SP fields) is skipped by its length rule (see decoder.hpp).
// Conventions: see common.hpp. Positions are WGS-84, degrees, north/east positive.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "asterix/common.hpp"
#include "types/samples.hpp"

namespace radreg::asterix::cat021 {

inline constexpr int kCategory = 21;

/// I021/040 Target Report Descriptor (first part and the first two extensions).
struct TargetReportDescriptor {
  std::uint8_t atp = 0;  ///< address type: 0 ICAO 24-bit, 1 duplicate, 2 surface vehicle, 3 anonymous
  std::uint8_t arc = 0;  ///< altitude reporting capability: 0 25 ft, 1 100 ft, 2 unknown, 3 invalid
  bool rc = false;       ///< range check passed, CPR validation pending
  bool rab = false;      ///< report from field monitor
  // first extension
  bool dcr = false;      ///< differential correction
  bool gbs = false;      ///< ground bit set
  bool sim = false;      ///< simulated target
  bool tst = false;      ///< test target
  bool saa = false;      ///< equipment NOT capable to provide selected altitude
  std::uint8_t cl = 0;   ///< confidence level: 0 valid, 1 suspect, 2 no information
  // second extension
  bool llc = false;   ///< list lookup failed
  bool ipc = false;   ///< independent position check failed
  bool nogo = false;  ///< NOGO bit set
  bool cpr = false;   ///< CPR validation failed
  bool ldpj = false;  ///< local decoding position jump detected
  bool rcf = false;   ///< range check failed
  bool operator==(const TargetReportDescriptor&) const = default;
};

/// WGS-84 position (I021/130: LSB 180/2^23 deg; I021/131: LSB 180/2^30 deg).
struct Position {
  double lat_deg = 0.0;  ///< latitude, degrees, north positive, [-90, 90]
  double lon_deg = 0.0;  ///< longitude, degrees, east positive, [-180, 180)
  bool operator==(const Position&) const = default;
};

/// I021/090 Quality indicators (fields of absent extensions are 0).
struct QualityIndicators {
  std::uint8_t nucr_nacv = 0;  ///< NUCr or NACv (3 bits)
  std::uint8_t nucp_nic = 0;   ///< NUCp or NIC (4 bits)
  // first extension
  bool nic_baro = false;       ///< NIC for barometric altitude
  std::uint8_t sil = 0;        ///< SIL (2 bits)
  std::uint8_t nacp = 0;       ///< NACp (4 bits)
  // second extension
  bool sil_supplement = false; ///< SIL measured per sample (else per flight hour)
  std::uint8_t sda = 0;        ///< SDA (2 bits)
  std::uint8_t gva = 0;        ///< GVA (2 bits)
  // third extension
  std::uint8_t pic = 0;        ///< position integrity category (4 bits)
  bool operator==(const QualityIndicators&) const = default;
};

/// I021/155 barometric or I021/157 geometric vertical rate.
struct VerticalRate {
  bool range_exceeded = false;  ///< RE: the true value is beyond the transmitted one
  double ft_per_min = 0.0;      ///< ft/min, up positive, LSB 6.25 ft/min, two's complement
  double mps() const { return ft_per_min * kMetresPerFoot / 60.0; }
  bool operator==(const VerticalRate&) const = default;
};

/// I021/160 Airborne ground vector.
struct GroundVector {
  bool range_exceeded = false;     ///< RE: ground speed beyond the transmitted value
  double ground_speed_nm_s = 0.0;  ///< NM/s, LSB 2^-14 NM/s, [0, 2)
  double track_angle_deg = 0.0;    ///< true track, degrees clockwise from north, LSB 360/2^16
  double ground_speed_mps() const { return ground_speed_nm_s * kMetresPerNm; }
  double ground_speed_kt() const { return ground_speed_nm_s * 3600.0; }
  bool operator==(const GroundVector&) const = default;
};

/// One CAT021 record. Absent optional = item not in the record.
struct Record {
  static constexpr int kCategory = cat021::kCategory;
  std::optional<DataSourceId> data_source;          ///< I021/010
  std::optional<TargetReportDescriptor> descriptor; ///< I021/040
  std::optional<double> toa_position_s;   ///< I021/071 time of applicability of position, s of day
  std::optional<double> tomr_position_s;  ///< I021/073 time of message reception, position
  std::optional<double> tomr_velocity_s;  ///< I021/075 time of message reception, velocity
  std::optional<Position> position;       ///< I021/130
  std::optional<Position> position_hr;    ///< I021/131 high resolution
  std::optional<double> geometric_height_ft;  ///< I021/140, ft above the WGS-84 ellipsoid, LSB 6.25
  std::optional<double> flight_level;     ///< I021/145, FL, LSB 1/4, two's complement
  std::optional<Icao24> target_address;   ///< I021/080
  std::optional<std::string> target_id;   ///< I021/170, callsign, trailing spaces cut
  std::optional<QualityIndicators> quality;      ///< I021/090
  std::optional<VerticalRate> baro_vertical_rate;  ///< I021/155
  std::optional<VerticalRate> geo_vertical_rate;   ///< I021/157
  std::optional<GroundVector> ground_vector;       ///< I021/160
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat021
