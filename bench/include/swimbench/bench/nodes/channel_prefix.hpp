#pragma once
// The rig's LCM channel prefix: with RIG1_, the plant publishes RIG1_CAMERA, the actuate node
// listens on RIG1_GAIT_PLAN and RIG1_ESTOP, and so on, so that two rigs on one network do not
// hear each other. Set by --channel-prefix, or inherited through SWIMBENCH_CHANNEL_PREFIX (the
// launcher and the demo hand it to the nodes they start that way, as LCM_DEFAULT_URL is).
// Channels read from a recorded log keep the names they were recorded with.
#include <string>
#include <string_view>

namespace swimbench::bench::node {

inline constexpr const char* kChannelPrefixVariable = "SWIMBENCH_CHANNEL_PREFIX";

// Why `prefix` cannot be a prefix (letters, digits and '_', at most 32), or "" if it can.
std::string channel_prefix_refusal(std::string_view prefix);
// Sets the prefix for this process and for the processes it starts; throws std::invalid_argument.
void set_channel_prefix(const std::string& prefix);
// The prefix in force: the last set_channel_prefix(), else the environment's (checked by
// check_channel_prefix_environment() when the command line starts), else none.
const std::string& channel_prefix();
// "" or why the environment's prefix is refused.
std::string check_channel_prefix_environment();

// `name` on this rig: the prefix and the name.
std::string channel(std::string_view name);

}  // namespace swimbench::bench::node
