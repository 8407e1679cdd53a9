// Validation against Wireshark's ASTERIX dissector (tshark): every record radreg decodes must be
// a record tshark finds at the same offset with the same length and the same set of items, and
// every field radreg decodes must equal tshark's value. .gps/.ast recordings are first wrapped
// into a temporary pcap (one UDP datagram per data block) with asterix::write_pcap.
//
// tshark missing => FAIL, unless RADREG_ALLOW_NO_TSHARK=1 (then skipped).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "asterix/encoder.hpp"
#include "random_records.hpp"
#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

// ---- running tshark --------------------------------------------------------------------------

bool tshark_available() {
  return std::system("tshark -v > /dev/null 2>&1") == 0;
}

void require_tshark() {
  if (tshark_available()) return;
  const char* allow = std::getenv("RADREG_ALLOW_NO_TSHARK");
  if (allow && std::string(allow) == "1") GTEST_SKIP() << "tshark not found (RADREG_ALLOW_NO_TSHARK=1)";
  FAIL() << "tshark (Wireshark's CLI, Debian package 'tshark') is required for the ASTERIX "
            "validation test; install it or set RADREG_ALLOW_NO_TSHARK=1 to skip.";
}

// GTEST_SKIP/FAIL in a helper only leave the helper: return from the test body as well.
#define REQUIRE_TSHARK()                                                          \
  do {                                                                            \
    require_tshark();                                                             \
    if (::testing::Test::IsSkipped() || ::testing::Test::HasFatalFailure()) return; \
  } while (0)

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[1 << 16];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

// ---- PDML parsing ----------------------------------------------------------------------------

struct TsRecord {
  int category = -1;
  std::size_t frame = 0;  // 0-based
  std::size_t pos = 0;    // in frame
  std::size_t size = 0;
  std::set<std::string> items;                // "048_040", "021_RE", ...
  std::map<std::string, std::string> fields;  // "048_040_RHO" -> show (first occurrence)
};

std::string attr(const std::string& line, const char* name) {
  const std::string key = std::string(" ") + name + "=\"";
  const auto a = line.find(key);
  if (a == std::string::npos) return {};
  const auto b = line.find('"', a + key.size());
  if (b == std::string::npos) return {};
  return line.substr(a + key.size(), b - a - key.size());
}

std::string unescape(std::string s) {
  const std::pair<const char*, const char*> ents[] = {
      {"&#x27;", "'"}, {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}};
  for (const auto& [e, r] : ents) {
    for (std::size_t p = s.find(e); p != std::string::npos; p = s.find(e, p + 1))
      s.replace(p, std::strlen(e), r);
  }
  return s;
}

std::map<std::pair<std::size_t, std::size_t>, TsRecord> parse_pdml(const std::string& xml) {
  std::map<std::pair<std::size_t, std::size_t>, TsRecord> out;
  std::size_t frame = 0;
  bool seen_packet = false;
  int category = -1;
  TsRecord* cur = nullptr;
  std::size_t msg_indent = 0;
  std::size_t start = 0;
  while (start < xml.size()) {
    std::size_t end = xml.find('\n', start);
    if (end == std::string::npos) end = xml.size();
    const std::string line = xml.substr(start, end - start);
    start = end + 1;
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) continue;
    if (line.compare(indent, 8, "<packet>") == 0) {
      if (seen_packet) ++frame;
      seen_packet = true;
      cur = nullptr;
      continue;
    }
    if (line.compare(indent, 6, "<field") != 0) continue;
    const std::string name = attr(line, "name");
    if (name.rfind("asterix.", 0) != 0) continue;
    const std::string n = name.substr(8);
    if (n == "category") {
      category = std::atoi(attr(line, "show").c_str());
      cur = nullptr;
      continue;
    }
    if (n == "message") {
      TsRecord r;
      r.category = category;
      r.frame = frame;
      r.pos = std::strtoul(attr(line, "pos").c_str(), nullptr, 10);
      r.size = std::strtoul(attr(line, "size").c_str(), nullptr, 10);
      cur = &(out[{frame, r.pos}] = r);
      msg_indent = indent;
      continue;
    }
    if (!cur || indent <= msg_indent) continue;
    // Names look like "048_040" (item) or "048_040_RHO" (subfield).
    if (n.size() < 5 || n[3] != '_') continue;
    const auto second = n.find('_', 4);
    if (indent == msg_indent + 2 && second == std::string::npos) {
      cur->items.insert(n);
    } else if (second != std::string::npos && !cur->fields.count(n)) {
      cur->fields[n] = unescape(attr(line, "show"));
    }
  }
  return out;
}

