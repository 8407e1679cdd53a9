// Malformed input is rejected with a reason naming the item and the byte offset; the decoder
// never reads outside its input (every buffer here is an exact-size heap copy, so ASan/valgrind
// catch any overread), never throws and never aborts.
#include <gtest/gtest.h>

#include <random>

#include "asterix/encoder.hpp"
#include "asterix/passthrough.hpp"
#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

using Bytes = std::vector<std::uint8_t>;

DecodeResult dec(const Bytes& b) { return decode(b); }

void expect_error(const Bytes& b, std::size_t offset, int category, const std::string& item,
                  const std::string& words) {
  const DecodeResult r = dec(b);
  ASSERT_EQ(r.errors.size(), 1u) << "input of " << b.size() << " octets";
  const DecodeError& e = r.errors[0];
  EXPECT_EQ(e.offset, offset) << e.to_string();
  EXPECT_EQ(e.category, category) << e.to_string();
  EXPECT_EQ(e.item, item) << e.to_string();
  EXPECT_NE(e.message.find(words), std::string::npos) << e.to_string();
  const std::string s = e.to_string();
  EXPECT_NE(s.find(item), std::string::npos) << s;
  EXPECT_NE(s.find("byte " + std::to_string(offset)), std::string::npos) << s;
}

/// FSPEC for the given FRNs (ascending).
Bytes fspec(std::initializer_list<int> frns) {
  int top = 0;
  for (int f : frns) top = std::max(top, f);
  Bytes o(static_cast<std::size_t>((top + 6) / 7), 0);
  for (int f : frns) o[static_cast<std::size_t>((f - 1) / 7)] |= static_cast<std::uint8_t>(0x80 >> ((f - 1) % 7));
  for (std::size_t i = 0; i + 1 < o.size(); ++i) o[i] |= 1;
  return o;
}

Bytes block(int cat, const Bytes& body) {
  Bytes b = {static_cast<std::uint8_t>(cat), static_cast<std::uint8_t>((body.size() + 3) >> 8),
             static_cast<std::uint8_t>(body.size() + 3)};
  b.insert(b.end(), body.begin(), body.end());
  return b;
}

Bytes cat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(Malformed, EmptyBufferIsNoBlocksNoError) {
  const DecodeResult r = dec({});
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.blocks.empty());
  EXPECT_TRUE(r.records.empty());
}

TEST(Malformed, BlockHeaderTooShort) {
  expect_error({48}, 0, 48, "block header", "only 1 octets left");
  expect_error({48, 0}, 0, 48, "block header", "only 2 octets left");
}

TEST(Malformed, ZeroAndTooSmallLen) {
  expect_error({48, 0, 0}, 1, 48, "LEN", "LEN 0 is smaller");
  expect_error({48, 0, 2, 0xFF}, 1, 48, "LEN", "LEN 2 is smaller");
}

TEST(Malformed, LenPastEndOfBuffer) {
  expect_error({48, 0, 10, 0x80, 1, 2}, 1, 48, "LEN", "runs past the end of the buffer");
}

TEST(Malformed, LenMismatchAfterAGoodBlock) {
  // A good block, then a block whose LEN is larger than what is left: the first is kept.
  const Bytes good = block(48, cat(fspec({1}), {25, 11}));
  const Bytes b = cat(good, {34, 0, 9, 0xC0, 1, 2, 1});
  const DecodeResult r = dec(b);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].item, "LEN");
  EXPECT_EQ(r.errors[0].offset, good.size() + 1);
  EXPECT_EQ(r.errors[0].category, 34);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(std::get<cat048::Record>(r.records[0].value).data_source, (DataSourceId{25, 11}));
}

TEST(Malformed, EmptyBlockIsValid) {
  const DecodeResult r = dec({48, 0, 3});
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].records, 0u);
  EXPECT_TRUE(r.blocks[0].complete);
}

TEST(Malformed, FspecRunsPastEndOfBlock) {
  // FX set on the last octet of the block; the byte after the block (next block's CAT) must not
  // be read as FSPEC.
  const Bytes b = cat(block(48, {0xFF, 0xFF}), block(34, cat(fspec({1}), {1, 2})));
  const DecodeResult r = dec(b);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].item, "FSPEC");
  EXPECT_EQ(r.errors[0].offset, 5u);
  EXPECT_NE(r.errors[0].message.find("past the end of the block"), std::string::npos);
  // The next block is still decoded.
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].category, 34);
  EXPECT_FALSE(r.blocks[0].complete);
  EXPECT_TRUE(r.blocks[1].complete);
}

