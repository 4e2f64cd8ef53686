#pragma once
// A launch file (examples/sim.launch.yaml): the nodes the launcher starts, in order.
#include <string>
#include <vector>

namespace swimbench::bench {

struct LaunchEntry {
  std::string name;
  std::vector<std::string> command;  // program and arguments; "swimbench" is this binary
  bool restart = true;
  double delay = 0;  // seconds after launch before the first start
};

struct LaunchFile {
  std::vector<LaunchEntry> nodes;
  std::string log_dir;  // where each node's log is kept (log_dir:), empty if not asked for
  std::string
      channel_prefix;  // the rig's LCM channel prefix (channel_prefix:), handed to the nodes
};

// Throws std::runtime_error naming the file and the entry's field for a file it cannot use.
LaunchFile read_launch_file(const std::string& path);

}  // namespace swimbench::bench
