#include "swimbench/optimizer/result_json.hpp"

namespace swimbench::optimizer {

using nlohmann::json;

namespace {
json pose(const SE2& g) {
  return {{"x", g.x()}, {"y", g.y()}, {"theta", g.theta()}};
}
}  // namespace

json evaluation_json(const Evaluation& e, const FluidModel& fluid,
                     const EvaluationOptions& options) {
  return {{"displacement", pose(e.displacement)},
          {"lie_bracket_estimate", pose(e.lie_bracket_estimate)},
          {"cost", e.cost},
          {"efficiency", e.efficiency},
          {"direction", to_string(e.direction)},
          {"re", fluid.name()},
          {"segments", e.segments},
          {"time_samples", e.time_samples},
          {"tolerance", options.tolerance},
          {"integration_steps", e.integration_steps}};
}

json result_json(const OptimizationResult& r, const std::string& swimmer) {
  const auto& e = r.evaluation;
  return {{"swimmer", swimmer},
          {"direction", to_string(e.direction)},
          {"efficiency", e.efficiency},
          {"displacement", pose(e.displacement)},
          {"cost", e.cost},
          {"min_distance", r.min_distance},
          {"iterations", r.iterations},
          {"evaluations", r.evaluations},
          {"seconds", r.seconds},
          {"algorithm", r.algorithm},
          {"termination", r.termination},
          {"gradient", r.gradient},
          {"segments", e.segments}};
}

}  // namespace swimbench::optimizer
