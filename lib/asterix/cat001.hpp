// ASTERIX Category 001 (monoradar target reports, the legacy format CAT048 replaced), editions
// 1.1-1.4: value types of the decoded items.
//
// CAT001 has two UAPs, chosen per record by I001/020 TYP: one for plots (TYP = 0) and one for
// tracks (TYP = 1). FRN 1 and 2 (I010, I020) are the same in both; I020 is therefore required.
//   plot  UAP: 010 020 040 070 090 130 141 050 120 131 080 100 060 030 150 - - - - SP RFS
//   track UAP: 010 020 161 040 042 200 070 090 141 130 131 120 170 210 050 080 100 060 030 SP RFS 150
// Every item of both UAPs is decoded except SP (skipped) and RFS (random field sequencing: its
// extent is followed, the items inside it are not decoded). A record holding an item of the
// other UAP (e.g. a plot with I161) cannot be encoded.
//
// Times: CAT001 carries only I141, the time of day modulo 512 s (truncated time of day). Turn it
// into an absolute time with resolve_truncated_time_of_day() (time_of_day.hpp) against a time
// known to within +-256 s: the receiving time, a recording's time stamp, or the full time of day
// of the radar's latest CAT002 north marker.
//
// Conventions: see common.hpp. I040 is the radar's slant polar frame; I042 the radar-local
// Cartesian plane (x east, y north), both centred on the antenna.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "asterix/common.hpp"

namespace radreg::asterix::cat001 {

inline constexpr int kCategory = 1;

/// I001/020 Target Report Descriptor (first part and first extension).
struct TargetReportDescriptor {
  bool track = false;  ///< TYP: 0 plot, 1 track; selects the record's UAP
  bool sim = false;    ///< simulated plot or track
  /// SSR/PSR detection in the last antenna scan: 0 none, 1 sole primary, 2 sole secondary,
  /// 3 combined primary and secondary.
  std::uint8_t ssr_psr = 0;
  bool antenna_2 = false;  ///< ANT: report from antenna 2
  bool spi = false;        ///< special position identification
  bool rab = false;        ///< plot or track from a fixed transponder
  // first extension
  bool tst = false;  ///< test target
  /// DS1/DS2: 0 default, 1 unlawful interference (7500), 2 radio-communication failure (7600),
  /// 3 emergency (7700).
  std::uint8_t ds1_ds2 = 0;
  bool me = false;  ///< military emergency
  bool mi = false;  ///< military identification
  bool operator==(const TargetReportDescriptor&) const = default;
};

/// Low-quality flags of the pulses of an SSR reply, as a monopulse SSR station gives them
/// (I001/060 Mode 2, I001/080 Mode 3/A, and the Mode C pulses of I001/100); true = low quality.
struct PulseQuality {
  bool a4 = false, a2 = false, a1 = false;  ///< pulses A4, A2, A1
  bool b4 = false, b2 = false, b1 = false;  ///< pulses B4, B2, B1
  bool c4 = false, c2 = false, c1 = false;  ///< pulses C4, C2, C1
  bool d4 = false, d2 = false, d1 = false;  ///< pulses D4, D2, D1
  bool operator==(const PulseQuality&) const = default;
};

/// I001/100 Mode-C code in Gray notation, as received, with the quality of each pulse.
struct ModeCGray : PulseQuality {
  bool not_validated = false;  ///< V bit
  bool garbled = false;        ///< G bit
  std::uint16_t gray_code = 0;  ///< 12 bits, Gray-coded altitude (C1 A1 C2 A2 C4 A4 B1 D1 B2 D2 B4 D4)
  bool operator==(const ModeCGray&) const = default;
};

/// I001/170 Track Status (first part and first extension).
struct TrackStatus {
  bool tentative = false;  ///< CON: track in initialisation phase (0 = confirmed)
  bool ssr = false;        ///< RAD: SSR or combined track (0 = primary track)
  bool manoeuvre = false;  ///< MAN: aircraft manoeuvring
  bool doubtful = false;   ///< DOU: doubtful plot-to-track association
  bool rdp_chain_2 = false;  ///< RDPC: radar data processing chain 2 (a track number discontinuity)
  bool ghost = false;      ///< GHO: ghost track
  // first extension
  bool last_report = false;  ///< TRE: last report for a track
  bool operator==(const TrackStatus&) const = default;
};

/// I001/150 Presence of X-pulse.
struct XPulse {
  bool mode_3a = false;  ///< XA: X-pulse in the Mode-3/A reply
  bool mode_c = false;   ///< XC: X-pulse in the Mode-C reply
  bool mode_2 = false;   ///< X2: X-pulse in the Mode-2 reply
  bool operator==(const XPulse&) const = default;
};

/// One CAT001 record, plot or track (see descriptor->track). Absent optional = item not in the
/// record.
struct Record {
  static constexpr int kCategory = cat001::kCategory;
  std::optional<DataSourceId> data_source;           ///< I001/010
  std::optional<TargetReportDescriptor> descriptor;  ///< I001/020 (selects the UAP)
  std::optional<PolarPosition> polar;  ///< I001/040, rho LSB 1/128 NM [0, 512), theta 360/2^16 deg
  std::optional<CartesianPosition> cartesian;  ///< I001/042 (tracks), LSB 1/64 NM, [-512, 512)
  std::optional<PolarVelocity> velocity;       ///< I001/200 (tracks)
  std::optional<Mode3A> mode_3a;               ///< I001/070
  std::optional<Mode3A> mode_2;                ///< I001/050 Mode-2 code (same layout as Mode 3/A)
  std::optional<FlightLevel> flight_level;     ///< I001/090 Mode C, binary, LSB 1/4 FL
  std::optional<ModeCGray> mode_c_gray;        ///< I001/100
  std::optional<PulseQuality> mode_3a_quality;  ///< I001/080
  std::optional<PulseQuality> mode_2_quality;   ///< I001/060
  /// I001/141 Truncated time of day: UTC time of day modulo 512 s, LSB 1/128 s, [0, 512).
  std::optional<double> truncated_time_of_day_s;
  /// I001/161 Track/plot number, 16 bits (the track number in a track record).
  std::optional<std::uint16_t> track_plot_number;
  std::optional<TrackStatus> track_status;     ///< I001/170 (tracks)
  /// I001/120 Measured radial Doppler speed, NM/s, LSB 2^-8 NM/s, two's complement.
  std::optional<double> doppler_speed_nm_s;
  std::optional<int> received_power_dbm;       ///< I001/131, dBm, two's complement
  /// I001/130 Radar plot characteristics: the 7-bit values of its FX-chained octets (their
  /// meaning is radar-specific).
  std::optional<std::vector<std::uint8_t>> plot_characteristics;
  /// I001/210 Track quality: the 7-bit values of its FX-chained octets (radar-specific).
  std::optional<std::vector<std::uint8_t>> track_quality;
  /// I001/030 Warning/error conditions: the 7-bit codes of its FX-chained octets (0 none,
  /// 1 garbled, 2 reflection, 3 sidelobe, 4 split plot, 5 second time around, 6 angels, 7
  /// terrestrial vehicle, 64-127 application-defined).
  std::optional<std::vector<std::uint8_t>> warnings;
  std::optional<XPulse> x_pulse;               ///< I001/150
  bool operator==(const Record&) const = default;
};

}  // namespace radreg::asterix::cat001
