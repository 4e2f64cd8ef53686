#pragma once
// What the plant needs of a robot body, whichever model computes it: the kinematic body (the
// optimiser's own connection, swimming_body.hpp) or the elastic rod (elastic_body.hpp). The
// plant, its camera, its truth and the trials see only this.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "swimbench/optimizer/se2.hpp"

namespace swimbench::bench {

struct Tank {
  double x_min = -0.6, x_max = 0.6, y_min = -0.4, y_max = 0.4;  // walls, metres
};

// What the actuators did to the body over the last step (elastic body; zeros for the kinematic
// one, whose actuators do no work it could know of).
struct BodyLoads {
  std::vector<double> moment;  // N m: each actuator's active moment where it bends the body most
  std::vector<double> power;   // W: each actuator's mean power over the last step (signed)
  std::vector<double> work;    // J: each actuator's work since the body was placed
};

class PlantBody {
 public:
  virtual ~PlantBody() = default;
  // Moves from the current actuator states to `states` over dt seconds.
  virtual void advance(const Eigen::VectorXd& states, double dt) = 0;
  // Places the body (a reset in simulation; the operator in the tank), keeping its shape.
  virtual void reposition(const optimizer::SE2& pose_metres) = 0;
  // Sets shape and pose at once, at rest, without swimming there (the start of a simulation).
  virtual void place(const Eigen::VectorXd& states, const optimizer::SE2& pose_metres) = 0;

  virtual const optimizer::SE2& pose() const = 0;  // reported frame in the tank, metres
  virtual const Eigen::VectorXd& states() const = 0;
  // The true backbone (tail to head) in tank metres, and its curvature in 1/m, at `points`
  // evenly spaced in arclength.
  virtual std::vector<cv::Point2d> backbone(int points) const = 0;
  virtual std::vector<double> curvature(int points) const = 0;
  virtual double length() const = 0;
  virtual BodyLoads loads() const { return {}; }
  // False once the state became non-finite; the body then stays where it last was finite.
  virtual bool finite() const { return true; }

  // Distance from the nearest backbone point to the nearest wall (negative: through it).
  double wall_clearance(const Tank& tank) const;
};

}  // namespace swimbench::bench
