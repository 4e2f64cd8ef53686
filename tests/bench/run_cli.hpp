#pragma once
// Runs the swimbench binary as a user would, capturing exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swimbench::test {
namespace fs = std::filesystem;

struct Run {
  int status;
  std::string out, err;
};

// `input`: a file the command reads as its standard input (default: none, /dev/null).
inline Run run(const std::string& args, const std::string& input = "/dev/null") {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() / ("swimbench-cli-" + std::to_string(::getpid()) +
                                                     "-" + std::to_string(counter++));
  const std::string cmd = std::string(SWIMBENCH_BINARY) + " " + args + " >" + base.string() +
                          ".out 2>" + base.string() + ".err <" + input;
  const int raw = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    fs::remove(p);
    return ss.str();
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(base.string() + ".out"),
          slurp(base.string() + ".err")};
}

}  // namespace swimbench::test
