#pragma once
// Shared by `optimize` and `reproduce`: one optimisation from a request to a written gait file.
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "swimbench/optimizer/co_optimizer.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"

namespace swimbench::bench {

struct OptimizeRequest {
  std::string swimmer;
  optimizer::FluidModel fluid;
  std::string init, out;
  std::optional<optimizer::GaitFile> seed;  // used when no init file is given
  int control_points = 10;
  optimizer::OptimizeOptions options;
  std::function<void()> search_done;  // called when the search returns (ends a progress line)
};

// Validates, optimises, writes `out` atomically. Returns the exit status (0, 2 bad input, 1).
int run_optimize(const OptimizeRequest& req, std::ostream& out, std::ostream& err,
                 optimizer::OptimizationResult* result = nullptr);

}  // namespace swimbench::bench
