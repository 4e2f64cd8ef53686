// --log-file and --log-level, for every command that runs as a node (nodes/node_log.hpp).
#include <stdexcept>
#include <string>

#include "swimbench/bench/commands.hpp"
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

}  // namespace swimbench::bench
