#pragma once
// A derivative-free NLopt search over a value type with `double score(const std::vector<double>&)`
// (which keeps its own best): the callback, and a stop on roundoff that leaves the best so far.
#include <nlopt.hpp>
#include <vector>

namespace swimbench::bench::detail {

template <typename Search>
void nlopt_search(nlopt::opt& o, std::vector<double> x, Search& search, bool maximise) {
  const nlopt::func f = [](unsigned n, const double* v, double*, void* self) {
    return static_cast<Search*>(self)->score(std::vector<double>(v, v + n));
  };
  if (maximise)
    o.set_max_objective(f, &search);
  else
    o.set_min_objective(f, &search);
  double value = 0.0;
  try {
    o.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // Steps below what the score resolves: the best so far stands.
  }
}

}  // namespace swimbench::bench::detail
