// CAT062 UAP (edition 1.19) and the tables of its decoded items (asterix-specs names).
#include "asterix/cat062.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

constexpr double kLat25 = 180.0 / 33554432.0;  // 180 / 2^25 deg

using Pos = cat062::Position;
constexpr Element<Pos> k105[] = {
    quantity<Pos>("LAT", 0, 32, Coding::kSigned, kLat25, "deg", &Pos::lat_deg, within(-90.0, 90.0)),
    quantity<Pos>("LON", 32, 32, Coding::kSigned, kLat25, "deg", &Pos::lon_deg, within_open(-180.0, 180.0))};
// I062/100 (X, Y: 24 bits, 0.5 m), I062/185 (VX, VY: 16 bits, 1/4 m/s), I062/210 (AX, AY: 8
// bits, 1/4 m/s^2): two's complement components of a Cartesian vector.
inline constexpr char kX[] = "X", kY[] = "Y", kVX[] = "VX", kVY[] = "VY", kAX[] = "AX", kAY[] = "AY";
inline constexpr char kM[] = "m", kMps[] = "m/s", kMps2[] = "m/s2";
constexpr double kHalfMetre = 0.5;
using XY = cat062::XY;
template <const char* X, const char* Y, int Bits, const double& Lsb, const char* Unit>
constexpr Element<XY> kVector[] = {quantity<XY>(X, 0, Bits, Coding::kSigned, Lsb, Unit, &XY::x),
                                   quantity<XY>(Y, Bits, Bits, Coding::kSigned, Lsb, Unit, &XY::y)};
using M3A = cat062::Mode3A;
constexpr Element<M3A> k060[] = {
    flag<M3A>("V", 0, &M3A::not_validated), flag<M3A>("G", 1, &M3A::garbled), flag<M3A>("CH", 2, &M3A::changed),
    bits<M3A>("MODE3A", 4, 12, &M3A::code)};

// I062/380 Aircraft Derived Data: the subfields decoded, and the extents of the others.
constexpr Element<double> kAngle[] = {quantity<double>("VALUE", 0, 16, Coding::kCyclic, kAngle16, "deg", Self{})};
constexpr Element<double> kTrueAirspeed[] = {
    quantity<double>("VALUE", 0, 16, Coding::kUnsigned, 1.0, "kt", Self{}, within(0.0, 2046.0))};
constexpr Element<double> kVerticalRate[] = {
    quantity<double>("VALUE", 0, 16, Coding::kSigned, kFeet25Quarter, "ft/min", Self{})};
constexpr Element<double> kGroundSpeed[] = {
    quantity<double>("VALUE", 0, 16, Coding::kSigned, kSpeed14, "NM/s", Self{}, within_open(-2.0, 2.0))};
using ADD = cat062::AircraftDerivedData;
constexpr Subfield k380[] = {
    sub<&ADD::address, kAddress>("ADR", 3), sub_chars<&ADD::callsign>("ID"),
    sub<&ADD::magnetic_heading_deg, kAngle>("MHG", 2), skip("IAS", 2),
    sub<&ADD::true_airspeed_kt, kTrueAirspeed>("TAS", 2), skip("SAL", 2), skip("FSS", 2),
    skip("TIS", Rule::kExtended, 1), skip("TID", Rule::kRepetitive, 15), skip("COM", 2), skip("SAB", 2),
    skip("ACS", 7), sub<&ADD::baro_vertical_rate_ft_min, kVerticalRate>("BVR", 2),
    sub<&ADD::geo_vertical_rate_ft_min, kVerticalRate>("GVR", 2), skip("RAN", 2), skip("TAR", 2),
    sub<&ADD::track_angle_deg, kAngle>("TAN", 2), sub<&ADD::ground_speed_nm_s, kGroundSpeed>("GS", 2),
    skip("VUN", 1), skip("MET", 8), skip("EMC", 1), skip("POS", 6), skip("GAL", 2), skip("PUN", 1),
    skip("MB", Rule::kRepetitive, 8), skip("IAR", 2), skip("MAC", 2), skip("BPS", 2)};

