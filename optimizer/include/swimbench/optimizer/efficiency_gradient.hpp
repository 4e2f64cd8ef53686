#pragma once
// Exact gradients of the one-cycle displacement and of the cost with respect to the decision
// variables (design and gait control points).
//
// Displacement: for d/dt g = g xi^, a change of xi moves the end pose by
//   eta(1) = integral_0^1 Ad_{g(1)^-1 g(t)} dxi(t) dt      (body frame at the end),
// integrated with Gauss-Legendre points inside every knot interval of the gait, at poses from
// the adaptive integration (its continuous extension); dxi comes from the connection's change.
// Every change of the body is a change of its tangent-angle field, so at each time sample one
// reverse pass (SwimmerModel::connection_sensitivities, metric_sensitivity) gives a scalar's
// gradient over that field, and every variable's derivative is a dot product with it: the cost
// of a gradient does not grow with the number of mode control points.
// Cost: exact at both Re. At high Re the metric's second derivatives enter only along bd and
// along M^-1 F: the rate of change of a metric sensitivity along them, exact from the reverse
// pass run on dual numbers.
#include <Eigen/Core>

#include "swimbench/optimizer/design_variables.hpp"
#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

struct PartsGradient {
  SE2 displacement;
  double cost = 0.0;
  Eigen::Matrix<double, 3, Eigen::Dynamic> displacement_gradient;  // d(x, y, theta) / dx_k
  Eigen::RowVectorXd cost_gradient;
  std::vector<double> step_times;  // of the displacement integration at x
};

struct GradientOptions {
  int segments = 100;
  int time_samples = 100;
  double tolerance = 1e-9;
  int gauss_points = 8;  // per knot interval of the gait (4 leave ~1e-5 relative error)
  bool displacement_gradient = true;  // false: the displacement's value only
};

PartsGradient parts_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                             const GradientOptions& o = {});

}  // namespace swimbench::optimizer
