// CAT021 UAP (editions 2.1-2.6) and the tables of its decoded items (asterix-specs names).
#include "asterix/cat021.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

// I021/040 Target Report Descriptor: one line per octet (FX in each octet's last bit).
using TRD = cat021::TargetReportDescriptor;
constexpr Element<TRD> k040[] = {
    bits<TRD>("ATP", 0, 3, &TRD::atp), bits<TRD>("ARC", 3, 2, &TRD::arc), flag<TRD>("RC", 5, &TRD::rc),
    flag<TRD>("RAB", 6, &TRD::rab),
    flag<TRD>("DCR", 8, &TRD::dcr), flag<TRD>("GBS", 9, &TRD::gbs), flag<TRD>("SIM", 10, &TRD::sim),
    flag<TRD>("TST", 11, &TRD::tst), flag<TRD>("SAA", 12, &TRD::saa), bits<TRD>("CL", 13, 2, &TRD::cl),
    flag<TRD>("LLC", 17, &TRD::llc), flag<TRD>("IPC", 18, &TRD::ipc), flag<TRD>("NOGO", 19, &TRD::nogo),
    flag<TRD>("CPR", 20, &TRD::cpr), flag<TRD>("LDPJ", 21, &TRD::ldpj), flag<TRD>("RCF", 22, &TRD::rcf)};

// I021/130 and I021/131 positions in WGS-84: latitude [-90, 90], longitude [-180, 180).
constexpr double kLat23 = 180.0 / 8388608.0;     // 180 / 2^23 deg
constexpr double kLat30 = 180.0 / 1073741824.0;  // 180 / 2^30 deg
using Pos = cat021::Position;
template <int Bits, const double& Lsb>
constexpr Element<Pos> kPosition[] = {
    quantity<Pos>("LAT", 0, Bits, Coding::kSigned, Lsb, "deg", &Pos::lat_deg, within(-90.0, 90.0)),
    quantity<Pos>("LON", Bits, Bits, Coding::kSigned, Lsb, "deg", &Pos::lon_deg, within_open(-180.0, 180.0))};

// I021/090 Quality Indicators: one line per octet.
using Q = cat021::QualityIndicators;
constexpr Element<Q> k090[] = {
    bits<Q>("NUCRNACV", 0, 3, &Q::nucr_nacv), bits<Q>("NUCPNIC", 3, 4, &Q::nucp_nic),
    flag<Q>("NICBARO", 8, &Q::nic_baro), bits<Q>("SIL", 9, 2, &Q::sil), bits<Q>("NACP", 11, 4, &Q::nacp),
    flag<Q>("SILS", 18, &Q::sil_supplement), bits<Q>("SDA", 19, 2, &Q::sda), bits<Q>("GVA", 21, 2, &Q::gva),
    bits<Q>("PIC", 24, 4, &Q::pic)};

// I021/155 Barometric and I021/157 Geometric Vertical Rate: RE + 15 bits, LSB 6.25 ft/min.
inline constexpr char kBVR[] = "BVR";
inline constexpr char kGVR[] = "GVR";
using VR = cat021::VerticalRate;
template <const char* Name>
constexpr Element<VR> kVerticalRate[] = {
    flag<VR>("RE", 0, &VR::range_exceeded),
    quantity<VR>(Name, 1, 15, Coding::kSigned, kFeet25Quarter, "ft/min", &VR::ft_per_min)};

// I021/160 Airborne Ground Vector.
using GV = cat021::GroundVector;
constexpr Element<GV> k160[] = {
    flag<GV>("RE", 0, &GV::range_exceeded),
    quantity<GV>("GS", 1, 15, Coding::kUnsigned, kSpeed14, "NM/s", &GV::ground_speed_nm_s),
    quantity<GV>("TA", 16, 16, Coding::kCyclic, kAngle16, "deg", &GV::track_angle_deg)};

// Skipped compound items.
// I021/220 Met information: WS, WD, TMP (2 octets each), TRB (1 octet).
constexpr wire::SubfieldSpec k220[] = {{Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 1}};
// I021/110 Trajectory intent: TIS (extended), TID (repetitive, 15 octets each).
constexpr wire::SubfieldSpec k110[] = {{Rule::kExtended, 0}, {Rule::kRepetitive, 15}};
// I021/295 Data ages: 23 subfields of one octet each.
constexpr auto k295 = uniform_subfields<23>(Rule::kFixed, 1);

using cat021::Record;
constexpr UapItem kItems[] = {
    // FRN 1-7
    fixed<&Record::data_source, kDataSource>("I021/010", 2), extended<&Record::descriptor, k040>("I021/040"),
    skipped("I021/161", Rule::kFixed, 2), skipped("I021/015", Rule::kFixed, 1),
    fixed<&Record::toa_position_s, kTimeOfDay>("I021/071", 3),
    fixed<&Record::position, kPosition<24, kLat23>>("I021/130", 6),
    fixed<&Record::position_hr, kPosition<32, kLat30>>("I021/131", 8),
    // FRN 8-14
    skipped("I021/072", Rule::kFixed, 3), skipped("I021/150", Rule::kFixed, 2), skipped("I021/151", Rule::kFixed, 2),
    fixed<&Record::target_address, kAddress>("I021/080", 3), fixed<&Record::tomr_position_s, kTimeOfDay>("I021/073", 3),
    skipped("I021/074", Rule::kFixed, 4), fixed<&Record::tomr_velocity_s, kTimeOfDay>("I021/075", 3),
    // FRN 15-21
    skipped("I021/076", Rule::kFixed, 4), fixed<&Record::geometric_height_ft, kGeometricHeight<true>>("I021/140", 2),
    extended<&Record::quality, k090>("I021/090"), skipped("I021/210", Rule::kFixed, 1),
    skipped("I021/070", Rule::kFixed, 2), skipped("I021/230", Rule::kFixed, 2),
    fixed<&Record::flight_level, kFlightLevel16<true>>("I021/145", 2),
    // FRN 22-28
    skipped("I021/152", Rule::kFixed, 2), skipped("I021/200", Rule::kFixed, 1),
    fixed<&Record::baro_vertical_rate, kVerticalRate<kBVR>>("I021/155", 2),
    fixed<&Record::geo_vertical_rate, kVerticalRate<kGVR>>("I021/157", 2),
    fixed<&Record::ground_vector, k160>("I021/160", 4), skipped("I021/165", Rule::kFixed, 2),
    skipped("I021/077", Rule::kFixed, 3),
    // FRN 29-35
    chars<&Record::target_id>("I021/170"), skipped("I021/020", Rule::kFixed, 1), skipped("I021/220", k220),
    skipped("I021/146", Rule::kFixed, 2), skipped("I021/148", Rule::kFixed, 2), skipped("I021/110", k110),
    skipped("I021/016", Rule::kFixed, 1),
    // FRN 36-42
    skipped("I021/008", Rule::kFixed, 1), skipped("I021/271", Rule::kExtended), skipped("I021/132", Rule::kFixed, 1),
    skipped("I021/250", Rule::kRepetitive, 8), skipped("I021/260", Rule::kFixed, 7),
    skipped("I021/400", Rule::kFixed, 1), skipped("I021/295", k295),
    // FRN 43-49
    spare_frn(), spare_frn(), spare_frn(), spare_frn(), spare_frn(), skipped("I021/RE", Rule::kExplicit),
    skipped("I021/SP", Rule::kExplicit),
};

}  // namespace

const Uap kCat021Uap{.category = cat021::kCategory, .items = kItems};

}  // namespace radreg::asterix::detail
