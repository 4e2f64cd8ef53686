#include <CLI/CLI.hpp>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"

// The command line without image I/O: what needs a camera, a window or an image file is handed
// to swimbench-imaging before anything is parsed (imaging_commands.hpp).
int main(int argc, char** argv) {
  namespace b = swimbench::bench;
  if (argc > 1 && b::is_imaging_command(argv[1])) return b::exec_imaging(argv);
  CLI::App app;
  b::prepare_app(app);
  int status = 0;
  b::add_evaluate_command(app, status);
  b::add_examples_command(app, status);
  b::add_optimize_command(app, status);
  b::add_can_command(app, status);
  b::add_plant_command(app, status);
  b::add_replay_command(app, status);
  b::add_run_command(app, status);
  b::add_estop_command(app, status);
  b::add_actuate_command(app, status);
  b::add_launch_command(app, status);
  b::add_timeline_command(app, status);
  b::add_design_command(app, status);
  b::add_measure_command(app, status);
  b::add_imaging_placeholders(app);
  return b::run_command_line(app, argc, argv, status);
}
