#pragma once
// The no-self-collision constraint: over the whole period, body points far apart in arclength
// stay at least a clearance apart (default two body radii, 0.02 L).
#include <Eigen/Core>

#include "swimbench/optimizer/design_variables.hpp"
#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::optimizer {

struct SelfCollisionOptions {
  double clearance = 0.02;  // L
  // Only pairs further apart than this along the body: a body that brings them within the
  // clearance has folded onto itself (L). Neighbours closer along the body are bounded by their
  // arclength anyway, so a clearance must stay below half of this.
  double min_separation = 0.25;
  int time_samples = 24;
  int body_points = 51;
  double sharpness = 2000.0;  // of the smooth maximum (1/L)
};

struct SelfCollision {
  double min_distance;  // smallest distance between far-apart points over the samples (L)
  double aggregate;     // smooth max of (clearance - distance); feasible when <= 0
};

SelfCollision self_collision(const SwimmerModel& model, const Gait& gait,
                             const SelfCollisionOptions& o = {});

// The aggregate and its exact gradient with respect to the decision variables: the smooth
// maximum's weights back through each pair's distance, the interpolation between nodes and the
// trapezoidal backbone to the tangent angles, then to the shape variables (gait control points)
// and to the mode profiles (mode control points).
struct SelfCollisionGradient {
  SelfCollision value;
  Eigen::RowVectorXd gradient;
};
SelfCollisionGradient self_collision_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                                              int segments, const SelfCollisionOptions& o = {});

}  // namespace swimbench::optimizer
