// Validation against Wireshark's ASTERIX dissector (tshark), shared by tshark_test.cpp
// (recordings) and tshark_encode_test.cpp (what radreg encodes): run tshark on a pcap, read its
// PDML, and check record by record that every record radreg decodes is a record tshark finds at
// the same offset with the same length and the same set of items, and that every element
// radreg decodes equals tshark's value. Elements are compared by the names of radreg's item
// tables (asterix-specs names, which Wireshark's dissector uses: "048_040_RHO"), and for
// CAT048/CAT021/CAT034 also through the hand-written getters below.
//
// Known dissector limitations, handled and counted (never silently):
//   * Wireshark 4.0 shows the I048/090 flight level unsigned (asterix-specs CAT048 1.27-1.31);
//     it is compared modulo 4096 FL.
//   * Wireshark 4.0 reads every CAT001 record with the plot UAP, ignoring I001/020 TYP: a block
//     holding a CAT001 track record is not compared (its records are counted instead).
//   * Wireshark 4.0 shows only the first octet of the FX-chained ("repetitive fx") items of
//     CAT001 and CAT002 (I001/030, I001/130, I001/210, I002/050, I002/060, I002/080), though it
//     steps over all of them (the record lengths agree): the later values are counted, not
//     compared.
//   * Wireshark 4.0 cannot read I062/510 and does not implement RFS: neither is in the
//     synthetic records given to it.
//
// tshark missing => FAIL, unless RADREG_ALLOW_NO_TSHARK=1 (then skipped).
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "asterix/decoder.hpp"
#include "asterix/recording.hpp"
#include "test_util.hpp"

namespace tshark {

using namespace radreg::asterix;
using asterix_test::data_path;
using asterix_test::read_file;
using Bytes = std::vector<std::uint8_t>;

inline bool available() { return std::system("tshark -v > /dev/null 2>&1") == 0; }

inline void require() {
  if (available()) return;
  const char* allow = std::getenv("RADREG_ALLOW_NO_TSHARK");
  if (allow && std::string(allow) == "1") GTEST_SKIP() << "tshark not found (RADREG_ALLOW_NO_TSHARK=1)";
  FAIL() << "tshark (Wireshark's CLI, Debian package 'tshark') is required for the ASTERIX "
            "validation test; install it or set RADREG_ALLOW_NO_TSHARK=1 to skip.";
}

// GTEST_SKIP/FAIL in a helper only leave the helper: return from the test body as well.
#define REQUIRE_TSHARK()                                                            \
  do {                                                                              \
    tshark::require();                                                              \
    if (::testing::Test::IsSkipped() || ::testing::Test::HasFatalFailure()) return; \
  } while (0)

/// Runs `cmd`, handing each line of its standard output to `on_line`; the exit status.
inline int run_lines(const std::string& cmd, const std::function<void(const std::string&)>& on_line) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::string line;
  char buf[1 << 16];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      if (buf[i] != '\n') {
        line += buf[i];
        continue;
      }
      on_line(line);
      line.clear();
    }
  }
  if (!line.empty()) on_line(line);
  return pclose(p);
}

// ---- PDML ------------------------------------------------------------------------------------

struct TsRecord {
  int category = -1;
  std::size_t frame = 0;  // 0-based
  std::size_t pos = 0;    // in frame
  std::size_t size = 0;
  std::set<std::string> items;                             // "048_040", "021_RE", ...
  std::map<std::string, std::vector<std::string>> fields;  // "048_040_RHO" -> shows, in order
  const std::string* first(const std::string& name) const {
    const auto it = fields.find(name);
    return it == fields.end() ? nullptr : &it->second.front();
  }
};

struct Pdml {
  std::map<std::pair<std::size_t, std::size_t>, TsRecord> records;  // by (frame, pos)
  std::set<std::size_t> malformed_frames;                           // "[Malformed Packet: ASTERIX]"
};

