// CAT034 UAP (editions 1.27-1.29) and the tables of its decoded items (asterix-specs names).
#include "asterix/cat034.hpp"
#include "asterix/shared_items.hpp"
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

namespace {

using namespace table;

// Skipped compound items. I034/050 System configuration and status: COM, spare, spare, PSR,
// SSR, MDS (2 octets); I034/060 System processing mode: COM, spare, spare, PSR, SSR, MDS.
constexpr wire::SubfieldSpec k050[] = {{Rule::kFixed, 1}, {}, {}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
                                       {Rule::kFixed, 2}};
constexpr wire::SubfieldSpec k060[] = {{Rule::kFixed, 1}, {}, {}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
                                       {Rule::kFixed, 1}};

using cat034::Record;
constexpr UapItem kItems[] = {
    fixed<&Record::data_source, kDataSource>("I034/010", 2), fixed<&Record::message_type, kOctet>("I034/000", 1),
    fixed<&Record::time_of_day_s, kTimeOfDay>("I034/030", 3),
    fixed<&Record::sector_azimuth_deg, kSectorNumber>("I034/020", 1),
    fixed<&Record::antenna_period_s, kAntennaPeriod>("I034/041", 2),
    skipped("I034/050", k050), skipped("I034/060", k060), skipped("I034/070", Rule::kRepetitive, 2),
    skipped("I034/100", Rule::kFixed, 8), skipped("I034/110", Rule::kFixed, 1), skipped("I034/120", Rule::kFixed, 8),
    skipped("I034/090", Rule::kFixed, 2), skipped("I034/RE", Rule::kExplicit), skipped("I034/SP", Rule::kExplicit),
};

}  // namespace

const Uap kCat034Uap{.category = cat034::kCategory, .items = kItems};

}  // namespace radreg::asterix::detail
