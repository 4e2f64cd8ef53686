// Arbitrary bytes as a plant file (`swimbench plant --config`): every input ends in a setup or a
// ConfigError naming the file; a setup has finite numbers where the plant divides by them.
// Anything else (a crash, a sanitizer report, another exception) stops the fuzzer.
#include <cmath>
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/bench/plant/plant_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz-plant.yaml");
  try {
    const auto s = swimbench::bench::read_plant_config(path);
    if (!(s.camera.pixels_per_metre > 0) || !std::isfinite(s.max_half_width)) std::abort();
  } catch (const swimbench::bench::ConfigError& e) {
    if (!swimbench::fuzz::names_the_file(e, path)) std::abort();
  }
  return 0;
}
