// ASTERIX Category 048 (monoradar target reports), edition 1.2x-1.31 UAP: value types of the
// decoded items. Items decoded: I010, I140, I020, I040, I070, I090, I130, I220, I240, I161, I042,
// I200, I170, I110. Every other UAP item (I250, I210, I030, I080, I100, I120, I230, I260, I055,
// I050, I065, I060, SP, RE) is skipped by its length rule (see decoder.hpp).
// Conventions: see common.hpp. Frames: I040 is the radar's own slant polar frame (rho = slant
// range, theta = azimuth from north, clockwise); I042 is the radar-local Cartesian plane
// (x east, y north), both centred on the radar antenna.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "asterix/common.hpp"
#include "types/samples.hpp"

namespace radreg::asterix::cat048 {

inline constexpr int kCategory = 48;

/// I048/020 Target Report Descriptor (first part and the first two extensions).
struct TargetReportDescriptor {
  /// 0 no detection, 1 single PSR, 2 single SSR, 3 SSR+PSR, 4 Mode S all-call,
  /// 5 Mode S roll-call, 6 Mode S all-call + PSR, 7 Mode S roll-call + PSR.
  std::uint8_t typ = 0;
  bool sim = false;  ///< simulated target report
  bool rdp = false;  ///< report from RDP chain 2
  bool spi = false;  ///< special position identification
  bool rab = false;  ///< report from a field monitor (fixed transponder)
  // first extension
  bool tst = false;  ///< test target
  bool err = false;  ///< extended range present
  bool xpp = false;  ///< X-pulse present
  bool me = false;   ///< military emergency
  bool mi = false;   ///< military identification
  std::uint8_t foe_fri = 0;  ///< 0 no Mode 4, 1 friendly, 2 unknown, 3 no reply
  // second extension (edition 1.30+): element-populated bit + value
  std::uint8_t adsb = 0;  ///< 2 bits: EP, VAL (on-site ADS-B information)
  std::uint8_t scn = 0;   ///< 2 bits: EP, VAL (surveillance cluster network information)
  std::uint8_t pai = 0;   ///< 2 bits: EP, VAL (passive acquisition interface information)
  bool operator==(const TargetReportDescriptor&) const = default;
};

/// I048/040 Measured position in slant polar co-ordinates: rho LSB 1/256 NM, [0, 256).
using PolarPosition = asterix::PolarPosition;
/// I048/070 Mode-3/A code in octal representation.
using Mode3A = asterix::Mode3A;
/// I048/090 Flight level (Mode C / Mode S altitude), binary, two's complement (see cat048.cpp on
/// the editions' signedness).
using FlightLevel = asterix::FlightLevel;

/// I048/130 Radar plot characteristics (compound: each subfield optional).
struct PlotCharacteristics {
  std::optional<double> srl_deg;       ///< SSR plot runlength, LSB 360/2^13 deg
  std::optional<std::uint8_t> srr;     ///< number of received (M)SSR replies
  std::optional<int> sam_dbm;          ///< amplitude of (M)SSR reply, dBm, signed
  std::optional<double> prl_deg;       ///< primary plot runlength, LSB 360/2^13 deg
  std::optional<int> pam_dbm;          ///< amplitude of primary plot, dBm, signed
  std::optional<double> rpd_nm;        ///< range PSR - SSR, NM, LSB 1/256, signed
  std::optional<double> apd_deg;       ///< azimuth PSR - SSR, deg, LSB 360/2^14, signed
  bool operator==(const PlotCharacteristics&) const = default;
};

/// I048/042 Calculated position in the radar-local Cartesian plane (x east, y north), LSB
/// 1/128 NM, [-256, 256).
using CartesianPosition = asterix::CartesianPosition;
/// I048/200 Calculated track velocity in polar co-ordinates.
using PolarVelocity = asterix::PolarVelocity;

/// I048/170 Track status (first part and first extension).
struct TrackStatus {
  bool cnf = false;      ///< tentative track (0 = confirmed)
  std::uint8_t rad = 0;  ///< 0 combined, 1 PSR, 2 SSR/Mode S, 3 invalid
  bool dou = false;      ///< low confidence in plot-to-track association
  bool mah = false;      ///< horizontal manoeuvre sensed
  std::uint8_t cdm = 0;  ///< 0 maintaining, 1 climbing, 2 descending, 3 unknown
  // first extension
  bool tre = false;  ///< end of track
  bool gho = false;  ///< ghost target track
  bool sup = false;  ///< maintained with information from a neighbouring node
  bool tcc = false;  ///< slant-range corrected, projected plane tracking
  bool operator==(const TrackStatus&) const = default;
};

/// One CAT048 record. Absent optional = item not in the record.
struct Record {
  static constexpr int kCategory = cat048::kCategory;
  std::optional<DataSourceId> data_source;         ///< I048/010
  std::optional<double> time_of_day_s;             ///< I048/140, s since UTC midnight, LSB 1/128
  std::optional<TargetReportDescriptor> descriptor;  ///< I048/020
  std::optional<PolarPosition> polar;              ///< I048/040
  std::optional<Mode3A> mode_3a;                   ///< I048/070
  std::optional<FlightLevel> flight_level;         ///< I048/090
  std::optional<PlotCharacteristics> plot;         ///< I048/130
  std::optional<Icao24> aircraft_address;          ///< I048/220, 24-bit Mode S address
  std::optional<std::string> aircraft_id;          ///< I048/240, callsign, trailing spaces cut
  std::optional<std::uint16_t> track_number;       ///< I048/161, 12 bits
  std::optional<CartesianPosition> cartesian;      ///< I048/042
  std::optional<PolarVelocity> velocity;           ///< I048/200
  std::optional<TrackStatus> track_status;         ///< I048/170
  std::optional<double> height_3d_ft;  ///< I048/110, 3D-radar height above MSL, ft, LSB 25 ft
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat048
