// Recording containers (.pcap both byte orders, .gps, .ast) and time-of-day resolution.
#include <gtest/gtest.h>

#include <cmath>

#include "asterix/time_of_day.hpp"
#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

using Bytes = std::vector<std::uint8_t>;

UdpDatagram dg(Time t, std::uint16_t port, const Bytes& payload) {
  UdpDatagram d;
  d.time = t;
  d.src_ip = 0xC0A80001;  // 192.168.0.1
  d.dst_ip = 0xE9020304;  // 233.2.3.4
  d.src_port = 4000;
  d.dst_port = port;
  d.payload = payload;
  return d;
}

void put_u32(Bytes& b, std::uint32_t v, bool big) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(big ? v >> (24 - 8 * i) : v >> (8 * i)));
}

/// Global header + frames given as raw link-layer bytes (Ethernet unless link_type says).
Bytes raw_pcap(const std::vector<Bytes>& frames, bool big, std::uint32_t magic = 0xa1b2c3d4,
               std::uint32_t link_type = 1) {
  Bytes b;
  put_u32(b, magic, big);
  b.insert(b.end(), big ? std::initializer_list<std::uint8_t>{0, 2, 0, 4}
                        : std::initializer_list<std::uint8_t>{2, 0, 4, 0});
  put_u32(b, 0, big);
  put_u32(b, 0, big);
  put_u32(b, 65535, big);
  put_u32(b, link_type, big);
  std::uint32_t t = 1000;
  for (const auto& f : frames) {
    put_u32(b, t++, big);
    put_u32(b, 250, big);
    put_u32(b, static_cast<std::uint32_t>(f.size()), big);
    put_u32(b, static_cast<std::uint32_t>(f.size()), big);
    b.insert(b.end(), f.begin(), f.end());
  }
  return b;
}

Bytes ipv4_udp(const Bytes& payload, std::uint8_t proto = 17, std::uint16_t frag = 0x4000) {
  const std::size_t total = 20 + 8 + payload.size();
  Bytes ip = {0x45, 0, static_cast<std::uint8_t>(total >> 8), static_cast<std::uint8_t>(total),
              0, 0, static_cast<std::uint8_t>(frag >> 8), static_cast<std::uint8_t>(frag), 64, proto,
              0, 0, 10, 0, 0, 1, 10, 0, 0, 2,
              0x1F, 0x90, 0x21, 0x98, static_cast<std::uint8_t>((8 + payload.size()) >> 8),
              static_cast<std::uint8_t>(8 + payload.size()), 0, 0};
  ip.insert(ip.end(), payload.begin(), payload.end());
  return ip;
}

Bytes ether(std::uint16_t type, const Bytes& l3, bool vlan = false) {
  Bytes e(12, 0x11);
  if (vlan) e.insert(e.end(), {0x81, 0x00, 0x00, 0x64});
  e.push_back(static_cast<std::uint8_t>(type >> 8));
  e.push_back(static_cast<std::uint8_t>(type));
  e.insert(e.end(), l3.begin(), l3.end());
  return e;
}

}  // namespace

TEST(Pcap, WriteParseRoundTripBothByteOrders) {
  const Bytes p1 = {48, 0, 3}, p2 = {34, 0, 4, 0x80}, p3;
  const std::vector<UdpDatagram> in = {dg(1462433756.508929, 21131, p1), dg(1462433757.999999, 22131, p2),
                                       dg(1462433758.0000004, 8600, p3)};
  for (bool big : {false, true}) {
    Bytes file;
    ASSERT_FALSE(write_pcap(in, file, big));
    const PcapCapture c = parse_pcap(file);
    ASSERT_FALSE(c.error) << c.error->to_string();
    EXPECT_EQ(c.big_endian, big);
    EXPECT_FALSE(c.nanosecond);
    EXPECT_EQ(c.link_type, 1u);
    EXPECT_EQ(c.frames, 3u);
    ASSERT_EQ(c.datagrams.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& d = c.datagrams[i];
      EXPECT_NEAR(d.time, in[i].time, 0.6e-6);
      EXPECT_EQ(d.src_ip, 0xC0A80001u);
      EXPECT_EQ(d.dst_ip, 0xE9020304u);
      EXPECT_EQ(d.src_port, 4000);
      EXPECT_EQ(d.dst_port, in[i].dst_port);
      EXPECT_EQ(Bytes(d.payload.begin(), d.payload.end()), Bytes(in[i].payload.begin(), in[i].payload.end()));
      EXPECT_EQ(d.frame_index, i);
      EXPECT_EQ(d.payload_offset_in_frame, 42u);
      EXPECT_EQ(d.payload.data(), file.data() + d.payload_offset);
    }
  }
}

