// ASTERIX Category 062 (SDPS system track messages), edition 1.19 UAP (as 1.16-1.21 for the items
// below): value types of the decoded items.
//   UAP: 010 - 015 070 105 100 185 210 060 245 380 040 080 290 200 295 136 130 135 220 390 270
//        300 110 120 510 500 340 - - - - - RE SP
// Decoded: I010, I015, I070, I105, I100, I185, I210, I060, I380 (subfields ADR, ID, MHG, TAS,
// BVR, GVR, TAN, GS), I040, I080 (all six parts), I290 (every age), I200, I136, I130, I135,
// I220. Skipped by their length rules (and passed through raw by reemit): I245, the other I380
// subfields, I295, I390, I270, I300, I110, I120, I510, I500, I340, RE, SP.
//
// Frames and units: I105 is WGS-84 (degrees, north/east positive); I100 and I185 are in the
// SDPS's system plane (x east, y north at the system centre, metres and m/s; the y axis of
// I185 points to geographical north at the target); heights in ft, flight levels in FL.
// Conventions: see common.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "asterix/common.hpp"
#include "types/samples.hpp"

namespace radreg::asterix::cat062 {

inline constexpr int kCategory = 62;

/// I062/105 Calculated position in WGS-84, LSB 180/2^25 deg.
struct Position {
  double lat_deg = 0.0;  ///< [-90, 90]
  double lon_deg = 0.0;  ///< [-180, 180)
  bool operator==(const Position&) const = default;
};

/// A Cartesian vector in the SDPS's system plane: I062/100 position (m, LSB 0.5), I062/185
/// velocity (m/s, LSB 1/4, [-8192, 8191.75]; y towards geographical north at the target),
/// I062/210 acceleration (m/s^2, LSB 1/4).
struct XY {
  double x = 0.0;  ///< east
  double y = 0.0;  ///< north
  bool operator==(const XY&) const = default;
};

/// I062/060 Track Mode 3/A code.
struct Mode3A {
  bool not_validated = false;  ///< V
  bool garbled = false;        ///< G
  bool changed = false;        ///< CH: Mode 3/A has changed
  std::uint16_t code = 0;      ///< 12 bits (octal digits)
  bool operator==(const Mode3A&) const = default;
};

/// I062/380 Aircraft derived data: the subfields radreg decodes (others are skipped).
struct AircraftDerivedData {
  std::optional<Icao24> address;           ///< ADR, 24-bit Mode S address
  std::optional<std::string> callsign;     ///< ID, 8 ICAO characters, trailing spaces cut
  std::optional<double> magnetic_heading_deg;  ///< MHG, LSB 360/2^16
  std::optional<double> true_airspeed_kt;  ///< TAS, kt, [0, 2046]
  std::optional<double> baro_vertical_rate_ft_min;  ///< BVR, LSB 6.25 ft/min, two's complement
  std::optional<double> geo_vertical_rate_ft_min;   ///< GVR, LSB 6.25 ft/min, two's complement
  std::optional<double> track_angle_deg;   ///< TAN, LSB 360/2^16
  std::optional<double> ground_speed_nm_s;  ///< GS, LSB 2^-14 NM/s, [-2, 2)
  bool operator==(const AircraftDerivedData&) const = default;
};

/// I062/080 Track status (all six parts; fields of absent extensions are 0).
struct TrackStatus {
  bool mon = false;      ///< monosensor track (0 = multisensor)
  bool spi = false;      ///< SPI present in the last report of a sensor able to decode it
  bool mrh = false;      ///< most reliable height: 1 geometric, 0 barometric (Mode C)
  /// SRC, source of the calculated geometric altitude (I062/130): 0 none, 1 GNSS, 2 3D radar,
  /// 3 triangulation, 4 height from coverage, 5 speed look-up table, 6 default, 7 multilateration.
  std::uint8_t src = 0;
  bool cnf = false;      ///< tentative track (0 = confirmed)
  // first extension
  bool sim = false;               ///< simulated track
  bool tse = false, tsb = false;  ///< last / first message transmitted to the user for the track
  bool fpc = false, aff = false;  ///< flight-plan correlated / ADS-B inconsistent with others
  bool stp = false, kos = false;  ///< slave track promotion / background service used
  // second extension
  bool ama = false;  ///< track resulting from amalgamation
  std::uint8_t md4 = 0;  ///< Mode 4: 0 none, 1 friendly, 2 unknown, 3 no reply
  bool me = false, mi = false;  ///< military emergency / military identification
  std::uint8_t md5 = 0;  ///< Mode 5: 0 none, 1 friendly, 2 unknown, 3 no reply
  // third extension: ages beyond the system's thresholds (coasting), per sensor type
  bool cst = false;  ///< CST: the last track update of any kind
  bool psr = false, ssr = false, mds = false, ads = false;  ///< PSR, SSR, Mode S, ADS-B update
  bool suc = false, aac = false;  ///< special used code / assigned Mode A code conflict
  // fourth extension
  std::uint8_t sds = 0;  ///< 0 combined, 1 co-operative only, 2 non-cooperative only
  std::uint8_t ems = 0;  ///< emergency status (0 none, 1 general, ... 5 unlawful interference)
  bool pft = false, fplt = false;  ///< potential false track / created or updated from FPL data
  // fifth extension
  bool dupt = false, dupf = false, dupm = false;  ///< duplicate Mode 3/A / flight plan / manual
  bool sfc = false, idd = false, iec = false;  ///< surface target / duplicate flight ID / emergency
  bool operator==(const TrackStatus&) const = default;
};

/// I062/290 System track update ages, s, LSB 1/4 s (ADS-C age up to 16383.75 s, the others up
/// to 63.75 s: the maximum means that age or more). A subfield is absent when that kind of
/// data never updated the track.
struct UpdateAges {
  std::optional<double> track_s;  ///< TRK: actual track age
  std::optional<double> psr_s, ssr_s, mode_s_s;  ///< PSR, SSR, MDS: last primary, secondary, Mode S detection
  std::optional<double> ads_c_s;  ///< ADS: last ADS-C report (two octets)
  std::optional<double> adsb_es_s, adsb_vdl_s, adsb_uat_s;  ///< ES, VDL, UAT: last ADS-B report of that link
  std::optional<double> loop_s, mlat_s;  ///< LOP, MLT: last magnetic loop, multilateration detection
  bool operator==(const UpdateAges&) const = default;
};

/// I062/200 Mode of movement.
struct ModeOfMovement {
  std::uint8_t trans = 0;  ///< 0 constant course, 1 right turn, 2 left turn, 3 undetermined
  std::uint8_t longi = 0;  ///< LONG: 0 constant speed, 1 increasing, 2 decreasing, 3 undetermined
  std::uint8_t vert = 0;   ///< 0 level, 1 climb, 2 descent, 3 undetermined
  bool adf = false;        ///< altitude discrepancy flag
  bool operator==(const ModeOfMovement&) const = default;
};

/// I062/135 Calculated track barometric altitude.
struct BarometricAltitude {
  bool qnh = false;  ///< QNH correction applied
  double fl = 0.0;   ///< CTB, FL, LSB 1/4, two's complement, [-15, 1500]
  bool operator==(const BarometricAltitude&) const = default;
};

/// One CAT062 record. Absent optional = item not in the record.
struct Record {
  static constexpr int kCategory = cat062::kCategory;
  std::optional<DataSourceId> data_source;  ///< I062/010
  std::optional<std::uint8_t> service_id;   ///< I062/015
  std::optional<std::uint16_t> track_number;  ///< I062/040
  std::optional<double> time_of_track_s;    ///< I062/070, s since UTC midnight, LSB 1/128
  std::optional<Position> position;         ///< I062/105
  /// I062/100 position (m), I062/185 velocity (m/s), I062/210 acceleration (m/s^2).
  std::optional<XY> cartesian, velocity, acceleration;
  std::optional<Mode3A> mode_3a;            ///< I062/060
  std::optional<AircraftDerivedData> aircraft;  ///< I062/380
  std::optional<TrackStatus> status;            ///< I062/080
  std::optional<UpdateAges> update_ages;        ///< I062/290
  std::optional<ModeOfMovement> movement;       ///< I062/200
  /// I062/136 Measured flight level, FL, LSB 1/4, two's complement, [-15, 1500]; I062/130
  /// Calculated geometric altitude above the WGS-84 ellipsoid, ft, LSB 6.25, [-1500, 150000].
  std::optional<double> measured_fl, geometric_altitude_ft;
  std::optional<BarometricAltitude> barometric_altitude;  ///< I062/135
  /// I062/220 Calculated rate of climb/descent, ft/min, LSB 6.25, two's complement (up positive).
  std::optional<double> rate_of_climb_ft_min;
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat062