// ---- fields compared -------------------------------------------------------------------------

/// A decoded value to compare: number or string; nullopt-like when item absent.
struct Value {
  bool present = false;
  bool is_string = false;
  double num = 0;
  std::string str;
};
Value num(double v) { return {true, false, v, {}}; }
Value str(const std::string& s) { return {true, true, 0, s}; }
const Value kAbsent{};

template <typename Rec>
using Getter = std::function<Value(const Rec&)>;

template <typename T, typename F>
Value opt(const std::optional<T>& o, F f) {
  return o ? f(*o) : kAbsent;
}

const std::vector<std::pair<std::string, Getter<cat048::Record>>>& fields048() {
  using R = cat048::Record;
  static const std::vector<std::pair<std::string, Getter<R>>> f = {
      {"048_010_SAC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sac); }); }},
      {"048_010_SIC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sic); }); }},
      {"048_140_VALUE", [](const R& r) { return opt(r.time_of_day_s, [](auto& v) { return num(v); }); }},
      {"048_020_TYP", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.typ); }); }},
      {"048_020_SIM", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.sim); }); }},
      {"048_020_RDP", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.rdp); }); }},
      {"048_020_SPI", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.spi); }); }},
      {"048_020_RAB", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.rab); }); }},
      {"048_020_TST", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.tst); }); }},
      {"048_020_ERR", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.err); }); }},
      {"048_020_XPP", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.xpp); }); }},
      {"048_020_ME", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.me); }); }},
      {"048_020_MI", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.mi); }); }},
      {"048_020_FOEFRI", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.foe_fri); }); }},
      {"048_020_ADSB", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.adsb); }); }},
      {"048_020_SCN", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.scn); }); }},
      {"048_020_PAI", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.pai); }); }},
      {"048_040_RHO", [](const R& r) { return opt(r.polar, [](auto& v) { return num(v.rho_nm); }); }},
      {"048_040_THETA", [](const R& r) { return opt(r.polar, [](auto& v) { return num(v.theta_deg); }); }},
      {"048_070_V", [](const R& r) { return opt(r.mode_3a, [](auto& v) { return num(v.not_validated); }); }},
      {"048_070_G", [](const R& r) { return opt(r.mode_3a, [](auto& v) { return num(v.garbled); }); }},
      {"048_070_L", [](const R& r) { return opt(r.mode_3a, [](auto& v) { return num(v.not_extracted); }); }},
      {"048_070_MODE3A", [](const R& r) { return opt(r.mode_3a, [](auto& v) { return num(v.code); }); }},
      {"048_090_V", [](const R& r) { return opt(r.flight_level, [](auto& v) { return num(v.not_validated); }); }},
      {"048_090_G", [](const R& r) { return opt(r.flight_level, [](auto& v) { return num(v.garbled); }); }},
      {"048_090_FL", [](const R& r) { return opt(r.flight_level, [](auto& v) { return num(v.fl); }); }},
      {"048_130_SRL_VALUE", [](const R& r) { return r.plot && r.plot->srl_deg ? num(*r.plot->srl_deg) : kAbsent; }},
      {"048_130_SRR_VALUE", [](const R& r) { return r.plot && r.plot->srr ? num(*r.plot->srr) : kAbsent; }},
      {"048_130_SAM_VALUE", [](const R& r) { return r.plot && r.plot->sam_dbm ? num(*r.plot->sam_dbm) : kAbsent; }},
      {"048_130_PRL_VALUE", [](const R& r) { return r.plot && r.plot->prl_deg ? num(*r.plot->prl_deg) : kAbsent; }},
      {"048_130_PAM_VALUE", [](const R& r) { return r.plot && r.plot->pam_dbm ? num(*r.plot->pam_dbm) : kAbsent; }},
      {"048_130_RPD_VALUE", [](const R& r) { return r.plot && r.plot->rpd_nm ? num(*r.plot->rpd_nm) : kAbsent; }},
      {"048_130_APD_VALUE", [](const R& r) { return r.plot && r.plot->apd_deg ? num(*r.plot->apd_deg) : kAbsent; }},
      {"048_220_VALUE", [](const R& r) { return opt(r.aircraft_address, [](auto& v) { return num(v); }); }},
      {"048_240_VALUE", [](const R& r) { return opt(r.aircraft_id, [](auto& v) { return str(v); }); }},
      {"048_161_TRN", [](const R& r) { return opt(r.track_number, [](auto& v) { return num(v); }); }},
      {"048_042_X", [](const R& r) { return opt(r.cartesian, [](auto& v) { return num(v.x_nm); }); }},
      {"048_042_Y", [](const R& r) { return opt(r.cartesian, [](auto& v) { return num(v.y_nm); }); }},
      {"048_200_GSP", [](const R& r) { return opt(r.velocity, [](auto& v) { return num(v.ground_speed_nm_s); }); }},
      {"048_200_HDG", [](const R& r) { return opt(r.velocity, [](auto& v) { return num(v.heading_deg); }); }},
      {"048_170_CNF", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.cnf); }); }},
      {"048_170_RAD", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.rad); }); }},
      {"048_170_DOU", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.dou); }); }},
      {"048_170_MAH", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.mah); }); }},
      {"048_170_CDM", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.cdm); }); }},
      {"048_170_TRE", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.tre); }); }},
      {"048_170_GHO", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.gho); }); }},
      {"048_170_SUP", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.sup); }); }},
      {"048_170_TCC", [](const R& r) { return opt(r.track_status, [](auto& v) { return num(v.tcc); }); }},
      {"048_110_3DH", [](const R& r) { return opt(r.height_3d_ft, [](auto& v) { return num(v); }); }},
  };
  return f;
}

