// Every record of the bundled recordings decodes without error, with the counts stated in
// tests/data/asterix/README.md.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

struct Tally {
  std::map<int, std::size_t> blocks;   // category -> blocks
  std::map<int, std::size_t> records;  // category -> records
  std::size_t unsupported_blocks = 0;
  std::size_t datagrams = 0;
  std::vector<DecodeError> errors;
  std::vector<DecodedRecord> all;
};

Tally tally(const std::string& name) {
  Tally t;
  std::string err;
  const auto dgs = datagrams_of(name, &err);
  EXPECT_EQ(err, "") << name;
  t.datagrams = dgs.size();
  for (const auto& d : dgs) {
    const DecodeResult r = decode(d);
    for (const auto& b : r.blocks) {
      ++t.blocks[b.category];
      if (!b.supported) ++t.unsupported_blocks;
      EXPECT_TRUE(b.complete) << name << " block at " << b.offset;
    }
    for (const auto& rec : r.records) {
      ++t.records[rec.category];
      t.all.push_back(rec);
    }
    t.errors.insert(t.errors.end(), r.errors.begin(), r.errors.end());
  }
  return t;
}

std::string first_error(const Tally& t) { return t.errors.empty() ? "" : t.errors[0].to_string(); }

}  // namespace

TEST(Recordings, Spain79MinGps) {
  const Tally t = tally(kGps79);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.datagrams, 1830u + 951u);
  EXPECT_EQ(t.blocks.at(48), 1830u);
  EXPECT_EQ(t.blocks.at(34), 951u);
  EXPECT_EQ(t.blocks.size(), 2u);
  EXPECT_EQ(t.records.at(48), 1830u);
  EXPECT_EQ(t.records.at(34), 951u);

  std::set<Icao24> addresses;
  double tod_min = 1e9, tod_max = -1;
  for (const auto& r : t.all) {
    if (const auto* p = std::get_if<cat048::Record>(&r.value)) {
      ASSERT_TRUE(p->data_source);
      EXPECT_EQ(p->data_source->sac, 20);
      EXPECT_EQ(p->data_source->sic, 4);
      ASSERT_TRUE(p->aircraft_address);
      addresses.insert(*p->aircraft_address);
      ASSERT_TRUE(p->time_of_day_s);
      tod_min = std::min(tod_min, *p->time_of_day_s);
      tod_max = std::max(tod_max, *p->time_of_day_s);
    } else if (const auto* s = std::get_if<cat034::Record>(&r.value)) {
      ASSERT_TRUE(s->message_type);
      EXPECT_TRUE(*s->message_type == cat034::kNorthMarker ||
                  *s->message_type == cat034::kSectorCrossing);
    }
  }
  EXPECT_EQ(addresses, (std::set<Icao24>{0x343085, 0x3430D8}));
  EXPECT_NEAR(tod_min, 30015.6, 0.05);
  EXPECT_NEAR(tod_max, 34756.3, 0.05);
}

TEST(Recordings, Spain79MinGpsTrailerTimes) {
  const auto file = read_file(data_path(kGps79));
  const BlockRecording rec = parse_gps(file);
  ASSERT_FALSE(rec.error) << rec.error->to_string();
  ASSERT_EQ(rec.blocks.size(), 2781u);
  // The recording time stamps each block shortly after the radar's own time stamp.
  std::size_t compared = 0;
  double prev = -1;
  for (const auto& b : rec.blocks) {
    ASSERT_TRUE(b.recording_tod_s);
    EXPECT_GE(*b.recording_tod_s, prev - 1e-9);  // non-decreasing
    prev = *b.recording_tod_s;
    const DecodeResult r = decode(b.bytes);
    for (const auto& d : r.records) {
      const auto* p = std::get_if<cat048::Record>(&d.value);
      if (!p || !p->time_of_day_s) continue;
      const double lag = *b.recording_tod_s - *p->time_of_day_s;
      EXPECT_GT(lag, -0.5);
      EXPECT_LT(lag, 5.0);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1830u);
  // First trailer: 3a 9f e5 = 3841989 / 128 s.
  EXPECT_DOUBLE_EQ(*rec.blocks.front().recording_tod_s, 0x3a9fe5 / 128.0);
}

TEST(Recordings, Spain6sMultiRadarGps) {
  const Tally t = tally(kGps6s);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.records.at(48), 770u);
  EXPECT_GT(t.blocks.at(34), 0u);
  for (int cat : {1, 2, 8, 19, 20}) EXPECT_GT(t.blocks.count(cat), 0u) << "CAT" << cat;
  std::size_t unsupported = 0;
  for (const auto& [cat, n] : t.blocks)
    if (!is_supported_category(cat)) unsupported += n;
  EXPECT_EQ(t.unsupported_blocks, unsupported);
  EXPECT_GT(unsupported, 0u);

  std::set<int> sics;
  std::map<Icao24, std::set<int>> radars_per_address;
  for (const auto& r : t.all) {
    if (const auto* p = std::get_if<cat048::Record>(&r.value)) {
      ASSERT_TRUE(p->data_source);
      EXPECT_EQ(p->data_source->sac, 20);
      sics.insert(p->data_source->sic);
      if (p->aircraft_address) radars_per_address[*p->aircraft_address].insert(p->data_source->sic);
    }
  }
  EXPECT_EQ(sics, (std::set<int>{1, 4, 7, 9, 11}));
  EXPECT_EQ(radars_per_address.size(), 262u);
  std::size_t two = 0, three = 0;
  for (const auto& [a, s] : radars_per_address) {
    two += s.size() >= 2;
    three += s.size() >= 3;
  }
  EXPECT_EQ(two, 173u);
  EXPECT_EQ(three, 104u);
}

