#include <exception>
#include <filesystem>
#include <iostream>

#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::bench {

void prepare_app(CLI::App& app) {
  app.description(
      "swimbench: design-and-gait co-optimisation and a test bench for soft swimming robots");
  app.set_version_flag("--version", SWIMBENCH_VERSION);
  app.require_subcommand(1);
}

int run_command_line(CLI::App& app, int argc, char** argv, const int& status) {
  if (const std::string bad = node::check_channel_prefix_environment(); !bad.empty()) {
    std::cerr << "swimbench: " << bad << "\n";
    return 2;  // a rig's prefix that would be ignored would let two rigs hear each other
  }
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
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "swimbench: " << e.what() << "\n";
    // A path no file system can hold is bad input; a disk that fails is a failure at run time.
    return e.code() == std::errc::filename_too_long ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "swimbench: " << e.what() << "\n";
    return 1;
  }
  return status;
}

}  // namespace swimbench::bench
