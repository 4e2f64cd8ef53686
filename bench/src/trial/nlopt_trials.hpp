#pragma once
// Trials from inside an NLopt search (refine_gait, refine_gait_constrained). Only NLopt's own
// exceptions may leave its callbacks: a RefineStop, or any failure of a trial, becomes its forced
// stop, and the failure is rethrown once the search has returned.
#include <exception>
#include <functional>
#include <nlopt.hpp>
#include <vector>

#include "swimbench/bench/trial/gait_refiner.hpp"

namespace swimbench::bench::detail {

inline RefineStep trial_in_search(
    const std::function<RefineStep(const std::vector<double>&)>& trial,
    const std::vector<double>& x, std::exception_ptr& failure) {
  try {
    return trial(x);
  } catch (const RefineStop&) {
    throw nlopt::forced_stop();
  } catch (...) {
    failure = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// Runs the search from x; a stop by measurements noisier than the steps leaves the best so far.
inline void run_search(nlopt::opt& opt, std::vector<double> x, const std::exception_ptr& failure) {
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // Steps below what the trials resolve: the best so far stands.
  } catch (const nlopt::forced_stop&) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace swimbench::bench::detail
