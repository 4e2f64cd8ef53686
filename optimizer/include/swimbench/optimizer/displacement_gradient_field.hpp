#pragma once
// Where along the body and when in the cycle a change of curvature moves the swimmer (the
// paper's Fig. 3): G(s, t) with delta(displacement) = integral G(s, t) delta kappa(s, t) ds dt,
// for one component of the net displacement (in the frame at the end of the cycle). From the
// SE(2) variation of the displacement, xi = integral A(s) dkappa/dt ds, and one integration by
// parts in time:
//   G(s, t) = -d/dt [w(t)' A(s, t)] + w(t)' (D_s A) bdot,
// where w(t)' is the component's row of Ad_{g(1)^-1 g(t)} and D_s A the change of the connection
// when the tangent angle steps by one at s (a unit curvature impulse there).
#include <Eigen/Core>

#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

struct DisplacementGradientField {
  std::vector<double> s;       // the model's nodes
  std::vector<double> t;       // k / time_samples
  Eigen::MatrixXd field;       // rows t, columns s (per unit length and unit time)
  Eigen::MatrixXd connection;  // w(t)' A(s, t): what the first term differentiates, same grid
};

DisplacementGradientField displacement_gradient_field(const SwimmerModel& model, const Gait& gait,
                                                      Direction direction, int time_samples = 100);

}  // namespace swimbench::optimizer
