#pragma once
// One pass over the gait's time samples that serves both the cost and the first-order term of
// the Lie-bracket estimate, so a full evaluation visits each sample once.
#include <vector>

#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer::detail {

struct GaitSweep {
  Twist first_order = Twist::Zero();  // mean of A(b) bdot: the line integral of the connection
  double cost_rate_mean = 0.0;        // mean of sqrt(P) (low Re) or a' M a (high Re)
};

GaitSweep sweep_gait(const SwimmerModel& model, const Gait& gait, int samples, bool with_cost);
double finish_cost(const SwimmerModel& model, const GaitSweep& sweep);
// Second-order term: the local Lie bracket over the cone from the mean shape to the gait, on
// its own grid of time samples.
Twist cone_bracket(const SwimmerModel& model, const Gait& gait, int time_samples,
                   int radial_points);

}  // namespace swimbench::optimizer::detail
