// Arbitrary bytes as an experiment's YAML (`swimbench run CONFIG`), beside files of the names it
// may refer to: a configuration in its ranges, or a ConfigError naming the file. Anything else
// stops the fuzzer.
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/bench/trial/experiment_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz-experiment.yaml");
  try {
    const auto c = swimbench::bench::read_experiment_config(path);
    if (c.trials < 1 || c.measure_cycles < 1 || !(c.period_s > 0)) std::abort();
  } catch (const swimbench::bench::ConfigError& e) {
    if (!swimbench::fuzz::names_the_file(e, path)) std::abort();
  }
  return 0;
}
