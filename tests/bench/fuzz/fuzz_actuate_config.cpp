// Arbitrary bytes as an actuate node's configuration: a configuration whose shapes match its
// channel count, or a ConfigError naming the file. Anything else stops the fuzzer.
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz-actuate.yaml");
  try {
    const auto c = swimbench::bench::read_actuate_config(path);
    if (c.shapes.size() != static_cast<std::size_t>(c.client.protocol.channels) ||
        c.gains.size() != c.shapes.size())
      std::abort();
  } catch (const swimbench::bench::ConfigError& e) {
    if (!swimbench::fuzz::names_the_file(e, path)) std::abort();
  }
  return 0;
}
