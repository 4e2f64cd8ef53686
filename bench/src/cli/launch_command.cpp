// `swimbench launch FILE`: the launcher (nodes/launcher.cpp) from the command line.
#include <iostream>
#include <memory>
#include <stdexcept>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/launcher.hpp"

namespace swimbench::bench {

void add_launch_command(CLI::App& app, int& status) {
  auto file = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(0);
  auto log_dir = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "launch", "Start a set of nodes (examples/sim.launch.yaml), restart, stop in order");
  c->add_option("file", *file, "launch file")->required()->check(CLI::ExistingFile);
  c->add_option("--seconds", *seconds, "stop everything after S seconds")
      ->check(CLI::PositiveNumber);
  c->add_option("--log-dir", *log_dir,
                "keep each node's log in DIR/NAME.log, time-stamped (overrides log_dir:)");
  add_channel_prefix_option(c);
  c->callback([file, seconds, log_dir, &status] {
    try {
      status = run_launch(*file, *seconds, *log_dir);
    } catch (const std::runtime_error& e) {
      std::cerr << "swimbench launch: " << e.what() << "\n";
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
