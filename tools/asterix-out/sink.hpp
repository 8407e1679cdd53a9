// radreg-asterix-out's outputs: a UDP socket (unicast, or an IPv4 multicast group) and a raw
// .ast file (data blocks back to back, as radreg-asterix --replay reads them).
#pragma once

#include <cstdint>
#include <fstream>
#include <span>
#include <string>

namespace radreg::asterix_out {

/// Sends each data block as one datagram to "ADDR:PORT". A multicast ADDR gets the TTL and,
/// when `iface` is given, leaves on that interface's address. Throws std::runtime_error naming
/// the option at fault.
class UdpSink {
 public:
  UdpSink(const std::string& dest, int ttl, const std::string& iface);
  ~UdpSink();
  UdpSink(const UdpSink&) = delete;
  UdpSink& operator=(const UdpSink&) = delete;
  /// False when the kernel refused the datagram (errno kept for the log).
  bool send(std::span<const std::uint8_t> block);
  int last_errno() const { return errno_; }

 private:
  int fd_ = -1;
  int errno_ = 0;
};

/// Appends each data block to a file.
class FileSink {
 public:
  explicit FileSink(const std::string& path);
  bool write(std::span<const std::uint8_t> block);
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

}  // namespace radreg::asterix_out
