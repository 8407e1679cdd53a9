#include "udp.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace radreg::bridge {
namespace {

bool parse_host_port(const std::string& s, in_addr& addr, std::uint16_t& port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = s.substr(0, colon), p = s.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos) return false;
  const long v = std::stol(p);
  if (v <= 0 || v > 65535) return false;
  port = static_cast<std::uint16_t>(v);
  if (host.empty()) {
    addr.s_addr = htonl(INADDR_ANY);
    return true;
  }
  return inet_pton(AF_INET, host.c_str(), &addr) == 1;
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

int open_udp_socket(const std::string& listen, const std::string& group, const std::string& iface) {
  in_addr addr{};
  std::uint16_t port = 0;
  if (!parse_host_port(listen, addr, port)) throw std::runtime_error("--listen: expected ADDR:PORT, got " + listen);
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  auto fail = [fd](const std::string& what) {
    close(fd);
    throw std::runtime_error(what);
  };
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const int rcvbuf = 8 << 20;  // capped by net.core.rmem_max
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  sa.sin_addr = addr;
  if (bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) fail("bind " + listen + ": " + std::strerror(errno));
  if (!group.empty()) {
    ip_mreq m{};
    if (inet_pton(AF_INET, group.c_str(), &m.imr_multiaddr) != 1 || !IN_MULTICAST(ntohl(m.imr_multiaddr.s_addr)))
      fail("--group: not an IPv4 multicast address: " + group);
    m.imr_interface.s_addr = htonl(INADDR_ANY);
    if (!iface.empty() && inet_pton(AF_INET, iface.c_str(), &m.imr_interface) != 1)
      fail("--interface: not an IPv4 address: " + iface);
    if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0)
      fail("joining " + group + ": " + std::strerror(errno));
  }
  return fd;
}

UdpReceiver::UdpReceiver(int fd) : fd_(fd) {
  const int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
  rx_ = std::thread([this] { run(); });
}

UdpReceiver::~UdpReceiver() {
  stop_ = true;
  rx_.join();
  close(fd_);
}

void UdpReceiver::run() {
  std::vector<std::uint8_t> buf(65536);
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
  while (!stop_) {
    pollfd pfd{fd_, POLLIN, 0};
    if (poll(&pfd, 1, 100) <= 0 || !(pfd.revents & POLLIN)) continue;
    for (;;) {
      iovec iov{buf.data(), buf.size()};
      msghdr mh{};
      mh.msg_iov = &iov;
      mh.msg_iovlen = 1;
      mh.msg_control = control;
      mh.msg_controllen = sizeof control;
      const ssize_t len = recvmsg(fd_, &mh, MSG_DONTWAIT);
      if (len < 0) break;
      for (cmsghdr* c = CMSG_FIRSTHDR(&mh); c; c = CMSG_NXTHDR(&mh, c))
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
          std::uint32_t v = 0;
          std::memcpy(&v, CMSG_DATA(c), sizeof v);
          kernel_drops_ = v;  // cumulative
        }
      std::lock_guard lk(mu_);
      if (queue_.size() >= kMaxQueue) {
        ++queue_drops_;
        continue;
      }
      queue_.push_back({std::vector<std::uint8_t>(buf.begin(), buf.begin() + len), wall_now()});
    }
    cv_.notify_one();
  }
}

void UdpReceiver::take(std::deque<Datagram>& out, std::chrono::milliseconds timeout) {
  std::unique_lock lk(mu_);
  cv_.wait_for(lk, timeout, [&] { return !queue_.empty(); });
  for (auto& d : queue_) out.push_back(std::move(d));
  queue_.clear();
}

}  // namespace radreg::bridge
