#pragma once
// The commands that read, write or show images (track, render, calibrate, report, reproduce,
// demo) live in a second executable, swimbench-imaging, beside swimbench: OpenCV's codecs, video
// and window modules cost every process that links them a quarter second and 70 MB at start, and
// the rest of the command line needs none of them (docs/architecture.md). swimbench lists them in
// its help and hands them on with the command line unchanged.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace swimbench::bench {

struct ImagingCommand {
  const char* name;
  const char* description;
};
const std::vector<ImagingCommand>& imaging_commands();
// The one-line description of an imaging command, as both executables show it.
const char* imaging_description(const std::string& name);
bool is_imaging_command(const char* name);
// Lists the imaging commands in swimbench's help (they are never parsed here).
void add_imaging_placeholders(CLI::App& app);
// Replaces this process by swimbench-imaging with the same arguments (argv[0] kept, so usage
// lines read the same, and the same PID, so a launcher's signals reach it). Returns only on
// failure: 1, with the reason on stderr.
int exec_imaging(char** argv);
// From swimbench-imaging: the swimbench beside it (or in ../../bin when it sits in libexec).
std::filesystem::path swimbench_executable();

// The title, --version and "one subcommand" that both executables' command lines share.
void prepare_app(CLI::App& app);

// Parses and runs `app`: 0/1/2 as the subcommand set `status`, 2 for bad arguments and for an
// input the model refuses, 1 for any other failure (formats.md's exit statuses).
int run_command_line(CLI::App& app, int argc, char** argv, const int& status);

}  // namespace swimbench::bench