inline std::string attr(const std::string& line, const char* name) {
  const std::string key = std::string(" ") + name + "=\"";
  const auto a = line.find(key);
  if (a == std::string::npos) return {};
  const auto b = line.find('"', a + key.size());
  if (b == std::string::npos) return {};
  return line.substr(a + key.size(), b - a - key.size());
}

inline std::string unescape(std::string s) {
  const std::pair<const char*, const char*> ents[] = {
      {"&#x27;", "'"}, {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}};
  for (const auto& [e, r] : ents) {
    for (std::size_t p = s.find(e); p != std::string::npos; p = s.find(e, p + 1)) s.replace(p, std::strlen(e), r);
  }
  return s;
}

/// Reads tshark's PDML line by line.
class PdmlParser {
 public:
  void line(const std::string& line) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) return;
    if (line.compare(indent, 8, "<packet>") == 0) {
      if (seen_packet_) ++frame_;
      seen_packet_ = true;
      cur_ = nullptr;
      return;
    }
    if (line.compare(indent, 27, "<proto name=\"_ws.malformed\"") == 0) {
      out_.malformed_frames.insert(frame_);
      return;
    }
    if (line.compare(indent, 6, "<field") != 0) return;
    const std::string name = attr(line, "name");
    if (name.rfind("asterix.", 0) != 0) return;
    const std::string n = name.substr(8);
    if (n == "category") {
      category_ = std::atoi(attr(line, "show").c_str());
      cur_ = nullptr;
      return;
    }
    if (n == "message") {
      TsRecord r;
      r.category = category_;
      r.frame = frame_;
      r.pos = std::strtoul(attr(line, "pos").c_str(), nullptr, 10);
      r.size = std::strtoul(attr(line, "size").c_str(), nullptr, 10);
      cur_ = &(out_.records[{frame_, r.pos}] = r);
      msg_indent_ = indent;
      return;
    }
    if (!cur_ || indent <= msg_indent_) return;
    // Names look like "048_040" (item) or "048_040_RHO" (element, or compound subfield).
    if (n.size() < 5 || n[3] != '_') return;
    const auto second = n.find('_', 4);
    if (indent == msg_indent_ + 2 && second == std::string::npos) cur_->items.insert(n);
    else if (second != std::string::npos) cur_->fields[n].push_back(unescape(attr(line, "show")));
  }
  Pdml& result() { return out_; }

 private:
  Pdml out_;
  std::size_t frame_ = 0;
  bool seen_packet_ = false;
  int category_ = -1;
  TsRecord* cur_ = nullptr;
  std::size_t msg_indent_ = 0;
};

/// tshark's reading of `pcap_path`, with the ASTERIX dissector on the UDP ports `port_spec`.
inline Pdml read_with_tshark(const std::string& pcap_path, const std::string& port_spec, int* status) {
  PdmlParser p;
  const std::string cmd = "tshark -n -r '" + pcap_path + "' -d 'udp.port==" + port_spec +
                          ",asterix' -T pdml -J asterix 2>/dev/null";
  *status = run_lines(cmd, [&](const std::string& l) { p.line(l); });
  return std::move(p.result());
}

// ---- comparisons -----------------------------------------------------------------------------

struct Stats {
  std::size_t records = 0;          // radreg records checked
  std::size_t records_matched = 0;  // found in tshark with same length and item set
  std::size_t tshark_records = 0;   // tshark records of supported categories (compared blocks)
  std::map<std::string, std::pair<std::size_t, std::size_t>> fields;    // getters: (equal, compared)
  std::map<std::string, std::pair<std::size_t, std::size_t>> elements;  // tables: (equal, compared)
  std::size_t absent_zero = 0;  // radreg elements of absent extensions (0), which tshark omits
  std::set<std::string> not_decoded;  // tshark fields of items radreg decodes, that radreg leaves
  std::size_t mismatches = 0;
  std::size_t fl_twos_complement = 0;  // I048/090 values tshark shows unsigned
  std::size_t cat001_track_blocks = 0, cat001_track_records = 0;  // not compared (see top)
  std::size_t decode_errors = 0;
  std::size_t tshark_only = 0;      // tshark records radreg does not produce (decode_ok = false)
  std::size_t fx_tail_unshown = 0;  // later octets of FX-chained CAT001/CAT002 items (see top)
};

