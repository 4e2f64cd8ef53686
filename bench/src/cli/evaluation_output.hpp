#pragma once
// One evaluation as the commands print it (evaluate, examples, optimize): the table; the JSON
// object of formats.md is the optimizer's (result_json.hpp).
#include <ostream>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/result_json.hpp"

namespace swimbench::bench {

void print_evaluation(std::ostream& os, const optimizer::Evaluation& e,
                      const optimizer::GaitFile& file);

}  // namespace swimbench::bench
