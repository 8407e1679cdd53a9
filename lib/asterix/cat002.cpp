// CAT002 UAP (editions 1.0-1.1) and the tables of its items (asterix-specs names).
#include "asterix/cat002.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

// I002/070 Plot count values, per repetition: A, IDENT (5 bits), COUNTER (10 bits).
using PC = cat002::PlotCount;
constexpr Element<PC> k070[] = {
    flag<PC>("A", 0, &PC::antenna_2), bits<PC>("IDENT", 1, 5, &PC::ident), bits<PC>("COUNTER", 6, 10, &PC::count)};

// I002/100 Dynamic window type 1: rho start and end (LSB 1/128 NM), theta start and end.
using PW = cat002::PolarWindow;
constexpr Element<PW> k100[] = {
    quantity<PW>("RS", 0, 16, Coding::kUnsigned, kNm128, "NM", &PW::rho_start_nm),
    quantity<PW>("RE", 16, 16, Coding::kUnsigned, kNm128, "NM", &PW::rho_end_nm),
    quantity<PW>("TS", 32, 16, Coding::kCyclic, kAngle16, "deg", &PW::theta_start_deg),
    quantity<PW>("TE", 48, 16, Coding::kCyclic, kAngle16, "deg", &PW::theta_end_deg)};

// I002/090 Collimation error: range (LSB 1/128 NM) and azimuth (LSB 360/2^14 deg) errors.
using CE = cat002::CollimationError;
constexpr Element<CE> k090[] = {
    quantity<CE>("RE", 0, 8, Coding::kSigned, kNm128, "NM", &CE::range_nm),
    quantity<CE>("AE", 8, 8, Coding::kSigned, kAngle14, "deg", &CE::azimuth_deg)};

using cat002::Record;
constexpr UapItem kItems[] = {
    fixed<&Record::data_source, kDataSource>("I002/010", 2), fixed<&Record::message_type, kOctet>("I002/000", 1),
    fixed<&Record::sector_azimuth_deg, kSectorNumber>("I002/020", 1), fixed<&Record::time_of_day_s, kTimeOfDay>("I002/030", 3),
    fixed<&Record::antenna_period_s, kAntennaPeriod>("I002/041", 2),
    fx_list<&Record::station_status, kSevenBits<kSCS>>("I002/050"),
    fx_list<&Record::processing_mode, kSevenBits<kSPM>>("I002/060"),
    repetitive<&Record::plot_counts, k070>("I002/070"), fixed<&Record::dynamic_window, k100>("I002/100", 8),
    fixed<&Record::collimation_error, k090>("I002/090", 2), fx_list<&Record::warnings, kSevenBits<kWE>>("I002/080"),
    spare_frn(), skipped("I002/SP", Rule::kExplicit), skipped("I002/RFS", Rule::kRandomFieldSequencing),
};

}  // namespace

const Uap kCat002Uap{.category = cat002::kCategory, .items = kItems};

}  // namespace radreg::asterix::detail