const std::vector<std::pair<std::string, Getter<cat021::Record>>>& fields021() {
  using R = cat021::Record;
  static const std::vector<std::pair<std::string, Getter<R>>> f = {
      {"021_010_SAC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sac); }); }},
      {"021_010_SIC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sic); }); }},
      {"021_040_ATP", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.atp); }); }},
      {"021_040_ARC", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.arc); }); }},
      {"021_040_RC", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.rc); }); }},
      {"021_040_RAB", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.rab); }); }},
      {"021_040_DCR", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.dcr); }); }},
      {"021_040_GBS", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.gbs); }); }},
      {"021_040_SIM", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.sim); }); }},
      {"021_040_TST", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.tst); }); }},
      {"021_040_SAA", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.saa); }); }},
      {"021_040_CL", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.cl); }); }},
      {"021_040_LLC", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.llc); }); }},
      {"021_040_IPC", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.ipc); }); }},
      {"021_040_NOGO", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.nogo); }); }},
      {"021_040_CPR", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.cpr); }); }},
      {"021_040_LDPJ", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.ldpj); }); }},
      {"021_040_RCF", [](const R& r) { return opt(r.descriptor, [](auto& v) { return num(v.rcf); }); }},
      {"021_071_VALUE", [](const R& r) { return opt(r.toa_position_s, [](auto& v) { return num(v); }); }},
      {"021_073_VALUE", [](const R& r) { return opt(r.tomr_position_s, [](auto& v) { return num(v); }); }},
      {"021_075_VALUE", [](const R& r) { return opt(r.tomr_velocity_s, [](auto& v) { return num(v); }); }},
      {"021_130_LAT", [](const R& r) { return opt(r.position, [](auto& v) { return num(v.lat_deg); }); }},
      {"021_130_LON", [](const R& r) { return opt(r.position, [](auto& v) { return num(v.lon_deg); }); }},
      {"021_131_LAT", [](const R& r) { return opt(r.position_hr, [](auto& v) { return num(v.lat_deg); }); }},
      {"021_131_LON", [](const R& r) { return opt(r.position_hr, [](auto& v) { return num(v.lon_deg); }); }},
      {"021_140_VALUE", [](const R& r) { return opt(r.geometric_height_ft, [](auto& v) { return num(v); }); }},
      {"021_145_VALUE", [](const R& r) { return opt(r.flight_level, [](auto& v) { return num(v); }); }},
      {"021_080_VALUE", [](const R& r) { return opt(r.target_address, [](auto& v) { return num(v); }); }},
      {"021_170_VALUE", [](const R& r) { return opt(r.target_id, [](auto& v) { return str(v); }); }},
      {"021_090_NUCRNACV", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.nucr_nacv); }); }},
      {"021_090_NUCPNIC", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.nucp_nic); }); }},
      {"021_090_NICBARO", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.nic_baro); }); }},
      {"021_090_SIL", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.sil); }); }},
      {"021_090_NACP", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.nacp); }); }},
      {"021_090_SILS", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.sil_supplement); }); }},
      {"021_090_SDA", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.sda); }); }},
      {"021_090_GVA", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.gva); }); }},
      {"021_090_PIC", [](const R& r) { return opt(r.quality, [](auto& v) { return num(v.pic); }); }},
      {"021_155_RE", [](const R& r) { return opt(r.baro_vertical_rate, [](auto& v) { return num(v.range_exceeded); }); }},
      {"021_155_BVR", [](const R& r) { return opt(r.baro_vertical_rate, [](auto& v) { return num(v.ft_per_min); }); }},
      {"021_157_RE", [](const R& r) { return opt(r.geo_vertical_rate, [](auto& v) { return num(v.range_exceeded); }); }},
      {"021_157_GVR", [](const R& r) { return opt(r.geo_vertical_rate, [](auto& v) { return num(v.ft_per_min); }); }},
      {"021_160_RE", [](const R& r) { return opt(r.ground_vector, [](auto& v) { return num(v.range_exceeded); }); }},
      {"021_160_GS", [](const R& r) { return opt(r.ground_vector, [](auto& v) { return num(v.ground_speed_nm_s); }); }},
      {"021_160_TA", [](const R& r) { return opt(r.ground_vector, [](auto& v) { return num(v.track_angle_deg); }); }},
  };
  return f;
}

