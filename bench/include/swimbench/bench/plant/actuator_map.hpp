#pragma once
// From the curvature a gait plan asks for to the setpoints of the robot's actuators: each
// actuator bends the body with its own shape kappa_k(s) times its gain, so the setpoints are the
// least-squares fit of sum_k gain_k kappa_k(s) u_k to the plan's kappa(s, t) along the body.
#include <vector>

#include <Eigen/Dense>

#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

class ActuatorMap {
 public:
  ActuatorMap(optimizer::Design shapes, std::vector<double> gains, int samples = 50);
  int actuators() const { return static_cast<int>(shapes_.size()); }
  // Setpoints for the curvature field sum_i modes_i(s) b_i.
  std::vector<double> setpoints(const optimizer::Design& modes, const Eigen::VectorXd& b) const;
  // RMS over s of what the actuators cannot make of that field (1/L).
  double residual(const optimizer::Design& modes, const Eigen::VectorXd& b) const;

 private:
  Eigen::VectorXd wanted(const optimizer::Design& modes, const Eigen::VectorXd& b) const;
  optimizer::Design shapes_;
  std::vector<double> s_;
  Eigen::MatrixXd basis_;  // samples x actuators: gain_k kappa_k(s_j)
  Eigen::MatrixXd pinv_;
};

}  // namespace swimbench::bench
