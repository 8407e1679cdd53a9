// CAT048 UAP (editions 1.27-1.31) and the tables of its decoded items (asterix-specs names).
#include "asterix/cat048.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

// I048/020 Target Report Descriptor: one line per octet (FX in each octet's last bit).
using TRD = cat048::TargetReportDescriptor;
constexpr Element<TRD> k020[] = {
    bits<TRD>("TYP", 0, 3, &TRD::typ), flag<TRD>("SIM", 3, &TRD::sim), flag<TRD>("RDP", 4, &TRD::rdp),
    flag<TRD>("SPI", 5, &TRD::spi), flag<TRD>("RAB", 6, &TRD::rab),
    flag<TRD>("TST", 8, &TRD::tst), flag<TRD>("ERR", 9, &TRD::err), flag<TRD>("XPP", 10, &TRD::xpp),
    flag<TRD>("ME", 11, &TRD::me), flag<TRD>("MI", 12, &TRD::mi), bits<TRD>("FOEFRI", 13, 2, &TRD::foe_fri),
    bits<TRD>("ADSB", 16, 2, &TRD::adsb), bits<TRD>("SCN", 18, 2, &TRD::scn), bits<TRD>("PAI", 20, 2, &TRD::pai)};

// I048/130 Radar Plot Characteristics: seven one-octet subfields.
constexpr double kRunlength = 360.0 / 8192.0;
constexpr Element<double> kRunlengthDeg[] = {
    quantity<double>("VALUE", 0, 8, Coding::kUnsigned, kRunlength, "deg", Self{})};
constexpr Element<int> kDbm[] = {quantity<int>("VALUE", 0, 8, Coding::kSigned, 1.0, "dBm", Self{})};
constexpr Element<std::uint8_t> kCount[] = {bits<std::uint8_t>("VALUE", 0, 8, Self{})};
constexpr Element<double> kRangeDiff[] = {
    quantity<double>("VALUE", 0, 8, Coding::kSigned, kNm256, "NM", Self{})};
constexpr Element<double> kAzimuthDiff[] = {
    quantity<double>("VALUE", 0, 8, Coding::kSigned, kAngle14, "deg", Self{})};
using PC = cat048::PlotCharacteristics;
constexpr Subfield k130[] = {
    sub<&PC::srl_deg, kRunlengthDeg>("SRL", 1), sub<&PC::srr, kCount>("SRR", 1), sub<&PC::sam_dbm, kDbm>("SAM", 1),
    sub<&PC::prl_deg, kRunlengthDeg>("PRL", 1), sub<&PC::pam_dbm, kDbm>("PAM", 1),
    sub<&PC::rpd_nm, kRangeDiff>("RPD", 1), sub<&PC::apd_deg, kAzimuthDiff>("APD", 1)};

// I048/161 Track Number: 4 spare bits, 12-bit number.
constexpr Element<std::uint16_t> k161[] = {bits<std::uint16_t>("TRN", 4, 12, Self{})};

// I048/170 Track Status: one line per octet.
using TS = cat048::TrackStatus;
constexpr Element<TS> k170[] = {
    flag<TS>("CNF", 0, &TS::cnf), bits<TS>("RAD", 1, 2, &TS::rad), flag<TS>("DOU", 3, &TS::dou),
    flag<TS>("MAH", 4, &TS::mah), bits<TS>("CDM", 5, 2, &TS::cdm),
    flag<TS>("TRE", 8, &TS::tre), flag<TS>("GHO", 9, &TS::gho), flag<TS>("SUP", 10, &TS::sup),
    flag<TS>("TCC", 11, &TS::tcc)};

// I048/110 Height Measured by a 3D Radar: 2 spare bits, 14 bits two's complement, LSB 25 ft.
constexpr Element<double> k110[] = {quantity<double>("3DH", 2, 14, Coding::kSigned, 25.0, "ft", Self{})};

// Skipped compound items: I048/120 CAL (2 octets), RDS (repetitive, 6 octets each).
constexpr wire::SubfieldSpec k120[] = {{Rule::kFixed, 2}, {Rule::kRepetitive, 6}};

using cat048::Record;
constexpr UapItem kItems[] = {
    // FRN 1-7
    fixed<&Record::data_source, kDataSource>("I048/010", 2), fixed<&Record::time_of_day_s, kTimeOfDay>("I048/140", 3),
    extended<&Record::descriptor, k020>("I048/020"), fixed<&Record::polar, kPolarPosition<kNm256>>("I048/040", 4),
    fixed<&Record::mode_3a, kModeCode<kMODE3A>>("I048/070", 2),
    fixed<&Record::flight_level, kFlightLevel<kFL>>("I048/090", 2), compound<&Record::plot, k130>("I048/130"),
    // FRN 8-14
    fixed<&Record::aircraft_address, kAddress>("I048/220", 3), chars<&Record::aircraft_id>("I048/240"),
    skipped("I048/250", Rule::kRepetitive, 8), fixed<&Record::track_number, k161>("I048/161", 2),
    fixed<&Record::cartesian, kCartesian16<kNm128>>("I048/042", 4),
    fixed<&Record::velocity, kPolarVelocity>("I048/200", 4), extended<&Record::track_status, k170>("I048/170"),
    // FRN 15-21
    skipped("I048/210", Rule::kFixed, 4), skipped("I048/030", Rule::kExtended), skipped("I048/080", Rule::kFixed, 2),
    skipped("I048/100", Rule::kFixed, 4), fixed<&Record::height_3d_ft, k110>("I048/110", 2), skipped("I048/120", k120),
    skipped("I048/230", Rule::kFixed, 2),
    // FRN 22-28
    skipped("I048/260", Rule::kFixed, 7), skipped("I048/055", Rule::kFixed, 1), skipped("I048/050", Rule::kFixed, 2),
    skipped("I048/065", Rule::kFixed, 1), skipped("I048/060", Rule::kFixed, 2), skipped("I048/SP", Rule::kExplicit),
    skipped("I048/RE", Rule::kExplicit),
};

}  // namespace

const Uap kCat048Uap{.category = cat048::kCategory, .items = kItems};

}  // namespace radreg::asterix::detail
