#pragma once
// The gait: one periodic shape variable b_i(t) per shape mode, over a period T = 1.
#include <Eigen/Core>
#include <vector>

#include "swimbench/optimizer/cubic_spline.hpp"

namespace swimbench::optimizer {

class Gait {
 public:
  // One row of periodic control points per shape mode (rows may differ in length).
  explicit Gait(const std::vector<std::vector<double>>& control_points);

  int size() const { return static_cast<int>(variables_.size()); }
  // Shape b, shape velocity bdot and shape acceleration bddot at time t.
  void sample(double t, double* b, double* bdot, double* bddot = nullptr) const;
  Eigen::VectorXd shape(double t) const;
  const std::vector<PeriodicCubicSpline>& variables() const { return variables_; }
  std::vector<std::vector<double>> control_points() const;
  // Times in [0, 1] where some shape variable changes cubic piece (its bddot has a kink), sorted,
  // with 0 and 1 included: integrators step between them.
  std::vector<double> breakpoints() const;

 private:
  std::vector<PeriodicCubicSpline> variables_;
};

}  // namespace swimbench::optimizer