TEST(Malformed, FspecLongerThanUap) {
  expect_error(block(48, {0x01, 0x01, 0x01, 0x01, 0x00}), 7, 48, "FSPEC", "longer than the UAP");
  expect_error(block(34, {0x81, 0x01, 0x00, 1, 2}), 5, 34, "FSPEC", "longer than the UAP");
}

TEST(Malformed, FspecAnnouncesSpareFrn) {
  // CAT021 FRN 43-47 are spare.
  const Bytes b = block(21, cat(fspec({1, 44}), {0, 1}));
  expect_error(b, 3, 21, "FSPEC", "FRN 44");
}

TEST(Malformed, EmptyFspec) { expect_error(block(48, {0x00}), 3, 48, "FSPEC", "empty FSPEC"); }

TEST(Malformed, FixedItemTruncated) {
  // I048/040 needs 4 octets, only 3 left in the block.
  const Bytes b = block(48, cat(fspec({1, 4}), {25, 11, 0xC5, 0xAF, 0xF1}));
  expect_error(b, 6, 48, "I048/040", "only 3 left");
}

TEST(Malformed, ExtendedItemFxRunsPastEnd) {
  const Bytes b = block(48, cat(fspec({3}), {0xA1, 0x01}));
  expect_error(b, 4, 48, "I048/020", "FX chain");
}

TEST(Malformed, RepetitionCountPastEnd) {
  // I048/250 (FRN 10): REP = 5 but only one 8-octet BDS register follows.
  Bytes body = fspec({1, 10});
  body.insert(body.end(), {25, 11, 5, 1, 2, 3, 4, 5, 6, 7, 8});
  expect_error(block(48, body), 7, 48, "I048/250", "repetition factor 5");
  // Same for CAT034 I070 (FRN 8, 2 octets per repetition).
  Bytes b34 = fspec({8});
  b34.insert(b34.end(), {3, 0, 1, 0, 2});
  expect_error(block(34, b34), 5, 34, "I034/070", "repetition factor 3");
}

TEST(Malformed, ExplicitLengthZeroOrPastEnd) {
  // CAT048 SP (FRN 27): length octet 0.
  Bytes b = fspec({27});
  b.push_back(0);
  expect_error(block(48, b), 7, 48, "I048/SP", "length octet is 0");
  // CAT021 RE (FRN 48): length 9 but 3 octets left.
  Bytes r = fspec({48});
  r.insert(r.end(), {9, 1, 2});
  expect_error(block(21, r), 10, 21, "I021/RE", "explicit length 9");
}

TEST(Malformed, CompoundUndefinedSubfieldOrTruncated) {
  // I048/120 primary with a spare bit (bit 6) set.
  Bytes b = fspec({20});
  b.insert(b.end(), {0x20, 0, 0});
  expect_error(block(48, b), 6, 48, "I048/120", "undefined subfield #3");
  // I048/130 announcing 3 subfields with 2 octets left.
  Bytes c = fspec({7});
  c.insert(c.end(), {0xE0, 1, 2});
  expect_error(block(48, c), 7, 48, "I048/130", "subfield #3");
  // I034/050 announcing MDS (2 octets) with 1 left.
  Bytes d = fspec({6});
  d.insert(d.end(), {0x84, 1, 2});
  expect_error(block(34, d), 6, 34, "I034/050", "subfield #6");
  // CAT021 I295 primary FX chain runs past the end.
  Bytes e = fspec({42});
  e.insert(e.end(), {0x01, 0x01, 0x01});
  expect_error(block(21, e), 9, 21, "I021/295", "primary subfield FX chain");
}

TEST(Malformed, ErrorInSecondRecordKeepsFirst) {
  Bytes body = cat(fspec({1}), {25, 11});
  body = cat(body, cat(fspec({1, 4}), {25, 12, 0xC5}));  // second record truncated
  const DecodeResult r = dec(block(48, body));
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].item, "I048/040");
  EXPECT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.blocks[0].records, 1u);
  EXPECT_FALSE(r.blocks[0].complete);
}

