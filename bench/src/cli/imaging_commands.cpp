#include "swimbench/bench/imaging_commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace swimbench::bench {
namespace fs = std::filesystem;

const std::vector<ImagingCommand>& imaging_commands() {
  static const std::vector<ImagingCommand> commands{
      {"reproduce", "Run the paper's comparison at low and high Re"},
      {"track", "Track the body curve from a camera, video file or image folder"},
      {"camera", "Publish a camera's frames on LCM (the camera node), raw or as JPEG"},
      {"monitor", "Serve the operator's live page: camera, nodes, actuators, e-stop button"},
      {"render", "Write rendered camera frames of a swimming body with known truth"},
      {"calibrate", "Calibrate the tank camera (docs/tank-guide.md)"},
      {"report", "Write an experiment's HTML report with its figures (DIR/report.html)"},
      {"demo",
       "The main job: model optimum, closed-loop refinement on the simulated plant, report"},
  };
  return commands;
}

const char* imaging_description(const std::string& name) {
  for (const auto& c : imaging_commands())
    if (name == c.name) return c.description;
  return "";
}

bool is_imaging_command(const char* name) {
  return name != nullptr && imaging_description(name)[0] != '\0';
}

void add_imaging_placeholders(CLI::App& app) {
  for (const auto& c : imaging_commands()) app.add_subcommand(c.name, c.description);
}

namespace {

// `name` beside this executable (the build tree, an installed bin/), else at `elsewhere`
// relative to this executable's folder (an installation that keeps helpers in libexec).
fs::path beside_me(const char* name, const fs::path& elsewhere) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return name;
  const fs::path beside = self.parent_path() / name;
  if (fs::exists(beside, ec)) return beside;
  return (self.parent_path() / elsewhere / name).lexically_normal();
}

}  // namespace

fs::path swimbench_executable() {
  return beside_me("swimbench", "../../bin");
}

int exec_imaging(char** argv) {
  const fs::path helper = beside_me("swimbench-imaging", "../libexec/swimbench");
  ::execv(helper.c_str(), argv);
  const int err = errno;
  std::cerr << "swimbench: " << argv[1] << " runs in " << helper.string()
            << ", which could not be started: " << std::strerror(err) << "\n";
  return 1;
}

}  // namespace swimbench::bench