const std::vector<std::pair<std::string, Getter<cat034::Record>>>& fields034() {
  using R = cat034::Record;
  static const std::vector<std::pair<std::string, Getter<R>>> f = {
      {"034_010_SAC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sac); }); }},
      {"034_010_SIC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sic); }); }},
      {"034_000_VALUE", [](const R& r) { return opt(r.message_type, [](auto& v) { return num(v); }); }},
      {"034_030_VALUE", [](const R& r) { return opt(r.time_of_day_s, [](auto& v) { return num(v); }); }},
      {"034_020_VALUE", [](const R& r) { return opt(r.sector_azimuth_deg, [](auto& v) { return num(v); }); }},
      {"034_041_VALUE", [](const R& r) { return opt(r.antenna_period_s, [](auto& v) { return num(v); }); }},
  };
  return f;
}

std::string rtrim(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

struct Stats {
  std::size_t records = 0;             // radreg records checked
  std::size_t records_matched = 0;     // found in tshark with same length and item set
  std::size_t tshark_records = 0;      // tshark records of supported categories
  std::map<std::string, std::pair<std::size_t, std::size_t>> fields;  // name -> (equal, compared)
  std::size_t mismatches = 0;
  std::size_t fl_twos_complement = 0;  // I048/090 values tshark shows unsigned (see below)
};

void fail(Stats& s, const std::string& msg) {
  if (++s.mismatches <= 25) ADD_FAILURE() << msg;
}

template <typename Rec>
void compare_fields(const std::vector<std::pair<std::string, Getter<Rec>>>& spec, const Rec& rec,
                    const TsRecord& ts, const std::string& where, Stats& st) {
  for (const auto& [name, get] : spec) {
    const auto it = ts.fields.find(name);
    if (it == ts.fields.end()) continue;  // not shown by tshark (item or extension absent)
    const Value v = get(rec);
    auto& [equal, compared] = st.fields[name];
    ++compared;
    if (!v.present) {
      fail(st, where + " " + name + ": tshark shows '" + it->second + "', radreg has no value");
      continue;
    }
    bool ok;
    std::string got;
    if (v.is_string) {
      std::string mine = v.str;
      for (char& c : mine)
        if (c == '#') c = ' ';  // radreg marks characters outside the ICAO set with '#'
      got = mine;
      ok = rtrim(mine) == rtrim(it->second);
    } else {
      const std::string& s = it->second;
      double want = s.rfind("0x", 0) == 0 ? static_cast<double>(std::strtoull(s.c_str(), nullptr, 16))
                                          : std::strtod(s.c_str(), nullptr);
      // Known dissector quirk: Wireshark 4.0 (asterix-specs CAT048 1.27-1.31) shows the 14-bit
      // I048/090 flight level as unsigned, while EUROCONTROL defines it in two's complement
      // (raw 0x3FFC is FL -1, not FL 4095). Compare modulo 2^14 x 1/4 FL and count these.
      if (name == "048_090_FL" && want >= 2048.0) {
        want -= 4096.0;
        ++st.fl_twos_complement;
      }
      ok = std::abs(v.num - want) <= 1e-9 * std::max(1.0, std::abs(want));
      got = std::to_string(v.num);
    }
    if (ok) ++equal;
    else fail(st, where + " " + name + ": radreg " + got + ", tshark '" + it->second + "'");
  }
}

std::string ts_item_name(int category, int frn) {
  const char* n = uap_item_name(category, frn);  // "I048/040"
  return n ? std::string(n + 1, 3) + "_" + std::string(n + 5) : "?";
}

/// Validate one recording. `datagrams` are the UDP payloads as tshark sees them, with the
/// offset of each payload in its frame.
void validate(const std::string& label, const std::string& pcap_path, const std::string& port_spec,
              const std::vector<std::pair<std::vector<std::uint8_t>, std::size_t>>& datagrams,
              Stats& st) {
  int status = 0;
  const std::string cmd = "tshark -n -r '" + pcap_path + "' -d 'udp.port==" + port_spec +
                          ",asterix' -T pdml -J asterix 2>/dev/null";
  const std::string xml = run(cmd, &status);
  ASSERT_EQ(status, 0) << cmd;
  ASSERT_FALSE(xml.empty()) << cmd;
  const auto ts = parse_pdml(xml);
  ASSERT_FALSE(ts.empty()) << label << ": tshark found no ASTERIX record";

  std::set<std::pair<std::size_t, std::size_t>> used;
  for (std::size_t f = 0; f < datagrams.size(); ++f) {
    const auto& [bytes, payload_off] = datagrams[f];
    const DecodeResult r = decode(bytes);
    EXPECT_TRUE(r.ok()) << label << " frame " << f << ": " << r.errors[0].to_string();
    for (const auto& rec : r.records) {
      ++st.records;
      const std::string where = label + " frame " + std::to_string(f + 1) + " record@" +
                                std::to_string(rec.offset);
      const auto it = ts.find({f, payload_off + rec.offset});
      if (it == ts.end()) {
        fail(st, where + ": no tshark record at this offset");
        continue;
      }
      used.insert(it->first);
      const TsRecord& t = it->second;
      std::set<std::string> mine;
      for (int frn = 1; frn <= 64; ++frn)
        if ((rec.items >> (frn - 1)) & 1) mine.insert(ts_item_name(rec.category, frn));
      bool same = true;
      if (t.category != rec.category) {
        fail(st, where + ": category differs");
        same = false;
      }
      if (t.size != rec.length) {
        fail(st, where + ": length " + std::to_string(rec.length) + " vs tshark " +
                     std::to_string(t.size));
        same = false;
      }
      if (t.items != mine) {
        std::string a, b;
        for (const auto& s : mine) a += s + " ";
        for (const auto& s : t.items) b += s + " ";
        fail(st, where + ": items {" + a + "} vs tshark {" + b + "}");
        same = false;
      }
      if (same) ++st.records_matched;
      if (const auto* p = std::get_if<cat048::Record>(&rec.value)) compare_fields(fields048(), *p, t, where, st);
      if (const auto* p = std::get_if<cat021::Record>(&rec.value)) compare_fields(fields021(), *p, t, where, st);
      if (const auto* p = std::get_if<cat034::Record>(&rec.value)) compare_fields(fields034(), *p, t, where, st);
    }
  }
  for (const auto& [key, t] : ts) {
    if (!is_supported_category(t.category)) continue;
    ++st.tshark_records;
    if (!used.count(key))
      fail(st, label + ": tshark record in frame " + std::to_string(key.first + 1) + " at " +
                   std::to_string(key.second) + " (CAT" + std::to_string(t.category) +
                   ") not produced by radreg");
  }
}

std::string temp_path(const std::string& stem) {
  static int counter = 0;
  return (std::filesystem::temp_directory_path() /
          ("radreg_asterix_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" +
           stem + ".pcap"))
      .string();
}

void report(const std::string& label, const Stats& st) {
  std::size_t eq = 0, cmp = 0;
  std::string detail;
  for (const auto& [name, ec] : st.fields) {
    eq += ec.first;
    cmp += ec.second;
    detail += " " + name + "=" + std::to_string(ec.first) + "/" + std::to_string(ec.second);
  }
  std::cout << "[ tshark   ] " << label << ": records " << st.records_matched << "/" << st.records
            << " (tshark " << st.tshark_records << "), field values " << eq << "/" << cmp
            << " equal";
  if (st.fl_twos_complement)
    std::cout << " (" << st.fl_twos_complement
              << " negative I048/090 FL shown unsigned by tshark, compared modulo 4096 FL)";
  std::cout << "\n[ tshark   ]  " << detail << "\n";
}

/// Wrap each buffer into a UDP datagram to port 8600, write a temporary pcap and validate.
void validate_datagrams(const std::string& label, const std::vector<std::vector<std::uint8_t>>& payloads,
                        std::size_t min_records) {
  std::vector<UdpDatagram> dgs;
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    UdpDatagram d;
    d.time = 1.0 * static_cast<double>(i);
    d.src_ip = 0x0A000001;
    d.dst_ip = 0x0A000002;
    d.src_port = 8600;
    d.dst_port = 8600;
    d.payload = payloads[i];
    dgs.push_back(d);
  }
  std::vector<std::uint8_t> pcap;
  ASSERT_FALSE(write_pcap(dgs, pcap));
  const std::string path = temp_path(label);
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(pcap.data()), static_cast<std::streamsize>(pcap.size()));
  }
  std::vector<std::pair<std::vector<std::uint8_t>, std::size_t>> frames;
  for (const auto& b : payloads) frames.emplace_back(b, 42);
  Stats st;
  validate(label, path, "8600", frames, st);
  std::filesystem::remove(path);
  report(label, st);
  EXPECT_EQ(st.mismatches, 0u);
  EXPECT_EQ(st.records_matched, st.records);
  EXPECT_EQ(st.tshark_records, st.records);
  EXPECT_GE(st.records, min_records);
}

