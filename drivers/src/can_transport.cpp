#include "swimbench/drivers/can_transport.hpp"

#include <poll.h>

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
  for (std::uint32_t base : {kEmcyBase, kStatusBase, kStatusFdBase, kHeartbeatBase}) {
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

std::uint64_t receive_time_us(msghdr& msg) {
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      return static_cast<std::uint64_t>(tv.tv_sec) * 1000000ULL +
             static_cast<std::uint64_t>(tv.tv_usec);
    }
  }
  return realtime_now_us();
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
