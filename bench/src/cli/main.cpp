#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "swimbench/bench/commands.hpp"
#include "swimbench/optimizer/evaluation.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swimbench: design-and-gait co-optimisation and a test bench for soft swimming robots"};
  app.set_version_flag("--version", SWIMBENCH_VERSION);
  app.require_subcommand(1);
  int status = 0;
  swimbench::bench::add_evaluate_command(app, status);
  swimbench::bench::add_examples_command(app, status);
  swimbench::bench::add_optimize_command(app, status);
  swimbench::bench::add_reproduce_command(app, status);
  swimbench::bench::add_can_command(app, status);
  swimbench::bench::add_track_command(app, status);
  swimbench::bench::add_calibrate_command(app, status);
  swimbench::bench::add_plant_command(app, status);
  swimbench::bench::add_replay_command(app, status);
  swimbench::bench::add_run_command(app, status);
  swimbench::bench::add_report_command(app, status);
  swimbench::bench::add_demo_command(app, status);
  swimbench::bench::add_estop_command(app, status);
  swimbench::bench::add_actuate_command(app, status);
  swimbench::bench::add_launch_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // bad arguments are bad input, as for files (formats.md)
  } catch (const swimbench::optimizer::EvaluationRefused& e) {
    std::cerr << "swimbench: refused: " << e.what() << "\n";
    return 2;  // an input the model will not integrate is bad input
  } catch (const std::exception& e) {
    std::cerr << "swimbench: " << e.what() << "\n";
    return 1;
  }
  return status;
}
