#pragma once
// The JSON forms of an evaluation (`evaluate --json`, one line of `evaluate --batch`) and of an
// optimisation's result (the `result` object of an optimised gait file), as formats.md gives
// them: written once, for the command line and the Python module alike.
#include <nlohmann/json.hpp>
#include <string>

#include "swimbench/optimizer/co_optimizer.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/fluid.hpp"

namespace swimbench::optimizer {

nlohmann::json evaluation_json(const Evaluation& e, const FluidModel& fluid,
                               const EvaluationOptions& options);
nlohmann::json result_json(const OptimizationResult& r, const std::string& swimmer);

}  // namespace swimbench::optimizer
