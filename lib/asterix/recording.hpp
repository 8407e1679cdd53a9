// Recording containers used to replay ASTERIX, parsed from a byte buffer the caller has read
// (no file I/O here), and a pcap writer (bytes out) to wrap datagrams for tools such as tshark.
//
//   .gps  : a 2200-octet header, then each ASTERIX data block followed by a 10-octet trailer
//           whose octets 6-8 (0-based) hold the recording time of day in 1/128 s, big-endian.
//   .ast  : raw data blocks back to back.
//   .pcap : libpcap classic (either byte order, micro- or nanosecond time stamps); link types
//           Ethernet (with 802.1Q/802.1ad tags), raw IPv4 and Linux cooked (SLL); IPv4/UDP
//           frames give UDP payloads, everything else is counted and skipped.
//
// Every view (std::span) returned points into the caller's buffer, which must outlive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "asterix/error.hpp"
#include "types/samples.hpp"

namespace radreg::asterix {

/// One ASTERIX data block located in a .gps or .ast recording.
struct RecordedBlock {
  std::span<const std::uint8_t> bytes;  ///< the whole block (CAT, LEN, records)
  std::size_t offset = 0;               ///< byte offset of the block in the file
  /// .gps only: the trailer's recording time, seconds since UTC midnight (no date).
  std::optional<double> recording_tod_s;
};

struct BlockRecording {
  std::vector<RecordedBlock> blocks;
  /// Set when parsing stopped early (truncated file, bad LEN); blocks before it are kept.
  std::optional<DecodeError> error;
};

inline constexpr std::size_t kGpsHeaderSize = 2200;
inline constexpr std::size_t kGpsTrailerSize = 10;

/// Split a .gps recording into its data blocks and trailer times.
BlockRecording parse_gps(std::span<const std::uint8_t> file);

/// Split a raw .ast recording (blocks back to back) into its data blocks.
BlockRecording parse_ast(std::span<const std::uint8_t> file);

/// One UDP datagram (IPv4).
struct UdpDatagram {
  Time time = 0.0;             ///< capture time stamp, UTC seconds since the epoch
  std::uint32_t src_ip = 0;    ///< IPv4 address, host order (10.0.0.1 = 0x0A000001)
  std::uint32_t dst_ip = 0;
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const std::uint8_t> payload;  ///< UDP payload (cut to the UDP length: no padding)
  std::size_t frame_index = 0;            ///< 0-based index of the frame in the capture
  std::size_t payload_offset = 0;         ///< byte offset of the payload in the file
  std::size_t payload_offset_in_frame = 0;  ///< byte offset of the payload in its frame
};

struct PcapCapture {
  std::vector<UdpDatagram> datagrams;
  std::uint32_t link_type = 0;  ///< pcap LINKTYPE_ value
  bool big_endian = false;      ///< file written big-endian
  bool nanosecond = false;      ///< nanosecond time stamps (magic a1b23c4d)
  std::size_t frames = 0;               ///< frames read
  std::size_t skipped_non_udp = 0;      ///< not IPv4/UDP (ARP, IPv6, TCP, ICMP, ...)
  std::size_t skipped_fragments = 0;    ///< IPv4 fragments (not reassembled)
  std::size_t skipped_truncated = 0;    ///< captured bytes shorter than the headers announce
  /// Set when parsing stopped early (bad magic, unsupported link type, truncated record);
  /// frames before it are kept.
  std::optional<DecodeError> error;
};

/// Extract the IPv4/UDP datagrams of a classic libpcap capture.
PcapCapture parse_pcap(std::span<const std::uint8_t> file);

/// Append a classic libpcap capture (microsecond time stamps, Ethernet link type, one
/// Ethernet/IPv4/UDP frame per datagram; frame_index and the offsets of the inputs are ignored)
/// to `out`. Fails, appending nothing, if a payload exceeds 65507 octets.
std::optional<EncodeError> write_pcap(std::span<const UdpDatagram> datagrams,
                                      std::vector<std::uint8_t>& out, bool big_endian = false);

}  // namespace radreg::asterix