/// .gps / .ast: one datagram per data block.
void validate_blocks(const std::string& name, std::size_t min_records) {
  std::string err;
  const auto blocks = datagrams_of(name, &err);
  ASSERT_EQ(err, "");
  validate_datagrams(name, blocks, min_records);
}

void validate_pcap(const std::string& name, std::size_t min_records) {
  const auto file = read_file(data_path(name));
  const PcapCapture cap = parse_pcap(file);
  ASSERT_FALSE(cap.error);
  std::vector<std::pair<std::vector<std::uint8_t>, std::size_t>> frames;
  std::uint16_t lo = 65535, hi = 0;
  std::size_t expect_frame = 0;
  for (const auto& d : cap.datagrams) {
    ASSERT_EQ(d.frame_index, expect_frame++) << "test assumes every frame is UDP";
    frames.emplace_back(std::vector<std::uint8_t>(d.payload.begin(), d.payload.end()),
                        d.payload_offset_in_frame);
    lo = std::min(lo, d.dst_port);
    hi = std::max(hi, d.dst_port);
  }
  Stats st;
  validate(name, data_path(name), std::to_string(lo) + "-" + std::to_string(hi), frames, st);
  report(name, st);
  EXPECT_EQ(st.mismatches, 0u);
  EXPECT_EQ(st.records_matched, st.records);
  EXPECT_EQ(st.tshark_records, st.records);
  EXPECT_GE(st.records, min_records);
}

}  // namespace

