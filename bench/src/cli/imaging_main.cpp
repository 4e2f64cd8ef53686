#include <CLI/CLI.hpp>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"

// swimbench-imaging: the commands that read, write or show images, started by swimbench with
// its own command line (argv[0] is still "swimbench").
int main(int argc, char** argv) {
  namespace b = swimbench::bench;
  CLI::App app;
  b::prepare_app(app);
  int status = 0;
  b::add_reproduce_command(app, status);
  b::add_track_command(app, status);
  b::add_camera_command(app, status);
  b::add_monitor_command(app, status);
  b::add_render_command(app, status);
  b::add_calibrate_command(app, status);
  b::add_report_command(app, status);
  b::add_demo_command(app, status);
  return b::run_command_line(app, argc, argv, status);
}
