// What every node shares on the command line: --log-file and --log-level (nodes/node_log.hpp),
// and the rig's --channel-prefix (nodes/channel_prefix.hpp).
#include <stdexcept>
#include <string>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace swimbench::bench {

void add_node_log_options(CLI::App* command) {
  command->add_option_function<std::string>(
      "--log-file",
      [](const std::string& path) {
        try {
          node::open_log_file(path);
        } catch (const std::runtime_error& e) {
          throw CLI::ValidationError("--log-file", e.what());
        }
      },
      "also append the node's log (the stamped lines of stderr) to FILE");
  command
      ->add_option_function<std::string>(
          "--log-level",
          [](const std::string& word) { node::set_log_level(*node::parse_log_level(word)); },
          "least level logged: debug, info (default), warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
}

void add_channel_prefix_option(CLI::App* command) {
  command->add_option_function<std::string>(
      "--channel-prefix",
      [](const std::string& prefix) {
        try {
          node::set_channel_prefix(prefix);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--channel-prefix", e.what());
        }
      },
      "this rig's LCM channels: RIG1_ means RIG1_CAMERA, RIG1_ESTOP, ... (default: "
      "SWIMBENCH_CHANNEL_PREFIX, else none)");
}

}  // namespace swimbench::bench