TEST(Malformed, EveryTruncationOfEveryRealDatagram) {
  // Cut each real datagram at every length (as an exact-size copy): the decoder must report an
  // error for every cut that is not at a block boundary. Then also patch LEN to the cut so the
  // header is consistent and the records themselves are truncated.
  std::size_t cuts = 0, rejected = 0, len_patched = 0, len_patched_rejected = 0;
  for (const char* name : {kGps79, kGps6s, kPcap48, kPcap62Cat065, kAst21, kGpsCat001, kAst001}) {
    std::size_t n = 0;
    for (const auto& dg : datagrams_of(name)) {
      if (++n > 400) break;  // plenty; keeps the test fast
      const DecodeResult full = dec(dg);
      ASSERT_TRUE(full.ok());
      std::vector<std::size_t> ends;  // block boundaries
      for (const auto& b : full.blocks) ends.push_back(b.offset + b.length);
      for (std::size_t L = 1; L < dg.size(); ++L) {
        const Bytes cut(dg.begin(), dg.begin() + static_cast<long>(L));
        const DecodeResult r = dec(cut);
        ++cuts;
        const bool boundary = std::find(ends.begin(), ends.end(), L) != ends.end();
        if (boundary) {
          EXPECT_TRUE(r.ok());
        } else {
          EXPECT_FALSE(r.ok()) << name << " cut at " << L;
          rejected += !r.ok();
        }
        for (const auto& d : r.records) EXPECT_LE(d.offset + d.length, L);
        // LEN patched to the cut (single-block datagrams only; L >= 3).
        if (full.blocks.size() == 1 && L >= 3 && is_supported_category(dg[0])) {
          Bytes p = cut;
          p[1] = static_cast<std::uint8_t>(L >> 8);
          p[2] = static_cast<std::uint8_t>(L);
          const DecodeResult q = dec(p);
          ++len_patched;
          // Accepted only if the cut falls exactly on a record boundary.
          bool record_boundary = L == 3;
          for (const auto& d : full.records) record_boundary |= d.offset + d.length == L;
          EXPECT_EQ(q.ok(), record_boundary) << name << " LEN patched to " << L;
          len_patched_rejected += !q.ok();
          for (const auto& e : q.errors) {
            EXPECT_FALSE(e.item.empty());
            EXPECT_LE(e.offset, L);
          }
        }
      }
    }
  }
  EXPECT_GT(rejected, 10000u);
  EXPECT_GT(len_patched_rejected, 10000u);
  std::cout << "[ truncate ] " << cuts << " cuts (" << rejected << " rejected), " << len_patched
            << " LEN-patched cuts (" << len_patched_rejected << " rejected)\n";
}

TEST(Malformed, RandomCorruptionNeverCrashes) {
  // Flip, insert and delete random octets of real datagrams; whatever comes out must be
  // self-consistent.
  std::mt19937 rng(42);
  std::vector<Bytes> seeds;
  for (const char* name : {kGps79, kGps6s, kPcap48, kAst21, kPcap62, kPcap62Cat065, kGpsCat001, kAst001})
    for (const auto& dg : datagrams_of(name)) seeds.push_back(dg);
  std::size_t runs = 0, with_errors = 0, records = 0;
  for (int i = 0; i < 30000; ++i) {
    Bytes b = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !b.empty(); ++k) {
      const std::size_t at = rng() % b.size();
      switch (rng() % 3) {
        case 0: b[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng())); break;
        case 2: b.erase(b.begin() + static_cast<long>(at)); break;
      }
    }
    const DecodeResult r = dec(b);
    ++runs;
    with_errors += !r.ok();
    records += r.records.size();
    for (const auto& e : r.errors) {
      EXPECT_LE(e.offset, b.size());
      EXPECT_FALSE(e.item.empty());
      EXPECT_FALSE(e.message.empty());
    }
    for (const auto& d : r.records) {
      EXPECT_LE(d.offset + d.length, b.size());
      EXPECT_TRUE(is_supported_category(d.category));
    }
    for (const auto& bl : r.blocks) EXPECT_LE(bl.offset + bl.length, b.size());
  }
  EXPECT_GT(with_errors, runs / 10);
  EXPECT_GT(records, runs / 10);  // most edits break LEN, but many records still decode
}

TEST(Malformed, Cat001RecordWithoutDescriptorHasNoUap) {
  // FRN 1 (I010) and FRN 3: the item at FRN 3 is I040 in the plot UAP and I161 in the track
  // UAP; without I020 the record cannot be read.
  expect_error(block(1, cat(fspec({1, 3}), {20, 130, 1, 2, 3, 4})), 3, 1, "I001/020", "plot or track");
  // Only the items common to both UAPs: decodable (as the plot UAP names them).
  const DecodeResult r = dec(block(1, cat(fspec({1}), {20, 130})));
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(std::get<cat001::Record>(r.records[0].value).data_source, (DataSourceId{20, 130}));
}