TEST(Pcap, NanosecondTimestamps) {
  Bytes f = raw_pcap({ether(0x0800, ipv4_udp({48, 0, 3}))}, true, 0xa1b23c4d);
  const PcapCapture c = parse_pcap(f);
  ASSERT_FALSE(c.error);
  EXPECT_TRUE(c.nanosecond);
  EXPECT_TRUE(c.big_endian);
  ASSERT_EQ(c.datagrams.size(), 1u);
  EXPECT_NEAR(c.datagrams[0].time, 1000.000000250, 1e-9);
}

TEST(Pcap, SkipsAndCountsNonUdpFrames) {
  const Bytes ast = {48, 0, 3};
  std::vector<Bytes> frames = {
      ether(0x0800, ipv4_udp(ast)),                        // UDP: kept
      ether(0x0806, Bytes(28, 0)),                         // ARP
      ether(0x86DD, Bytes(48, 0)),                         // IPv6
      ether(0x0800, ipv4_udp(ast, 6)),                     // TCP
      ether(0x0800, ipv4_udp(ast, 17, 0x2000)),            // first fragment (MF)
      ether(0x0800, ipv4_udp(ast, 17, 0x0010)),            // later fragment
      ether(0x0800, ipv4_udp(ast), true),                  // VLAN-tagged UDP: kept
      Bytes(10, 0),                                        // runt frame
  };
  // Ethernet padding after a short UDP datagram must not become payload.
  Bytes padded = ether(0x0800, ipv4_udp(ast));
  padded.insert(padded.end(), 15, 0x88);
  frames.push_back(padded);
  // IPv4 total length larger than the captured frame (snaplen cut).
  Bytes cut = ether(0x0800, ipv4_udp(Bytes(100, 1)));
  cut.resize(cut.size() - 50);
  frames.push_back(cut);
  for (bool big : {false, true}) {
    const Bytes file = raw_pcap(frames, big);  // the datagrams' spans point into it
    const PcapCapture c = parse_pcap(file);
    ASSERT_FALSE(c.error) << c.error->to_string();
    EXPECT_EQ(c.frames, frames.size());
    EXPECT_EQ(c.skipped_non_udp, 3u);
    EXPECT_EQ(c.skipped_fragments, 2u);
    EXPECT_EQ(c.skipped_truncated, 2u);
    ASSERT_EQ(c.datagrams.size(), 3u);
    EXPECT_EQ(c.datagrams[0].frame_index, 0u);
    EXPECT_EQ(c.datagrams[1].frame_index, 6u);
    EXPECT_EQ(c.datagrams[1].payload_offset_in_frame, 46u);
    EXPECT_EQ(c.datagrams[2].frame_index, 8u);
    for (const auto& d : c.datagrams) {
      EXPECT_EQ(Bytes(d.payload.begin(), d.payload.end()), ast);
      EXPECT_EQ(d.src_port, 8080);
      EXPECT_EQ(d.dst_port, 8600);
    }
  }
}

TEST(Pcap, RawIpAndLinuxCookedLinkTypes) {
  const Bytes ast = {48, 0, 3};
  const Bytes raw_file = raw_pcap({ipv4_udp(ast)}, false, 0xa1b2c3d4, 101);
  const PcapCapture raw = parse_pcap(raw_file);
  ASSERT_FALSE(raw.error);
  ASSERT_EQ(raw.datagrams.size(), 1u);
  EXPECT_EQ(raw.datagrams[0].payload_offset_in_frame, 28u);
  Bytes sll(14, 0);
  sll.insert(sll.end(), {0x08, 0x00});
  const Bytes ip = ipv4_udp(ast);
  sll.insert(sll.end(), ip.begin(), ip.end());
  const Bytes cooked_file = raw_pcap({sll}, false, 0xa1b2c3d4, 113);
  const PcapCapture cooked = parse_pcap(cooked_file);
  ASSERT_FALSE(cooked.error);
  ASSERT_EQ(cooked.datagrams.size(), 1u);
  EXPECT_EQ(Bytes(cooked.datagrams[0].payload.begin(), cooked.datagrams[0].payload.end()), ast);
}

