// Arbitrary bytes as a plant file, and when it reads, the plant it describes simulated for 20 ms
// (at most 2000 body steps) from a bent start (every actuator at 0.8 of its range, released): the
// body either stays finite or says it stopped being finite (PlantTruth::body_finite, which the
// plant node reports in PLANT_TRUTH). A crash, a sanitizer report, an exception from a plant
// the reader accepted, or a non-finite state the plant does not own up to stops the fuzzer.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/plant/simulated_plant.hpp"

namespace {

bool finite(const swimbench::bench::PlantTruth& t) {
  bool ok = std::isfinite(t.pose.x()) && std::isfinite(t.pose.y()) && std::isfinite(t.pose.theta());
  for (double v : t.actuator_states) ok = ok && std::isfinite(v);
  for (double v : t.actuator_power) ok = ok && std::isfinite(v);
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz-plant-sim.yaml");
  swimbench::bench::PlantSetup s;
  try {
    s = swimbench::bench::read_plant_config(path);
  } catch (const swimbench::bench::ConfigError&) {
    return 0;
  }
  swimbench::bench::SimulatedPlant plant(s.plant);
  plant.boot(0);
  const Eigen::VectorXd bent =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(s.plant.actuators.size()), 0.8);
  plant.place(bent, swimbench::optimizer::SE2(0.0, 0.0, 0.0));
  // 20 ms, or 2000 of the elastic body's own steps if those are shorter: bounded work per input.
  const double dt =
      s.plant.body_model == swimbench::bench::BodyModel::Elastic ? s.plant.elastic.time_step : 1e-3;
  const auto horizon_us = static_cast<std::uint64_t>(std::min(0.02, 2000 * dt) * 1e6);
  for (int i = 1; i <= 20; ++i) plant.step(std::max<std::uint64_t>(1, horizon_us * i / 20));
  const auto truth = plant.truth();
  if (truth.body_finite && !finite(truth)) std::abort();
  return 0;
}
