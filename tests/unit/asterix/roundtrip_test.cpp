// Encoder: decode(encode(x)) == x for each category (exactly for LSB multiples, within half an
// LSB otherwise), known byte layouts, re-encoding of the real recordings, and encoder errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <map>

#include "asterix/encoder.hpp"
#include "asterix/passthrough.hpp"
#include "asterix/record_codec.hpp"
#include "random_records.hpp"
#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

template <typename Rec>
std::vector<Rec> decode_all(const std::vector<std::uint8_t>& bytes, std::size_t* errors = nullptr) {
  const DecodeResult r = decode(bytes);
  if (errors) *errors = r.errors.size();
  std::vector<Rec> out;
  for (const auto& d : r.records) out.push_back(std::get<Rec>(d.value));
  return out;
}

template <typename Rec, typename Gen>
void random_round_trip(Gen gen, int category) {
  RandomRecords rr(1234 + category);
  std::size_t total = 0, items = 0;
  for (int block = 0; block < 200; ++block) {
    std::vector<Rec> recs;
    const int n = 1 + block % 17;
    for (int i = 0; i < n; ++i) recs.push_back(gen(rr));
    std::vector<std::uint8_t> bytes;
    auto e = encode_block(std::span<const Rec>(recs), bytes);
    ASSERT_FALSE(e) << e->to_string();
    ASSERT_EQ(bytes[0], category);
    ASSERT_EQ(wire::be16(bytes.data() + 1), bytes.size());
    std::size_t errors = 0;
    const auto back = decode_all<Rec>(bytes, &errors);
    ASSERT_EQ(errors, 0u);
    ASSERT_EQ(back.size(), recs.size());
    for (std::size_t i = 0; i < recs.size(); ++i) {
      EXPECT_TRUE(back[i] == recs[i]) << "block " << block << " record " << i;
      ++total;
    }
    const DecodeResult r = decode(bytes);
    for (const auto& d : r.records) items += static_cast<std::size_t>(__builtin_popcountll(d.items));
  }
  EXPECT_EQ(total, 1774u);     // sum over blocks of 1 + block % 17
  EXPECT_GT(items, total * 3);  // records are not near-empty (80 % of the items present)
}

}  // namespace

TEST(RoundTrip, Cat048RandomRecordsExact) {
  random_round_trip<cat048::Record>([](RandomRecords& r) { return r.cat048(); }, 48);
}
TEST(RoundTrip, Cat021RandomRecordsExact) {
  random_round_trip<cat021::Record>([](RandomRecords& r) { return r.cat021(); }, 21);
}
TEST(RoundTrip, Cat034RandomRecordsExact) {
  random_round_trip<cat034::Record>([](RandomRecords& r) { return r.cat034(); }, 34);
}
TEST(RoundTrip, Cat001RandomPlotsAndTracksExact) {
  // plots and tracks alternate within a block: each record's I020 TYP picks its UAP
  std::size_t n = 0;
  random_round_trip<cat001::Record>([&n](RandomRecords& r) { return r.cat001(n++ % 2 == 1); }, 1);
}
TEST(RoundTrip, Cat002RandomRecordsExact) {
  random_round_trip<cat002::Record>([](RandomRecords& r) { return r.cat002(); }, 2);
}
TEST(RoundTrip, Cat062RandomRecordsExact) {
  random_round_trip<cat062::Record>([](RandomRecords& r) { return r.cat062(); }, 62);
}

TEST(RoundTrip, Cat048KnownBytes) {
  cat048::Record r;
  r.data_source = DataSourceId{25, 201};
  r.time_of_day_s = 27354.6015625;
  r.polar = cat048::PolarPosition{197.68359375, 340.13671875};
  std::vector<std::uint8_t> b;
  ASSERT_FALSE(encode_block(std::span<const cat048::Record>(&r, 1), b));
  // FSPEC: FRN 1, 2, 4 -> 1101 0000. Values as in the first record of the Croatia capture.
  const std::vector<std::uint8_t> want = {0x30, 0x00, 0x0D, 0xD0, 0x19, 0xC9, 0x35,
                                          0x6D, 0x4D, 0xC5, 0xAF, 0xF1, 0xE0};
  EXPECT_EQ(b, want);
}