TEST(Pcap, RejectsBadFiles) {
  EXPECT_TRUE(parse_pcap(Bytes(10, 0)).error);
  Bytes ng = raw_pcap({}, false, 0x0a0d0d0a);  // pcapng section header magic
  const PcapCapture c = parse_pcap(ng);
  ASSERT_TRUE(c.error);
  EXPECT_NE(c.error->message.find("bad magic"), std::string::npos);
  const PcapCapture lt = parse_pcap(raw_pcap({}, false, 0xa1b2c3d4, 105));  // 802.11
  ASSERT_TRUE(lt.error);
  EXPECT_NE(lt.error->message.find("link type 105"), std::string::npos);
  // A truncated last record: the earlier frames are kept and the error names the record.
  Bytes f = raw_pcap({ether(0x0800, ipv4_udp({48, 0, 3})), ether(0x0800, ipv4_udp({48, 0, 3}))}, false);
  f.resize(f.size() - 5);
  const PcapCapture t = parse_pcap(f);
  ASSERT_TRUE(t.error);
  EXPECT_EQ(t.error->item, "pcap record header");
  EXPECT_EQ(t.datagrams.size(), 1u);
  f.resize(24 + 16 + 45 + 7);  // cut inside the second record header
  const PcapCapture h = parse_pcap(f);
  ASSERT_TRUE(h.error);
  EXPECT_NE(h.error->message.find("truncated record header"), std::string::npos);
}

TEST(Pcap, WriterRejectsOversizedPayload) {
  const Bytes big(65508, 0);
  Bytes out = {9};
  const auto e = write_pcap(std::vector<UdpDatagram>{dg(0, 1, big)}, out);
  ASSERT_TRUE(e);
  EXPECT_EQ(out, Bytes{9});
}

TEST(Gps, ParsesBlocksAndTrailers) {
  Bytes f(kGpsHeaderSize, ' ');
  const Bytes b1 = {48, 0, 5, 0x80, 0x01}, b2 = {34, 0, 3};
  auto add = [&](const Bytes& b, std::uint32_t tod128) {
    f.insert(f.end(), b.begin(), b.end());
    const Bytes tr = {0, 0, 0, 0, 0, 0, static_cast<std::uint8_t>(tod128 >> 16),
                      static_cast<std::uint8_t>(tod128 >> 8), static_cast<std::uint8_t>(tod128), 0};
    f.insert(f.end(), tr.begin(), tr.end());
  };
  add(b1, 3841989);
  add(b2, 0xFFFFFF);
  const BlockRecording r = parse_gps(f);
  ASSERT_FALSE(r.error);
  ASSERT_EQ(r.blocks.size(), 2u);
  EXPECT_EQ(r.blocks[0].offset, kGpsHeaderSize);
  EXPECT_EQ(Bytes(r.blocks[0].bytes.begin(), r.blocks[0].bytes.end()), b1);
  EXPECT_DOUBLE_EQ(*r.blocks[0].recording_tod_s, 3841989 / 128.0);
  EXPECT_EQ(r.blocks[1].offset, kGpsHeaderSize + 15);
  EXPECT_DOUBLE_EQ(*r.blocks[1].recording_tod_s, 0xFFFFFF / 128.0);
  // Truncated trailer.
  Bytes t = f;
  t.resize(t.size() - 1);
  const BlockRecording rt = parse_gps(t);
  ASSERT_TRUE(rt.error);
  EXPECT_EQ(rt.blocks.size(), 1u);
  EXPECT_EQ(rt.error->offset, kGpsHeaderSize + 15 + 1);
  EXPECT_NE(rt.error->message.find("trailer"), std::string::npos);
  // Too short for the header.
  EXPECT_TRUE(parse_gps(Bytes(100, 0)).error);
  // Header only: no blocks, no error.
  const BlockRecording empty = parse_gps(Bytes(kGpsHeaderSize, 0));
  EXPECT_FALSE(empty.error);
  EXPECT_TRUE(empty.blocks.empty());
}

TEST(Ast, ParsesConcatenatedBlocks) {
  const auto file = read_file(data_path(kAst21));
  ASSERT_EQ(file.size(), 91u);
  const BlockRecording r = parse_ast(file);
  ASSERT_FALSE(r.error);
  ASSERT_EQ(r.blocks.size(), 2u);
  EXPECT_EQ(r.blocks[0].bytes.size(), 44u);
  EXPECT_EQ(r.blocks[1].offset, 44u);
  EXPECT_EQ(r.blocks[1].bytes.size(), 47u);
  EXPECT_FALSE(r.blocks[0].recording_tod_s);
  const BlockRecording z = parse_ast(Bytes{48, 0, 0, 1});
  ASSERT_TRUE(z.error);
  EXPECT_EQ(z.error->item, "LEN");
  EXPECT_EQ(z.error->category, 48);
}

