// CAT048 UAP (editions 1.27-1.31), item parsers and serialisers.
#include <cstdlib>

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
using wire::sign_extend;
using wire::SubfieldSpec;

namespace {

constexpr double kTodLsb = 1.0 / 128.0;
constexpr double kAngle16Lsb = 360.0 / 65536.0;

// I048/130: SRL, SRR, SAM, PRL, PAM, RPD, APD, one octet each.
constexpr SubfieldSpec k130[] = {{Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
                                 {Rule::kFixed, 1}, {Rule::kFixed, 1}, {Rule::kFixed, 1},
                                 {Rule::kFixed, 1}};
// I048/120: CAL (2 octets), RDS (repetitive, 6 octets each); the other 5 bits are spare.
constexpr SubfieldSpec k120[] = {{Rule::kFixed, 2}, {Rule::kRepetitive, 6}};

constexpr ItemSpec kItems[] = {
    {"I048/010", Rule::kFixed, 2},       {"I048/140", Rule::kFixed, 3},
    {"I048/020", Rule::kExtended, 0},    {"I048/040", Rule::kFixed, 4},
    {"I048/070", Rule::kFixed, 2},       {"I048/090", Rule::kFixed, 2},
    {"I048/130", Rule::kCompound, 0, k130, 7},
    {"I048/220", Rule::kFixed, 3},       {"I048/240", Rule::kFixed, 6},
    {"I048/250", Rule::kRepetitive, 8},  {"I048/161", Rule::kFixed, 2},
    {"I048/042", Rule::kFixed, 4},       {"I048/200", Rule::kFixed, 4},
    {"I048/170", Rule::kExtended, 0},    {"I048/210", Rule::kFixed, 4},
    {"I048/030", Rule::kExtended, 0},    {"I048/080", Rule::kFixed, 2},
    {"I048/100", Rule::kFixed, 4},       {"I048/110", Rule::kFixed, 2},
    {"I048/120", Rule::kCompound, 0, k120, 2},
    {"I048/230", Rule::kFixed, 2},       {"I048/260", Rule::kFixed, 7},
    {"I048/055", Rule::kFixed, 1},       {"I048/050", Rule::kFixed, 2},
    {"I048/065", Rule::kFixed, 1},       {"I048/060", Rule::kFixed, 2},
    {"I048/SP", Rule::kExplicit, 0},     {"I048/RE", Rule::kExplicit, 0},
};

// FRNs of the decoded items.
enum Frn : int {
  k010 = 1, k140 = 2, k020 = 3, k040 = 4, k070 = 5, k090 = 6, k130f = 7,
  k220 = 8, k240 = 9, k161 = 11, k042 = 12, k200 = 13, k170 = 14, k110 = 19,
};

EncodeError range_error(const char* item, const std::string& what) { return {item, what}; }

}  // namespace

const Uap& cat048_uap() {
  static constexpr Uap u{48, kItems, static_cast<int>(sizeof(kItems) / sizeof(kItems[0]))};
  return u;
}

bool parse_item(int frn, Bytes b, cat048::Record& r, std::string& why) {
  (void)why;
  switch (frn) {
    case k010:
      r.data_source = DataSourceId{b[0], b[1]};
      return true;
    case k140:
      r.time_of_day_s = be24(b.data()) * kTodLsb;
      return true;
    case k020: {
      cat048::TargetReportDescriptor d;
      d.typ = static_cast<std::uint8_t>(b[0] >> 5);
      d.sim = b[0] & 0x10;
      d.rdp = b[0] & 0x08;
      d.spi = b[0] & 0x04;
      d.rab = b[0] & 0x02;
      if (b.size() >= 2) {
        d.tst = b[1] & 0x80;
        d.err = b[1] & 0x40;
        d.xpp = b[1] & 0x20;
        d.me = b[1] & 0x10;
        d.mi = b[1] & 0x08;
        d.foe_fri = static_cast<std::uint8_t>((b[1] >> 1) & 3);
      }
      if (b.size() >= 3) {
        d.adsb = static_cast<std::uint8_t>((b[2] >> 6) & 3);
        d.scn = static_cast<std::uint8_t>((b[2] >> 4) & 3);
        d.pai = static_cast<std::uint8_t>((b[2] >> 2) & 3);
      }
      r.descriptor = d;
      return true;
    }
    case k040:
      r.polar = cat048::PolarPosition{be16(b.data()) / 256.0, be16(b.data() + 2) * kAngle16Lsb};
      return true;
    case k070: {
      const std::uint32_t v = be16(b.data());
      r.mode_3a = cat048::Mode3A{(v & 0x8000) != 0, (v & 0x4000) != 0, (v & 0x2000) != 0,
                                 static_cast<std::uint16_t>(v & 0x0FFF)};
      return true;
    }
    case k090: {
      const std::uint32_t v = be16(b.data());
      r.flight_level = cat048::FlightLevel{(v & 0x8000) != 0, (v & 0x4000) != 0,
                                           sign_extend(v & 0x3FFF, 14) / 4.0};
      return true;
    }
    case k130f: {
      cat048::PlotCharacteristics p;
      // Primary: subfield bits 8..2 of the first octet; further primary octets (if any) hold
      // only undefined subfields, which the length rule has already rejected when set.
      const std::size_t prim = *wire::fx_chain_length(b);
      std::size_t pos = prim;
      for (int k = 0; k < 7; ++k) {
        if (((b[0] >> (7 - k)) & 1) == 0) continue;
        const std::uint8_t u = b[pos++];
        const int s = static_cast<std::int8_t>(u);
        switch (k) {
          case 0: p.srl_deg = u * (360.0 / 8192.0); break;
          case 1: p.srr = u; break;
          case 2: p.sam_dbm = s; break;
          case 3: p.prl_deg = u * (360.0 / 8192.0); break;
          case 4: p.pam_dbm = s; break;
          case 5: p.rpd_nm = s / 256.0; break;
          case 6: p.apd_deg = s * (360.0 / 16384.0); break;
        }
      }
      r.plot = p;
      return true;
    }
    case k220:
      r.aircraft_address = be24(b.data());
      return true;
    case k240:
      r.aircraft_id = wire::decode_icao_chars(b.data());
      return true;
    case k161:
      r.track_number = static_cast<std::uint16_t>(be16(b.data()) & 0x0FFF);
      return true;
    case k042:
      r.cartesian = cat048::CartesianPosition{sign_extend(be16(b.data()), 16) / 128.0,
                                              sign_extend(be16(b.data() + 2), 16) / 128.0};
      return true;
    case k200:
      r.velocity = cat048::PolarVelocity{be16(b.data()) / 16384.0,
                                         be16(b.data() + 2) * kAngle16Lsb};
      return true;
    case k170: {
      cat048::TrackStatus t;
      t.cnf = b[0] & 0x80;
      t.rad = static_cast<std::uint8_t>((b[0] >> 5) & 3);
      t.dou = b[0] & 0x10;
      t.mah = b[0] & 0x08;
      t.cdm = static_cast<std::uint8_t>((b[0] >> 1) & 3);
      if (b.size() >= 2) {
        t.tre = b[1] & 0x80;
        t.gho = b[1] & 0x40;
        t.sup = b[1] & 0x20;
        t.tcc = b[1] & 0x10;
      }
      r.track_status = t;
      return true;
    }
    case k110:
      r.height_3d_ft = sign_extend(be16(b.data()) & 0x3FFF, 14) * 25.0;
      return true;
    default:
      return true;  // skipped item
  }
}

std::optional<EncodeError> encode_items(const cat048::Record& r, std::vector<std::uint8_t>& o,
                                        std::uint64_t& bits) {
  auto mark = [&bits](int frn) { bits |= std::uint64_t{1} << (frn - 1); };
  if (r.data_source) {
    mark(k010);
    put8(o, r.data_source->sac);
    put8(o, r.data_source->sic);
  }
  if (r.time_of_day_s) {
    auto q = wire::quantise(*r.time_of_day_s, kTodLsb, 0, 0xFFFFFF);
    if (!q) return range_error("I048/140", "time of day outside [0, 131072) s");
    mark(k140);
    put24(o, static_cast<std::uint32_t>(*q));
  }
  if (r.descriptor) {
    const auto& d = *r.descriptor;
    if (d.typ > 7 || d.foe_fri > 3 || d.adsb > 3 || d.scn > 3 || d.pai > 3)
      return range_error("I048/020", "field value too large for its bits");
    mark(k020);
    const bool ext2 = d.adsb || d.scn || d.pai;
    const bool ext1 = ext2 || d.tst || d.err || d.xpp || d.me || d.mi || d.foe_fri;
    put8(o, (d.typ << 5) | (d.sim << 4) | (d.rdp << 3) | (d.spi << 2) | (d.rab << 1) | ext1);
    if (ext1)
      put8(o, (d.tst << 7) | (d.err << 6) | (d.xpp << 5) | (d.me << 4) | (d.mi << 3) |
                  (d.foe_fri << 1) | ext2);
    if (ext2) put8(o, (d.adsb << 6) | (d.scn << 4) | (d.pai << 2));
  }
  if (r.polar) {
    auto rho = wire::quantise(r.polar->rho_nm, 1.0 / 256.0, 0, 0xFFFF);
    if (!rho) return range_error("I048/040", "rho outside [0, 256) NM");
    auto th = wire::quantise_wrapped(r.polar->theta_deg, kAngle16Lsb, 65536);
    if (!th) return range_error("I048/040", "theta not finite");
    mark(k040);
    put16(o, static_cast<std::uint32_t>(*rho));
    put16(o, *th);
  }
  if (r.mode_3a) {
    const auto& m = *r.mode_3a;
    if (m.code > 0x0FFF) return range_error("I048/070", "code wider than 12 bits");
    mark(k070);
    put16(o, (m.not_validated << 15) | (m.garbled << 14) | (m.not_extracted << 13) | m.code);
  }
  if (r.flight_level) {
    const auto& f = *r.flight_level;
    auto q = wire::quantise(f.fl, 0.25, -8192, 8191);
    if (!q) return range_error("I048/090", "flight level outside [-2048, 2048) FL");
    mark(k090);
    put16(o, (f.not_validated << 15) | (f.garbled << 14) |
                 (static_cast<std::uint32_t>(*q) & 0x3FFF));
  }
  if (r.plot) {
    const auto& p = *r.plot;
    std::uint8_t prim = 0;
    std::uint8_t sub[7];
    int n = 0;
    auto add = [&](int k, std::uint8_t v) {
      prim |= static_cast<std::uint8_t>(1u << (7 - k));
      sub[n++] = v;
    };
    if (p.srl_deg) {
      auto q = wire::quantise(*p.srl_deg, 360.0 / 8192.0, 0, 255);
      if (!q) return range_error("I048/130", "SRL outside [0, 11.2] deg");
      add(0, static_cast<std::uint8_t>(*q));
    }
    if (p.srr) add(1, *p.srr);
    if (p.sam_dbm) {
      if (*p.sam_dbm < -128 || *p.sam_dbm > 127) return range_error("I048/130", "SAM outside int8");
      add(2, static_cast<std::uint8_t>(*p.sam_dbm));
    }
    if (p.prl_deg) {
      auto q = wire::quantise(*p.prl_deg, 360.0 / 8192.0, 0, 255);
      if (!q) return range_error("I048/130", "PRL outside [0, 11.2] deg");
      add(3, static_cast<std::uint8_t>(*q));
    }
    if (p.pam_dbm) {
      if (*p.pam_dbm < -128 || *p.pam_dbm > 127) return range_error("I048/130", "PAM outside int8");
      add(4, static_cast<std::uint8_t>(*p.pam_dbm));
    }
    if (p.rpd_nm) {
      auto q = wire::quantise(*p.rpd_nm, 1.0 / 256.0, -128, 127);
      if (!q) return range_error("I048/130", "RPD outside [-0.5, 0.5) NM");
      add(5, static_cast<std::uint8_t>(*q));
    }
    if (p.apd_deg) {
      auto q = wire::quantise(*p.apd_deg, 360.0 / 16384.0, -128, 127);
      if (!q) return range_error("I048/130", "APD outside [-2.8125, 2.8125) deg");
      add(6, static_cast<std::uint8_t>(*q));
    }
    mark(k130f);
    put8(o, prim);
    for (int i = 0; i < n; ++i) put8(o, sub[i]);
  }
  if (r.aircraft_address) {
    if (*r.aircraft_address > 0xFFFFFF) return range_error("I048/220", "address wider than 24 bits");
    mark(k220);
    put24(o, *r.aircraft_address);
  }
  if (r.aircraft_id) {
    if (auto e = wire::encode_icao_chars(*r.aircraft_id, "I048/240", o)) return e;
    mark(k240);
  }
  if (r.track_number) {
    if (*r.track_number > 0x0FFF) return range_error("I048/161", "track number wider than 12 bits");
    mark(k161);
    put16(o, *r.track_number);
  }
  if (r.cartesian) {
    auto x = wire::quantise(r.cartesian->x_nm, 1.0 / 128.0, -32768, 32767);
    auto y = wire::quantise(r.cartesian->y_nm, 1.0 / 128.0, -32768, 32767);
    if (!x || !y) return range_error("I048/042", "x or y outside [-256, 256) NM");
    mark(k042);
    put16(o, static_cast<std::uint32_t>(*x) & 0xFFFF);
    put16(o, static_cast<std::uint32_t>(*y) & 0xFFFF);
  }
  if (r.velocity) {
    auto gs = wire::quantise(r.velocity->ground_speed_nm_s, 1.0 / 16384.0, 0, 0xFFFF);
    if (!gs) return range_error("I048/200", "ground speed outside [0, 4) NM/s");
    auto hd = wire::quantise_wrapped(r.velocity->heading_deg, kAngle16Lsb, 65536);
    if (!hd) return range_error("I048/200", "heading not finite");
    mark(k200);
    put16(o, static_cast<std::uint32_t>(*gs));
    put16(o, *hd);
  }
  if (r.track_status) {
    const auto& t = *r.track_status;
    if (t.rad > 3 || t.cdm > 3) return range_error("I048/170", "field value too large for its bits");
    mark(k170);
    const bool ext = t.tre || t.gho || t.sup || t.tcc;
    put8(o, (t.cnf << 7) | (t.rad << 5) | (t.dou << 4) | (t.mah << 3) | (t.cdm << 1) | ext);
    if (ext) put8(o, (t.tre << 7) | (t.gho << 6) | (t.sup << 5) | (t.tcc << 4));
  }
  if (r.height_3d_ft) {
    auto q = wire::quantise(*r.height_3d_ft, 25.0, -8192, 8191);
    if (!q) return range_error("I048/110", "height outside [-204800, 204775] ft");
    mark(k110);
    put16(o, static_cast<std::uint32_t>(*q) & 0x3FFF);
  }
  return std::nullopt;
}

}  // namespace radreg::asterix::detail