// I062/080 Track Status: one line per octet (FX in each octet's last bit).
using TS = cat062::TrackStatus;
constexpr Element<TS> k080[] = {
    flag<TS>("MON", 0, &TS::mon), flag<TS>("SPI", 1, &TS::spi), flag<TS>("MRH", 2, &TS::mrh),
    bits<TS>("SRC", 3, 3, &TS::src), flag<TS>("CNF", 6, &TS::cnf),
    flag<TS>("SIM", 8, &TS::sim), flag<TS>("TSE", 9, &TS::tse), flag<TS>("TSB", 10, &TS::tsb),
    flag<TS>("FPC", 11, &TS::fpc), flag<TS>("AFF", 12, &TS::aff), flag<TS>("STP", 13, &TS::stp),
    flag<TS>("KOS", 14, &TS::kos),
    flag<TS>("AMA", 16, &TS::ama), bits<TS>("MD4", 17, 2, &TS::md4), flag<TS>("ME", 19, &TS::me),
    flag<TS>("MI", 20, &TS::mi), bits<TS>("MD5", 21, 2, &TS::md5),
    flag<TS>("CST", 24, &TS::cst), flag<TS>("PSR", 25, &TS::psr), flag<TS>("SSR", 26, &TS::ssr),
    flag<TS>("MDS", 27, &TS::mds), flag<TS>("ADS", 28, &TS::ads), flag<TS>("SUC", 29, &TS::suc),
    flag<TS>("AAC", 30, &TS::aac),
    bits<TS>("SDS", 32, 2, &TS::sds), bits<TS>("EMS", 34, 3, &TS::ems), flag<TS>("PFT", 37, &TS::pft),
    flag<TS>("FPLT", 38, &TS::fplt),
    flag<TS>("DUPT", 40, &TS::dupt), flag<TS>("DUPF", 41, &TS::dupf), flag<TS>("DUPM", 42, &TS::dupm),
    flag<TS>("SFC", 43, &TS::sfc), flag<TS>("IDD", 44, &TS::idd), flag<TS>("IEC", 45, &TS::iec)};

// I062/290 System Track Update Ages: LSB 1/4 s, one octet each but ADS-C (two).
template <int Bits>
constexpr Element<double> kAge[] = {quantity<double>("VALUE", 0, Bits, Coding::kUnsigned, kQuarter, "s", Self{})};
using Ages = cat062::UpdateAges;
constexpr Subfield k290[] = {
    sub<&Ages::track_s, kAge<8>>("TRK", 1), sub<&Ages::psr_s, kAge<8>>("PSR", 1), sub<&Ages::ssr_s, kAge<8>>("SSR", 1),
    sub<&Ages::mode_s_s, kAge<8>>("MDS", 1), sub<&Ages::ads_c_s, kAge<16>>("ADS", 2),
    sub<&Ages::adsb_es_s, kAge<8>>("ES", 1), sub<&Ages::adsb_vdl_s, kAge<8>>("VDL", 1),
    sub<&Ages::adsb_uat_s, kAge<8>>("UAT", 1), sub<&Ages::loop_s, kAge<8>>("LOP", 1),
    sub<&Ages::mlat_s, kAge<8>>("MLT", 1)};

// I062/200 Mode of Movement: TRANS LONG VERT (2 bits each), ADF, spare.
using MoM = cat062::ModeOfMovement;
constexpr Element<MoM> k200[] = {bits<MoM>("TRANS", 0, 2, &MoM::trans), bits<MoM>("LONG", 2, 2, &MoM::longi),
                                 bits<MoM>("VERT", 4, 2, &MoM::vert), flag<MoM>("ADF", 6, &MoM::adf)};

// I062/135 Calculated track barometric altitude (I062/136 and I062/130: shared_items.hpp).
using Baro = cat062::BarometricAltitude;
constexpr Element<Baro> k135[] = {
    flag<Baro>("QNH", 0, &Baro::qnh),
    quantity<Baro>("CTB", 1, 15, Coding::kSigned, kQuarter, "FL", &Baro::fl, within(-15.0, 1500.0))};

