#pragma once
// The checks of an ACTUATOR_COMMAND before the actuate node takes it (its envelope still clamps
// what it takes): every field the node uses, in range.
#include <cmath>
#include <cstdint>
#include <string>
#include <swimbench_lcm/actuator_command_t.hpp>

namespace swimbench::bench {

// Empty when the command can be taken at real time `now_utime`, else the reason it is refused.
inline std::string command_refusal(const swimbench_lcm::actuator_command_t& m, int channels,
                                   std::int64_t now_utime) {
  if (m.count != channels) return "count is not the actuator count";
  if (m.expires_utime <= now_utime) return "already expired";
  for (double v : m.setpoint) {
    if (!std::isfinite(v) || std::abs(v) > 3.2) return "setpoint not finite or beyond +-3.2";
  }
  return "";
}

}  // namespace swimbench::bench