TEST(Recordings, CroatiaCat034Cat048Pcap) {
  const auto file = read_file(data_path(kPcap48));
  const PcapCapture cap = parse_pcap(file);
  ASSERT_FALSE(cap.error) << cap.error->to_string();
  EXPECT_EQ(cap.frames, 100u);
  EXPECT_EQ(cap.datagrams.size(), 100u);
  EXPECT_EQ(cap.skipped_non_udp, 0u);
  EXPECT_EQ(cap.link_type, 1u);
  // Capture time 2016-05-05 07:35:56 UTC.
  EXPECT_NEAR(cap.datagrams.front().time, 1462433756.0, 1.0);

  const Tally t = tally(kPcap48);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.blocks.at(48), 86u);
  EXPECT_EQ(t.blocks.at(34), 34u);
  // The shared README counts "8 blocks of category 136": those are Ethernet padding octets
  // (0x88 = 136) after the UDP payload of 12 short frames (60-octet minimum Ethernet frame).
  // Payloads are cut at the UDP length, so no such block exists.
  EXPECT_EQ(t.blocks.count(136), 0u);
  EXPECT_EQ(t.unsupported_blocks, 0u);
  EXPECT_EQ(t.blocks.size(), 2u);
  std::size_t padded = 0;
  for (const auto& d : cap.datagrams) {
    const std::size_t frame_len = 14 + 20 + 8 + d.payload.size();
    if (frame_len < 60) {
      ++padded;
      EXPECT_EQ(file[d.payload_offset + d.payload.size()], 0x88) << "frame " << d.frame_index;
    }
  }
  EXPECT_EQ(padded, 12u);
  EXPECT_EQ(t.records.at(48), 128u);

  std::set<Icao24> addresses;
  std::set<int> sics;
  for (const auto& r : t.all) {
    if (const auto* p = std::get_if<cat048::Record>(&r.value)) {
      EXPECT_EQ(p->data_source->sac, 25);
      sics.insert(p->data_source->sic);
      if (p->aircraft_address) addresses.insert(*p->aircraft_address);
    }
  }
  EXPECT_EQ(addresses.size(), 63u);
  for (int sic : sics) EXPECT_TRUE(std::set<int>({11, 12, 13, 14, 201, 204, 205}).count(sic)) << sic;
}

TEST(Recordings, CroatiaCat062PcapIsSkippedAsUnsupported) {
  const Tally t = tally(kPcap62);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.datagrams, 100u);
  EXPECT_EQ(t.blocks.at(62), 100u);
  EXPECT_EQ(t.unsupported_blocks, 100u);
  EXPECT_TRUE(t.records.empty());
}

TEST(Recordings, CroatiaCat021WithReservedExpansion) {
  const Tally t = tally(kAst21);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  ASSERT_EQ(t.blocks.at(21), 2u);
  ASSERT_EQ(t.all.size(), 2u);
  // Values as shown by Wireshark 4.0's CAT021 dissector for the first record.
  const auto& d = t.all[0];
  EXPECT_EQ(d.offset, 3u);
  EXPECT_EQ(d.length, 41u);
  EXPECT_TRUE((d.items >> (48 - 1)) & 1) << "RE field present";
  EXPECT_STREQ(uap_item_name(21, 48), "I021/RE");
  const auto& r = std::get<cat021::Record>(d.value);
  EXPECT_EQ(r.data_source, (DataSourceId{0, 1}));
  ASSERT_TRUE(r.descriptor);
  EXPECT_EQ(r.descriptor->atp, 0);
  EXPECT_TRUE(r.descriptor->gbs);
  ASSERT_TRUE(r.position);
  EXPECT_NEAR(r.position->lat_deg, 61.4753293991089, 1e-12);
  EXPECT_NEAR(r.position->lon_deg, -7.87869930267334, 1e-12);
  EXPECT_EQ(r.target_address, 1u);
  EXPECT_EQ(r.tomr_position_s, 28802.921875);
  ASSERT_TRUE(r.quality);
  EXPECT_EQ(r.quality->nucp_nic, 0);
  EXPECT_FALSE(r.toa_position_s);
  const auto& r2 = std::get<cat021::Record>(t.all[1].value);
  EXPECT_EQ(r2.target_address, 2u);
  EXPECT_EQ(r2.tomr_position_s, 28803.1640625);
}
