// The plant's body models in simulated time on one core, camera off: how many times faster than
// real time one simulated second runs (the plant steps its body every millisecond).
//   build/release/benchmarks/bench_plant_body [--benchmark_repetitions=5]
// The counter `x_real_time` is simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <cmath>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/plant/simulated_plant.hpp"

namespace {

using namespace swimbench::bench;

// One simulated second per iteration: the serpenoid actuator states, the body stepped each ms.
void swim_seconds(benchmark::State& state, PlantBody& body) {
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i, ++k) {
      Eigen::VectorXd b(2);
      b << std::cos(2 * M_PI * k / 1000.0), std::sin(2 * M_PI * k / 1000.0);
      body.advance(b, 1e-3);
    }
    benchmark::DoNotOptimize(body.pose());
  }
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void run_one_second(benchmark::State& state, const char* example) {
  const PlantSetup s = read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/" + example);
  ElasticBodyParams p = s.plant.elastic;
  p.length = s.plant.body_length;
  p.segments = static_cast<int>(state.range(0));
  ElasticBody body(s.plant.actuator_shapes, p);
  swim_seconds(state, body);
}

void BM_ElasticLowRe(benchmark::State& state) {
  run_one_second(state, "elastic-plant.yaml");
}
void BM_ElasticHighRe(benchmark::State& state) {
  run_one_second(state, "elastic-plant-high-re.yaml");
}
BENCHMARK(BM_ElasticLowRe)->Arg(30)->Arg(60)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ElasticHighRe)->Arg(30)->Arg(60)->Arg(100)->Unit(benchmark::kMillisecond);

// The kinematic body (the optimiser's connection), for comparison.
void BM_Kinematic(benchmark::State& state) {
  const PlantSetup s = read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/plant.yaml");
  SwimmingBody body(s.plant.actuator_shapes, s.plant.fluid, s.plant.body_length,
                    static_cast<int>(state.range(0)));
  swim_seconds(state, body);
}
BENCHMARK(BM_Kinematic)->Arg(60)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
