#pragma once
// The launcher: a set of nodes from a launch file (examples/sim.launch.yaml) as child processes,
// their output prefixed, restarted with a growing backoff when they die, stopped in reverse order.
#include <string>

namespace swimbench::bench {

// Runs until SIGINT/SIGTERM, or for `seconds` (> 0). Keeps the logs in `log_dir` when given, else
// in the launch file's log_dir, if any. Throws std::runtime_error for a launch file it cannot use
// or a log folder it cannot write, naming what is wrong; returns the exit status otherwise.
int run_launch(const std::string& path, double seconds, const std::string& log_dir = "");

}  // namespace swimbench::bench
