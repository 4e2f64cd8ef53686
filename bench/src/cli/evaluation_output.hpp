#pragma once
// One evaluation as the commands print it (evaluate, examples, optimize): a table, or the JSON
// object of formats.md.
#include <nlohmann/json.hpp>
#include <ostream>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

nlohmann::json evaluation_json(const optimizer::Evaluation& e, const optimizer::FluidModel& fluid,
                               const optimizer::EvaluationOptions& options);
void print_evaluation(std::ostream& os, const optimizer::Evaluation& e,
                      const optimizer::GaitFile& file);

}  // namespace swimbench::bench
