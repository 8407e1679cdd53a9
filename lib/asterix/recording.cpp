#include "asterix/recording.hpp"

#include <cmath>
#include <string>

#include "asterix/wire.hpp"

namespace radreg::asterix {

namespace {

using wire::be16;
using wire::be24;
using wire::be32;
using wire::Bytes;

DecodeError container_error(std::size_t offset, const char* item, std::string msg,
                            int category = -1) {
  return DecodeError{offset, category, item, std::move(msg)};
}

/// Shared by .gps and .ast: data blocks from `pos`, each followed by `trailer` octets.
BlockRecording split_blocks(Bytes f, std::size_t pos, std::size_t trailer, const char* fmt) {
  BlockRecording out;
  while (pos < f.size()) {
    const std::size_t left = f.size() - pos;
    if (left < 3) {
      out.error = container_error(pos, "block header",
                                  std::string(fmt) + ": " + std::to_string(left) +
                                      " trailing octets, too few for a data block header");
      return out;
    }
    const std::size_t len = be16(f.data() + pos + 1);
    if (len < 3) {
      out.error = container_error(pos + 1, "LEN",
                                  "LEN " + std::to_string(len) + " smaller than the 3-octet header",
                                  f[pos]);
      return out;
    }
    if (len + trailer > left) {
      out.error = container_error(
          pos + 1, "LEN",
          std::string(fmt) + ": block of LEN " + std::to_string(len) +
              (trailer ? " plus its " + std::to_string(trailer) + "-octet trailer" : std::string()) +
              " runs past the end of the file (" + std::to_string(left) + " octets left)",
          f[pos]);
      return out;
    }
    RecordedBlock b;
    b.bytes = f.subspan(pos, len);
    b.offset = pos;
    if (trailer) b.recording_tod_s = be24(f.data() + pos + len + 6) / 128.0;
    out.blocks.push_back(b);
    pos += len + trailer;
  }
  return out;
}

struct PcapEndian {
  bool big = false;
  std::uint32_t u32(const std::uint8_t* p) const { return big ? be32(p) : wire::le32(p); }
};

}  // namespace

BlockRecording parse_gps(std::span<const std::uint8_t> file) {
  if (file.size() < kGpsHeaderSize) {
    BlockRecording out;
    out.error = container_error(0, "gps header",
                                "file of " + std::to_string(file.size()) +
                                    " octets is shorter than the 2200-octet .gps header");
    return out;
  }
  return split_blocks(file, kGpsHeaderSize, kGpsTrailerSize, ".gps");
}

BlockRecording parse_ast(std::span<const std::uint8_t> file) {
  return split_blocks(file, 0, 0, ".ast");
}

PcapCapture parse_pcap(std::span<const std::uint8_t> f) {
  PcapCapture out;
  if (f.size() < 24) {
    out.error = container_error(0, "pcap global header", "file shorter than 24 octets");
    return out;
  }
  const std::uint32_t magic = wire::le32(f.data());
  PcapEndian e;
  switch (magic) {
    case 0xa1b2c3d4: break;
    case 0xd4c3b2a1: e.big = true; break;
    case 0xa1b23c4d: out.nanosecond = true; break;
    case 0x4d3cb2a1: e.big = true; out.nanosecond = true; break;
    default:
      out.error = container_error(0, "pcap global header",
                                  "not a classic libpcap file (bad magic; pcapng is not supported)");
      return out;
  }
  out.big_endian = e.big;
  out.link_type = e.u32(f.data() + 20) & 0x0FFFFFFF;  // upper bits: FCS info
  const std::uint32_t lt = out.link_type;
  if (lt != 1 && lt != 101 && lt != 228 && lt != 113) {
    out.error = container_error(20, "pcap global header",
                                "unsupported link type " + std::to_string(lt) +
                                    " (Ethernet, raw IPv4 and Linux SLL are supported)");
    return out;
  }
  const double frac = out.nanosecond ? 1e-9 : 1e-6;

  std::size_t pos = 24;
  while (pos < f.size()) {
    if (f.size() - pos < 16) {
      out.error = container_error(pos, "pcap record header", "truncated record header");
      return out;
    }
    const std::uint32_t ts_sec = e.u32(f.data() + pos);
    const std::uint32_t ts_frac = e.u32(f.data() + pos + 4);
    const std::size_t incl = e.u32(f.data() + pos + 8);
    const std::size_t frame_off = pos + 16;
    if (incl > f.size() - frame_off) {
      out.error = container_error(pos + 8, "pcap record header",
                                  "captured length " + std::to_string(incl) +
                                      " runs past the end of the file");
      return out;
    }
    const Bytes frame = f.subspan(frame_off, incl);
    const std::size_t index = out.frames++;
    pos = frame_off + incl;

    // Link layer -> offset of the IPv4 header, or skip.
    std::size_t ip = 0;
    bool is_ipv4 = false;
    if (lt == 1) {
      if (frame.size() < 14) { ++out.skipped_truncated; continue; }
      std::size_t off = 12;
      std::uint32_t type = be16(frame.data() + off);
      for (int tags = 0; (type == 0x8100 || type == 0x88a8) && tags < 2; ++tags) {
        off += 4;
        if (frame.size() < off + 2) break;
        type = be16(frame.data() + off);
      }
      if (frame.size() < off + 2) { ++out.skipped_truncated; continue; }
      is_ipv4 = type == 0x0800;
      ip = off + 2;
    } else if (lt == 113) {
      if (frame.size() < 16) { ++out.skipped_truncated; continue; }
      is_ipv4 = be16(frame.data() + 14) == 0x0800;
      ip = 16;
    } else {  // raw IP
      is_ipv4 = !frame.empty() && (frame[0] >> 4) == 4;
      ip = 0;
    }
    if (!is_ipv4) { ++out.skipped_non_udp; continue; }
    if (frame.size() < ip + 20) { ++out.skipped_truncated; continue; }
    const std::uint8_t* h = frame.data() + ip;
    if ((h[0] >> 4) != 4) { ++out.skipped_non_udp; continue; }
    const std::size_t ihl = std::size_t{h[0] & 0x0Fu} * 4;
    const std::size_t total = be16(h + 2);
    if (ihl < 20 || total < ihl) { ++out.skipped_truncated; continue; }
    if (total > frame.size() - ip) { ++out.skipped_truncated; continue; }
    if (h[9] != 17) { ++out.skipped_non_udp; continue; }
    const std::uint32_t frag = be16(h + 6);
    if ((frag & 0x2000) || (frag & 0x1FFF)) { ++out.skipped_fragments; continue; }
    if (total < ihl + 8) { ++out.skipped_truncated; continue; }
    const std::uint8_t* u = h + ihl;
    const std::size_t ulen = be16(u + 4);
    if (ulen < 8 || ulen > total - ihl) { ++out.skipped_truncated; continue; }

    UdpDatagram d;
    d.time = static_cast<double>(ts_sec) + static_cast<double>(ts_frac) * frac;
    d.src_ip = be32(h + 12);
    d.dst_ip = be32(h + 16);
    d.src_port = static_cast<std::uint16_t>(be16(u));
    d.dst_port = static_cast<std::uint16_t>(be16(u + 2));
    d.payload_offset_in_frame = ip + ihl + 8;
    d.payload_offset = frame_off + d.payload_offset_in_frame;
    d.payload = frame.subspan(d.payload_offset_in_frame, ulen - 8);
    d.frame_index = index;
    out.datagrams.push_back(d);
  }
  return out;
}

std::optional<EncodeError> write_pcap(std::span<const UdpDatagram> dgs,
                                      std::vector<std::uint8_t>& out, bool big_endian) {
  for (const auto& d : dgs) {
    if (d.payload.size() > 65507)
      return EncodeError{"pcap", "UDP payload of " + std::to_string(d.payload.size()) +
                                     " octets exceeds 65507"};
  }
  auto u16 = [&](std::uint32_t v) {
    if (big_endian) {
      wire::put16(out, v);
    } else {
      wire::put8(out, v);
      wire::put8(out, v >> 8);
    }
  };
  auto u32 = [&](std::uint32_t v) {
    if (big_endian) {
      wire::put32(out, v);
    } else {
      u16(v & 0xFFFF);
      u16(v >> 16);
    }
  };
  u32(0xa1b2c3d4);
  u16(2);
  u16(4);
  u32(0);
  u32(0);
  u32(65535);
  u32(1);
  for (const auto& d : dgs) {
    double sec = std::floor(d.time);
    double usec = std::round((d.time - sec) * 1e6);
    if (usec >= 1e6) {
      sec += 1;
      usec -= 1e6;
    }
    const std::size_t ip_len = 20 + 8 + d.payload.size();
    const std::size_t frame_len = 14 + ip_len;
    u32(static_cast<std::uint32_t>(sec));
    u32(static_cast<std::uint32_t>(usec));
    u32(static_cast<std::uint32_t>(frame_len));
    u32(static_cast<std::uint32_t>(frame_len));
    // Ethernet II: zero MAC addresses, IPv4.
    out.insert(out.end(), 12, 0);
    wire::put16(out, 0x0800);
    // IPv4 header with checksum.
    std::uint8_t ih[20] = {0x45, 0, static_cast<std::uint8_t>(ip_len >> 8),
                           static_cast<std::uint8_t>(ip_len), 0, 0, 0x40, 0, 64, 17, 0, 0,
                           static_cast<std::uint8_t>(d.src_ip >> 24),
                           static_cast<std::uint8_t>(d.src_ip >> 16),
                           static_cast<std::uint8_t>(d.src_ip >> 8),
                           static_cast<std::uint8_t>(d.src_ip),
                           static_cast<std::uint8_t>(d.dst_ip >> 24),
                           static_cast<std::uint8_t>(d.dst_ip >> 16),
                           static_cast<std::uint8_t>(d.dst_ip >> 8),
                           static_cast<std::uint8_t>(d.dst_ip)};
    std::uint32_t sum = 0;
    for (int i = 0; i < 20; i += 2) sum += be16(ih + i);
    while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
    const std::uint32_t csum = ~sum & 0xFFFF;
    ih[10] = static_cast<std::uint8_t>(csum >> 8);
    ih[11] = static_cast<std::uint8_t>(csum);
    out.insert(out.end(), ih, ih + 20);
    // UDP header, no checksum.
    wire::put16(out, d.src_port);
    wire::put16(out, d.dst_port);
    wire::put16(out, static_cast<std::uint32_t>(8 + d.payload.size()));
    wire::put16(out, 0);
    out.insert(out.end(), d.payload.begin(), d.payload.end());
  }
  return std::nullopt;
}

}  // namespace radreg::asterix