TEST(Malformed, Cat001FspecAnnouncesAnFrnOfTheOtherUap) {
  // FRN 22 (I150) exists only in the track UAP: a plot announcing it is malformed.
  const Bytes plot = cat(fspec({2, 22}), {0x00, 0x80});
  expect_error(block(1, plot), 3, 1, "FSPEC", "FRN 22");
  const Bytes track = cat(fspec({2, 22}), {0x80, 0x80});
  const DecodeResult r = dec(block(1, track));
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  EXPECT_EQ(r.records[0].uap_variation, 1);
  EXPECT_TRUE(std::get<cat001::Record>(r.records[0].value).x_pulse->mode_3a);
}

TEST(Malformed, RandomFieldSequencingExtent) {
  // CAT002 RFS (FRN 14): 2 fields, I002/000 (FRN 2, 1 octet) and I002/030 (FRN 4, 3 octets);
  // the items inside are skipped, the record after it is read.
  const Bytes rfs = cat(fspec({1, 14}), {20, 130, 2, 2, 0x01, 4, 0x01, 0x02, 0x03});
  const Bytes next = cat(fspec({2}), {0x02});
  const DecodeResult r = dec(block(2, cat(rfs, next)));
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[0].length, rfs.size());
  EXPECT_EQ(std::get<cat002::Record>(r.records[1].value).message_type, 2);
  // A field past the end, an FRN that is not in the UAP, and RFS inside RFS are rejected.
  expect_error(block(2, cat(fspec({14}), {2, 2, 0x01})), 8, 2, "I002/RFS", "field 2");
  expect_error(block(2, cat(fspec({14}), {1, 12, 0x01})), 6, 2, "I002/RFS", "FRN 12");
  expect_error(block(2, cat(fspec({14}), {1, 14, 0x00})), 6, 2, "I002/RFS", "FRN 14");
  expect_error(block(2, cat(fspec({14}), {1, 4, 0x01})), 7, 2, "I002/RFS", "I002/030");
}

TEST(Malformed, ValuesOutsideTheLimitsAreFlaggedNotDropped) {
  // I048/140 time of day 86400 s (raw 0xA8C000) is beyond the day; I062/105 latitude 91 deg.
  const DecodeResult r = dec(block(48, cat(fspec({1, 2}), {20, 4, 0xA8, 0xC0, 0x00})));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].out_of_limits, std::uint64_t{1} << 1);  // FRN 2
  EXPECT_EQ(std::get<cat048::Record>(r.records[0].value).time_of_day_s, 86400.0);
  std::vector<std::uint8_t> out;
  const auto e = encode_record(std::get<cat048::Record>(r.records[0].value), out);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->item, "I048/140");
  EXPECT_NE(e->message.find("86400"), std::string::npos) << e->message;
  const std::uint32_t lat = static_cast<std::uint32_t>(91.0 * 33554432 / 180);
  const Bytes pos = {static_cast<std::uint8_t>(lat >> 24), static_cast<std::uint8_t>(lat >> 16),
                     static_cast<std::uint8_t>(lat >> 8), static_cast<std::uint8_t>(lat), 0, 0, 0, 0};
  const DecodeResult r62 = dec(block(62, cat(fspec({5}), pos)));
  ASSERT_TRUE(r62.ok());
  EXPECT_EQ(r62.records[0].out_of_limits, std::uint64_t{1} << 4);  // FRN 5
  EXPECT_NEAR(std::get<cat062::Record>(r62.records[0].value).position->lat_deg, 91.0, 1e-5);
}

TEST(Malformed, FuzzerRegressions) {
  // A CAT001 record of only I010 decodes (with the plot UAP) and re-encodes the same way.
  const DecodeResult r = dec(block(1, cat(fspec({1}), {20, 130})));
  ASSERT_TRUE(r.ok());
  Bytes out;
  ASSERT_FALSE(encode_record(std::get<cat001::Record>(r.records[0].value), out));
  EXPECT_EQ(out, cat(fspec({1}), {20, 130}));
  // A record whose FSPEC is longer than it needs (trailing octets with no item): passed through
  // as received, FSPEC included; re-encoded with the minimal FSPEC.
  const Bytes loose = {0xC1, 0x01, 0x00, 25, 11, 0x35, 0x6D, 0x4D};  // FRN 1, 2 in three octets
  const DecodeResult q = dec(block(48, loose));
  ASSERT_TRUE(q.ok()) << q.errors[0].to_string();
  out.clear();
  ASSERT_FALSE(reemit(loose, cat048::Record{}, out));
  EXPECT_EQ(out, loose);
  out.clear();
  ASSERT_FALSE(encode_record(std::get<cat048::Record>(q.records[0].value), out));
  EXPECT_EQ(out, (Bytes{0xC0, 25, 11, 0x35, 0x6D, 0x4D}));
}
