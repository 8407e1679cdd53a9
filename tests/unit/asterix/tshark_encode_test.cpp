// What radreg encodes, read back by Wireshark's ASTERIX dissector (tshark): hand-made records
// using every item of each UAP, random records of every category over their whole range,
// corrected CAT048 plots (I040 replaced, I161/I220/I240 set, every other item passed through),
// and passed-through CAT034/CAT002 messages. See tshark_util.hpp for what is compared.
#include <random>

#include "asterix/encoder.hpp"
#include "asterix/passthrough.hpp"
#include "random_records.hpp"
#include "tshark_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;
using namespace tshark;

namespace {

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

/// CAT001 plot record with every item of the plot UAP but RFS.
Bytes cat001_plot_all_items() {
  return raw_record({
      {1, {20, 130}},
      {2, {0x35, 0xD0}},  // SSR/PSR 3, SPI, and the extension: TST, DS1/DS2 2, ME
      {3, {0x02, 0xA4, 0xBF, 0xCA}},
      {4, {0x04, 0xB8}},
      {5, {0x3F, 0xFC}},  // FL -1 (two's complement)
      {6, {0x0D, 0x0E}},  // two 7-bit values
      {7, {0xBF, 0xCA}},
      {8, {0x82, 0x05}},
      {9, {0xF9}},  // negative Doppler speed
      {10, {0xB5}},
      {11, {0x0A, 0x5A}},
      {12, {0x85, 0x82, 0x0A, 0xC9}},
      {13, {0x0F, 0xFF}},
      {14, {0x03, 0x09, 0x22}},  // three warning codes
      {15, {0xA4}},
      {20, {2, 0x77}},
  });
}

/// CAT002 record with every item of the UAP but RFS.
Bytes cat002_all_items() {
  return raw_record({
      {1, {20, 130}},
      {2, {2}},
      {3, {0x40}},
      {4, {0x81, 0xC0, 0xD1}},
      {5, {0x02, 0x00}},
      {6, {0x03, 0x04}},
      {7, {0x08}},
      {8, {2, 0x08, 0x10, 0x90, 0x20}},
      {9, {0x01, 0x00, 0x20, 0x00, 0x10, 0x00, 0x20, 0x00}},
      {10, {0xFE, 0x05}},  // negative range error
      {11, {0x41, 0x02}},
      {13, {2, 0x33}},
  });
}

/// CAT062 record with every item of the 1.19 UAP, decoded or skipped (compound items with many
/// of their subfields, I080 with all six parts), but I062/510: Wireshark 4.0 cannot read it (a
/// one-part I510 is a malformed packet to it, a two-part one is read one octet short). Its extent
/// is checked in roundtrip_test.cpp.
Bytes cat062_all_items() {
  return raw_record({
      {1, {25, 100}},
      {3, {1}},
      {4, {0x59, 0xF8, 0xE1}},
      {5, {0x00, 0x81, 0x6F, 0x00, 0xFF, 0xD2, 0xC5, 0x81}},  // 45.5 N, 15.9 W
      {6, {0xFF, 0x19, 0x6B, 0x0F, 0x79, 0xA0}},
      {7, {0xFC, 0xBD, 0x00, 0x0F}},
      {8, {0xFC, 0x09}},
      {9, {0x62, 0xBD}},
      {10, {0x40, 0x10, 0xC2, 0x36, 0xD4, 0x18, 0x20}},
      {11, {0xFF, 0xFF, 0xB1, 0x12,                                 // I380 primary
            0x4C, 0xA7, 0xA8, 0x10, 0xC2, 0x36, 0xD4, 0x18, 0x20,  // ADR, ID
            0x40, 0x00, 0x01, 0x00, 0x01, 0xC2, 0x85, 0xDC, 0x85, 0xDC,  // MHG IAS TAS SAL FSS
            0x80, 1, 0x81, 0x0B, 0xB8, 0x2B, 0xB7, 0x3E, 0xFA, 0x65, 0xBA, 0x18, 0x00, 0x10, 0x00, 0x00, 0x64,  // TIS TID
            0x24, 0xF6, 0x12, 0x03, 1, 2, 3, 4, 5, 6, 7, 0xFF, 0xC0, 0x00, 0x40,  // COM SAB ACS BVR GVR
            0x01, 0x00, 0x80, 0x00, 0x07, 0xB9,  // RAN TAN GS
            1, 1, 2, 3, 4, 5, 6, 7, 8, 0x03, 0xF5}},  // MB BPS
      {12, {0x12, 0x69}},
      {13, {0xD9, 0x53, 0xAD, 0x4B, 0x6D, 0xA4}},  // I080, six parts
      {14, {0xFF, 0xE0, 0x10, 0x17, 0x0D, 0x0D, 0x01, 0x00, 0x04, 0x05, 0x06, 0x07, 0xFF}},  // all ten ages
      {15, {0x6E}},
      {16, {0x90, 0x0D, 0x0D}},
      {17, {0x05, 0xF0}},
      {18, {0x16, 0xCD}},
      {19, {0x86, 0x18}},
      {20, {0xFF, 0x00}},
      {21, {0xC1, 0x28, 25, 100, 'B', 'A', 'W', '8', '9', '1', ' ', 0x05, 0x78, 1, 0x08, 0x0C, 0x1E, 0x00}},
      {22, {0x51, 0x41, 0x28}},
      {23, {0x05}},
      {24, {0xFE, 0x80, 0, 1, 2, 3, 0x2B, 0xB7, 0x3E, 0xFA, 0x65, 0xBA, 0x00, 0x64, 0x01, 0x23, 0x05, 0x1F}},
      {25, {0x01, 0x23}},
      {27, {0x90, 0x00, 0x10, 0x00, 0x20, 0x05}},
      {28, {0xD4, 25, 12, 0x93, 0xBA, 0x88, 0xE8, 0x06, 0x18, 0xA0}},
      {34, {3, 0x01, 0x02}},
      {35, {2, 0x99}},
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
  for (const Bytes& b : {raw_block(1, {cat001_plot_all_items()}), raw_block(2, {cat002_all_items()}),
                         raw_block(62, {cat062_all_items(), cat062_all_items()})})
    multi.insert(multi.end(), b.begin(), b.end());
  dgs.push_back(multi);
  const DecodeResult r = decode(multi);
  ASSERT_TRUE(r.ok()) << r.errors[0].to_string();
  ASSERT_EQ(r.records.size(), 9u);
  EXPECT_EQ(r.records[0].items, (std::uint64_t{1} << 28) - 1);  // FRN 1-28
  EXPECT_EQ(r.records[2].items, ((std::uint64_t{1} << 42) - 1) | (std::uint64_t{3} << 47));
  EXPECT_EQ(r.records[3].items, (std::uint64_t{1} << 14) - 1);
  EXPECT_EQ(r.records[5].items, ((std::uint64_t{1} << 15) - 1) | (std::uint64_t{1} << 19));  // FRN 1-15, SP
  EXPECT_EQ(r.records[6].items, ((std::uint64_t{1} << 11) - 1) | (std::uint64_t{1} << 12));  // FRN 1-11, SP
  EXPECT_EQ(r.records[7].items, (((std::uint64_t{1} << 28) - 1) & ~(std::uint64_t{1} << 1) & ~(std::uint64_t{1} << 25)) |
                                    (std::uint64_t{3} << 33));
  for (const auto& d : r.records) EXPECT_EQ(d.out_of_limits, 0u) << int{d.category};
  const Stats st = validate_datagrams("synthetic-all-items", dgs);
  expect_agreement(st, 9);
  for (const char* e : {"001_020_DS1DS2", "001_100_QD4", "001_030_WE", "002_070_COUNTER", "002_090_RE", "062_080_IEC",
                        "062_290_MLT_VALUE", "062_380_GS_VALUE", "062_185_VX"})
    EXPECT_GT(st.elements.count(e), 0u) << e;
}

TEST(Tshark, SyntheticRandomEncodedRecords) {
  REQUIRE_TSHARK();
  // radreg-encoded random records with every decoded item over its full range (negative
  // values, all extensions): tshark must read the same values from the same bytes.
  // CAT001: plots only (tshark reads every CAT001 record with the plot UAP). Each record must
  // also decode back to exactly the value encoded, so tshark shows the values meant.
  RandomRecords rr(777, 0.85);
  std::vector<Bytes> dgs;
  std::size_t n = 0;
  for (int i = 0; i < 60; ++i) {
    Bytes d;
    const auto add = [&](auto records) {
      using R = typename decltype(records)::value_type;
      ASSERT_FALSE(encode_block(std::span<const R>(records), d));
      n += records.size();
    };
    std::vector<cat048::Record> r48;
    std::vector<cat021::Record> r21;
    std::vector<cat034::Record> r34;
    std::vector<cat001::Record> r01;
    std::vector<cat002::Record> r02;
    std::vector<cat062::Record> r62;
    for (int k = 0; k < 8; ++k) r48.push_back(rr.cat048());
    for (int k = 0; k < 8; ++k) r21.push_back(rr.cat021());
    for (int k = 0; k < 4; ++k) r34.push_back(rr.cat034());
    for (int k = 0; k < 6; ++k) r01.push_back(rr.cat001(false));
    for (int k = 0; k < 3; ++k) r02.push_back(rr.cat002());
    for (int k = 0; k < 6; ++k) r62.push_back(rr.cat062());
    add(r48);
    add(r21);
    add(r34);
    add(r01);
    add(r02);
    add(r62);
    // decode(encode(x)) == x, record by record, in the order encoded
    const DecodeResult back = decode(d);
    ASSERT_TRUE(back.ok()) << back.errors[0].to_string();
    ASSERT_EQ(back.records.size(), 35u);
    std::size_t k = 0;
    for (const auto& x : r48) EXPECT_TRUE(std::get<cat048::Record>(back.records[k++].value) == x);
    for (const auto& x : r21) EXPECT_TRUE(std::get<cat021::Record>(back.records[k++].value) == x);
    for (const auto& x : r34) EXPECT_TRUE(std::get<cat034::Record>(back.records[k++].value) == x);
    for (const auto& x : r01) EXPECT_TRUE(std::get<cat001::Record>(back.records[k++].value) == x);
    for (const auto& x : r02) EXPECT_TRUE(std::get<cat002::Record>(back.records[k++].value) == x);
    for (const auto& x : r62) EXPECT_TRUE(std::get<cat062::Record>(back.records[k++].value) == x);
    dgs.push_back(d);
  }
  EXPECT_EQ(n, 60u * 35u);
  const Stats st = validate_datagrams("synthetic-random", dgs);
  expect_agreement(st, 60 * 35);
  EXPECT_GT(st.elements.at("062_105_LAT").second, 100u);
  EXPECT_GT(st.elements.at("001_040_RHO").second, 100u);
}

namespace {

/// CAT048 records of real recordings, as received: their octets.
std::vector<Bytes> real_cat048_records(std::size_t max_per_file) {
  std::vector<Bytes> out;
  for (const char* name : {kPcap48, kGps79, kGps6s}) {
    std::size_t n = 0;
    for (const auto& dg : datagrams_of(name)) {
      const DecodeResult r = decode(dg);
      for (const auto& d : r.records) {
        if (d.category != 48 || n >= max_per_file) continue;
        const auto o = record_octets(dg, d);
        out.emplace_back(o.begin(), o.end());
        ++n;
      }
    }
  }
  return out;
}

/// tshark's reading of each record of `records`, one block per record, one datagram each.
std::vector<TsRecord> tshark_records(int category, const std::vector<Bytes>& records) {
  std::vector<Bytes> blocks;
  for (const auto& r : records) blocks.push_back(raw_block(category, {r}));
  const Pdml ts = read_datagrams_with_tshark("records", blocks);
  std::vector<TsRecord> out;
  for (const auto& [key, t] : ts.records) out.push_back(t);
  EXPECT_EQ(out.size(), records.size());
  return out;
}

std::string show_of(const TsRecord& t, const std::string& name) {
  const std::string* s = t.first(name);
  return s ? *s : "<absent>";
}

}  // namespace

TEST(TsharkEncode, CorrectedCat048PlotsCarryTheCorrectionAndEveryOtherItem) {
  REQUIRE_TSHARK();
  // Real CAT048 records (with items radreg does not decode: I250 BDS registers, I210, I030,
  // I080, I100, ...) re-emitted as registered plots: I040 replaced, I161 set, I220 and I240 set
  // on some. tshark must read the corrected values, and exactly the original values in every
  // other item.
  const std::vector<Bytes> originals = real_cat048_records(150);
  ASSERT_GT(originals.size(), 400u);
  std::vector<Bytes> corrected;
  std::vector<cat048::PlotCorrection> corrections;
  for (std::size_t k = 0; k < originals.size(); ++k) {
    const DecodeResult r = decode(raw_block(48, {originals[k]}));
    ASSERT_TRUE(r.ok());
    const auto& in = std::get<cat048::Record>(r.records[0].value);
    cat048::PlotCorrection c;
    const double rho = in.polar ? in.polar->rho_nm : 100.0;
    c.polar = PolarPosition{rho < 250.0 ? rho + 0.75 : rho - 0.75, std::fmod((in.polar ? in.polar->theta_deg : 0.0) + 359.5, 360.0)};
    c.track_number = static_cast<std::uint16_t>(4095 - k % 4096);
    if (k % 3 == 0) c.aircraft_address = 0x3C0000u + static_cast<Icao24>(k);
    if (k % 4 == 0) c.aircraft_id = "RADREG" + std::to_string(k % 100);
    Bytes out;
    ASSERT_FALSE(encode_corrected_plot(originals[k], c, out));
    corrected.push_back(out);
    corrections.push_back(c);
  }
  const std::vector<TsRecord> before = tshark_records(48, originals);
  const std::vector<TsRecord> after = tshark_records(48, corrected);
  ASSERT_EQ(before.size(), originals.size());
  ASSERT_EQ(after.size(), originals.size());
  const std::set<std::string> replaced = {"048_040", "048_161", "048_220", "048_240"};
  std::size_t other_fields = 0, mismatches = 0;
  auto fail = [&](const std::string& m) {
    if (++mismatches <= 20) ADD_FAILURE() << m;
  };
  for (std::size_t k = 0; k < originals.size(); ++k) {
    const TsRecord& b = before[k];
    const TsRecord& a = after[k];
    const auto& c = corrections[k];
    const std::string where = "record " + std::to_string(k);
    // the correction, as tshark reads it (within half an LSB of what was asked)
    if (std::abs(std::strtod(show_of(a, "048_040_RHO").c_str(), nullptr) - c.polar.rho_nm) > 0.5 / 256 ||
        std::abs(std::strtod(show_of(a, "048_040_THETA").c_str(), nullptr) - c.polar.theta_deg) > 0.5 * 360 / 65536)
      fail(where + ": I040 " + show_of(a, "048_040_RHO") + " / " + show_of(a, "048_040_THETA"));
    if (std::strtoul(show_of(a, "048_161_TRN").c_str(), nullptr, 0) != *c.track_number)
      fail(where + ": I161 " + show_of(a, "048_161_TRN"));
    if (c.aircraft_address && std::strtoul(show_of(a, "048_220_VALUE").c_str(), nullptr, 0) != *c.aircraft_address)
      fail(where + ": I220 " + show_of(a, "048_220_VALUE"));
    if (!c.aircraft_address && show_of(a, "048_220_VALUE") != show_of(b, "048_220_VALUE"))
      fail(where + ": I220 changed without a correction");
    if (c.aircraft_id && rtrim(show_of(a, "048_240_VALUE")) != *c.aircraft_id)
      fail(where + ": I240 '" + show_of(a, "048_240_VALUE") + "'");
    // every other item: present in both or neither, with the same fields
    std::set<std::string> items_b, items_a;
    for (const auto& i : b.items) if (!replaced.count(i)) items_b.insert(i);
    for (const auto& i : a.items) if (!replaced.count(i)) items_a.insert(i);
    if (items_a != items_b) fail(where + ": the other items differ");
    for (const auto& [name, shows] : b.fields) {
      if (replaced.count(name.substr(0, 7))) continue;
      ++other_fields;
      const auto it = a.fields.find(name);
      if (it == a.fields.end() || it->second != shows) fail(where + ": " + name + " changed");
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(other_fields, 10000u);
  std::cout << "[ tshark   ] corrected CAT048 plots: " << originals.size() << " records, " << other_fields
            << " fields of the other items identical in tshark\n";
  // and radreg reads its own output back as corrected (decoded values, tshark-agreed)
  std::vector<Bytes> dgs;
  for (const auto& r : corrected) dgs.push_back(raw_block(48, {r}));
  expect_agreement(validate_datagrams("corrected-cat048", dgs), originals.size());
}

TEST(TsharkEncode, PassedThroughCat034AndCat002MessagesAreTheOriginals) {
  REQUIRE_TSHARK();
  // North markers and sector crossings re-emitted with an empty replacement: the same octets,
  // hence the same tshark reading; with the time of day replaced, only I030 changes.
  std::vector<Bytes> originals, retimed;
  std::vector<int> cats;
  for (const char* name : {kGps79, kGpsCat001, kAst001}) {
    for (const auto& dg : datagrams_of(name)) {
      const DecodeResult r = decode(dg);
      for (const auto& d : r.records) {
        if (d.category != 34 && d.category != 2) continue;
        if (std::count(cats.begin(), cats.end(), d.category) >= 150) continue;
        const auto o = record_octets(dg, d);
        Bytes same, moved;
        if (d.category == 34) {
          ASSERT_FALSE(reemit(o, cat034::Record{}, same));
          cat034::Record t;
          t.time_of_day_s = 43200.5;
          ASSERT_FALSE(reemit(o, t, moved));
        } else {
          ASSERT_FALSE(reemit(o, cat002::Record{}, same));
          cat002::Record t;
          t.time_of_day_s = 43200.5;
          ASSERT_FALSE(reemit(o, t, moved));
        }
        EXPECT_EQ(same, Bytes(o.begin(), o.end()));
        originals.push_back(same);
        retimed.push_back(moved);
        cats.push_back(d.category);
      }
    }
  }
  EXPECT_EQ(std::count(cats.begin(), cats.end(), 34), 150);
  EXPECT_EQ(std::count(cats.begin(), cats.end(), 2), 137);  // 136 north markers, 1 sector crossing
  std::size_t checked = 0;
  for (int cat : {34, 2}) {
    std::vector<Bytes> o, m;
    for (std::size_t i = 0; i < originals.size(); ++i)
      if (cats[i] == cat) {
        o.push_back(originals[i]);
        m.push_back(retimed[i]);
      }
    ASSERT_FALSE(o.empty()) << cat;
    const auto b = tshark_records(cat, o);
    const auto a = tshark_records(cat, m);
    const std::string tod = cat == 34 ? "034_030_VALUE" : "002_030_VALUE";
    for (std::size_t i = 0; i < o.size() && i < b.size() && i < a.size(); ++i) {
      EXPECT_EQ(show_of(a[i], tod), "43200.5");
      for (const auto& [name, shows] : b[i].fields) {
        if (name.rfind(tod.substr(0, 7), 0) == 0) continue;
        EXPECT_EQ(a[i].fields.at(name), shows) << name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500u);
}