TEST(TimeOfDay, ResolvesNearestDayAcrossMidnight) {
  const Time midnight = 1462406400.0;  // 2016-05-05T00:00:00Z
  EXPECT_DOUBLE_EQ(utc_midnight(midnight + 27356.4), midnight);
  EXPECT_DOUBLE_EQ(utc_midnight(midnight), midnight);
  EXPECT_DOUBLE_EQ(resolve_time_of_day(27336.3, midnight + 27400.0), midnight + 27336.3);
  // Just after midnight, a report stamped just before midnight belongs to the previous day.
  EXPECT_DOUBLE_EQ(resolve_time_of_day(86399.5, midnight + 10.0), midnight - 0.5);
  // Just before midnight, a report stamped just after midnight belongs to the next day.
  EXPECT_DOUBLE_EQ(resolve_time_of_day(0.25, midnight - 1.0), midnight + 0.25);
  // Result always within 12 h of the reference.
  for (double ref = midnight - 3e5; ref < midnight + 3e5; ref += 3599.7) {
    for (double tod : {0.0, 1.5, 43199.0, 43201.0, 86399.99}) {
      const Time t = resolve_time_of_day(tod, ref);
      EXPECT_LE(std::abs(t - ref), 43200.0);
      EXPECT_NEAR(t - utc_midnight(t), tod, 1e-6);
    }
  }
  EXPECT_TRUE(std::isnan(resolve_time_of_day(std::nan(""), midnight)));
}

TEST(TimeOfDay, ResolvesTruncatedTimeOfDayAgainstAReference) {
  const Time midnight = 1462406400.0;  // 2016-05-05 00:00:00 UTC
  // I001/141 = time of day mod 512 s. 66431.6640625 s of the day = 129 x 512 + 383.6640625.
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(383.578125, midnight + 66431.6640625), midnight + 66431.578125);
  // a reference up to 256 s off either way still gives the same instant
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(383.578125, midnight + 66431.578125 + 255.0), midnight + 66431.578125);
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(383.578125, midnight + 66431.578125 - 255.0), midnight + 66431.578125);
  // the truncated value wraps: 511.9 just before, 0.1 just after a multiple of 512 s
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(511.875, midnight + 1024.5), midnight + 1023.875);
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(0.125, midnight + 1023.5), midnight + 1024.125);
  // Midnight: the day's last period is 86400 - 168 x 512 = 384 s long, the next day restarts at
  // 0. Just after midnight, truncated 383.5 is 0.5 s before midnight (tod 86399.5), not 128.5 s
  // after the period boundary that a plain modulo 512 of the epoch seconds would give.
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(383.5, midnight + 86400.0 + 2.0), midnight + 86399.5);
  EXPECT_DOUBLE_EQ(resolve_truncated_time_of_day(1.0, midnight + 86399.0), midnight + 86401.0);
  for (double bad : {-0.1, 512.0, kNaN}) EXPECT_TRUE(std::isnan(resolve_truncated_time_of_day(bad, midnight)));
  EXPECT_TRUE(std::isnan(resolve_truncated_time_of_day(1.0, kNaN)));
}

TEST(TimeOfDay, TruncatedTimesOfTheSpanishRecordingFollowItsTrailers) {
  // Each CAT001 plot's I141, resolved against its block's .gps recording time, lies within a
  // few seconds before it: the radar's time stamp, then the recorder's.
  const auto file = read_file(data_path(kGpsCat001));
  const BlockRecording rec = parse_gps(file);
  ASSERT_FALSE(rec.error);
  const Time day = 1462406400.0;  // any date: the recording has none
  std::size_t n = 0;
  double lag_min = 1e9, lag_max = -1e9;
  for (const auto& b : rec.blocks) {
    const DecodeResult r = decode(b.bytes);
    for (const auto& d : r.records) {
      const auto* p = std::get_if<cat001::Record>(&d.value);
      if (!p) continue;
      const Time recorded = day + *b.recording_tod_s;
      const Time t = resolve_truncated_time_of_day(*p->truncated_time_of_day_s, recorded);
      lag_min = std::min(lag_min, recorded - t);
      lag_max = std::max(lag_max, recorded - t);
      ++n;
    }
  }
  EXPECT_EQ(n, 5255u);
  EXPECT_GE(lag_min, 0.0);
  EXPECT_LT(lag_max, 0.5);
  std::cout << "[ tod      ] CAT001 I141 resolved against the .gps trailer: recorded " << lag_min << " to "
            << lag_max << " s after the radar's time\n";
}
