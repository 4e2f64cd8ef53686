#pragma once
// What every node process shares: a stop flag set by SIGINT/SIGTERM, and waiting on its
// descriptors until the next deadline with microsecond resolution.
#include <poll.h>
#include <sys/prctl.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <initializer_list>
#include <vector>

#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench::node {

inline std::atomic<bool>& stop_flag() {
  static std::atomic<bool> stop{false};
  return stop;
}
extern "C" inline void on_stop_signal(int) {
  stop_flag() = true;
}

// Installs the handlers and the tight timer slack a 1 kHz loop wants.
inline void prepare_process() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  ::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
}

// Waits until one of `fds` is readable or `deadline_us` (monotonic) passes; which were readable.
inline std::vector<bool> wait_until(std::initializer_list<int> fds, std::uint64_t deadline_us) {
  std::vector<pollfd> p;
  for (int fd : fds) p.push_back({fd, POLLIN, 0});
  const std::uint64_t now = drivers::monotonic_now_us();
  const std::uint64_t wait = deadline_us > now ? deadline_us - now : 0;
  timespec ts{static_cast<time_t>(wait / 1000000), static_cast<long>((wait % 1000000) * 1000)};
  if (wait > 0) ::ppoll(p.data(), p.size(), &ts, nullptr);
  std::vector<bool> ready;
  for (const auto& q : p) ready.push_back((q.revents & POLLIN) != 0);
  return ready;
}

}  // namespace swimbench::bench::node
