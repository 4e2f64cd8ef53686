#pragma once
// One ESTOP, the same message from whoever sends it: `swimbench estop`, the operator page's
// button and a trial's supervisor.
#include <lcm/lcm.h>

#include <cstdint>
#include <string>
#include <swimbench_lcm/estop_t.hpp>
#include <vector>

#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench::node {

// On this process's ESTOP channel (its rig's prefix); true when LCM took it.
inline bool publish_estop(lcm_t* lcm, const std::string& source, const std::string& reason) {
  swimbench_lcm::estop_t m;
  m.utime = static_cast<std::int64_t>(drivers::realtime_now_us());
  m.source = source;
  m.reason = reason;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return lcm_publish(lcm, channel("ESTOP").c_str(), buf.data(),
                     static_cast<unsigned>(buf.size())) == 0;
}

}  // namespace swimbench::bench::node