TEST(Tshark, Spain79MinGps) {
  REQUIRE_TSHARK();
  validate_blocks(kGps79, 1830 + 951);
}

TEST(Tshark, Spain6sMultiRadarGps) {
  REQUIRE_TSHARK();
  validate_blocks(kGps6s, 770);
}

TEST(Tshark, CroatiaCat021Ast) {
  REQUIRE_TSHARK();
  validate_blocks(kAst21, 2);
}

TEST(Tshark, CroatiaCat034Cat048Pcap) {
  REQUIRE_TSHARK();
  validate_pcap(kPcap48, 128 + 34);
}

TEST(Tshark, CroatiaCat062PcapHasNoSupportedRecord) {
  REQUIRE_TSHARK();
  const auto file = read_file(data_path(kPcap62));
  const PcapCapture cap = parse_pcap(file);
  ASSERT_FALSE(cap.error);
  int status = 0;
  const std::string xml = run("tshark -n -r '" + data_path(kPcap62) +
                                  "' -d 'udp.port==20402,asterix' -T pdml -J asterix 2>/dev/null",
                              &status);
  ASSERT_EQ(status, 0);
  const auto ts = parse_pdml(xml);
  std::size_t cat62 = 0;
  for (const auto& [k, t] : ts) cat62 += t.category == 62;
  EXPECT_GT(cat62, 100u - 1);  // tshark decodes the CAT062 records radreg skips
  std::size_t radreg_records = 0, blocks62 = 0;
  for (const auto& d : cap.datagrams) {
    const DecodeResult r = decode(d.payload);
    EXPECT_TRUE(r.ok());
    radreg_records += r.records.size();
    for (const auto& b : r.blocks) blocks62 += b.category == 62 && !b.supported;
  }
  EXPECT_EQ(radreg_records, 0u);
  EXPECT_EQ(blocks62, 100u);
  std::cout << "[ tshark   ] " << kPcap62 << ": tshark CAT062 records " << cat62
            << ", radreg: 100 unsupported CAT062 blocks skipped\n";
}

