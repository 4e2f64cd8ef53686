// The log replay behind `swimbench replay LOG`: publishes a recorded session (an lcm-logger log)
// again, with its original timing or scaled, optionally only some channels, so that any node can be
// fed from a log: a tracker re-tracking recorded frames, a bench node re-scoring a trial. What is
// damaged in the log is skipped and reported; every good event before and after it is still
// published.
#include <lcm/lcm.h>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "node_support.hpp"
#include "swimbench/bench/nodes/lcm_log.hpp"
#include "swimbench/bench/nodes/log_replay.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench {

int run_replay(const ReplayOptions& o) {
  LcmLogReader reader(o.log);
  lcm_t* lcm = lcm_create(o.lcm_url.empty() ? nullptr : o.lcm_url.c_str());
  if (lcm == nullptr) {
    node::error() << "swimbench replay: LCM provider did not start (is there a multicast route?)\n";
    return 1;
  }
  const std::unique_ptr<lcm_t, void (*)(lcm_t*)> guard(lcm, lcm_destroy);
  node::prepare_process();
  const std::set<std::string> only(o.channels.begin(), o.channels.end());
  std::map<std::string, long> published;
  std::int64_t log_start = -1;
  std::uint64_t wall_start = 0;
  while (!node::stop_flag()) {
    auto e = reader.next();
    if (!e) break;
    if (log_start < 0) log_start = e->utime;
    const double at = static_cast<double>(e->utime - log_start) * 1e-6;
    if (at < o.skip || (!only.empty() && !only.count(e->channel))) continue;
    if (o.speed > 0) {
      if (wall_start == 0)
        wall_start =
            drivers::monotonic_now_us() - static_cast<std::uint64_t>((o.skip / o.speed) * 1e6);
      const auto due = wall_start + static_cast<std::uint64_t>(at / o.speed * 1e6);
      while (!node::stop_flag() && drivers::monotonic_now_us() < due) node::wait_until({}, due);
    }
    if (lcm_publish(lcm, e->channel.c_str(), e->data.data(),
                    static_cast<unsigned>(e->data.size())) != 0) {
      node::error() << "swimbench replay: publishing on " << e->channel << " failed\n";
      return 1;
    }
    ++published[e->channel];
  }
  long total = 0;
  for (const auto& [ch, n] : published) total += n;
  const bool damaged = reader.truncated() || reader.skipped_bytes() > 0;
  node::LogLine summary(damaged ? node::LogLevel::warn : node::LogLevel::info);
  summary << "swimbench replay: " << reader.summary() << "; published " << total;
  for (const auto& [ch, n] : published) summary << ", " << ch << " " << n;
  return damaged ? 1 : 0;
}

}  // namespace swimbench::bench
