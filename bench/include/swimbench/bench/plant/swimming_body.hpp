#pragma once
// The simulated robot's body in the tank, in SI units: its realised curvature is the sum of each
// actuator's own bending shape times that actuator's state (not the curvature anyone asked for),
// and it swims by the model's local connection with the plant's own fluid, which may differ from
// what the optimiser assumed. Time-domain: each step moves the reported frame (geometric centre,
// mean tangent angle) by exp(xi dt) with xi = A(b_mid) (b1 - b0) / dt.
#include <vector>

#include <opencv2/core/types.hpp>

#include "swimbench/optimizer/se2.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::bench {

struct Tank {
  double x_min = -0.6, x_max = 0.6, y_min = -0.4, y_max = 0.4;  // walls, metres
};

class SwimmingBody {
 public:
  // `shapes`: each actuator's curvature per unit state (model units, 1/L); `length` in metres.
  SwimmingBody(optimizer::Design shapes, optimizer::FluidModel fluid, double length,
               int segments = 100);

  // Moves from the current actuator states to `states` over dt seconds.
  void advance(const Eigen::VectorXd& states, double dt);
  // Places the body (a reset in simulation; the operator in the tank), keeping its shape.
  void reposition(const optimizer::SE2& pose_metres);
  // Sets shape and pose at once, without swimming there (the start of a simulation).
  void place(const Eigen::VectorXd& states, const optimizer::SE2& pose_metres);

  const optimizer::SE2& pose() const { return pose_; }  // reported frame in the tank, metres
  const Eigen::VectorXd& states() const { return states_; }
  // The true backbone (tail to head) in tank metres, and its curvature in 1/m, at `points`.
  std::vector<cv::Point2d> backbone(int points) const;
  std::vector<double> curvature(int points) const;
  // Distance from the nearest backbone point to the nearest wall (negative: through it).
  double wall_clearance(const Tank& tank) const;
  double length() const { return length_; }

 private:
  optimizer::SwimmerModel model_;
  double length_;
  optimizer::SE2 pose_;
  Eigen::VectorXd states_;
};

}  // namespace swimbench::bench
