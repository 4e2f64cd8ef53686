// One full evaluation (exact displacement, Lie-bracket estimate, cost) of a two-mode swimmer,
// and its parts, over the segment count N and the number of time samples; and the exact
// gradient's cost in evaluations for every swimmer at both Re.
//   build/release/benchmarks/bench_evaluate --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
//   build/release/benchmarks/bench_evaluate --benchmark_filter=GradientInEvaluations
//     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "swimbench/optimizer/efficiency_gradient.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"

namespace {
using namespace swimbench::optimizer;

Design two_modes() {
  return {ShapeMode::spline({0.1, 0.5, 0.9, 1.0, 0.8, 0.3, -0.2, -0.6, -0.9, -1.0}),
          ShapeMode::spline({-0.4, 0.2, 0.7, 0.9, 0.6, 0.1, -0.5, -0.8, -0.7, -0.3})};
}
Gait circle(double a) {
  std::vector<std::vector<double>> rows(2);
  for (int j = 0; j < 10; ++j) {
    rows[0].push_back(a * std::cos(2 * std::numbers::pi * j / 10));
    rows[1].push_back(a * std::sin(2 * std::numbers::pi * j / 10));
  }
  return Gait(rows);
}
FluidModel fluid(int re) {
  return re == 0 ? FluidModel{Regime::Low, 2.0, 100.0} : FluidModel{Regime::High, 2.0, 100.0};
}

void BM_FullEvaluation(benchmark::State& state) {
  const SwimmerModel model(two_modes(), fluid(static_cast<int>(state.range(2))),
                           static_cast<int>(state.range(0)));
  const Gait gait = circle(3.0);
  EvaluationOptions o;
  o.time_samples = static_cast<int>(state.range(1));
  int evals = 0;
  for (auto _ : state) {
    const auto e = evaluate(model, gait, o);
    evals = e.connection_evaluations;
    benchmark::DoNotOptimize(e.efficiency);
  }
  state.counters["conn_evals"] = evals;
}
BENCHMARK(BM_FullEvaluation)
    ->ArgNames({"N", "T", "highRe"})
    ->Args({100, 100, 0})
    ->Args({100, 100, 1})
    ->Args({50, 100, 0})
    ->Args({200, 100, 0})
    ->Args({400, 100, 0})
    ->Args({100, 50, 0})
    ->Args({100, 200, 0})
    ->Args({100, 400, 0})
    ->Unit(benchmark::kMicrosecond);

void BM_ExactDisplacement(benchmark::State& state) {
  const SwimmerModel model(two_modes(), fluid(0), static_cast<int>(state.range(0)));
  const Gait gait = circle(3.0);
  for (auto _ : state) benchmark::DoNotOptimize(exact_displacement(model, gait).displacement.x());
}
BENCHMARK(BM_ExactDisplacement)->ArgName("N")->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_LieBracket(benchmark::State& state) {
  const SwimmerModel model(two_modes(), fluid(0), 100);
  const Gait gait = circle(3.0);
  for (auto _ : state) benchmark::DoNotOptimize(lie_bracket_estimate(model, gait, 100).x());
}
BENCHMARK(BM_LieBracket)->Unit(benchmark::kMicrosecond);

void BM_Cost(benchmark::State& state) {
  const SwimmerModel model(two_modes(), fluid(static_cast<int>(state.range(0))), 100);
  const Gait gait = circle(3.0);
  for (auto _ : state) benchmark::DoNotOptimize(gait_cost(model, gait, 100));
}
BENCHMARK(BM_Cost)->ArgName("highRe")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Connection(benchmark::State& state) {
  const SwimmerModel model(two_modes(), fluid(0), static_cast<int>(state.range(0)));
  auto ws = model.make_workspace();
  LocalQuantities lq;
  const double b[2] = {1.3, -0.7};
  for (auto _ : state) {
    model.evaluate(b, Need::Connection, lq, ws);
    benchmark::DoNotOptimize(lq.connection(0, 0));
  }
}
BENCHMARK(BM_Connection)->ArgName("N")->Arg(100)->Unit(benchmark::kMicrosecond);

// The exact gradient of the efficiency with respect to every decision variable, against one
// evaluation (exact displacement, bracket estimate, cost) of the same swimmer at the same point:
// gradient_in_evaluations is the gradient's cost in evaluations. Swimmers: 0 three-link,
// 1 serpenoid, 2 modes:2, 3 modes:3, 4 flexible, at their starting designs.
const char* const kSwimmers[] = {"three-link", "serpenoid", "modes:2", "modes:3", "flexible"};

DesignVariables swimmer_variables(const benchmark::State& state) {
  const auto kind = parse_swimmer(kSwimmers[state.range(0)]);
  return DesignVariables(starting_design(kind, fluid(static_cast<int>(state.range(1))), 10),
                         free_modes(kind));
}

// Both in one loop, alternating, each timed on its own clock: this VM's speed drifts by up to a
// third between runs, so the ratio is only meaningful from the same iterations.
void BM_GradientInEvaluations(benchmark::State& state) {
  const DesignVariables vars = swimmer_variables(state);
  const Eigen::VectorXd x = vars.initial();
  const GaitFile f = vars.to_file(x);
  const SwimmerModel model(f.modes, f.fluid, 100);
  const Gait gait = f.make_gait();
  using Clock = std::chrono::steady_clock;
  Clock::duration evaluation{}, gradient{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(evaluate(model, gait).efficiency);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(parts_gradient(vars, x).cost);
    const auto t2 = Clock::now();
    evaluation += t1 - t0;
    gradient += t2 - t1;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["variables"] = vars.size();
  state.counters["evaluation_ms"] =
      std::chrono::duration<double, std::milli>(evaluation).count() / iterations;
  state.counters["gradient_ms"] =
      std::chrono::duration<double, std::milli>(gradient).count() / iterations;
  state.counters["gradient_in_evaluations"] = std::chrono::duration<double>(gradient).count() /
                                              std::chrono::duration<double>(evaluation).count();
}

void swimmers_at_both_re(benchmark::internal::Benchmark* b) {
  b->ArgNames({"swimmer", "highRe"})->Unit(benchmark::kMillisecond);
  for (int re : {0, 1})
    for (int k = 0; k < 5; ++k) b->Args({k, re});
}
BENCHMARK(BM_GradientInEvaluations)->Apply(swimmers_at_both_re);

}  // namespace

BENCHMARK_MAIN();