TEST(RoundTrip, ExtendedItemsUseMinimalExtents) {
  cat048::Record r;
  r.descriptor = cat048::TargetReportDescriptor{};
  r.descriptor->typ = 5;
  std::vector<std::uint8_t> b;
  ASSERT_FALSE(encode_record(r, b));
  EXPECT_EQ(b, (std::vector<std::uint8_t>{0x20, 0xA0}));  // FRN 3; TYP=5, FX=0
  r.descriptor->pai = 2;  // needs the second extension, so both FX bits set
  b.clear();
  ASSERT_FALSE(encode_record(r, b));
  EXPECT_EQ(b, (std::vector<std::uint8_t>{0x20, 0xA1, 0x01, 0x08}));
  // A descriptor of all-zero extensions decodes to the same value as the minimal form.
  const std::vector<std::uint8_t> padded = {0x30, 0x00, 0x07, 0x20, 0xA1, 0x01, 0x00};
  const auto back = decode_all<cat048::Record>(padded);
  ASSERT_EQ(back.size(), 1u);
  cat048::Record minimal;
  minimal.descriptor = cat048::TargetReportDescriptor{};
  minimal.descriptor->typ = 5;
  EXPECT_TRUE(back[0] == minimal);
}

TEST(RoundTrip, NonLsbValuesWithinHalfLsbAndAnglesWrap) {
  cat048::Record r;
  r.time_of_day_s = 45296.123456;
  r.polar = cat048::PolarPosition{123.456789, 370.123};  // theta wraps to 10.123
  r.flight_level = cat048::FlightLevel{false, false, -12.34};
  r.cartesian = cat048::CartesianPosition{-100.001, 200.0049};
  r.velocity = cat048::PolarVelocity{0.123456, -90.0};  // heading wraps to 270
  r.height_3d_ft = 33333.0;
  std::vector<std::uint8_t> b;
  ASSERT_FALSE(encode_record(r, b));
  b.insert(b.begin(), {0x30, 0x00, static_cast<std::uint8_t>(b.size() + 3)});
  const auto back = decode_all<cat048::Record>(b);
  ASSERT_EQ(back.size(), 1u);
  const auto& d = back[0];
  EXPECT_NEAR(*d.time_of_day_s, 45296.123456, 0.5 / 128);
  EXPECT_NEAR(d.polar->rho_nm, 123.456789, 0.5 / 256);
  EXPECT_NEAR(d.polar->theta_deg, 10.123, 0.5 * 360 / 65536);
  EXPECT_NEAR(d.polar->rho_m(), 123.456789 * 1852.0, 0.5 / 256 * 1852.0);
  EXPECT_NEAR(d.flight_level->fl, -12.34, 0.125);
  EXPECT_NEAR(d.cartesian->x_nm, -100.001, 0.5 / 128);
  EXPECT_NEAR(d.cartesian->y_m(), 200.0049 * 1852.0, 0.5 / 128 * 1852.0);
  EXPECT_NEAR(d.velocity->ground_speed_nm_s, 0.123456, 0.5 / 16384);
  EXPECT_NEAR(d.velocity->heading_deg, 270.0, 0.5 * 360 / 65536);
  EXPECT_NEAR(*d.height_3d_ft, 33333.0, 12.5);

  cat021::Record a;
  a.position = cat021::Position{47.123456789, -122.987654321};
  a.position_hr = cat021::Position{47.123456789, -122.987654321};
  a.geometric_height_ft = 35001.0;
  a.ground_vector = cat021::GroundVector{false, 0.1234, 359.999};  // wraps to 0 at this LSB
  std::vector<std::uint8_t> ab;
  ASSERT_FALSE(encode_block(std::span<const cat021::Record>(&a, 1), ab));
  const auto ad = decode_all<cat021::Record>(ab);
  ASSERT_EQ(ad.size(), 1u);
  EXPECT_NEAR(ad[0].position->lat_deg, 47.123456789, 0.5 * 180 / 8388608);
  EXPECT_NEAR(ad[0].position->lon_deg, -122.987654321, 0.5 * 180 / 8388608);
  EXPECT_NEAR(ad[0].position_hr->lat_deg, 47.123456789, 0.5 * 180 / 1073741824);
  EXPECT_NEAR(ad[0].position_hr->lon_deg, -122.987654321, 0.5 * 180 / 1073741824);
  EXPECT_NEAR(*ad[0].geometric_height_ft, 35001.0, 3.125);
  EXPECT_DOUBLE_EQ(ad[0].ground_vector->track_angle_deg, 0.0);
}