inline void fail(Stats& s, const std::string& msg) {
  if (++s.mismatches <= 25) ADD_FAILURE() << msg;
}

inline std::string rtrim(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// "I048/040" -> "048_040".
inline std::string ts_prefix(const std::string& item) { return item.substr(1, 3) + "_" + item.substr(5); }

inline std::string ts_item_name(const DecodedRecord& rec, int frn) {
  const char* n = uap_item_name(rec.category, frn, rec.uap_variation);  // "I048/040"
  return n ? ts_prefix(n) : "?";
}

/// A number as tshark shows it (decimal, or 0x hex), with the I048/090 quirk undone.
inline double ts_number(const std::string& name, const std::string& show, Stats& st) {
  double v = show.rfind("0x", 0) == 0 ? static_cast<double>(std::strtoull(show.c_str(), nullptr, 16))
                                      : std::strtod(show.c_str(), nullptr);
  // Wireshark 4.0 (asterix-specs CAT048 1.27-1.31) shows the 14-bit I048/090 flight level
  // unsigned, while EUROCONTROL defines two's complement (raw 0x3FFC is FL -1, not 4095).
  if (name == "048_090_FL" && v >= 2048.0) {
    v -= 4096.0;
    ++st.fl_twos_complement;
  }
  return v;
}

inline bool same_number(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

inline bool same_text(std::string mine, const std::string& theirs) {
  for (char& c : mine)
    if (c == '#') c = ' ';  // radreg marks characters outside the ICAO set with '#'
  return rtrim(mine) == rtrim(theirs);
}

/// Every element radreg's tables decode in `rec`, against tshark's field of the same name.
inline void compare_elements(const DecodedRecord& rec, const TsRecord& t, const std::string& where, Stats& st) {
  std::set<std::string> mine, items;
  for (const ElementValue& e : element_values(rec)) {
    const std::string name = ts_prefix(e.item) + "_" + e.element;
    mine.insert(name);
    items.insert(ts_prefix(e.item) + "_");
    const auto it = t.fields.find(name);
    const std::string got = e.text ? "'" + *e.text + "'" : std::to_string(e.number);
    static const std::set<std::string> kFxLists = {"001_030", "001_130", "001_210", "002_050", "002_060", "002_080"};
    if (it != t.fields.end() && e.index >= 1 && it->second.size() == 1 && kFxLists.count(name.substr(0, 7))) {
      ++st.fx_tail_unshown;
      continue;
    }
    if (it == t.fields.end() || e.index >= it->second.size()) {
      if (e.text ? e.text->empty() : e.number == 0.0) {
        ++st.absent_zero;  // an element of an absent extension
      } else {
        ++st.elements[name].second;
        fail(st, where + " " + name + ": radreg " + got + ", tshark shows no such field");
      }
      continue;
    }
    auto& [equal, compared] = st.elements[name];
    ++compared;
    const std::string& show = it->second[e.index];
    const bool ok = e.text ? same_text(*e.text, show) : same_number(e.number, ts_number(name, show, st));
    if (ok) ++equal;
    else fail(st, where + " " + name + "[" + std::to_string(e.index) + "]: radreg " + got + ", tshark '" + show + "'");
  }
  for (const auto& [name, shows] : t.fields) {
    const bool has_value = std::any_of(shows.begin(), shows.end(), [](const std::string& s) { return !s.empty(); });
    if (has_value && !mine.count(name) && items.count(name.substr(0, 8))) st.not_decoded.insert(name);
  }
}

// Hand-written getters for CAT048, CAT021 and CAT034 (from before the tables: a second,
// independent path from the decoded value to the tshark field).
struct Value {
  bool present = false;
  bool is_string = false;
  double num = 0;
  std::string str;
};
inline Value num(double v) { return {true, false, v, {}}; }
inline Value str(const std::string& s) { return {true, true, 0, s}; }
inline const Value kAbsent{};

template <typename Rec>
using Getter = std::function<Value(const Rec&)>;
template <typename Rec>
using Getters = std::vector<std::pair<std::string, Getter<Rec>>>;

template <typename T, typename F>
Value opt(const std::optional<T>& o, F f) {
  return o ? f(*o) : kAbsent;
}

const Getters<cat048::Record>& fields048();
const Getters<cat021::Record>& fields021();
const Getters<cat034::Record>& fields034();

template <typename Rec>
void compare_fields(const Getters<Rec>& spec, const Rec& rec, const TsRecord& ts, const std::string& where,
                    Stats& st) {
  for (const auto& [name, get] : spec) {
    const std::string* show = ts.first(name);
    if (!show) continue;  // not shown by tshark (item or extension absent)
    const Value v = get(rec);
    auto& [equal, compared] = st.fields[name];
    ++compared;
    if (!v.present) {
      fail(st, where + " " + name + ": tshark shows '" + *show + "', radreg has no value");
      continue;
    }
    const bool ok = v.is_string ? same_text(v.str, *show) : same_number(v.num, ts_number(name, *show, st));
    if (ok) ++equal;
    else fail(st, where + " " + name + ": radreg " + (v.is_string ? v.str : std::to_string(v.num)) + ", tshark '" +
                      *show + "'");
  }
}

/// One frame as tshark sees it: the UDP payload and its offset in the frame.
struct Frame {
  Bytes payload;
  std::size_t offset_in_frame = 42;
};

/// Validate one capture against tshark's reading of it (`ts`). `decode_ok`: every frame must
/// decode without error, and every tshark record must be one radreg decodes (else tshark's
/// records radreg does not produce are only counted, in Stats::tshark_only).
inline void validate(const std::string& label, const Pdml& ts, const std::vector<Frame>& frames, Stats& st,
                     bool decode_ok = true) {
  std::set<std::pair<std::size_t, std::size_t>> used;
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> skipped;  // frame, [from, to)
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto& [bytes, payload_off] = frames[f];
    const DecodeResult r = decode(bytes);
    st.decode_errors += r.errors.size();
    if (decode_ok) {
      EXPECT_TRUE(r.ok()) << label << " frame " << f << ": " << r.errors[0].to_string();
    }
    std::set<std::size_t> track_blocks;
    for (const auto& rec : r.records)
      if (rec.category == 1 && rec.uap_variation == 1) track_blocks.insert(rec.block_index);
    for (std::size_t b : track_blocks) {
      ++st.cat001_track_blocks;
      const BlockInfo& bl = r.blocks[b];
      skipped.push_back({f, {payload_off + bl.offset, payload_off + bl.offset + bl.length}});
    }
    for (const auto& rec : r.records) {
      if (track_blocks.count(rec.block_index)) {
        ++st.cat001_track_records;
        continue;
      }
      ++st.records;
      const std::string where = label + " frame " + std::to_string(f + 1) + " record@" + std::to_string(rec.offset);
      const auto it = ts.records.find({f, payload_off + rec.offset});
      if (it == ts.records.end()) {
        fail(st, where + ": no tshark record at this offset");
        continue;
      }
      used.insert(it->first);
      const TsRecord& t = it->second;
      std::set<std::string> mine;
      for (int frn = 1; frn <= 64; ++frn)
        if ((rec.items >> (frn - 1)) & 1) mine.insert(ts_item_name(rec, frn));
      bool same = true;
      if (t.category != rec.category) {
        fail(st, where + ": category differs");
        same = false;
      }
      if (t.size != rec.length) {
        fail(st, where + ": length " + std::to_string(rec.length) + " vs tshark " + std::to_string(t.size));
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
      compare_elements(rec, t, where, st);
      if (const auto* p = std::get_if<cat048::Record>(&rec.value)) compare_fields(fields048(), *p, t, where, st);
      if (const auto* p = std::get_if<cat021::Record>(&rec.value)) compare_fields(fields021(), *p, t, where, st);
      if (const auto* p = std::get_if<cat034::Record>(&rec.value)) compare_fields(fields034(), *p, t, where, st);
    }
  }
  for (const auto& [key, t] : ts.records) {
    if (!is_supported_category(t.category)) continue;
    const bool in_skipped = std::any_of(skipped.begin(), skipped.end(), [&](const auto& s) {
      return s.first == key.first && key.second >= s.second.first && key.second < s.second.second;
    });
    if (in_skipped) continue;
    ++st.tshark_records;
    if (!used.count(key) && !decode_ok) ++st.tshark_only;
    else if (!used.count(key))
      fail(st, label + ": tshark record in frame " + std::to_string(key.first + 1) + " at " +
                   std::to_string(key.second) + " (CAT" + std::to_string(t.category) + ") not produced by radreg");
  }
}

inline std::string temp_path(const std::string& stem) {
  static int counter = 0;
  return (std::filesystem::temp_directory_path() /
          ("radreg_asterix_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" + stem + ".pcap"))
      .string();
}

inline void report(const std::string& label, const Stats& st) {
  std::size_t eq = 0, cmp = 0, eeq = 0, ecmp = 0;
  std::string detail;
  for (const auto& [name, ec] : st.elements) {
    eeq += ec.first;
    ecmp += ec.second;
    detail += " " + name + "=" + std::to_string(ec.first) + "/" + std::to_string(ec.second);
  }
  for (const auto& [name, ec] : st.fields) {
    eq += ec.first;
    cmp += ec.second;
  }
  std::cout << "[ tshark   ] " << label << ": records " << st.records_matched << "/" << st.records << " (tshark "
            << st.tshark_records << "), element values " << eeq << "/" << ecmp << " equal, getter values " << eq
            << "/" << cmp << " equal, mismatches " << st.mismatches;
  if (st.fl_twos_complement)
    std::cout << " (" << st.fl_twos_complement << " negative I048/090 FL shown unsigned by tshark, compared modulo 4096 FL)";
  if (st.fx_tail_unshown)
    std::cout << "; " << st.fx_tail_unshown << " later values of FX-chained CAT001/CAT002 items not shown by tshark";
  if (st.cat001_track_records)
    std::cout << "; " << st.cat001_track_records << " CAT001 track records in " << st.cat001_track_blocks
              << " blocks not compared (tshark reads CAT001 with the plot UAP)";
  std::cout << "\n[ tshark   ]  " << detail << "\n";
  if (!st.not_decoded.empty()) {
    std::cout << "[ tshark   ]  shown by tshark, not decoded by radreg:";
    for (const auto& n : st.not_decoded) std::cout << " " << n;
    std::cout << "\n";
  }
}

/// tshark's reading of `payloads`, each wrapped into a UDP datagram to port 8600 of a temporary
/// pcap (frame i holds payload i, at offset 42).
inline Pdml read_datagrams_with_tshark(const std::string& label, const std::vector<Bytes>& payloads) {
  std::vector<UdpDatagram> dgs(payloads.size());
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    dgs[i].time = 1.0 * static_cast<double>(i);
    dgs[i].src_ip = 0x0A000001;
    dgs[i].dst_ip = 0x0A000002;
    dgs[i].src_port = dgs[i].dst_port = 8600;
    dgs[i].payload = payloads[i];
  }
  std::vector<std::uint8_t> pcap;
  EXPECT_FALSE(write_pcap(dgs, pcap));
  const std::string path = temp_path(label.substr(label.find_last_of('/') + 1));
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(pcap.data()), static_cast<std::streamsize>(pcap.size()));
  int status = 0;
  Pdml ts = read_with_tshark(path, "8600", &status);
  std::filesystem::remove(path);
  EXPECT_EQ(status, 0) << "tshark on " << label;
  EXPECT_FALSE(ts.records.empty()) << label << ": tshark found no ASTERIX record";
  return ts;
}

