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
  const auto dgs = datagrams_of(name, &err);  // a bundled file's name, or a path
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

TEST(Recordings, CroatiaCat062PcapIsNotEdition1) {
  // install/sample_data/asterix.pcap of CroatiaControlLtd/asterix (2008) is not laid out as CAT062
  // edition 1.x: read with the 1.19 UAP (as Wireshark 4.0 reads it too), its first record has a
  // time of track of 127426 s and a latitude of 4330 deg, and most blocks end inside an item.
  // Every record that does decode holds a value outside the specification's limits: the data is
  // another layout, not a decoder fault. tshark_test.cpp checks that tshark reads it the same way.
  const auto dgs = datagrams_of(kPcap62);
  ASSERT_EQ(dgs.size(), 100u);
  std::size_t records = 0, flagged = 0, blocks = 0, complete = 0, errors = 0;
  for (const auto& d : dgs) {
    const DecodeResult r = decode(d);
    for (const auto& b : r.blocks) {
      EXPECT_EQ(b.category, 62);
      ++blocks;
      complete += b.complete;
    }
    errors += r.errors.size();
    for (const auto& rec : r.records) {
      ++records;
      flagged += rec.out_of_limits != 0;
    }
  }
  EXPECT_EQ(blocks, 100u);
  EXPECT_EQ(records, 48u);
  EXPECT_EQ(flagged, records);
  EXPECT_EQ(complete + errors, blocks);  // one error stops each incomplete block
  EXPECT_EQ(errors, 87u);
  const DecodeResult second = decode(dgs[1]);
  ASSERT_EQ(second.records.size(), 1u);
  const auto& r = std::get<cat062::Record>(second.records[0].value);
  EXPECT_EQ(r.data_source, (DataSourceId{25, 100}));
  EXPECT_DOUBLE_EQ(*r.time_of_track_s, 127426.109375);  // as tshark shows it
  EXPECT_NEAR(r.position->lat_deg, 4330.89073419571, 1e-9);
  EXPECT_TRUE(second.records[0].out_of_limits & (std::uint64_t{1} << 3));  // FRN 4, I062/070
}

TEST(Recordings, CroatiaCat062Cat065Pcap) {
  // install/sample_data/cat_062_065.pcap: two CAT062 1.x tracks and a CAT065 block (skipped).
  // Values as the CroatiaControl decoder prints them (install/sample_output/cat_062_065_json.txt).
  const Tally t = tally(kPcap62Cat065);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.records.at(62), 2u);
  EXPECT_EQ(t.unsupported_blocks, 1u);  // CAT065
  const auto& a = std::get<cat062::Record>(t.all[0].value);
  EXPECT_EQ(t.all[0].out_of_limits, 0u);
  EXPECT_EQ(a.data_source, (DataSourceId{25, 100}));
  EXPECT_EQ(a.service_id, 1);
  EXPECT_DOUBLE_EQ(*a.time_of_track_s, 45827.3984375);
  EXPECT_NEAR(a.position->lat_deg, 41.1671233, 5e-8);
  EXPECT_NEAR(a.position->lon_deg, 15.7088667, 5e-8);
  EXPECT_EQ(a.cartesian, (cat062::XY{-29514.5, -507088.0}));
  EXPECT_EQ(a.velocity, (cat062::XY{228.75, -47.25}));
  EXPECT_EQ(a.acceleration, (cat062::XY{0.0, 0.0}));
  EXPECT_EQ(a.mode_3a->code, 01275);
  EXPECT_EQ(a.aircraft->address, 0x4CA7A8u);
  EXPECT_EQ(a.aircraft->callsign, "RYR174C");
  EXPECT_EQ(a.track_number, 4713);
  EXPECT_EQ(a.status->src, 6);
  EXPECT_TRUE(a.status->kos);
  EXPECT_TRUE(a.status->ads);
  EXPECT_FALSE(a.status->cst);
  EXPECT_EQ(a.update_ages->psr_s, 5.75);
  EXPECT_EQ(a.update_ages->ssr_s, 3.25);
  EXPECT_EQ(a.update_ages->mode_s_s, 3.25);
  EXPECT_FALSE(a.update_ages->adsb_es_s.has_value());
  EXPECT_EQ(a.measured_fl, 390.0);
  EXPECT_EQ(a.geometric_altitude_ft, 36481.25);
  EXPECT_EQ(a.barometric_altitude, (cat062::BarometricAltitude{false, 390.0}));
  EXPECT_EQ(a.rate_of_climb_ft_min, 0.0);
  const auto& b = std::get<cat062::Record>(t.all[1].value);
  EXPECT_NEAR(b.position->lat_deg, 41.4169389, 5e-8);
  EXPECT_EQ(b.acceleration, (cat062::XY{0.0, 2.25}));
  EXPECT_EQ(b.aircraft->callsign, "ISS2007");
  EXPECT_EQ(b.track_number, 6831);
  EXPECT_EQ(b.movement->trans, 1);
  EXPECT_EQ(b.update_ages->psr_s, 8.0);
}

