// Measured refinement with the displacement floor as a constraint, not a penalty: NLopt's COBYLA
// in the same subspace and bounds as refine_gait. Under the energy objective the best command
// swims just the floor (a smaller stroke always costs less per metre), so the optimum sits on the
// floor's edge, where the floored score has a kink that a quadratic model (BOBYQA) reads as a
// slope away from it. COBYLA keeps the efficiency and the constraint as two linear models and
// walks along the edge.
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <optional>

#include "swimbench/bench/trial/gait_refiner.hpp"

#include "nlopt_trials.hpp"

namespace swimbench::bench {
namespace {

class ConstrainedSearch {
 public:
  ConstrainedSearch(const std::function<RefineStep(const std::vector<double>&)>& trial,
                    double floor, const RefineStep* known_start)
      : trial_(trial), floor_(floor), known_(known_start) {}

  // Signed efficiency, larger is better; an invalid trial gets the worst seen so far.
  double objective(const std::vector<double>& x) {
    const RefineStep& s = step_at(x);
    if (!s.valid) return worst_;
    if (sign_ == 0.0) sign_ = s.efficiency < 0 ? -1.0 : 1.0;
    const double value = sign_ * s.efficiency;
    worst_ = seen_ ? std::min(worst_, value) : value;
    seen_ = true;
    const bool feasible = floor_ <= 0 || std::abs(s.displacement) >= floor_;
    if (feasible && (!have_best_ || value > sign_ * out.best_efficiency)) {
      have_best_ = true;
      out.best = x;
      out.best_efficiency = s.efficiency;
    }
    return value;
  }

  // At most 0 where the trial swam the floor (relative to it); an invalid trial is infeasible.
  double constraint(const std::vector<double>& x) {
    const RefineStep& s = step_at(x);
    if (!s.valid) return 1.0;
    return floor_ > 0 ? (floor_ - std::abs(s.displacement)) / floor_ : -1.0;
  }

  RefineResult out;
  std::exception_ptr failure;

 private:
  // COBYLA asks for the objective and then the constraint at each point: one trial serves both.
  const RefineStep& step_at(const std::vector<double>& x) {
    if (last_x_ && *last_x_ == x) return last_;
    if (first_ && known_) {
      last_ = *known_;
    } else {
      last_ = detail::trial_in_search(trial_, x, failure);
      ++out.trials;
    }
    first_ = false;
    last_x_ = x;
    return last_;
  }

  const std::function<RefineStep(const std::vector<double>&)>& trial_;
  double floor_;
  const RefineStep* known_;
  bool first_ = true, seen_ = false, have_best_ = false;
  double worst_ = 0.0, sign_ = 0.0;
  std::optional<std::vector<double>> last_x_;
  RefineStep last_;
};

double call_objective(unsigned n, const double* x, double*, void* self) {
  return static_cast<ConstrainedSearch*>(self)->objective(std::vector<double>(x, x + n));
}

double call_constraint(unsigned n, const double* x, double*, void* self) {
  return static_cast<ConstrainedSearch*>(self)->constraint(std::vector<double>(x, x + n));
}

}  // namespace

RefineResult refine_gait_constrained(
    const optimizer::GaitFile& start, int budget,
    const std::function<RefineStep(const std::vector<double>& point)>& trial, double floor,
    const RefineStep* known_start, const std::vector<int>& harmonics) {
  const std::vector<double> x0 = open_loop_point(start, harmonics);
  const unsigned n = static_cast<unsigned>(x0.size());
  const std::size_t m = start.gait.size();
  ConstrainedSearch search(trial, floor, known_start);
  search.out.best = x0;
  nlopt::opt opt(nlopt::LN_COBYLA, n);
  const auto [lo, hi] = refine_bounds(m, harmonics);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  std::vector<double> step(n, 0.15);
  for (std::size_t i = m; i < n; ++i) step[i] = 0.04;
  opt.set_initial_step(step);
  opt.set_maxeval(budget + (known_start ? 1 : 0));
  opt.set_xtol_abs(1e-3);
  opt.set_max_objective(call_objective, &search);
  opt.add_inequality_constraint(call_constraint, &search, 1e-3);
  detail::run_search(opt, x0, search.failure);
  return search.out;
}

}  // namespace swimbench::bench
