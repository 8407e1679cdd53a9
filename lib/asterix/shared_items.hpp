// Internal to lib/asterix: the tables of the items (and LSBs) several categories share, written
// once here. Layouts from the specifications (asterix-specs names, bit 0 = most significant).
#pragma once

#include "asterix/common.hpp"
#include "asterix/item_table.hpp"
#include "types/samples.hpp"

namespace radreg::asterix::table {

// LSBs used by more than one item.
inline constexpr double kAngle16 = 360.0 / 65536.0;  ///< 16-bit azimuth / heading, degrees
inline constexpr double kAngle8 = 360.0 / 256.0;     ///< 8-bit sector number, degrees
inline constexpr double kAngle14 = 360.0 / 16384.0;  ///< azimuth differences (I048/130 APD, I002/090 AE)
inline constexpr double kTime128 = 1.0 / 128.0;      ///< time of day and periods, seconds
inline constexpr double kQuarter = 0.25;             ///< FL, m/s, s of the 1/4 LSBs
inline constexpr double kSpeed14 = 1.0 / 16384.0;    ///< ground speed, NM/s
inline constexpr double kFeet25Quarter = 6.25;       ///< heights and vertical rates, ft (ft/min)
inline constexpr double kNm256 = 1.0 / 256.0;        ///< NM (I048/040 range)
inline constexpr double kNm128 = 1.0 / 128.0;        ///< NM (I001/040 range, I048/042 x, y)
inline constexpr double kNm64 = 1.0 / 64.0;          ///< NM (I001/042 x, y)

/// I010 Data Source Identifier (every category).
inline constexpr Element<DataSourceId> kDataSource[] = {
    bits<DataSourceId>("SAC", 0, 8, &DataSourceId::sac), bits<DataSourceId>("SIC", 8, 8, &DataSourceId::sic)};

/// Time of day (I048/140, I034/030, I002/030, I062/070, I021/071 ...), 24 bits, LSB 1/128 s.
/// Every edition restarts it at midnight; CAT048 1.31 states the limit explicitly.
inline constexpr Element<double> kTimeOfDay[] = {
    quantity<double>("VALUE", 0, 24, Coding::kUnsigned, kTime128, "s", Self{}, below(kSecondsPerDay))};

/// Antenna rotation period (I034/041, I002/041), 16 bits, LSB 1/128 s.
inline constexpr Element<double> kAntennaPeriod[] = {
    quantity<double>("VALUE", 0, 16, Coding::kUnsigned, kTime128, "s", Self{})};

/// Sector number: the 8 most significant bits of the antenna azimuth (I034/020, I002/020).
inline constexpr Element<double> kSectorNumber[] = {
    quantity<double>("VALUE", 0, 8, Coding::kCyclic, kAngle8, "deg", Self{})};

/// One octet, raw (message types, service identifiers).
inline constexpr Element<std::uint8_t> kOctet[] = {bits<std::uint8_t>("VALUE", 0, 8, Self{})};
/// Two octets, raw (track numbers).
inline constexpr Element<std::uint16_t> kTwoOctets[] = {bits<std::uint16_t>("VALUE", 0, 16, Self{})};
/// 24-bit aircraft address (I048/220, I021/080, I062/380 ADR).
inline constexpr Element<Icao24> kAddress[] = {bits<Icao24>("VALUE", 0, 24, Self{})};

/// SSR code in octal representation, V G L spare + 12-bit code (I048/070 and I001/070 Mode 3/A,
/// I001/050 Mode 2).
inline constexpr char kMODE3A[] = "MODE3A";
inline constexpr char kMODE2[] = "MODE2";
template <const char* Name>
inline constexpr Element<Mode3A> kModeCode[] = {
    flag<Mode3A>("V", 0, &Mode3A::not_validated), flag<Mode3A>("G", 1, &Mode3A::garbled),
    flag<Mode3A>("L", 2, &Mode3A::not_extracted), bits<Mode3A>(Name, 4, 12, &Mode3A::code)};

/// Mode C flight level, V G + 14 bits two's complement, LSB 1/4 FL (I048/090, I001/090).
/// asterix-specs calls I048/090 unsigned in CAT048 editions 1.27-1.31 (as Wireshark 4.0 does)
/// and signed from 1.32; EUROCONTROL's text and CAT001 define two's complement: signed here.
inline constexpr char kFL[] = "FL";    // the element's name in I048/090
inline constexpr char kHGT[] = "HGT";  // and in I001/090
template <const char* Name>
inline constexpr Element<FlightLevel> kFlightLevel[] = {
    flag<FlightLevel>("V", 0, &FlightLevel::not_validated), flag<FlightLevel>("G", 1, &FlightLevel::garbled),
    quantity<FlightLevel>(Name, 2, 14, Coding::kSigned, kQuarter, "FL", &FlightLevel::fl)};

/// Geometric height above the WGS-84 ellipsoid, 16 bits two's complement, LSB 6.25 ft,
/// [-1500, 150000] ft (I062/130; I021/140 excludes 150000: MaxOpen).
template <bool MaxOpen>
inline constexpr Element<double> kGeometricHeight[] = {quantity<double>(
    "VALUE", 0, 16, Coding::kSigned, kFeet25Quarter, "ft", Self{}, Limits{-1500.0, 150000.0, MaxOpen})};
/// Flight level, 16 bits two's complement, LSB 1/4 FL, [-15, 1500] (I062/136; I021/145 excludes
/// 1500: MaxOpen).
template <bool MaxOpen>
inline constexpr Element<double> kFlightLevel16[] = {
    quantity<double>("VALUE", 0, 16, Coding::kSigned, kQuarter, "FL", Self{}, Limits{-15.0, 1500.0, MaxOpen})};

/// One 7-bit value per octet of a "repetitive fx" item (FX in each octet's last bit): I001/030
/// WE, I001/130 IND, I001/210 QI, I002/050 SCS, I002/060 SPM, I002/080 WE.
inline constexpr char kWE[] = "WE", kIND[] = "IND", kQI[] = "QI", kSCS[] = "SCS", kSPM[] = "SPM";
template <const char* Name>
inline constexpr Element<std::uint8_t> kSevenBits[] = {bits<std::uint8_t>(Name, 0, 7, Self{})};

/// Ground speed (LSB 2^-14 NM/s) and heading (I048/200, I001/200).
inline constexpr Element<PolarVelocity> kPolarVelocity[] = {
    quantity<PolarVelocity>("GSP", 0, 16, Coding::kUnsigned, kSpeed14, "NM/s", &PolarVelocity::ground_speed_nm_s),
    quantity<PolarVelocity>("HDG", 16, 16, Coding::kCyclic, kAngle16, "deg", &PolarVelocity::heading_deg)};

/// Polar position: 16-bit slant range of `RhoLsb` NM (I048/040: 1/256, below 256 NM; I001/040:
/// 1/128, up to 512 NM: the specifications' limits are what the bits hold) and 16-bit azimuth.
template <const double& RhoLsb>
inline constexpr Element<PolarPosition> kPolarPosition[] = {
    quantity<PolarPosition>("RHO", 0, 16, Coding::kUnsigned, RhoLsb, "NM", &PolarPosition::rho_nm),
    quantity<PolarPosition>("THETA", 16, 16, Coding::kCyclic, kAngle16, "deg", &PolarPosition::theta_deg)};

/// Cartesian position, two 16-bit two's complement components of `lsb` NM (I048/042, I001/042).
template <const double& Lsb>
inline constexpr Element<CartesianPosition> kCartesian16[] = {
    quantity<CartesianPosition>("X", 0, 16, Coding::kSigned, Lsb, "NM", &CartesianPosition::x_nm),
    quantity<CartesianPosition>("Y", 16, 16, Coding::kSigned, Lsb, "NM", &CartesianPosition::y_nm)};

}  // namespace radreg::asterix::table
