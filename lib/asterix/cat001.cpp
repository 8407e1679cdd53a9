// CAT001 plot and track UAPs (editions 1.1-1.4) and the tables of their items (asterix-specs
// names). The UAP is chosen by I001/020 TYP, the first bit of FRN 2.
#include "asterix/cat001.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

// I001/020 Target Report Descriptor: one line per octet (FX in each octet's last bit).
using TRD = cat001::TargetReportDescriptor;
constexpr Element<TRD> k020[] = {
    flag<TRD>("TYP", 0, &TRD::track), flag<TRD>("SIM", 1, &TRD::sim), bits<TRD>("SSRPSR", 2, 2, &TRD::ssr_psr),
    flag<TRD>("ANT", 4, &TRD::antenna_2), flag<TRD>("SPI", 5, &TRD::spi), flag<TRD>("RAB", 6, &TRD::rab),
    flag<TRD>("TST", 8, &TRD::tst), bits<TRD>("DS1DS2", 9, 2, &TRD::ds1_ds2), flag<TRD>("ME", 11, &TRD::me),
    flag<TRD>("MI", 12, &TRD::mi)};

// Pulse quality flags: I001/060 (Mode 2) and I001/080 (Mode 3/A) hold them after 4 spare bits,
// A4 first; I001/100 (Mode C) after V G, 2 spare, the 12-bit Gray code and 4 spare, in the
// Gray code's order. Each pulse with its bit in both layouts:
using PQ = cat001::PulseQuality;
struct PulseBit {
  const char* name;
  bool PQ::*member;
  int bit_in_code_item;  // I001/060, I001/080
  int bit_in_mode_c;     // I001/100
};
constexpr PulseBit kPulses[] = {
    {"QA4", &PQ::a4, 4, 25}, {"QA2", &PQ::a2, 5, 23}, {"QA1", &PQ::a1, 6, 21}, {"QB4", &PQ::b4, 7, 30},
    {"QB2", &PQ::b2, 8, 28}, {"QB1", &PQ::b1, 9, 26}, {"QC4", &PQ::c4, 10, 24}, {"QC2", &PQ::c2, 11, 22},
    {"QC1", &PQ::c1, 12, 20}, {"QD4", &PQ::d4, 13, 31}, {"QD2", &PQ::d2, 14, 29}, {"QD1", &PQ::d1, 15, 27}};

/// `head`, then one flag per pulse at its bit in `layout` (T: PulseQuality or derived from it).
template <class T, std::size_t N>
constexpr std::array<Element<T>, N + std::size(kPulses)> with_pulses(std::array<Element<T>, N> head,
                                                                     int PulseBit::*layout) {
  std::array<Element<T>, N + std::size(kPulses)> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = head[i];
  for (std::size_t k = 0; k < std::size(kPulses); ++k)
    a[N + k] = flag<T>(kPulses[k].name, kPulses[k].*layout, static_cast<bool T::*>(kPulses[k].member));
  return a;
}
constexpr auto kPulseQuality = with_pulses<PQ, 0>({}, &PulseBit::bit_in_code_item);
using MC = cat001::ModeCGray;
constexpr auto k100 = with_pulses<MC, 3>({flag<MC>("V", 0, &MC::not_validated), flag<MC>("G", 1, &MC::garbled),
                                          bits<MC>("MODEC", 4, 12, &MC::gray_code)},
                                         &PulseBit::bit_in_mode_c);

// I001/170 Track Status: CON RAD MAN DOU RDPC spare GHO FX | TRE spare FX.
using TS = cat001::TrackStatus;
constexpr Element<TS> k170[] = {
    flag<TS>("CON", 0, &TS::tentative), flag<TS>("RAD", 1, &TS::ssr), flag<TS>("MAN", 2, &TS::manoeuvre),
    flag<TS>("DOU", 3, &TS::doubtful), flag<TS>("RDPC", 4, &TS::rdp_chain_2), flag<TS>("GHO", 6, &TS::ghost),
    flag<TS>("TRE", 8, &TS::last_report)};

// I001/150 Presence of X-pulse: XA spare XC spare spare X2 spare spare.
using XP = cat001::XPulse;
constexpr Element<XP> k150[] = {
    flag<XP>("XA", 0, &XP::mode_3a), flag<XP>("XC", 2, &XP::mode_c), flag<XP>("X2", 5, &XP::mode_2)};