TEST(RoundTrip, CallsignCharacters) {
  cat048::Record r;
  r.aircraft_id = "ab#1";  // lower case is written upper case; '#' is outside the ICAO set
  std::vector<std::uint8_t> b;
  ASSERT_FALSE(encode_block(std::span<const cat048::Record>(&r, 1), b));
  const auto back = decode_all<cat048::Record>(b);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(*back[0].aircraft_id, "AB#1");
  r.aircraft_id = " A B";  // leading and inner spaces are kept, trailing ones dropped
  b.clear();
  ASSERT_FALSE(encode_block(std::span<const cat048::Record>(&r, 1), b));
  EXPECT_EQ(*decode_all<cat048::Record>(b)[0].aircraft_id, " A B");
}

TEST(RoundTrip, RealRecordingsReencode) {
  std::size_t n = 0, byte_identical = 0;
  for (const char* name : {kGps79, kGps6s, kPcap48, kAst21, kGpsCat001, kAst001, kPcap62Cat065}) {
    for (const auto& dg : datagrams_of(name)) {
      const DecodeResult r = decode(dg);
      ASSERT_TRUE(r.ok());
      for (const auto& d : r.records) {
        std::vector<std::uint8_t> enc;
        std::optional<EncodeError> e;
        std::visit([&](const auto& rec) { e = encode_record(rec, enc); }, d.value);
        ASSERT_FALSE(e) << name << ": " << e->to_string();
        EXPECT_LE(enc.size(), d.length);
        enc.insert(enc.begin(), {d.category, static_cast<std::uint8_t>((enc.size() + 3) >> 8),
                                 static_cast<std::uint8_t>(enc.size() + 3)});
        const DecodeResult back = decode(enc);
        ASSERT_TRUE(back.ok()) << back.errors[0].to_string();
        ASSERT_EQ(back.records.size(), 1u);
        EXPECT_TRUE(back.records[0].value == d.value) << name << " record at " << d.offset;
        if (std::equal(enc.begin() + 3, enc.end(), dg.begin() + static_cast<long>(d.offset)) &&
            enc.size() - 3 == d.length)
          ++byte_identical;
        ++n;
      }
    }
  }
  // 79-minute file: 1830 CAT048 + 951 CAT034; 6-second file: 770 CAT048, 5 CAT034, 1534 CAT001
  // (1240 plots, 294 tracks), 66 CAT002; Croatia: 162 CAT048/CAT034, 2 CAT021; the CAT001/CAT002
  // slice: 5255 CAT001 plots, 136 CAT002; Croatia CAT001/CAT002: 7 tracks + 1; Croatia CAT062: 2.
  EXPECT_EQ(n, 1830u + 951u + 775u + 1534u + 66u + 162u + 2u + 5255u + 136u + 7u + 1u + 2u);
  // Records made only of decoded items in minimal form come back byte for byte (the CAT034 ones
  // of the 79-minute file, for instance, carry I050 which is skipped, so they do not).
  EXPECT_GT(byte_identical, 0u);
  std::cout << "[ reencode ] " << n << " records re-encoded, " << byte_identical
            << " byte-identical to the original\n";
}

