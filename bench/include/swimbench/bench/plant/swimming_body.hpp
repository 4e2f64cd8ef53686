#pragma once
// The kinematic body model (plant YAML `body.model: kinematic`), in SI units: its realised
// curvature is the sum of each actuator's own bending shape times that actuator's state (not the
// curvature anyone asked for), and it swims by the model's local connection with the plant's own
// fluid, which may differ from what the optimiser assumed. Time-domain: each step moves the
// reported frame (geometric centre, mean tangent angle) by exp(xi dt) with xi = A(b_mid) (b1 - b0)
// / dt.
#include <vector>

#include "swimbench/bench/plant/plant_body.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::bench {

class SwimmingBody : public PlantBody {
 public:
  // `shapes`: each actuator's curvature per unit state (model units, 1/L); `length` in metres.
  SwimmingBody(optimizer::Design shapes, optimizer::FluidModel fluid, double length,
               int segments = 100);

  void advance(const Eigen::VectorXd& states, double dt) override;
  void reposition(const optimizer::SE2& pose_metres) override;
  void place(const Eigen::VectorXd& states, const optimizer::SE2& pose_metres) override;

  const optimizer::SE2& pose() const override { return pose_; }
  const Eigen::VectorXd& states() const override { return states_; }
  std::vector<cv::Point2d> backbone(int points) const override;
  std::vector<double> curvature(int points) const override;
  double length() const override { return length_; }

 private:
  optimizer::SwimmerModel model_;
  double length_;
  optimizer::SE2 pose_;
  Eigen::VectorXd states_;
};

}  // namespace swimbench::bench
