// radreg-asterix's live input: a UDP socket (unicast or an IPv4 multicast group) and the thread
// that drains it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "types/samples.hpp"

namespace radreg::bridge {

/// Opens and binds a UDP socket on "ADDR:PORT" (ADDR empty or 0.0.0.0: any), joining `group` on
/// `iface` when given. Throws std::runtime_error naming the option at fault.
int open_udp_socket(const std::string& listen, const std::string& group, const std::string& iface);

/// A receiver thread only drains the socket into a queue, so that a slow DDS write never makes
/// the kernel drop datagrams; the kernel's own drop count (SO_RXQ_OVFL) is kept. Owns the socket.
class UdpReceiver {
 public:
  struct Datagram {
    std::vector<std::uint8_t> bytes;
    Time wall = 0.0;  ///< receive time, host clock
  };
  static constexpr std::size_t kMaxQueue = 200000;

  explicit UdpReceiver(int fd);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  /// Waits up to `timeout` for datagrams and moves every one queued into `out`.
  void take(std::deque<Datagram>& out, std::chrono::milliseconds timeout);
  /// Datagrams dropped so far by the kernel (receive buffer full) and by the queue (full).
  std::uint64_t kernel_drops() const { return kernel_drops_; }
  std::uint64_t queue_drops() const { return queue_drops_; }

 private:
  void run();

  int fd_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Datagram> queue_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> kernel_drops_{0}, queue_drops_{0};
  std::thread rx_;
};

}  // namespace radreg::bridge