TEST(RoundTrip, EncoderRejectsUnrepresentableValues) {
  auto fails = [](const cat048::Record& r, const char* item) {
    std::vector<std::uint8_t> out = {0xAA};
    const auto e = encode_record(r, out);
    EXPECT_TRUE(e) << item;
    if (e) {
      EXPECT_EQ(e->item, item) << e->to_string();
    }
    EXPECT_EQ(out, std::vector<std::uint8_t>{0xAA}) << "nothing appended on error";
  };
  cat048::Record r;
  r.polar = cat048::PolarPosition{256.0, 0.0};
  fails(r, "I048/040");
  r = {};
  r.polar = cat048::PolarPosition{-0.01, 0.0};
  fails(r, "I048/040");
  r = {};
  r.time_of_day_s = std::numeric_limits<double>::quiet_NaN();
  fails(r, "I048/140");
  r = {};
  r.track_number = 4096;
  fails(r, "I048/161");
  r = {};
  r.aircraft_id = "TOOLONG12";
  fails(r, "I048/240");
  r = {};
  r.aircraft_address = 0x1000000;
  fails(r, "I048/220");
  r = {};
  r.mode_3a = cat048::Mode3A{false, false, false, 010000};
  fails(r, "I048/070");
  r = {};
  r.descriptor = cat048::TargetReportDescriptor{};
  r.descriptor->typ = 8;
  fails(r, "I048/020");
  r = {};
  r.cartesian = cat048::CartesianPosition{256.0, 0.0};
  fails(r, "I048/042");
  fails(cat048::Record{}, "CAT048");  // no item at all

  cat021::Record a;
  a.ground_vector = cat021::GroundVector{false, 2.0, 0.0};
  std::vector<std::uint8_t> out;
  auto e = encode_record(a, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I021/160");
  EXPECT_TRUE(out.empty());

  // A block that would exceed 65535 octets is refused and nothing is appended.
  std::vector<cat048::Record> many(9000);  // 9000 x 8 + 3 = 72003 octets
  for (auto& m : many) m.aircraft_id = "ABCDEFGH";  // 2 + 6 octets per record
  std::vector<std::uint8_t> big = {1, 2, 3};
  e = encode_block(std::span<const cat048::Record>(many), big);
  ASSERT_TRUE(e);
  EXPECT_EQ(big, (std::vector<std::uint8_t>{1, 2, 3}));
  many.resize(5000);  // 5000 x 8 + 3 = 40003 octets: fine
  big.clear();
  EXPECT_FALSE(encode_block(std::span<const cat048::Record>(many), big));
  EXPECT_EQ(big.size(), 40003u);
}

TEST(Wire, SignExtendAllWidths) {
  // Regression (found by the fuzzer): 32-bit fields such as I021/131 overflowed int32.
  EXPECT_EQ(wire::sign_extend(0x80000000u, 32), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(wire::sign_extend(0xFFFFFFFFu, 32), -1);
  EXPECT_EQ(wire::sign_extend(0x7FFFFFFFu, 32), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(wire::sign_extend(0x3FFC, 14), -4);
  EXPECT_EQ(wire::sign_extend(0xFFFF3FFC, 14), -4);  // bits above the field are ignored
  EXPECT_EQ(wire::sign_extend(0x1FFF, 14), 8191);
  EXPECT_EQ(wire::sign_extend(0x800000, 24), -8388608);
  EXPECT_EQ(wire::sign_extend(1, 1), -1);
  // Most negative high-resolution latitude/longitude decodes and re-encodes.
  const std::vector<std::uint8_t> b = {21, 0, 12, 0x02, 0x80, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF};
  const DecodeResult r = decode(b);
  ASSERT_TRUE(r.ok());
  const auto& p = *std::get<cat021::Record>(r.records[0].value).position_hr;
  EXPECT_DOUBLE_EQ(p.lat_deg, -360.0);  // -2^31 x 180 / 2^30: the most negative raw value
  EXPECT_DOUBLE_EQ(p.lon_deg, -180.0 / 1073741824);
}

namespace {

/// Where each item of a record lies (offset, length within the record), by FRN.
std::map<int, std::pair<std::size_t, std::size_t>> item_extents(int category, std::span<const std::uint8_t> record) {
  std::map<int, std::pair<std::size_t, std::size_t>> out;
  const detail::Uap* uap = detail::uap_for(category);
  cat048::Record scratch;  // the only category used here
  EXPECT_EQ(category, 48);
  void* rec = &scratch;
  std::size_t pos = 0;
  detail::RecordResult res;
  DecodeError err;
  detail::ItemExtents ext;
  EXPECT_TRUE(detail::decode_record(*uap, record, pos, 0, rec, res, err, &ext)) << err.to_string();
  for (int frn = 1; frn <= 64; ++frn)
    if ((res.items >> (frn - 1)) & 1) out[frn] = {ext.offset[frn - 1], ext.length[frn - 1]};
  return out;
}

}  // namespace

TEST(PassThrough, EveryRecordOfTheRecordingsComesBackOctetForOctet) {
  // reemit with an empty replacement is the identity, for every category and item (decoded or
  // not: I250 BDS registers, I030, SP, CAT001 RFS-free tracks, CAT062 I295/I340, ...)
  std::size_t n = 0;
  for (const char* name : {kGps79, kGps6s, kPcap48, kAst21, kGpsCat001, kAst001, kPcap62Cat065}) {
    for (const auto& dg : datagrams_of(name)) {
      const DecodeResult r = decode(dg);
      for (const auto& d : r.records) {
        const RawRecord raw = raw_record(dg, d);
        ASSERT_EQ(raw.octets.size(), d.length);
        std::vector<std::uint8_t> out;
        std::optional<EncodeError> e;
        std::visit([&](const auto& rec) { e = reemit(raw.view(), std::decay_t<decltype(rec)>{}, out); }, d.value);
        ASSERT_FALSE(e) << name << ": " << e->to_string();
        EXPECT_EQ(out, raw.octets) << name << " record at " << d.offset;
        ++n;
      }
    }
  }
  EXPECT_GT(n, 10000u);
}

TEST(PassThrough, CorrectedCat048PlotReplacesI040AndSetsI161I220I240Only) {
  // Every CAT048 record of the recordings, corrected: decoding the output gives the corrected
  // values, and every other item is the original's, octet for octet.
  std::size_t n = 0, other_items = 0, added = 0;
  for (const char* name : {kGps79, kGps6s, kPcap48}) {
    for (const auto& dg : datagrams_of(name)) {
      const DecodeResult r = decode(dg);
      for (const auto& d : r.records) {
        if (d.category != 48) continue;
        const auto original = record_octets(dg, d);
        const auto& in = std::get<cat048::Record>(d.value);
        cat048::PlotCorrection c;
        c.polar = PolarPosition{12.5 + static_cast<double>(n % 200), std::fmod(0.3 * static_cast<double>(n), 360.0)};
        c.track_number = static_cast<std::uint16_t>(n % 4096);
        if (n % 2) c.aircraft_address = 0xABC000u + static_cast<Icao24>(n % 4096);
        if (n % 3 == 0) c.aircraft_id = "RR" + std::to_string(n % 1000);
        std::vector<std::uint8_t> out;
        ASSERT_FALSE(encode_corrected_plot(original, c, out));
        std::vector<std::uint8_t> block = {48, static_cast<std::uint8_t>((out.size() + 3) >> 8),
                                           static_cast<std::uint8_t>(out.size() + 3)};
        block.insert(block.end(), out.begin(), out.end());
        const DecodeResult back = decode(block);
        ASSERT_TRUE(back.ok()) << back.errors[0].to_string();
        ASSERT_EQ(back.records.size(), 1u);
        const auto& got = std::get<cat048::Record>(back.records[0].value);
        EXPECT_NEAR(got.polar->rho_nm, c.polar.rho_nm, 0.5 / 256);
        EXPECT_NEAR(got.polar->theta_deg, c.polar.theta_deg, 0.5 * 360 / 65536);
        EXPECT_EQ(got.track_number, c.track_number);
        EXPECT_EQ(got.aircraft_address, c.aircraft_address ? c.aircraft_address : in.aircraft_address);
        EXPECT_EQ(got.aircraft_id, c.aircraft_id ? c.aircraft_id : in.aircraft_id);
        added += !in.track_number + (c.aircraft_address && !in.aircraft_address);
        // the other items: same FRNs, same octets
        const auto a = item_extents(48, original);
        const auto b = item_extents(48, out);
        for (const auto& [frn, ext] : a) {
          if (frn == 4 || frn == 8 || frn == 9 || frn == 11) continue;
          ASSERT_TRUE(b.count(frn)) << "FRN " << frn << " lost";
          EXPECT_TRUE(std::equal(original.begin() + static_cast<long>(ext.first),
                                 original.begin() + static_cast<long>(ext.first + ext.second),
                                 out.begin() + static_cast<long>(b.at(frn).first)))
              << "FRN " << frn << " changed";
          EXPECT_EQ(ext.second, b.at(frn).second);
          ++other_items;
        }
        for (const auto& [frn, ext] : b) {
          if (frn != 4 && frn != 8 && frn != 9 && frn != 11) {
            EXPECT_TRUE(a.count(frn)) << "FRN " << frn << " added";
          }
        }
        ++n;
      }
    }
  }
  EXPECT_EQ(n, 1830u + 770u + 128u);
  EXPECT_GT(other_items, 20000u);
  EXPECT_GT(added, 0u);  // records without I161 / I220 got them
}

TEST(PassThrough, ReplacingItemsAndErrors) {
  // A CAT034 north marker re-emitted with a new time of day and an added antenna period.
  const std::vector<std::uint8_t> marker = {0xE0, 20, 4, 1, 0x3A, 0xA0, 0xAE};  // I010 I000 I030
  cat034::Record t;
  t.time_of_day_s = 100.0;
  t.antenna_period_s = 4.0;
  std::vector<std::uint8_t> out = {0xEE};
  ASSERT_FALSE(reemit(marker, t, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0xEE, 0xE8, 20, 4, 1, 0x00, 0x32, 0x00, 0x02, 0x00}));
  // Errors append nothing: not one record, trailing octets, a value that cannot be encoded.
  out = {0xEE};
  EXPECT_TRUE(reemit(std::vector<std::uint8_t>{0x00}, cat034::Record{}, out));
  std::vector<std::uint8_t> two = marker;
  two.push_back(0x40);
  two.push_back(2);
  EXPECT_TRUE(reemit(two, cat034::Record{}, out));
  t.time_of_day_s = -1.0;
  const auto e = reemit(marker, t, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I034/030");
  EXPECT_EQ(out, std::vector<std::uint8_t>{0xEE});
  // CAT001: the replacement may not turn a plot into a track, nor add an item of the track UAP.
  const std::vector<std::uint8_t> plot = {0xE0, 20, 130, 0x20, 0x0A, 0x90, 0x80, 0x00};  // I010 I020 I040
  cat001::Record as_track;
  as_track.descriptor = cat001::TargetReportDescriptor{};
  as_track.descriptor->track = true;
  EXPECT_TRUE(reemit(plot, as_track, out));
  cat001::Record numbered;
  numbered.track_plot_number = 7;
  const auto e2 = reemit(plot, numbered, out);
  ASSERT_TRUE(e2);
  EXPECT_EQ(e2->item, "I001/161");
  EXPECT_EQ(out, std::vector<std::uint8_t>{0xEE});
  cat001::Record moved;
  moved.polar = PolarPosition{10.0, 90.0};
  ASSERT_FALSE(reemit(plot, moved, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0xEE, 0xE0, 20, 130, 0x20, 0x05, 0x00, 0x40, 0x00}));
}

TEST(RoundTrip, Cat001RecordsChooseTheirUap) {
  cat001::Record r;
  r.data_source = DataSourceId{20, 130};
  r.descriptor = cat001::TargetReportDescriptor{};
  r.track_plot_number = 42;  // only in the track UAP
  std::vector<std::uint8_t> out;
  auto e = encode_record(r, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I001/161");
  EXPECT_TRUE(out.empty());
  r.descriptor->track = true;
  ASSERT_FALSE(encode_record(r, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0xE0, 20, 130, 0x80, 0x00, 42}));  // FRN 1 2 3 = I010 I020 I161
  cat001::Record no_descriptor;
  no_descriptor.polar = PolarPosition{1.0, 0.0};
  e = encode_record(no_descriptor, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I001/020");
}

TEST(RoundTrip, EncoderRefusesValuesOutsideTheSpecificationLimits) {
  cat021::Record a;
  a.geometric_height_ft = 150000.0;  // I021/140 is [-1500, 150000) ft
  std::vector<std::uint8_t> out;
  auto e = encode_record(a, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I021/140");
  EXPECT_NE(e->message.find("150000"), std::string::npos) << e->message;
  a.geometric_height_ft = 149993.75;
  EXPECT_FALSE(encode_record(a, out));
  cat062::Record t;
  t.position = cat062::Position{90.5, 0.0};
  e = encode_record(t, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I062/105");
  t.position = cat062::Position{45.0, 180.0};  // longitude [-180, 180)
  EXPECT_TRUE(encode_record(t, out));
  t.position = cat062::Position{45.0, -180.0};
  EXPECT_FALSE(encode_record(t, out));
  cat048::Record r;
  r.time_of_day_s = 86400.0;  // a day has no such second
  e = encode_record(r, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I048/140");
}

TEST(RoundTrip, Cat062ComposedTrackNumberExtent) {
  // I062/510 (FRN 26) is an FX chain of 3-octet parts; radreg skips it by that extent.
  const std::vector<std::uint8_t> b = {62, 0, 15, 0x81, 0x01, 0x01, 0x08, 25, 100, 0x12, 0x34, 0x57, 0x65, 0x43, 0x20};
  const DecodeResult r = decode(b);
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].items, (std::uint64_t{1} << 0) | (std::uint64_t{1} << 25));
  EXPECT_EQ(r.records[0].length, 12u);
}