namespace {

using Bytes = std::vector<std::uint8_t>;

/// A record from raw items (FRN, octets), FRNs ascending: FSPEC + items.
Bytes raw_record(const std::vector<std::pair<int, Bytes>>& items) {
  int top = 0;
  for (const auto& [f, b] : items) top = std::max(top, f);
  Bytes out(static_cast<std::size_t>((top + 6) / 7), 0);
  for (const auto& [f, b] : items)
    out[static_cast<std::size_t>((f - 1) / 7)] |= static_cast<std::uint8_t>(0x80 >> ((f - 1) % 7));
  for (std::size_t i = 0; i + 1 < out.size(); ++i) out[i] |= 1;
  for (const auto& [f, b] : items) out.insert(out.end(), b.begin(), b.end());
  return out;
}

Bytes raw_block(int cat, const std::vector<Bytes>& records) {
  Bytes body;
  for (const auto& r : records) body.insert(body.end(), r.begin(), r.end());
  body.insert(body.begin(), 3, 0);
  body[0] = static_cast<std::uint8_t>(cat);
  body[1] = static_cast<std::uint8_t>(body.size() >> 8);
  body[2] = static_cast<std::uint8_t>(body.size());
  return body;
}

/// CAT048 record with every item of the UAP, decoded or skipped.
Bytes cat048_all_items() {
  return raw_record({
      {1, {25, 11}},
      {2, {0x35, 0x6D, 0x4D}},
      {3, {0xA1, 0x5B, 0x14}},  // TYP 5 + both extensions
      {4, {0xC5, 0xAF, 0xF1, 0xE0}},
      {5, {0x82, 0x00}},
      {6, {0x3F, 0xFC}},  // FL -1 (two's complement)
      {7, {0xFE, 0x10, 0x05, 0xB0, 0x08, 0xC8, 0xF0, 0x07}},  // all 7 subfields
      {8, {0x3C, 0x66, 0x0C}},
      {9, {0x10, 0xC2, 0x36, 0xD4, 0x18, 0x20}},
      {10, {2, 1, 2, 3, 4, 5, 6, 7, 0x40, 9, 8, 7, 6, 5, 4, 3, 0x50}},
      {11, {0x0D, 0xEB}},
      {12, {0xFF, 0x00, 0x12, 0x34}},
      {13, {0x07, 0xB9, 0x58, 0x2E}},
      {14, {0x41, 0xF0}},
      {15, {1, 2, 3, 4}},
      {16, {0x03, 0x09, 0x22}},  // three warning codes
      {17, {0x0A, 0xBC}},
      {18, {0xC1, 0x23, 0x04, 0x56}},
      {19, {0x3F, 0xF0}},  // negative 3D height
      {20, {0xC0, 0x81, 0x23, 2, 0, 100, 0, 50, 0x0C, 0x35, 0, 200, 0, 60, 0x0C, 0x36}},
      {21, {0x20, 0xF5}},
      {22, {1, 2, 3, 4, 5, 6, 7}},
      {23, {0x8A}},
      {24, {0x81, 0x23}},
      {25, {0x1F}},
      {26, {0x0F, 0xFF}},
      {27, {4, 0xAA, 0xBB, 0xCC}},
      {28, {3, 0x11, 0x22}},
  });
}

/// CAT021 record with every item of the UAP (ed. 2.1+), decoded or skipped.
Bytes cat021_all_items() {
  return raw_record({
      {1, {0, 1}},
      {2, {0x21, 0xEB, 0x7E}},  // both extensions
      {3, {0x01, 0x23}},
      {4, {7}},
      {5, {0x38, 0x41, 0x76}},
      {6, {0x2B, 0xB7, 0x3E, 0xFA, 0x65, 0xBA}},
      {7, {0x15, 0xDB, 0x9F, 0x00, 0xFD, 0x32, 0xDD, 0x00}},
      {8, {0x38, 0x41, 0x77}},
      {9, {0x01, 0x00}},
      {10, {0x01, 0xC2}},
      {11, {0x3C, 0x66, 0x0C}},
      {12, {0x38, 0x41, 0x78}},
      {13, {0x3A, 0xDC, 0x1E, 0x22}},
      {14, {0x38, 0x41, 0x79}},
      {15, {0x0A, 0x48, 0x5A, 0x0C}},
      {16, {0xFF, 0x10}},  // negative geometric height
      {17, {0x47, 0x91, 0x2D, 0x70}},  // all three extensions
      {18, {0x12}},
      {19, {0x02, 0x00}},
      {20, {0xFF, 0x38}},
      {21, {0x05, 0x28}},
      {22, {0x40, 0x00}},
      {23, {0x04}},
      {24, {0xFF, 0xC0}},  // -64 x 6.25 ft/min
      {25, {0x80, 0x40}},  // RE set
      {26, {0x07, 0xB9, 0x58, 0x2E}},
      {27, {0x00, 0x10}},
      {28, {0x38, 0x41, 0x80}},
      {29, {0x10, 0xC2, 0x36, 0xD4, 0x18, 0x20}},
      {30, {3}},
      {31, {0xF0, 0, 20, 1, 0x0E, 0xFF, 0xC4, 2}},  // WS WD TMP TRB
      {32, {0x85, 0xDC}},
      {33, {0x85, 0xDC}},
      {34, {0xC0, 0x00, 1, 0x01, 0x0B, 0xB8, 0x2B, 0xB7, 0x3E, 0xFA, 0x65, 0xBA, 0x18, 0, 0x10, 0, 0, 100}},
      {35, {8}},
      {36, {0x42}},
      {37, {0x09, 0x50}},
      {38, {0xCB}},
      {39, {1, 0x10, 0xC2, 0x36, 0xD4, 0x18, 0x20, 0x00, 0x20}},
      {40, {1, 2, 3, 4, 5, 6, 7}},
      {41, {3}},
      {42, {0x81, 0x41, 0x01, 0x40, 0x0D, 0x0E, 0x0F}},  // AOS, ISA, SCC
      {48, {3, 0x01, 0x02}},
      {49, {2, 0x99}},
  });
}

/// CAT034 record with every item of the UAP, decoded or skipped.
Bytes cat034_all_items() {
  return raw_record({
      {1, {20, 4}},
      {2, {2}},
      {3, {0x3A, 0xA0, 0xAE}},
      {4, {0x40}},
      {5, {0x02, 0x7E}},
      {6, {0x9C, 0x40, 0x21, 0x40, 0x51, 0x00}},  // COM PSR SSR MDS(2)
      {7, {0x9C, 0x40, 0x21, 0x40, 0x50}},        // COM PSR SSR MDS(1)
      {8, {2, 0x08, 0x10, 0x10, 0x20}},
      {9, {0x10, 0x00, 0x20, 0x00, 0x10, 0x00, 0x20, 0x00}},
      {10, {3}},
      {11, {0x00, 0x64, 0x2B, 0xB7, 0x3E, 0xFA, 0x65, 0xBA}},
      {12, {0xF0, 0x05}},
      {13, {2, 0x00}},
      {14, {3, 1, 2}},
  });
}

}  // namespace

