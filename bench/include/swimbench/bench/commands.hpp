#pragma once
// Subcommands of the swimbench binary. Each registers its options on the app and returns the
// exit status through the callback's `status`: 0 success, 2 bad input (formats.md), 1 failure.
#include <CLI/CLI.hpp>

namespace swimbench::bench {

void add_evaluate_command(CLI::App& app, int& status);
void add_examples_command(CLI::App& app, int& status);
void add_optimize_command(CLI::App& app, int& status);
void add_reproduce_command(CLI::App& app, int& status);
void add_can_command(CLI::App& app, int& status);
void add_track_command(CLI::App& app, int& status);
void add_camera_command(CLI::App& app, int& status);
void add_monitor_command(CLI::App& app, int& status);
void add_render_command(CLI::App& app, int& status);
void add_calibrate_command(CLI::App& app, int& status);
void add_plant_command(CLI::App& app, int& status);
void add_actuate_command(CLI::App& app, int& status);
void add_launch_command(CLI::App& app, int& status);
void add_replay_command(CLI::App& app, int& status);
void add_run_command(CLI::App& app, int& status);
void add_report_command(CLI::App& app, int& status);
void add_demo_command(CLI::App& app, int& status);
void add_estop_command(CLI::App& app, int& status);
void add_timeline_command(CLI::App& app, int& status);
void add_design_command(CLI::App& app, int& status);
void add_measure_command(CLI::App& app, int& status);
// --log-file FILE and --log-level L on a command that runs as a node (nodes/node_log.hpp).
void add_node_log_options(CLI::App* command);
// --channel-prefix P on a command that publishes or listens on LCM (nodes/channel_prefix.hpp).
void add_channel_prefix_option(CLI::App* command);
// DIR/report.html, or TO/report.html when `to` is given (and a headless-Chromium screenshot when
// `screenshot` is a path). The experiment itself is only read.
int write_experiment_report(const std::string& dir, const std::string& screenshot,
                            std::ostream& out, const std::string& to = "");

}  // namespace swimbench::bench