// One-element items.
constexpr Element<double> k141[] = {
    quantity<double>("VALUE", 0, 16, Coding::kUnsigned, kTime128, "s", Self{})};  // truncated ToD
constexpr Element<double> k120[] = {
    quantity<double>("VALUE", 0, 8, Coding::kSigned, kNm256, "NM/s", Self{})};  // Doppler speed
constexpr Element<int> k131[] = {quantity<int>("VALUE", 0, 8, Coding::kSigned, 1.0, "dBm", Self{})};

using cat001::Record;
constexpr UapItem kPlotItems[] = {
    // FRN 1-7
    fixed<&Record::data_source, kDataSource>("I001/010", 2), extended<&Record::descriptor, k020>("I001/020"),
    fixed<&Record::polar, kPolarPosition<kNm128>>("I001/040", 4),
    fixed<&Record::mode_3a, kModeCode<kMODE3A>>("I001/070", 2),
    fixed<&Record::flight_level, kFlightLevel<kHGT>>("I001/090", 2),
    fx_list<&Record::plot_characteristics, kSevenBits<kIND>>("I001/130"),
    fixed<&Record::truncated_time_of_day_s, k141>("I001/141", 2),
    // FRN 8-14
    fixed<&Record::mode_2, kModeCode<kMODE2>>("I001/050", 2), fixed<&Record::doppler_speed_nm_s, k120>("I001/120", 1),
    fixed<&Record::received_power_dbm, k131>("I001/131", 1),
    fixed<&Record::mode_3a_quality, kPulseQuality>("I001/080", 2), fixed<&Record::mode_c_gray, k100>("I001/100", 4),
    fixed<&Record::mode_2_quality, kPulseQuality>("I001/060", 2),
    fx_list<&Record::warnings, kSevenBits<kWE>>("I001/030"),
    // FRN 15-21
    fixed<&Record::x_pulse, k150>("I001/150", 1), spare_frn(), spare_frn(), spare_frn(), spare_frn(),
    skipped("I001/SP", Rule::kExplicit), skipped("I001/RFS", Rule::kRandomFieldSequencing),
};

constexpr UapItem kTrackItems[] = {
    kPlotItems[0], kPlotItems[1],  // I010, I020: the same in both UAPs
    fixed<&Record::track_plot_number, kTwoOctets>("I001/161", 2),
    kPlotItems[2],  // I040
    fixed<&Record::cartesian, kCartesian16<kNm64>>("I001/042", 4),
    fixed<&Record::velocity, kPolarVelocity>("I001/200", 4),
    kPlotItems[3], kPlotItems[4], kPlotItems[6], kPlotItems[5],  // I070, I090, I141, I130
    kPlotItems[9], kPlotItems[8],                                // I131, I120
    extended<&Record::track_status, k170>("I001/170"),
    fx_list<&Record::track_quality, kSevenBits<kQI>>("I001/210"),
    kPlotItems[7], kPlotItems[10], kPlotItems[11], kPlotItems[12], kPlotItems[13],  // I050 I080 I100 I060 I030
    kPlotItems[19], kPlotItems[20], kPlotItems[14],                                // SP, RFS, I150
};

const Uap* select_by_typ(const void* record) {
  const auto& r = *static_cast<const Record*>(record);
  if (!r.descriptor) return nullptr;
  return r.descriptor->track ? &kCat001TrackUap : &kCat001Uap;
}

constexpr const Uap* kVariations[] = {&kCat001Uap, &kCat001TrackUap};
constexpr const char* kNoDescriptor = "CAT001 record without I001/020: its UAP (plot or track) cannot be chosen";

}  // namespace

const Uap kCat001Uap{.category = cat001::kCategory, .items = kPlotItems, .select = &select_by_typ, .select_after = 2,
                     .select_failure = kNoDescriptor, .variations = kVariations, .variation = "plot",
                     .variation_index = 0};
const Uap kCat001TrackUap{.category = cat001::kCategory, .items = kTrackItems, .select = &select_by_typ,
                          .select_after = 2, .select_failure = kNoDescriptor, .variations = kVariations,
                          .variation = "track", .variation_index = 1};

}  // namespace radreg::asterix::detail