TEST(Tshark, SyntheticEveryItemOfEachUap) {
  REQUIRE_TSHARK();
  // Hand-made records using every item of each UAP (compound, repetitive, explicit and extended
  // items radreg only skips), several blocks per datagram.
  std::vector<Bytes> dgs;
  Bytes multi = raw_block(48, {cat048_all_items(), cat048_all_items()});
  const Bytes b21 = raw_block(21, {cat021_all_items()});
  const Bytes b34 = raw_block(34, {cat034_all_items(), cat034_all_items()});
  multi.insert(multi.end(), b21.begin(), b21.end());
  multi.insert(multi.end(), b34.begin(), b34.end());
  dgs.push_back(multi);
  const DecodeResult r = decode(multi);
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  ASSERT_EQ(r.records.size(), 5u);
  EXPECT_EQ(r.records[0].items, (std::uint64_t{1} << 28) - 1);  // FRN 1-28
  EXPECT_EQ(r.records[2].items, ((std::uint64_t{1} << 42) - 1) | (std::uint64_t{3} << 47));
  EXPECT_EQ(r.records[3].items, (std::uint64_t{1} << 14) - 1);
  validate_datagrams("synthetic-all-items", dgs, 5);
}

TEST(Tshark, SyntheticRandomEncodedRecords) {
  REQUIRE_TSHARK();
  // radreg-encoded random records with every decoded item over its full range (negative
  // values, all extensions): tshark must read the same values from the same bytes.
  RandomRecords rr(777, 0.85);
  std::vector<Bytes> dgs;
  for (int i = 0; i < 60; ++i) {
    std::vector<cat048::Record> r48;
    std::vector<cat021::Record> r21;
    std::vector<cat034::Record> r34;
    for (int k = 0; k < 8; ++k) r48.push_back(rr.cat048());
    for (int k = 0; k < 8; ++k) r21.push_back(rr.cat021());
    for (int k = 0; k < 4; ++k) r34.push_back(rr.cat034());
    Bytes d;
    ASSERT_FALSE(encode_block(std::span<const cat048::Record>(r48), d));
    ASSERT_FALSE(encode_block(std::span<const cat021::Record>(r21), d));
    ASSERT_FALSE(encode_block(std::span<const cat034::Record>(r34), d));
    dgs.push_back(d);
  }
  validate_datagrams("synthetic-random", dgs, 60 * 20);
}
