#include "sink.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace radreg::asterix_out {

UdpSink::UdpSink(const std::string& dest, int ttl, const std::string& iface) {
  const auto colon = dest.rfind(':');
  const std::string host = colon == std::string::npos ? "" : dest.substr(0, colon);
  const std::string port = colon == std::string::npos ? "" : dest.substr(colon + 1);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  if (host.empty() || port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stol(port) <= 0 || std::stol(port) > 65535 || inet_pton(AF_INET, host.c_str(), &sa.sin_addr) != 1)
    throw std::runtime_error("--out-udp: expected ADDR:PORT (IPv4), got " + dest);
  sa.sin_port = htons(static_cast<std::uint16_t>(std::stol(port)));
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  auto fail = [this](const std::string& what) {
    close(fd_);
    throw std::runtime_error(what + ": " + std::strerror(errno));
  };
  if (IN_MULTICAST(ntohl(sa.sin_addr.s_addr))) {
    const unsigned char t = static_cast<unsigned char>(ttl);
    if (setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &t, sizeof t) != 0) fail("--ttl");
    if (!iface.empty()) {
      in_addr ia{};
      if (inet_pton(AF_INET, iface.c_str(), &ia) != 1) {
        close(fd_);
        throw std::runtime_error("--interface: not an IPv4 address: " + iface);
      }
      if (setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &ia, sizeof ia) != 0) fail("--interface " + iface);
    }
  }
  // connect: the destination is fixed, and send() then reports ICMP errors of earlier datagrams
  if (connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) fail("connect " + dest);
}

UdpSink::~UdpSink() {
  if (fd_ >= 0) close(fd_);
}

bool UdpSink::send(std::span<const std::uint8_t> block) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (::send(fd_, block.data(), block.size(), 0) == static_cast<ssize_t>(block.size())) return true;
    errno_ = errno;
    if (errno_ != ECONNREFUSED) return false;  // an earlier datagram's ICMP error: this one is retried once
  }
  return false;
}

FileSink::FileSink(const std::string& path) : out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("--out-file: cannot open " + path);
}

bool FileSink::write(std::span<const std::uint8_t> block) {
  out_.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size()));
  return static_cast<bool>(out_);
}

}  // namespace radreg::asterix_out