// Skipped compound items (extents only).
constexpr auto k295 = uniform_subfields<31>(Rule::kFixed, 1);  // Track Data Ages
constexpr wire::SubfieldSpec k390[] = {  // Flight Plan Related Data
    {Rule::kFixed, 2}, {Rule::kFixed, 7}, {Rule::kFixed, 4}, {Rule::kFixed, 1}, {Rule::kFixed, 4},
    {Rule::kFixed, 1}, {Rule::kFixed, 4}, {Rule::kFixed, 4}, {Rule::kFixed, 3}, {Rule::kFixed, 2},
    {Rule::kFixed, 2}, {Rule::kRepetitive, 4}, {Rule::kFixed, 6}, {Rule::kFixed, 1}, {Rule::kFixed, 7},
    {Rule::kFixed, 7}, {Rule::kFixed, 2}, {Rule::kFixed, 7}};
constexpr wire::SubfieldSpec k110[] = {  // Mode 5 Data Reports and Extended Mode 1 Code
    {Rule::kFixed, 1}, {Rule::kFixed, 4}, {Rule::kFixed, 6}, {Rule::kFixed, 2}, {Rule::kFixed, 2},
    {Rule::kFixed, 1}, {Rule::kFixed, 1}};
constexpr wire::SubfieldSpec k500[] = {  // Estimated Accuracies
    {Rule::kFixed, 4}, {Rule::kFixed, 2}, {Rule::kFixed, 4}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
    {Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 1}};
constexpr wire::SubfieldSpec k340[] = {  // Measured Information
    {Rule::kFixed, 2}, {Rule::kFixed, 4}, {Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 2},
    {Rule::kFixed, 1}};

using cat062::Record;
constexpr UapItem kItems[] = {
    // FRN 1-7
    fixed<&Record::data_source, kDataSource>("I062/010", 2), spare_frn(),
    fixed<&Record::service_id, kOctet>("I062/015", 1), fixed<&Record::time_of_track_s, kTimeOfDay>("I062/070", 3),
    fixed<&Record::position, k105>("I062/105", 8),
    fixed<&Record::cartesian, kVector<kX, kY, 24, kHalfMetre, kM>>("I062/100", 6),
    fixed<&Record::velocity, kVector<kVX, kVY, 16, kQuarter, kMps>>("I062/185", 4),
    // FRN 8-14
    fixed<&Record::acceleration, kVector<kAX, kAY, 8, kQuarter, kMps2>>("I062/210", 2),
    fixed<&Record::mode_3a, k060>("I062/060", 2), skipped("I062/245", Rule::kFixed, 7),
    compound<&Record::aircraft, k380>("I062/380"), fixed<&Record::track_number, kTwoOctets>("I062/040", 2),
    extended<&Record::status, k080>("I062/080"), compound<&Record::update_ages, k290>("I062/290"),
    // FRN 15-21
    fixed<&Record::movement, k200>("I062/200", 1), skipped("I062/295", k295),
    fixed<&Record::measured_fl, kFlightLevel16<false>>("I062/136", 2),
    fixed<&Record::geometric_altitude_ft, kGeometricHeight<false>>("I062/130", 2),
    fixed<&Record::barometric_altitude, k135>("I062/135", 2),
    fixed<&Record::rate_of_climb_ft_min, kVerticalRate>("I062/220", 2), skipped("I062/390", k390),
    // FRN 22-28
    skipped("I062/270", Rule::kExtended, 1), skipped("I062/300", Rule::kFixed, 1), skipped("I062/110", k110),
    skipped("I062/120", Rule::kFixed, 2), skipped("I062/510", Rule::kExtended, 3), skipped("I062/500", k500),
    skipped("I062/340", k340),
    // FRN 29-35
    spare_frn(), spare_frn(), spare_frn(), spare_frn(), spare_frn(), skipped("I062/RE", Rule::kExplicit),
    skipped("I062/SP", Rule::kExplicit),
};

}  // namespace

const Uap kCat062Uap{.category = cat062::kCategory, .items = kItems};

}  // namespace radreg::asterix::detail
