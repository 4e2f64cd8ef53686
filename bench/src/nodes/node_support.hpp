#pragma once
// What every node process shares: a stop flag set by SIGINT/SIGTERM, and waiting on its
// descriptors until the next deadline with microsecond resolution.
#include <malloc.h>
#include <poll.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <lcm/lcm.h>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <memory>
#include <vector>

#include "message_decode.hpp"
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

// This process's resident memory in bytes (statm's second field, in pages); 0 if unreadable.
// The heap's free pages go back to the system first: a node that passes camera frames through
// several threads' malloc arenas otherwise reports the high-water mark of their churn, which
// rises now and then for as long as it runs and hides whether it leaks.
inline std::int64_t resident_bytes() {
  ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return static_cast<std::int64_t>(resident) * ::sysconf(_SC_PAGESIZE);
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

// Typed LCM subscriptions on LCM's C API. LCM 1.3.1's C++ subscription wrapper hands its
// callbacks a wrong pointer when built with AddressSanitizer (seen here, reproduced in a
// ten-line program); the C API does not. Decoding here also lets a node count a message it
// cannot decode (message_decode.hpp) instead of the wrapper printing and dropping it.
class Subscriptions {
 public:
  explicit Subscriptions(lcm_t* lcm) : lcm_(lcm) {}
  ~Subscriptions() {
    for (auto& b : bindings_) lcm_unsubscribe(lcm_, b->subscription);
  }
  Subscriptions(const Subscriptions&) = delete;
  Subscriptions& operator=(const Subscriptions&) = delete;

  template <class Message>
  void add(const char* channel, std::function<void(const Message&)> on_message,
           std::function<void()> on_undecodable) {
    auto b = std::make_unique<Binding>();
    b->dispatch = [on_message, on_undecodable](const lcm_recv_buf_t* rbuf) {
      Message m;
      if (!decode_message(m, rbuf->data, rbuf->data_size)) {
        on_undecodable();
      } else {
        on_message(m);
      }
    };
    b->subscription = lcm_subscribe(lcm_, channel, &Subscriptions::callback, b.get());
    bindings_.push_back(std::move(b));
  }

 private:
  struct Binding {
    std::function<void(const lcm_recv_buf_t*)> dispatch;
    lcm_subscription_t* subscription = nullptr;
  };
  static void callback(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<Binding*>(user)->dispatch(rbuf);
  }
  lcm_t* lcm_;
  std::vector<std::unique_ptr<Binding>> bindings_;
};

}  // namespace swimbench::bench::node
