#pragma once
// The no-self-collision constraint: over the whole period, body points far apart in arclength
// stay at least a clearance apart (default two body radii, 0.02 L).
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

}  // namespace swimbench::optimizer