/// Validate `payloads` (see read_datagrams_with_tshark); the statistics.
inline Stats validate_datagrams(const std::string& label, const std::vector<Bytes>& payloads, bool decode_ok = true) {
  Stats st;
  const Pdml ts = read_datagrams_with_tshark(label, payloads);
  std::vector<Frame> frames;
  for (const auto& b : payloads) frames.push_back({b, 42});
  validate(label, ts, frames, st, decode_ok);
  report(label, st);
  return st;
}

/// Every record agreed on: none missing on either side, no value differing.
inline void expect_agreement(const Stats& st, std::size_t min_records) {
  EXPECT_EQ(st.mismatches, 0u);
  EXPECT_EQ(st.records_matched, st.records);
  EXPECT_EQ(st.tshark_records, st.records);
  EXPECT_GE(st.records, min_records);
}

/// .gps / .ast (a bundled file's name or a path): one datagram per data block.
inline Stats validate_blocks(const std::string& name) {
  std::string err;
  const auto blocks = asterix_test::datagrams_of(name, &err);
  EXPECT_EQ(err, "");
  return validate_datagrams(name, blocks);
}

/// A bundled pcap, as it is (every frame must be UDP).
inline Stats validate_pcap(const std::string& name, bool decode_ok = true) {
  Stats st;
  const auto file = read_file(data_path(name));
  const PcapCapture cap = parse_pcap(file);
  EXPECT_FALSE(cap.error);
  std::vector<Frame> frames;
  std::uint16_t lo = 65535, hi = 0;
  std::size_t expect_frame = 0;
  for (const auto& d : cap.datagrams) {
    EXPECT_EQ(d.frame_index, expect_frame++) << "test assumes every frame is UDP";
    frames.push_back({Bytes(d.payload.begin(), d.payload.end()), d.payload_offset_in_frame});
    lo = std::min(lo, d.dst_port);
    hi = std::max(hi, d.dst_port);
  }
  int status = 0;
  const Pdml ts = read_with_tshark(data_path(name), std::to_string(lo) + "-" + std::to_string(hi), &status);
  EXPECT_EQ(status, 0);
  validate(name, ts, frames, st, decode_ok);
  report(name, st);
  return st;
}

// ---- building records by hand ----------------------------------------------------------------

/// A record from raw items (FRN, octets), FRNs ascending: FSPEC + items.
inline Bytes raw_record(const std::vector<std::pair<int, Bytes>>& items) {
  int top = 0;
  for (const auto& [f, b] : items) top = std::max(top, f);
  Bytes out(static_cast<std::size_t>((top + 6) / 7), 0);
  for (const auto& [f, b] : items)
    out[static_cast<std::size_t>((f - 1) / 7)] |= static_cast<std::uint8_t>(0x80 >> ((f - 1) % 7));
  for (std::size_t i = 0; i + 1 < out.size(); ++i) out[i] |= 1;
  for (const auto& [f, b] : items) out.insert(out.end(), b.begin(), b.end());
  return out;
}

inline Bytes raw_block(int cat, const std::vector<Bytes>& records) {
  Bytes body;
  for (const auto& r : records) body.insert(body.end(), r.begin(), r.end());
  body.insert(body.begin(), 3, 0);
  body[0] = static_cast<std::uint8_t>(cat);
  body[1] = static_cast<std::uint8_t>(body.size() >> 8);
  body[2] = static_cast<std::uint8_t>(body.size());
  return body;
}

}  // namespace tshark
