// Helpers shared by the asterix unit tests: bundled recordings, CSV reading.
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "asterix/decoder.hpp"
#include "asterix/recording.hpp"

namespace asterix_test {

inline std::string data_path(const std::string& name) {
  return std::string(RADREG_TEST_DATA) + "/asterix/" + name;
}

inline std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f),
                                   std::istreambuf_iterator<char>());
}

inline const char* kGps79 = "spain_sac20_sic4_cat048_cat034_79min.gps";
inline const char* kGps6s = "spain_sac20_multiradar_6s.gps";
inline const char* kPcap48 = "croatiacontrol_cat034_048.pcap";
inline const char* kPcap62 = "croatiacontrol_cat062.pcap";  // not CAT062 edition 1.x
inline const char* kAst21 = "croatiacontrol_cat021_re.ast";
inline const char* kGpsCat001 = "spain_sac20_cat001_cat002_9min.gps";  // slice of the 48-minute file
inline const char* kAst001 = "croatiacontrol_cat001_002.ast";  // ORADIS headers removed
/// CAT062 edition 1.x (kPcap62 is not: see recordings_test.cpp) and CAT065.
inline const char* kPcap62Cat065 = "croatiacontrol_cat062_065.pcap";

/// The shared reference recordings (../shared/data/asterix), when present next to the checkout.
inline std::string shared_path(const std::string& name) {
  return std::string(RADREG_SHARED) + "/data/asterix/" + name;
}
inline bool shared_available(const std::string& name) {
  return std::ifstream(shared_path(name), std::ios::binary).good();
}
inline const char* kShared48min = "spain_sac20_cat001_cat002_48min.gps";

/// A recording split into "datagrams": one UDP payload each for .pcap, one data block each for
/// .gps and .ast.
inline std::vector<std::vector<std::uint8_t>> datagrams_of(const std::string& name,
                                                           std::string* error = nullptr) {
  using namespace radreg::asterix;
  const std::string path = name.find('/') == std::string::npos ? data_path(name) : name;
  const auto file = read_file(path);
  std::vector<std::vector<std::uint8_t>> out;
  auto fail = [&](const std::string& e) {
    if (error) *error = e;
  };
  if (file.empty()) {
    fail("cannot read " + path);
    return out;
  }
  if (name.ends_with(".pcap")) {
    const PcapCapture cap = parse_pcap(file);
    if (cap.error) fail(cap.error->to_string());
    for (const auto& d : cap.datagrams) out.emplace_back(d.payload.begin(), d.payload.end());
  } else {
    const BlockRecording rec = name.ends_with(".gps") ? parse_gps(file) : parse_ast(file);
    if (rec.error) fail(rec.error->to_string());
    for (const auto& b : rec.blocks) out.emplace_back(b.bytes.begin(), b.bytes.end());
  }
  return out;
}

/// All CAT048 records of a recording, in order.
inline std::vector<radreg::asterix::cat048::Record> cat048_records(const std::string& name) {
  std::vector<radreg::asterix::cat048::Record> out;
  for (const auto& d : datagrams_of(name)) {
    const auto r = radreg::asterix::decode(d);
    for (const auto& rec : r.records) {
      if (auto* p = std::get_if<radreg::asterix::cat048::Record>(&rec.value)) out.push_back(*p);
    }
  }
  return out;
}

/// CSV with a header row: rows of string cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

inline Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream f(path);
  std::string line;
  if (std::getline(f, line)) csv.header = split_csv_line(line);
  while (std::getline(f, line)) {
    if (!line.empty()) csv.rows.push_back(split_csv_line(line));
  }
  return csv;
}

}  // namespace asterix_test
