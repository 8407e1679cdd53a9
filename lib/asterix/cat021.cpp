// CAT021 UAP (editions 2.1-2.6), item parsers and serialisers.
#include "asterix/uap.hpp"

namespace radreg::asterix::detail {

using wire::be16;
using wire::be24;
using wire::be32;
using wire::Bytes;
using wire::ItemSpec;
using wire::put16;
using wire::put24;
using wire::put32;
using wire::put8;
using wire::Rule;
using wire::sign_extend;
using wire::SubfieldSpec;

namespace {

constexpr double kTodLsb = 1.0 / 128.0;
constexpr double kLat23Lsb = 180.0 / 8388608.0;     // 180 / 2^23
constexpr double kLat30Lsb = 180.0 / 1073741824.0;  // 180 / 2^30
constexpr double kAngle16Lsb = 360.0 / 65536.0;

// I021/220 Met information: WS, WD, TMP (2 octets each), TRB (1 octet).
constexpr SubfieldSpec k220[] = {
    {Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 2}, {Rule::kFixed, 1}};
// I021/110 Trajectory intent: TIS (extended), TID (repetitive, 15 octets each).
constexpr SubfieldSpec k110[] = {{Rule::kExtended, 0}, {Rule::kRepetitive, 15}};
// I021/295 Data ages: 23 subfields of one octet each.
constexpr SubfieldSpec k295[] = {
    {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
    {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
    {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
    {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
    {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1}};

constexpr ItemSpec kItems[] = {
    {"I021/010", Rule::kFixed, 2},     {"I021/040", Rule::kExtended, 0},
    {"I021/161", Rule::kFixed, 2},     {"I021/015", Rule::kFixed, 1},
    {"I021/071", Rule::kFixed, 3},     {"I021/130", Rule::kFixed, 6},
    {"I021/131", Rule::kFixed, 8},
    {"I021/072", Rule::kFixed, 3},     {"I021/150", Rule::kFixed, 2},
    {"I021/151", Rule::kFixed, 2},     {"I021/080", Rule::kFixed, 3},
    {"I021/073", Rule::kFixed, 3},     {"I021/074", Rule::kFixed, 4},
    {"I021/075", Rule::kFixed, 3},
    {"I021/076", Rule::kFixed, 4},     {"I021/140", Rule::kFixed, 2},
    {"I021/090", Rule::kExtended, 0},  {"I021/210", Rule::kFixed, 1},
    {"I021/070", Rule::kFixed, 2},     {"I021/230", Rule::kFixed, 2},
    {"I021/145", Rule::kFixed, 2},
    {"I021/152", Rule::kFixed, 2},     {"I021/200", Rule::kFixed, 1},
    {"I021/155", Rule::kFixed, 2},     {"I021/157", Rule::kFixed, 2},
    {"I021/160", Rule::kFixed, 4},     {"I021/165", Rule::kFixed, 2},
    {"I021/077", Rule::kFixed, 3},
    {"I021/170", Rule::kFixed, 6},     {"I021/020", Rule::kFixed, 1},
    {"I021/220", Rule::kCompound, 0, k220, 4},
    {"I021/146", Rule::kFixed, 2},     {"I021/148", Rule::kFixed, 2},
    {"I021/110", Rule::kCompound, 0, k110, 2},
    {"I021/016", Rule::kFixed, 1},
    {"I021/008", Rule::kFixed, 1},     {"I021/271", Rule::kExtended, 0},
    {"I021/132", Rule::kFixed, 1},     {"I021/250", Rule::kRepetitive, 8},
    {"I021/260", Rule::kFixed, 7},     {"I021/400", Rule::kFixed, 1},
    {"I021/295", Rule::kCompound, 0, k295, 23},
    {nullptr, Rule::kUndefined, 0},    {nullptr, Rule::kUndefined, 0},
    {nullptr, Rule::kUndefined, 0},    {nullptr, Rule::kUndefined, 0},
    {nullptr, Rule::kUndefined, 0},    {"I021/RE", Rule::kExplicit, 0},
    {"I021/SP", Rule::kExplicit, 0},
};

enum Frn : int {
  k010 = 1, k040 = 2, k071 = 5, k130 = 6, k131 = 7, k080 = 11, k073 = 12, k075 = 14,
  k140 = 16, k090 = 17, k145 = 21, k155 = 24, k157 = 25, k160 = 26, k170 = 29,
};

cat021::VerticalRate vertical_rate(const std::uint8_t* p) {
  const std::uint32_t v = be16(p);
  return {(v & 0x8000) != 0, sign_extend(v & 0x7FFF, 15) * 6.25};
}

std::optional<EncodeError> put_vertical_rate(const cat021::VerticalRate& v, const char* item,
                                             std::vector<std::uint8_t>& o) {
  auto q = wire::quantise(v.ft_per_min, 6.25, -16384, 16383);
  if (!q) return EncodeError{item, "vertical rate outside [-102400, 102393.75] ft/min"};
  put16(o, (std::uint32_t{v.range_exceeded} << 15) | (static_cast<std::uint32_t>(*q) & 0x7FFF));
  return std::nullopt;
}

std::optional<EncodeError> put_tod(double t, const char* item, std::vector<std::uint8_t>& o) {
  auto q = wire::quantise(t, kTodLsb, 0, 0xFFFFFF);
  if (!q) return EncodeError{item, "time of day outside [0, 131072) s"};
  put24(o, static_cast<std::uint32_t>(*q));
  return std::nullopt;
}

}  // namespace

const Uap& cat021_uap() {
  static constexpr Uap u{21, kItems, static_cast<int>(sizeof(kItems) / sizeof(kItems[0]))};
  return u;
}

bool parse_item(int frn, Bytes b, cat021::Record& r, std::string& why) {
  (void)why;
  const std::uint8_t* p = b.data();
  switch (frn) {
    case k010:
      r.data_source = DataSourceId{b[0], b[1]};
      return true;
    case k040: {
      cat021::TargetReportDescriptor d;
      d.atp = static_cast<std::uint8_t>(b[0] >> 5);
      d.arc = static_cast<std::uint8_t>((b[0] >> 3) & 3);
      d.rc = b[0] & 0x04;
      d.rab = b[0] & 0x02;
      if (b.size() >= 2) {
        d.dcr = b[1] & 0x80;
        d.gbs = b[1] & 0x40;
        d.sim = b[1] & 0x20;
        d.tst = b[1] & 0x10;
        d.saa = b[1] & 0x08;
        d.cl = static_cast<std::uint8_t>((b[1] >> 1) & 3);
      }
      if (b.size() >= 3) {
        d.llc = b[2] & 0x40;
        d.ipc = b[2] & 0x20;
        d.nogo = b[2] & 0x10;
        d.cpr = b[2] & 0x08;
        d.ldpj = b[2] & 0x04;
        d.rcf = b[2] & 0x02;
      }
      r.descriptor = d;
      return true;
    }
    case k071:
      r.toa_position_s = be24(p) * kTodLsb;
      return true;
    case k073:
      r.tomr_position_s = be24(p) * kTodLsb;
      return true;
    case k075:
      r.tomr_velocity_s = be24(p) * kTodLsb;
      return true;
    case k130:
      r.position = cat021::Position{sign_extend(be24(p), 24) * kLat23Lsb,
                                    sign_extend(be24(p + 3), 24) * kLat23Lsb};
      return true;
    case k131:
      r.position_hr = cat021::Position{sign_extend(be32(p), 32) * kLat30Lsb,
                                       sign_extend(be32(p + 4), 32) * kLat30Lsb};
      return true;
    case k080:
      r.target_address = be24(p);
      return true;
    case k140:
      r.geometric_height_ft = sign_extend(be16(p), 16) * 6.25;
      return true;
    case k090: {
      cat021::QualityIndicators q;
      q.nucr_nacv = static_cast<std::uint8_t>(b[0] >> 5);
      q.nucp_nic = static_cast<std::uint8_t>((b[0] >> 1) & 0x0F);
      if (b.size() >= 2) {
        q.nic_baro = b[1] & 0x80;
        q.sil = static_cast<std::uint8_t>((b[1] >> 5) & 3);
        q.nacp = static_cast<std::uint8_t>((b[1] >> 1) & 0x0F);
      }
      if (b.size() >= 3) {
        q.sil_supplement = b[2] & 0x20;
        q.sda = static_cast<std::uint8_t>((b[2] >> 3) & 3);
        q.gva = static_cast<std::uint8_t>((b[2] >> 1) & 3);
      }
      if (b.size() >= 4) q.pic = static_cast<std::uint8_t>(b[3] >> 4);
      r.quality = q;
      return true;
    }
    case k145:
      r.flight_level = sign_extend(be16(p), 16) / 4.0;
      return true;
    case k155:
      r.baro_vertical_rate = vertical_rate(p);
      return true;
    case k157:
      r.geo_vertical_rate = vertical_rate(p);
      return true;
    case k160: {
      const std::uint32_t v = be16(p);
      r.ground_vector = cat021::GroundVector{(v & 0x8000) != 0, (v & 0x7FFF) / 16384.0,
                                             be16(p + 2) * kAngle16Lsb};
      return true;
    }
    case k170:
      r.target_id = wire::decode_icao_chars(p);
      return true;
    default:
      return true;
  }
}

std::optional<EncodeError> encode_items(const cat021::Record& r, std::vector<std::uint8_t>& o,
                                        std::uint64_t& bits) {
  auto mark = [&bits](int frn) { bits |= std::uint64_t{1} << (frn - 1); };
  if (r.data_source) {
    mark(k010);
    put8(o, r.data_source->sac);
    put8(o, r.data_source->sic);
  }
  if (r.descriptor) {
    const auto& d = *r.descriptor;
    if (d.atp > 7 || d.arc > 3 || d.cl > 3)
      return EncodeError{"I021/040", "field value too large for its bits"};
    mark(k040);
    const bool ext2 = d.llc || d.ipc || d.nogo || d.cpr || d.ldpj || d.rcf;
    const bool ext1 = ext2 || d.dcr || d.gbs || d.sim || d.tst || d.saa || d.cl;
    put8(o, (d.atp << 5) | (d.arc << 3) | (d.rc << 2) | (d.rab << 1) | ext1);
    if (ext1)
      put8(o, (d.dcr << 7) | (d.gbs << 6) | (d.sim << 5) | (d.tst << 4) | (d.saa << 3) |
                  (d.cl << 1) | ext2);
    if (ext2)
      put8(o, (d.llc << 6) | (d.ipc << 5) | (d.nogo << 4) | (d.cpr << 3) | (d.ldpj << 2) |
                  (d.rcf << 1));
  }
  if (r.toa_position_s) {
    if (auto e = put_tod(*r.toa_position_s, "I021/071", o)) return e;
    mark(k071);
  }
  if (r.position) {
    auto la = wire::quantise(r.position->lat_deg, kLat23Lsb, -8388608, 8388607);
    auto lo = wire::quantise(r.position->lon_deg, kLat23Lsb, -8388608, 8388607);
    if (!la || !lo) return EncodeError{"I021/130", "latitude/longitude outside [-180, 180) deg"};
    mark(k130);
    put24(o, static_cast<std::uint32_t>(*la) & 0xFFFFFF);
    put24(o, static_cast<std::uint32_t>(*lo) & 0xFFFFFF);
  }
  if (r.position_hr) {
    auto la = wire::quantise(r.position_hr->lat_deg, kLat30Lsb, INT32_MIN, INT32_MAX);
    auto lo = wire::quantise(r.position_hr->lon_deg, kLat30Lsb, INT32_MIN, INT32_MAX);
    if (!la || !lo) return EncodeError{"I021/131", "latitude/longitude outside [-360, 360) deg"};
    mark(k131);
    put32(o, static_cast<std::uint32_t>(*la));
    put32(o, static_cast<std::uint32_t>(*lo));
  }
  if (r.target_address) {
    if (*r.target_address > 0xFFFFFF) return EncodeError{"I021/080", "address wider than 24 bits"};
    mark(k080);
    put24(o, *r.target_address);
  }
  if (r.tomr_position_s) {
    if (auto e = put_tod(*r.tomr_position_s, "I021/073", o)) return e;
    mark(k073);
  }
  if (r.tomr_velocity_s) {
    if (auto e = put_tod(*r.tomr_velocity_s, "I021/075", o)) return e;
    mark(k075);
  }
  if (r.geometric_height_ft) {
    auto q = wire::quantise(*r.geometric_height_ft, 6.25, -32768, 32767);
    if (!q) return EncodeError{"I021/140", "height outside [-204800, 204793.75] ft"};
    mark(k140);
    put16(o, static_cast<std::uint32_t>(*q) & 0xFFFF);
  }
  if (r.quality) {
    const auto& q = *r.quality;
    if (q.nucr_nacv > 7 || q.nucp_nic > 15 || q.sil > 3 || q.nacp > 15 || q.sda > 3 ||
        q.gva > 3 || q.pic > 15)
      return EncodeError{"I021/090", "field value too large for its bits"};
    mark(k090);
    const bool ext3 = q.pic != 0;
    const bool ext2 = ext3 || q.sil_supplement || q.sda || q.gva;
    const bool ext1 = ext2 || q.nic_baro || q.sil || q.nacp;
    put8(o, (q.nucr_nacv << 5) | (q.nucp_nic << 1) | ext1);
    if (ext1) put8(o, (q.nic_baro << 7) | (q.sil << 5) | (q.nacp << 1) | ext2);
    if (ext2) put8(o, (q.sil_supplement << 5) | (q.sda << 3) | (q.gva << 1) | ext3);
    if (ext3) put8(o, q.pic << 4);
  }
  if (r.flight_level) {
    auto q = wire::quantise(*r.flight_level, 0.25, -32768, 32767);
    if (!q) return EncodeError{"I021/145", "flight level outside [-8192, 8192) FL"};
    mark(k145);
    put16(o, static_cast<std::uint32_t>(*q) & 0xFFFF);
  }
  if (r.baro_vertical_rate) {
    if (auto e = put_vertical_rate(*r.baro_vertical_rate, "I021/155", o)) return e;
    mark(k155);
  }
  if (r.geo_vertical_rate) {
    if (auto e = put_vertical_rate(*r.geo_vertical_rate, "I021/157", o)) return e;
    mark(k157);
  }
  if (r.ground_vector) {
    const auto& g = *r.ground_vector;
    auto gs = wire::quantise(g.ground_speed_nm_s, 1.0 / 16384.0, 0, 0x7FFF);
    if (!gs) return EncodeError{"I021/160", "ground speed outside [0, 2) NM/s"};
    auto ta = wire::quantise_wrapped(g.track_angle_deg, kAngle16Lsb, 65536);
    if (!ta) return EncodeError{"I021/160", "track angle not finite"};
    mark(k160);
    put16(o, (std::uint32_t{g.range_exceeded} << 15) | static_cast<std::uint32_t>(*gs));
    put16(o, *ta);
  }
  if (r.target_id) {
    if (auto e = wire::encode_icao_chars(*r.target_id, "I021/170", o)) return e;
    mark(k170);
  }
  return std::nullopt;
}

}  // namespace radreg::asterix::detail
