// Arbitrary bytes as a launch file (`swimbench launch FILE`): a list of nodes, each with a name
// and a command, or a std::runtime_error naming the file (and the entry). A YAML error that
// escapes the reader unnamed, or anything else, stops the fuzzer.
#include <yaml-cpp/yaml.h>

#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/bench/nodes/launch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz.launch.yaml");
  try {
    const auto nodes = swimbench::bench::read_launch_file(path).nodes;
    if (nodes.empty()) std::abort();
    for (const auto& n : nodes)
      if (n.command.empty() || !(n.delay >= 0)) std::abort();
  } catch (const YAML::Exception&) {
    std::abort();
  } catch (const std::runtime_error& e) {
    if (!swimbench::fuzz::names_the_file(e, path)) std::abort();
  }
  return 0;
}
