// Validation against Wireshark's ASTERIX dissector (tshark) of every bundled recording, record
// by record (see tshark_util.hpp for what is compared and the dissector's known limitations).
// .gps/.ast recordings are first wrapped into a temporary pcap (one UDP datagram per data block)
// with asterix::write_pcap. What radreg encodes is checked in tshark_encode_test.cpp.
#include "tshark_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;
using namespace tshark;

namespace tshark {

const Getters<cat048::Record>& fields048() {
  using R = cat048::Record;
  static const Getters<R> f = {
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

const Getters<cat021::Record>& fields021() {
  using R = cat021::Record;
  static const Getters<R> f = {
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

const Getters<cat034::Record>& fields034() {
  using R = cat034::Record;
  static const Getters<R> f = {
      {"034_010_SAC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sac); }); }},
      {"034_010_SIC", [](const R& r) { return opt(r.data_source, [](auto& v) { return num(v.sic); }); }},
      {"034_000_VALUE", [](const R& r) { return opt(r.message_type, [](auto& v) { return num(v); }); }},
      {"034_030_VALUE", [](const R& r) { return opt(r.time_of_day_s, [](auto& v) { return num(v); }); }},
      {"034_020_VALUE", [](const R& r) { return opt(r.sector_azimuth_deg, [](auto& v) { return num(v); }); }},
      {"034_041_VALUE", [](const R& r) { return opt(r.antenna_period_s, [](auto& v) { return num(v); }); }},
  };
  return f;
}

}  // namespace tshark

TEST(Tshark, Spain79MinGps) {
  REQUIRE_TSHARK();
  expect_agreement(validate_blocks(kGps79), 1830 + 951);
}

TEST(Tshark, Spain6sMultiRadarGps) {
  REQUIRE_TSHARK();
  // CAT048 and CAT034 of five radars, and CAT001/CAT002 of others: 770 CAT048, 5 CAT034, 1240
  // CAT001 plots, 66 CAT002. The 294 CAT001 tracks are in blocks tshark reads with the plot
  // UAP: those blocks are not compared (CroatiaCat001TracksAreReadWithThePlotUap below).
  const Stats st = validate_blocks(kGps6s);
  expect_agreement(st, 770 + 5);
  EXPECT_EQ(st.cat001_track_records, 294u);
  EXPECT_GT(st.elements.count("001_040_RHO"), 0u);
  EXPECT_GT(st.elements.count("002_000_VALUE"), 0u);
}

TEST(Tshark, CroatiaCat021Ast) {
  REQUIRE_TSHARK();
  expect_agreement(validate_blocks(kAst21), 2);
}

TEST(Tshark, CroatiaCat034Cat048Pcap) {
  REQUIRE_TSHARK();
  expect_agreement(validate_pcap(kPcap48), 128 + 34);
}

TEST(Tshark, SpainCat001Cat002Slice) {
  REQUIRE_TSHARK();
  const Stats st = validate_blocks(kGpsCat001);
  expect_agreement(st, 5255 + 136);
  EXPECT_EQ(st.records, 5255u + 136u);
  EXPECT_EQ(st.elements.at("001_141_VALUE").first, 5255u);
}

TEST(Tshark, SpainCat001Cat002FullRecording) {
  if (!shared_available(kShared48min)) GTEST_SKIP() << shared_path(kShared48min) << " not present";
  REQUIRE_TSHARK();
  // Every record of the 48-minute recording: 30651 CAT001 plots in 27929 blocks, 716 CAT002.
  const Stats st = validate_blocks(shared_path(kShared48min));
  expect_agreement(st, 30651 + 716);
  EXPECT_EQ(st.records, 30651u + 716u);
  EXPECT_EQ(st.elements.at("001_040_RHO").first, 30651u);
  EXPECT_EQ(st.elements.at("002_030_VALUE").first, 716u);
}

TEST(Tshark, CroatiaCat062Cat065Pcap) {
  REQUIRE_TSHARK();
  const Stats st = validate_pcap(kPcap62Cat065);
  expect_agreement(st, 2);
  EXPECT_EQ(st.records, 2u);
  for (const char* e : {"062_105_LAT", "062_185_VX", "062_380_ADR_VALUE", "062_380_ID_VALUE", "062_080_ADS",
                        "062_290_MDS_VALUE", "062_136_VALUE", "062_130_VALUE", "062_135_CTB"})
    EXPECT_EQ(st.elements.at(e).first, 2u) << e;
}

TEST(Tshark, CroatiaCat062PcapThatIsNotEdition1) {
  REQUIRE_TSHARK();
  // Not CAT062 edition 1.x (recordings_test.cpp): read with the same 1.19 UAP, radreg and tshark
  // must still agree on every record radreg decodes (and on its out-of-limits values), and every
  // record tshark shows but radreg does not must lie in a block radreg reports an error for.
  const Stats st = validate_pcap(kPcap62, /*decode_ok=*/false);
  EXPECT_EQ(st.records, 48u);
  EXPECT_EQ(st.records_matched, st.records);
  EXPECT_EQ(st.decode_errors, 87u);
  // The only disagreements allowed: tshark records where radreg stopped at an error.
  const auto file = read_file(data_path(kPcap62));
  const PcapCapture cap = parse_pcap(file);
  int status = 0;
  const Pdml ts = read_with_tshark(data_path(kPcap62), "20402", &status);
  ASSERT_EQ(status, 0);
  std::size_t ts62 = 0, past_an_error = 0, empty_fspec = 0;
  for (const auto& [key, t] : ts.records) {
    ts62 += t.category == 62;
    const auto& d = cap.datagrams[key.first];
    const DecodeResult r = decode(d.payload);
    const std::size_t pos = key.second - d.payload_offset_in_frame;
    if (std::any_of(r.records.begin(), r.records.end(), [&](const auto& x) { return x.offset == pos; })) continue;
    // Not decoded by radreg: its block must be one radreg stopped in, at or before this record.
    const auto block = std::find_if(r.blocks.begin(), r.blocks.end(),
                                    [&](const BlockInfo& b) { return pos >= b.offset && pos < b.offset + b.length; });
    ASSERT_NE(block, r.blocks.end()) << "frame " << key.first + 1;
    EXPECT_FALSE(block->complete) << "frame " << key.first + 1 << " record at " << pos;
    std::size_t stop = block->offset + 3;
    for (const auto& x : r.records)
      if (x.offset >= block->offset && x.offset < block->offset + block->length) stop = std::max(stop, x.offset + x.length);
    EXPECT_GE(pos, stop) << "frame " << key.first + 1;
    ++past_an_error;
    empty_fspec += t.items.empty();
  }
  std::cout << "[ tshark   ] " << kPcap62 << ": tshark shows " << ts62 << " CAT062 records in " << cap.datagrams.size()
            << " frames (" << ts.malformed_frames.size() << " malformed); radreg decodes " << st.records
            << " of them identically and reports " << st.decode_errors << " errors; " << past_an_error
            << " tshark records lie past a radreg error (" << empty_fspec << " of them an empty FSPEC)\n";
  EXPECT_EQ(past_an_error + st.records, ts62);
  EXPECT_EQ(st.tshark_only, past_an_error);
  EXPECT_EQ(st.mismatches, 0u);
}

TEST(Tshark, CroatiaCat001TracksAreReadWithThePlotUap) {
  REQUIRE_TSHARK();
  // The reason CAT001 track blocks are not compared: Wireshark 4.0 does not switch to the track
  // UAP when I001/020 TYP = 1. Its first track (FSPEC F7 C6: FRN 1-4, 6-9, 13, 14) comes out with
  // plot items (I040 at FRN 3, where the track UAP has I161). If a newer Wireshark reads it with
  // the track UAP, this test fails: compare the tracks then.
  const auto blocks = datagrams_of(kAst001);
  ASSERT_FALSE(blocks.empty());
  const Pdml ts = read_datagrams_with_tshark("cat001_tracks", {blocks[0]});
  ASSERT_FALSE(ts.records.empty());
  const TsRecord& first = ts.records.begin()->second;
  ASSERT_TRUE(first.first("001_020_TYP"));
  EXPECT_EQ(*first.first("001_020_TYP"), "1");
  EXPECT_FALSE(first.items.count("001_161")) << "tshark now reads CAT001 tracks with the track UAP";
  EXPECT_TRUE(first.items.count("001_040"));
  const DecodeResult r = decode(blocks[0]);
  ASSERT_FALSE(r.records.empty());
  EXPECT_EQ(r.records[0].uap_variation, 1);
  EXPECT_TRUE(std::get<cat001::Record>(r.records[0].value).track_plot_number.has_value());
}
