#include "swimbench/drivers/can_transport.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "transports.hpp"

namespace swimbench::drivers {

SendStatus CanTransport::send_frame(const CanFrame& frame) {
  const SendStatus s = do_send(frame);
  switch (s) {
    case SendStatus::kSent:
      ++counters_.sent;
      break;
    case SendStatus::kQueueFull:
      ++counters_.queue_full;
      break;
    case SendStatus::kError:
      ++counters_.send_errors;
      break;
  }
  return s;
}

std::vector<CanFilter> node_filters(std::uint8_t node_id) {
  constexpr std::uint32_t kExact = kCanEffFlag | kCanRtrFlag | kCanSffMask;
  std::vector<CanFilter> f;
  for (std::uint32_t base :
       {kEmcyBase, kStatusBase, kStatusFdBase, kPowerBase, kPowerFdBase, kHeartbeatBase}) {
    f.push_back({base + node_id, kExact});
  }
  return f;
}

std::unique_ptr<CanTransport> open_transport(const std::string& url) {
  if (url.rfind("socketcan:", 0) == 0) return open_socketcan(url.substr(10));
  if (url.rfind("udp:", 0) == 0) return open_udp(url.substr(4));
  throw TransportError("unknown CAN transport URL '" + url +
                       "' (expected socketcan:IFACE or udp:HOST:PORT@LOCALPORT)");
}

int wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR ? 0 : -1;
  return r > 0 ? 1 : 0;
}

ssize_t receive_stamped(int fd, void* buffer, std::size_t size, std::uint64_t& time_us) {
  iovec iov{buffer, size};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd, &msg, 0);
  time_us = 0;
  if (n < 0) return n;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      time_us = static_cast<std::uint64_t>(tv.tv_sec) * 1000000ULL +
                static_cast<std::uint64_t>(tv.tv_usec);
    }
  }
  if (time_us == 0) time_us = realtime_now_us();
  return n;
}

std::uint64_t realtime_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec / 1000);
}

std::uint64_t monotonic_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec / 1000);
}

}  // namespace swimbench::drivers
