// CAT034 UAP (editions 1.27-1.29), item parsers and serialisers.
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

using wire::be16;
using wire::be24;
using wire::Bytes;
using wire::ItemSpec;
using wire::put16;
using wire::put24;
using wire::put8;
using wire::Rule;
using wire::SubfieldSpec;

namespace {

constexpr double kTodLsb = 1.0 / 128.0;
constexpr double kSectorLsb = 360.0 / 256.0;

// I034/050 System configuration and status: COM, spare, spare, PSR, SSR, MDS (2 octets).
constexpr SubfieldSpec k050[] = {{Rule::kFixed, 1}, {},  {}, {Rule::kFixed, 1},
                                 {Rule::kFixed, 1}, {Rule::kFixed, 2}};
// I034/060 System processing mode: COM, spare, spare, PSR, SSR, MDS (1 octet each).
constexpr SubfieldSpec k060[] = {{Rule::kFixed, 1}, {},  {}, {Rule::kFixed, 1},
                                 {Rule::kFixed, 1}, {Rule::kFixed, 1}};

constexpr ItemSpec kItems[] = {
    {"I034/010", Rule::kFixed, 2},          {"I034/000", Rule::kFixed, 1},
    {"I034/030", Rule::kFixed, 3},          {"I034/020", Rule::kFixed, 1},
    {"I034/041", Rule::kFixed, 2},          {"I034/050", Rule::kCompound, 0, k050, 6},
    {"I034/060", Rule::kCompound, 0, k060, 6},
    {"I034/070", Rule::kRepetitive, 2},     {"I034/100", Rule::kFixed, 8},
    {"I034/110", Rule::kFixed, 1},          {"I034/120", Rule::kFixed, 8},
    {"I034/090", Rule::kFixed, 2},          {"I034/RE", Rule::kExplicit, 0},
    {"I034/SP", Rule::kExplicit, 0},
};

enum Frn : int { k010 = 1, k000 = 2, k030 = 3, k020 = 4, k041 = 5 };

}  // namespace

const Uap& cat034_uap() {
  static constexpr Uap u{34, kItems, static_cast<int>(sizeof(kItems) / sizeof(kItems[0]))};
  return u;
}

bool parse_item(int frn, Bytes b, cat034::Record& r, std::string& why) {
  (void)why;
  switch (frn) {
    case k010:
      r.data_source = DataSourceId{b[0], b[1]};
      return true;
    case k000:
      r.message_type = b[0];
      return true;
    case k030:
      r.time_of_day_s = be24(b.data()) * kTodLsb;
      return true;
    case k020:
      r.sector_azimuth_deg = b[0] * kSectorLsb;
      return true;
    case k041:
      r.antenna_period_s = be16(b.data()) * kTodLsb;
      return true;
    default:
      return true;
  }
}

std::optional<EncodeError> encode_items(const cat034::Record& r, std::vector<std::uint8_t>& o,
                                        std::uint64_t& bits) {
  auto mark = [&bits](int frn) { bits |= std::uint64_t{1} << (frn - 1); };
  if (r.data_source) {
    mark(k010);
    put8(o, r.data_source->sac);
    put8(o, r.data_source->sic);
  }
  if (r.message_type) {
    mark(k000);
    put8(o, *r.message_type);
  }
  if (r.time_of_day_s) {
    auto q = wire::quantise(*r.time_of_day_s, kTodLsb, 0, 0xFFFFFF);
    if (!q) return EncodeError{"I034/030", "time of day outside [0, 131072) s"};
    mark(k030);
    put24(o, static_cast<std::uint32_t>(*q));
  }
  if (r.sector_azimuth_deg) {
    auto q = wire::quantise_wrapped(*r.sector_azimuth_deg, kSectorLsb, 256);
    if (!q) return EncodeError{"I034/020", "sector azimuth not finite"};
    mark(k020);
    put8(o, *q);
  }
  if (r.antenna_period_s) {
    auto q = wire::quantise(*r.antenna_period_s, kTodLsb, 0, 0xFFFF);
    if (!q) return EncodeError{"I034/041", "antenna rotation period outside [0, 512) s"};
    mark(k041);
    put16(o, static_cast<std::uint32_t>(*q));
  }
  return std::nullopt;
}

}  // namespace radreg::asterix::detail