TEST(Recordings, CroatiaCat001TracksAsTheReferenceDecoderReadsThem) {
  // install/sample_data/cat_001_002.pcap of CroatiaControlLtd/asterix, its ORADIS headers
  // removed: seven CAT001 track records and a CAT002 sector message. Wireshark 4.0 reads every
  // CAT001 record with the plot UAP, so the tracks are checked against the values that
  // repository's decoder prints (install/sample_output/cat_001_002.txt).
  struct Want {
    int tn;
    int rho, theta, gsp, hdg;  // raw: 1/128 NM, 360/2^16 deg, 2^-14 NM/s, 360/2^16 deg
    int mode_3a;
    double fl;
    int tod;  // 1/128 s
    int ssr_psr;
  };
  const Want want[] = {{3762, 30335, 6292, 2218, 17112, 01464, 370, 32781, 2},
                       {3957, 25068, 6676, 1918, 46421, 07122, 340, 32788, 3},
                       {3530, 27102, 6780, 2032, 4369, 07060, 390, 32790, 3},
                       {3432, 23688, 7392, 2114, 20388, 00112, 310, 32802, 3},
                       {3297, 29527, 7720, 2077, 53520, 05304, 360, 32808, 3},
                       {3088, 20812, 8492, 1500, 58071, 02636, 150.5, 32824, 2},
                       {3853, 14334, 8648, 1877, 53702, 02645, 360, 32827, 3}};
  const Tally t = tally(kAst001);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  ASSERT_EQ(t.records.at(1), 7u);
  ASSERT_EQ(t.records.at(2), 1u);
  std::size_t k = 0;
  for (const auto& d : t.all) {
    if (d.category == 2) {
      const auto& m = std::get<cat002::Record>(d.value);
      EXPECT_EQ(m.data_source, (DataSourceId{25, 201}));
      EXPECT_EQ(m.message_type, cat002::kSectorCrossing);
      EXPECT_EQ(m.sector_azimuth_deg, 112.5);
      EXPECT_EQ(m.time_of_day_s, 45826.1796875);
      continue;
    }
    ASSERT_LT(k, std::size(want));
    const Want& w = want[k++];
    EXPECT_EQ(d.uap_variation, 1);
    const auto& r = std::get<cat001::Record>(d.value);
    EXPECT_EQ(r.data_source, (DataSourceId{25, 201}));
    ASSERT_TRUE(r.descriptor);
    EXPECT_TRUE(r.descriptor->track);
    EXPECT_EQ(r.descriptor->ssr_psr, w.ssr_psr);
    EXPECT_EQ(r.track_plot_number, w.tn);
    EXPECT_EQ(r.polar, (PolarPosition{w.rho / 128.0, w.theta * 360.0 / 65536}));
    EXPECT_EQ(r.velocity, (PolarVelocity{w.gsp / 16384.0, w.hdg * 360.0 / 65536}));
    EXPECT_EQ(r.mode_3a, (Mode3A{false, false, false, static_cast<std::uint16_t>(w.mode_3a)}));
    EXPECT_EQ(r.flight_level, (FlightLevel{false, false, w.fl}));
    EXPECT_EQ(r.truncated_time_of_day_s, w.tod / 128.0);
    EXPECT_EQ(r.track_status, (cat001::TrackStatus{false, true, false, false, false, false, false}));
    EXPECT_EQ(r.track_quality, (std::vector<std::uint8_t>{7}));
  }
  EXPECT_EQ(k, std::size(want));
}

namespace {
/// The Spanish CAT001/CAT002 recording (one radar, SAC 20 / SIC 130; plots and north markers):
/// what every record holds.
void check_spain_cat001(const std::string& path, std::size_t blocks1, std::size_t plots, std::size_t markers) {
  const Tally t = tally(path);
  EXPECT_TRUE(t.errors.empty()) << first_error(t);
  EXPECT_EQ(t.blocks.at(1), blocks1);
  EXPECT_EQ(t.blocks.at(2), markers);
  EXPECT_EQ(t.blocks.size(), 2u);
  EXPECT_EQ(t.records.at(1), plots);
  EXPECT_EQ(t.records.at(2), markers);
  for (const auto& d : t.all) {
    EXPECT_EQ(d.out_of_limits, 0u);
    if (const auto* p = std::get_if<cat001::Record>(&d.value)) {
      EXPECT_EQ(d.uap_variation, 0);
      EXPECT_EQ(p->data_source, (DataSourceId{20, 130}));
      ASSERT_TRUE(p->descriptor && p->polar && p->truncated_time_of_day_s);
      EXPECT_FALSE(p->descriptor->track);
      EXPECT_FALSE(p->track_plot_number.has_value());
      EXPECT_LT(*p->truncated_time_of_day_s, 512.0);
    } else {
      const auto& m = std::get<cat002::Record>(d.value);
      EXPECT_EQ(m.data_source, (DataSourceId{20, 130}));
      EXPECT_EQ(m.message_type, cat002::kNorthMarker);
      ASSERT_TRUE(m.time_of_day_s);
    }
  }
}
}  // namespace

TEST(Recordings, SpainCat001Cat002Slice) {
  // The first 4833 blocks of the 48-minute recording (see tests/data/asterix/README.md).
  check_spain_cat001(data_path(kGpsCat001), 4697, 5255, 136);
}

TEST(Recordings, SpainCat001Cat002FullRecording) {
  if (!shared_available(kShared48min)) GTEST_SKIP() << shared_path(kShared48min) << " not present";
  check_spain_cat001(shared_path(kShared48min), 27929, 30651, 716);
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
